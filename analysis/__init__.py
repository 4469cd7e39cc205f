"""Analysis of stored results: never imports YADE."""
