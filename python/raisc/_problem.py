"""raisc.Problem: the tuning problem for pygmo, scipy and any optimiser."""
import numpy as np

from . import _raisc as _core
from ._config import plain


class Problem:
    """The problem ``raisc tune`` solves, for another optimiser.

    ``Problem(controller, roads="B", config=None, set=None, threads=0, **options)``:
    the gains of ``controller`` (decision vector, in its ranges) minimising
    the tuning objective on ISO road class(es) ``roads`` under the
    constraints g(x) <= 0 (stroke, force, tyre load: the paper's Table 2).
    ``options`` are the tune keys that shape the problem (realisations,
    aggregate, sprung_mass_scatter, objective, evaluator, seed: the keys of
    ``raisc.keys(stage="tune")``). Several roads: one gain set for all, the
    mean objective, each constraint the worst road's.

    pygmo's user-defined problem protocol (fitness, batch_fitness,
    get_bounds, get_nobj, get_nic, get_nec, get_name): ``pygmo.problem(p)``.
    For scipy: ``objective``, ``constraints`` (both take one point or many,
    the gains along ``axis``), ``bounds``. Batches run in raisc's batch
    evaluator (the task pool and the simulator lanes, GIL released); the
    last call's points are kept, so objective and constraints of the same
    points cost one evaluation (``evaluations`` counts the points
    evaluated). Pickles (by its arguments).
    """

    def __init__(self, controller, roads="B", config=None, set=None, threads=0, **options):
        roads = [roads] if isinstance(roads, str) else list(roads)
        self._args = (controller, roads, plain(config), set, int(threads), dict(options))
        self._core = _core._TuningProblem(controller, roads, plain(config), set, dict(options), int(threads))
        self._memo = {}  # the last call's points (bytes) -> (fitness row, status)
        self._last_status = []
        self.evaluations = 0

    # -- what it is
    @property
    def names(self):
        """The gains, in decision-vector order."""
        return list(self._core.names)

    @property
    def dimension(self):
        return self._core.dimension

    @property
    def bounds(self):
        """[(low, high), ...] per gain (scipy's bounds)."""
        return list(zip(self._core.lower, self._core.upper))

    def gains(self, x):
        """The gains of decision vector x by name."""
        return dict(zip(self.names, (float(v) for v in np.asarray(x, dtype=float))))

    # -- evaluation
    def evaluate(self, points):
        """Rows (objective, g_1, ..., g_m) of the rows of ``points`` (n x dimension).

        The points of the last call are kept: a point asked for again (scipy
        asks for the constraints of a generation, then for the objective of
        some of its points) is not evaluated twice."""
        pts = np.ascontiguousarray(np.atleast_2d(np.asarray(points, dtype=float)))
        keys = [row.tobytes() for row in pts]
        memo = self._memo
        todo = [i for i, k in enumerate(keys) if k not in memo]
        if todo:
            f, ok, status = self._core.evaluate(pts[todo])
            self.evaluations += len(todo)
            fresh = {keys[i]: (f[j], status[j]) for j, i in enumerate(todo)}
        else:
            fresh = {}
        rows = [memo[k] if k in memo else fresh[k] for k in keys]
        self._memo = {k: r for k, r in zip(keys, rows)}
        self._last_status = [r[1] for r in rows]
        return np.array([r[0] for r in rows]).reshape(len(rows), -1)

    @property
    def last_status(self):
        """The statuses of the last batch's points ("ok" or what failed)."""
        return list(self._last_status)

    def _points(self, x, axis):
        a = np.asarray(x, dtype=float)
        if a.ndim == 1:
            return a[None, :], True
        return (a if axis in (-1, 1) else a.T), False

    def objective(self, x, axis=-1):
        """The objective of one point (a float) or of many (the gains along
        ``axis``: -1 rows of points; 0 scipy's vectorised shape, gains x points)."""
        pts, one = self._points(x, axis)
        f = self.evaluate(pts)[:, 0]
        return float(f[0]) if one else f

    def constraints(self, x, axis=-1):
        """g(x) <= 0 of one point (an array of m) or of many (points x m, or m
        x points for ``axis=0``): scipy's ``NonlinearConstraint(p.constraints, -inf, 0)``."""
        pts, one = self._points(x, axis)
        g = self.evaluate(pts)[:, 1:]
        return g[0] if one else (g if axis in (-1, 1) else g.T)

    # -- pygmo's protocol
    def fitness(self, x):
        return self.evaluate(np.asarray(x, dtype=float)[None, :])[0]

    def batch_fitness(self, dvs):
        d = self.dimension
        pts = np.asarray(dvs, dtype=float).reshape(-1, d)
        return self.evaluate(pts).ravel()

    def has_batch_fitness(self):
        return True

    def get_bounds(self):
        return (list(self._core.lower), list(self._core.upper))

    def get_nobj(self):
        return 1

    def get_nic(self):
        return self._core.constraint_count

    def get_nec(self):
        return 0

    def get_name(self):
        return f"raisc tuning: {self._args[0]} on {'+'.join(self._args[1])}"

    def get_extra_info(self):
        return f"gains {', '.join(self.names)}; g = stroke, force, tyre load over their limits - 1"

    def __reduce__(self):
        controller, roads, config, set, threads, options = self._args
        return (_rebuild, (controller, roads, config, set, threads, options))

    def __repr__(self):
        return f"raisc.Problem({self.get_name()}, gains {self.names})"


def _rebuild(controller, roads, config, set, threads, options):
    return Problem(controller, roads, config, set, threads, **options)
