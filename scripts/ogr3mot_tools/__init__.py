"""Python tools of ogr3mot: the sequence format, dataset converters, evaluation and baselines."""
