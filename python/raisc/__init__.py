"""raisc from Python: the same library as the ``raisc`` command, numpy in and out.

Every keyword comes from the registries the CLI's flags and the study keys
come from (``raisc.keys()``, ``raisc.keys(stage="tune")``); a bad value is
a :class:`ConfigError` (a ``ValueError``) with exactly the CLI's message.
Long calls release the GIL and stop on Ctrl-C (``KeyboardInterrupt``).
See docs/python.md.
"""
from ._raisc import ConfigError, Run, __version__, git_commit
from ._config import Config, keys
from ._runs import simulate, simulate_many
from ._tables import Table, column_unit, read_table
from ._problem import Problem
from ._workflows import (ClassifierModel, FitResult, ParetoResult, StudyResult, TuneResult, classify, fit_actuator,
                         pareto, run_study, train_classifier, tune)

__all__ = [
    "ConfigError", "Run", "Config", "keys", "simulate", "simulate_many", "Table", "column_unit", "read_table", "Problem",
    "tune", "TuneResult", "pareto", "ParetoResult", "train_classifier", "ClassifierModel", "classify", "fit_actuator",
    "FitResult", "run_study", "StudyResult", "__version__", "git_commit",
]
