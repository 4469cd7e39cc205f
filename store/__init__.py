"""The study's data layer, pure Python (no YADE, no plotting): where things are (``paths``), the
domains, bed methods and resources that make a bed set (``setups``), every run parameter with its
unit and allowed values (``spec``), the results files (``files``), yade-batch tables (``tables``),
the committed reference results (``archive``), stored runs (``runs``) and the declaration of a study
(``declare``). Both yade_scripts/ and analysis/ build on it; it imports nothing of theirs.
"""
