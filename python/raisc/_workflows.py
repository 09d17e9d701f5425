"""The workflows: tune, pareto, train_classifier, classify, fit_actuator, run_study.

tune, pareto, train_classifier and fit_actuator run the CLI's own
subcommand in this process (the GIL released), their keywords the keys of
the stage kind's section (``raisc.keys(stage=KIND)``) given as its flags,
so they write the files ``raisc tune`` etc. write, with their sidecars,
into ``out`` (or a temporary directory), and the result reads them back.
"""
import contextlib
import os
import shutil
import tempfile

import numpy as np

from . import _raisc as _core
from ._config import plain
from ._tables import Table, read_table

_EXIT_RUN_FAILED = 3


@contextlib.contextmanager
def _workdir(out):
    """(scratch dir for inputs, output dir): out kept; a dir we created removed on failure."""
    scratch = tempfile.mkdtemp(prefix="raisc-")
    created = False
    try:
        if out is None:
            yield scratch, scratch
        else:
            out = os.fspath(out)
            if not os.path.isdir(out):
                os.makedirs(out)
                created = True
            try:
                yield scratch, out
            except BaseException:
                if created:
                    shutil.rmtree(out, ignore_errors=True)
                raise
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _table(path):
    return read_table(path, pandas=False) if os.path.exists(path) else None


def _scenario_args(scratch, config, set, controller, duration_flag=True):
    path = os.path.join(scratch, "config.yaml")
    ctl, duration = _core._write_resolved_config(plain(config), set, controller or "", path)
    args = ["--config", path]
    if duration_flag:  # the subcommand's own --duration default must not replace the configuration's
        args += ["--duration", repr(float(duration))]
    return args, ctl


def _roads(roads):
    """A class, or classes; anything else goes to the key's own rule."""
    return [roads] if isinstance(roads, str) else list(roads) if isinstance(roads, (list, tuple)) else roads


class TuneResult:
    """What ``raisc tune`` wrote: the controller database (``database``, a
    dict; ``database_yaml``, usable as ``--gains``), the per-class table,
    the iteration log and the gains table (raisc.Table each), ``feasible``
    (every class), ``files`` (their paths when ``out`` was given)."""

    def __init__(self, controller, roads, feasible, database_yaml, table, log, gains, files):
        self.controller, self.roads, self.feasible = controller, roads, feasible
        self.database_yaml, self.table, self.log, self.gains, self.files = database_yaml, table, log, gains, files
        self.database = _core._parse_yaml(database_yaml)

    def gains_of(self, road):
        """The tuned gains of road class ``road`` by name."""
        return dict(self.database["sets"][road]["gains"])

    def __repr__(self):
        return f"raisc.TuneResult({self.controller} on {', '.join(self.roads)}, feasible={self.feasible})"


def tune(controller, roads=None, config=None, set=None, out=None, threads=0, **options):
    """Tune ``controller``'s gains per road class, as ``raisc tune``.

    ``roads``: ISO classes (default the tune key's, B); ``options``: the
    keys of ``raisc.keys(stage="tune")`` (swarm, iterations, realisations,
    objective, seed, ...). Writes controller_db.yaml, tune.csv,
    tune_log.csv and tune_gains.csv into ``out`` when given.
    """
    with _workdir(out) as (scratch, d):
        scen, ctl = _scenario_args(scratch, config, set, controller)
        names = {"database": "controller_db.yaml", "table": "tune.csv", "log": "tune_log.csv", "gains": "tune_gains.csv"}
        paths = {k: os.path.join(d, v) for k, v in names.items()}
        if roads is not None:
            options = dict(options, roads=_roads(roads))
        args = ["tune", "--controller", ctl, "--display", "off", "--threads", str(_core._threads(int(threads)))] + scen
        args += ["--out", paths["database"], "--metrics", paths["table"], "--log", paths["log"], "--table", paths["gains"]]
        args += _core._workflow_args("tune", options)
        code = _core._run_command(args)
        with open(paths["database"], encoding="utf-8") as f:
            db = f.read()
        table = _table(paths["table"])
        return TuneResult(ctl, list(table["road"]), code != _EXIT_RUN_FAILED, db, table, _table(paths["log"]),
                          _table(paths["gains"]), None if out is None else list(paths.values()))


class ParetoResult:
    """What ``raisc pareto`` wrote: ``front`` (one row per non-dominated
    point), ``summary`` (per road class: the passive point, the
    hypervolume), ``log`` (raisc.Table each); ``files`` when ``out`` was given."""

    def __init__(self, front, summary, log, files, found):
        self.front, self.summary, self.log, self.files, self.found = front, summary, log, files, found

    def __repr__(self):
        return f"raisc.ParetoResult({self.front.rows} points)"


def pareto(controller=None, roads=None, config=None, set=None, out=None, threads=0, **options):
    """A design's Pareto front per road class by NSGA-II, or with
    ``model="h2"`` the closed-form reference front, as ``raisc pareto``.
    ``options``: the keys of ``raisc.keys(stage="pareto")``. Writes
    pareto_front.csv, pareto_summary.csv and pareto_log.csv into ``out``."""
    with _workdir(out) as (scratch, d):
        scen, ctl = _scenario_args(scratch, config, set, controller)
        names = {"front": "pareto_front.csv", "summary": "pareto_summary.csv", "log": "pareto_log.csv"}
        paths = {k: os.path.join(d, v) for k, v in names.items()}
        if roads is not None:
            options = dict(options, roads=_roads(roads))
        args = ["pareto", "--threads", str(_core._threads(int(threads)))] + scen
        if controller is not None:
            args += ["--controller", ctl]
        args += ["--out", paths["front"], "--summary", paths["summary"], "--log", paths["log"]]
        args += _core._workflow_args("pareto", options)
        code = _core._run_command(args)
        return ParetoResult(_table(paths["front"]), _table(paths["summary"]), _table(paths["log"]),
                            None if out is None else list(paths.values()), code != _EXIT_RUN_FAILED)


class ClassifierModel:
    """A trained road classifier (``raisc train-classifier``'s model YAML):
    ``yaml`` (its text, what ``classify(model=...)`` reads), ``model`` (a
    dict), the report tables (``scores``, ``confusion``, ``roc``,
    ``fig6a``, ``validation``; raisc.Table each). Pickles."""

    def __init__(self, yaml_text, tables, files=None):
        self.yaml = yaml_text
        self.model = _core._parse_yaml(yaml_text)
        self.scores = tables.get("scores")
        self.confusion = tables.get("confusion")
        self.roc = tables.get("roc")
        self.fig6a = tables.get("fig6a")
        self.validation = tables.get("validation")
        self.files = files

    @classmethod
    def load(cls, path):
        with open(os.fspath(path), encoding="utf-8") as f:
            return cls(f.read(), {})

    def __repr__(self):
        return f"raisc.ClassifierModel(method={self.model.get('method')!r}, classes={self.model.get('classes')})"


def train_classifier(config=None, set=None, out=None, threads=0, controller_db=None, **options):
    """Train the road classifier (Sect 3.3), as ``raisc train-classifier``.
    ``options``: the keys of ``raisc.keys(stage="train-classifier")``;
    ``controller_db``: the gain sets A, B, C (default the paper's Table 2).
    Writes classifier.yaml and its report tables into ``out`` when given."""
    with _workdir(out) as (scratch, d):
        scen, _ = _scenario_args(scratch, config, set, None, duration_flag=False)
        model = os.path.join(d, "classifier.yaml")
        args = ["train-classifier", "--threads", str(_core._threads(int(threads)))] + scen
        args += ["--out", model, "--report-dir", d]
        if controller_db is not None:
            args += ["--controller-db", os.fspath(controller_db)]
        args += _core._workflow_args("train-classifier", options)
        _core._run_command(args)
        with open(model, encoding="utf-8") as f:
            text = f.read()
        names = {"scores": "classifier_scores.csv", "fig6a": "fig6a_insensitive_index.csv", "roc": "fig6b_roc.csv",
                 "confusion": "confusion.csv", "validation": "validation_frames.csv"}
        tables = {k: _table(os.path.join(d, v)) for k, v in names.items()}
        files = None if out is None else [model] + [os.path.join(d, v) for v in names.values()]
        return ClassifierModel(text, tables, files)


def classify(signal, rate_hz, speed_kmh=None, method=None, model=None, body=None, config=None, set=None):
    """Classify a signal frame by frame, as ``raisc classify``.

    ``signal``: the wheel acceleration [m/s^2] (a body_acc model's: the
    body's) sampled at ``rate_hz``; ``model``: a classifier YAML path or a
    :class:`ClassifierModel`, or ``method="iso_psd"`` (no model: the road
    PSD fitted from both accelerometers, ``body`` the body acceleration;
    ``config``/``set`` the vehicle). Returns a raisc.Table: t_s (from the
    first sample), class ('' when unknown), p_<class> (NaN when unknown),
    status and reason.
    """
    path = text = None
    if isinstance(model, ClassifierModel):
        text = model.yaml
    elif model is not None:
        path = os.fspath(model)
    cols = _core._classify(signal, body, float(rate_hz), speed_kmh, path, text, method, plain(config), set)
    return Table({k: (v if isinstance(v, np.ndarray) else np.array(v, dtype=str)) for k, v in cols.items()})


class FitResult:
    """What ``raisc fit-actuator`` wrote: ``status`` (ok, or why not),
    ``report`` (per parameter: initial, fitted, std_error, status),
    ``actuator_yaml`` (the fitted ``actuator:`` section, a --config; None
    when nothing was fitted), ``actuator`` (its dict, usable as
    ``config=``), ``weak`` (the parameters the record did not determine),
    ``outliers`` (raisc.Table or None). Pickles."""

    def __init__(self, ok, report, actuator_yaml, outliers, files):
        self.ok, self.report, self.actuator_yaml, self.outliers, self.files = ok, report, actuator_yaml, outliers, files
        values = _core._parse_yaml(actuator_yaml) if actuator_yaml else None
        self.weak = list(values.pop("weak", [])) if values else []
        self.actuator = values
        self.fitted = ({str(p): float(v) for p, v in zip(report["parameter"], report["fitted"])}
                       if report is not None else {})

    def __repr__(self):
        return f"raisc.FitResult(ok={self.ok}, fitted={self.fitted})"


_FIT_KEYS = ("fit", "initial_factor", "huber_scale", "segments", "max_step", "weak_threshold")


def _assignments(name, values):
    if values is None:
        return []
    if not isinstance(values, dict):
        raise _core.ConfigError(f"{name}: expected a dict of actuator parameters, e.g. {{'P_s': 1.034e7}}")
    return [f"--{name}", ",".join(f"{k}={float(v)!r}" for k, v in values.items())]


def fit_actuator(time, valve, velocity, force, config=None, set=None, out=None, fix=None, initial=None, truth=None,
                 design=None, **options):
    """Fit the actuator's alpha, C_tp and Cd_w to a bench record, as ``raisc fit-actuator``.

    ``time`` [s], ``valve`` (spool command U [m]), ``velocity`` (piston
    relative velocity [m/s]), ``force`` [N]: arrays of one length.
    ``config``/``set``: the nominal actuator (the fit's start, with
    ``initial_factor``); ``fix``/``initial``: dicts of known values and
    start values; ``truth``, ``design``: YAML paths as the CLI's flags;
    ``options``: fit, initial_factor, huber_scale, segments, max_step,
    weak_threshold. Writes fit_report.csv, actuator.yaml, fit_outliers.csv
    into ``out`` when given.
    """
    for k in options:
        if k not in _FIT_KEYS:
            raise _core.ConfigError(f"{k}: unknown option of fit_actuator (one of {', '.join(_FIT_KEYS)})")
    with _workdir(out) as (scratch, d):
        data = os.path.join(scratch, "record.csv")
        _core._write_bench_record(time, valve, velocity, force, plain(config), set, data)
        scen, _ = _scenario_args(scratch, config, set, None, duration_flag=False)
        paths = {"report": os.path.join(d, "fit_report.csv"), "actuator": os.path.join(d, "actuator.yaml"),
                 "outliers": os.path.join(d, "fit_outliers.csv")}
        args = ["fit-actuator", "--data", data] + scen
        args += ["--report", paths["report"], "--out", paths["actuator"], "--outliers", paths["outliers"]]
        args += _assignments("fix", fix) + _assignments("initial", initial)
        if truth is not None:
            args += ["--truth", os.fspath(truth)]
        if design is not None:
            args += ["--design", os.fspath(design)]
        args += _core._workflow_args("fit-actuator", options)
        code = _core._run_command(args)
        act = None
        if os.path.exists(paths["actuator"]):
            with open(paths["actuator"], encoding="utf-8") as f:
                act = f.read()
        return FitResult(code != _EXIT_RUN_FAILED, _table(paths["report"]), act, _table(paths["outliers"]),
                         None if out is None else [p for p in paths.values() if os.path.exists(p)])


class StudyResult:
    """A study's run (``raisc run``): ``name``, ``out`` (its directory),
    ``stages`` (per stage: name, kind, cached, skipped, cases, failed,
    resumed, files, wall_s), ``ok`` (no case failed). ``table(name)`` reads
    one of its CSV files."""

    def __init__(self, name, out, stages, any_failed):
        self.name, self.out, self.stages, self.ok = name, out, stages, not any_failed

    def table(self, name, pandas=None):
        path = name if os.path.isabs(name) else os.path.join(self.out, name)
        return read_table(path if path.endswith(".csv") else path + ".csv", pandas=pandas)

    def __repr__(self):
        return f"raisc.StudyResult({self.name!r}, {len(self.stages)} stages, ok={self.ok})"


def run_study(path, out=None, profile=None, threads=0, resume=False, force=False, only=None):
    """Run a YAML study, as ``raisc run PATH`` (``out`` default results/NAME;
    ``only``: these stages and what they need). Ctrl-C stops it between
    cases; ``resume=True`` continues with identical tables."""
    only = [only] if isinstance(only, str) else only
    name, d, stages, failed = _core._run_study(os.fspath(path), out, profile, int(threads), bool(resume), bool(force), only)
    return StudyResult(name, d, stages, failed)


def _document(fn, kind, only=None):
    """Appends the workflow's keywords, from the registry itself, to its docstring."""
    lines = []
    for k in _core._keys("passive", "quarter", kind):
        if only is not None and k["key"] not in only:
            continue
        unit = f", {k['unit']}" if k["unit"] not in ("", "-") else ""
        lines.append(f"        {k['key']} [{k['type']}{unit}] = {k['default']!r}: {k['doc']}")
    fn.__doc__ = (fn.__doc__ or "") + "\n    Keywords (the keys of raisc.keys(stage=%r), the CLI's flags):\n%s\n" % (
        kind, "\n".join(lines))


for _fn, _kind in ((tune, "tune"), (pareto, "pareto"), (train_classifier, "train-classifier")):
    _document(_fn, _kind)
_document(fit_actuator, "fit-actuator", _FIT_KEYS)
