"""Hydrodynamics of the Yergey et al. (2010) incipient-motion study.

Pure numpy physics (``units``, ``profile``, ``concentration``, ``forces``) and the
YADE PyRunner that applies it (``coupling``, the only module that imports YADE).
"""
