"""raisc.simulate and raisc.simulate_many."""
from . import _raisc as _core
from ._config import plain


def simulate(config=None, set=None, trace=False):
    """One closed-loop run, as ``raisc simulate``.

    ``config``: None (the paper's defaults), a dict nested as the YAML file,
    the path of one, or a :class:`raisc.Config`; ``set``: a dict of dotted
    keys, each applied as ``--set key=value``. Returns a :class:`raisc.Run`
    (``.status``, ``.metrics``, with ``trace=True`` ``.trace``: numpy arrays
    over the run's memory). A diverged run is a Run with its status; bad
    input raises :class:`raisc.ConfigError`.
    """
    return _core._simulate(plain(config), set, bool(trace))


def simulate_many(configs, threads=0, set=None):
    """Many runs at once: the GIL released, the runs in raisc's task pool and
    simulator lanes over ``threads`` threads (0: all cores). Each Run is the
    one :func:`simulate` gives for that configuration, bit for bit. ``set``
    applies to every configuration."""
    return _core._simulate_many([plain(c) for c in configs], set, int(threads))
