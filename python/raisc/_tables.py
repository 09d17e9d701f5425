"""Tables raisc wrote: raisc.read_table, raisc.Table, raisc.column_unit."""
import json
import os

import numpy as np

from . import _raisc as _core

# The unit of a column is its name's suffix (metric_columns.hpp: _m_s2,
# _m, _N, _rad_s2; ratios bare). Longest suffix first.
_UNITS = [
    ("_m2_s4_per_hz", "(m/s^2)^2/Hz"), ("_rad_s2", "rad/s^2"), ("_m_s2", "m/s^2"), ("_rad_s", "rad/s"), ("_m_s", "m/s"),
    ("_kmh", "km/h"), ("_hz", "Hz"), ("_Hz", "Hz"), ("_Pa", "Pa"), ("_rad", "rad"), ("_N", "N"), ("_m", "m"),
    ("_s", "s"),
]


def column_unit(name):
    """The unit of a column named as raisc names them ("rms_body_acc_m_s2": "m/s^2"); "" when bare."""
    for suffix, unit in _UNITS:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit
    return ""


class Table(dict):
    """Columns by name: numpy float arrays (an empty field is NaN), or arrays
    of text. ``units`` (by column), ``provenance`` (the sidecar
    ``FILE.json``, or None) and ``path``."""

    def __init__(self, columns, path=None, provenance=None):
        super().__init__(columns)
        self.path = path
        self.provenance = provenance
        self.units = {name: column_unit(name) for name in columns}

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0

    def to_pandas(self):
        """A pandas DataFrame of the columns (``attrs``: units, provenance, path)."""
        import pandas as pd
        df = pd.DataFrame(dict(self))
        df.attrs.update(units=dict(self.units), provenance=self.provenance, path=self.path)
        return df

    def __reduce__(self):
        return (_rebuild_table, (dict(self), self.path, self.provenance))

    def __repr__(self):
        return f"raisc.Table({self.rows} rows: {', '.join(self.keys())})"


def _rebuild_table(columns, path, provenance):
    return Table(columns, path, provenance)


def _columns(path):
    cols = _core._read_columns(path)
    return {k: (v if isinstance(v, np.ndarray) else np.array(v, dtype=str)) for k, v in cols.items()}


def read_table(path, pandas=None):
    """A CSV table raisc wrote, read by the same CSV rule as raisc's own readers.

    Returns a pandas DataFrame (``attrs``: units, provenance) when pandas is
    installed and ``pandas`` is not False, else a :class:`raisc.Table`.
    ``pandas=True`` requires pandas.
    """
    path = os.fspath(path)
    provenance = None
    if os.path.exists(path + ".json"):
        with open(path + ".json", encoding="utf-8") as f:
            provenance = json.load(f)
    table = Table(_columns(path), path, provenance)
    if pandas is False:
        return table
    try:
        import pandas as _pd  # noqa: F401
    except ImportError:
        if pandas:
            raise
        return table
    return table.to_pandas()
