"""Configurations: raisc.Config and raisc.keys."""
import copy

from . import _raisc as _core


class Config:
    """A validated configuration with every key resolved (``raisc simulate --print-config``).

    ``Config(config=None, set=None)``: ``config`` a dict nested as the YAML
    file, the path of one, or another Config; ``set`` a dict of dotted keys
    applied after it, each as ``--set key=value``. Pickles (as its values),
    and is accepted wherever a ``config=`` is.
    """

    __slots__ = ("_values",)

    def __init__(self, config=None, set=None):
        self._values = _core._resolve(plain(config), set)

    @classmethod
    def _from_values(cls, values):
        c = cls.__new__(cls)
        c._values = values
        return c

    def to_dict(self):
        """The configuration as a dict nested as the YAML file (a copy)."""
        return copy.deepcopy(self._values)

    def with_set(self, set):
        """A new Config: this one with the dotted keys of ``set`` applied."""
        return Config(self, set)

    def __getitem__(self, path):
        """The value of a dotted key, e.g. ``cfg["vehicle.sprung_mass"]``."""
        node = self._values
        for part in path.split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(path)
            node = node[part]
        return copy.deepcopy(node)

    def __eq__(self, other):
        return isinstance(other, Config) and self._values == other._values

    def __reduce__(self):
        return (Config._from_values, (self._values,))

    def __repr__(self):
        c = self._values.get("controller", {}).get("type", "?")
        r = self._values.get("road", {})
        return f"raisc.Config(controller={c!r}, road={r.get('type')}:{r.get('class')}, speed_kmh={r.get('speed_kmh')})"


def plain(config):
    """What the core takes for a config: a Config's values, else the argument."""
    return config._values if isinstance(config, Config) else config


def keys(controller="passive", layout="quarter", stage=None):
    """Every configuration key as a dict (path, type, unit, default, doc), as ``raisc keys``.

    ``controller`` and ``layout`` choose which controller and vehicle keys
    exist; ``stage`` (a stage kind such as "tune", "pareto",
    "train-classifier", or "all") lists that workflow's keys instead, which
    are the workflow function's keywords (with ``key`` and ``flag``).
    """
    return _core._keys(controller, layout, stage)
