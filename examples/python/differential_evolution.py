#!/usr/bin/env python3
"""scipy's differential evolution over raisc.Problem beside raisc's PSO, on the same budget (docs/python.md).

HOSM-NSTSM's four gains on class B (two road realisations per evaluation,
5 s runs): scipy.optimize.differential_evolution, vectorised over
``Problem.objective``/``Problem.constraints`` (each generation one batch
in raisc's batch evaluator), against ``raisc.tune``'s PSO with the same
number of evaluations and the same realisations. Prints each one's best
objective (mean RMS body acceleration [m/s^2]), whether it meets the
constraints, its evaluations and its wall time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/differential_evolution.py [swarm iterations]
"""
import sys
import time

import numpy as np
from scipy.optimize import NonlinearConstraint, differential_evolution

import raisc

swarm, iterations = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) > 2 else (20, 10)
budget = swarm * iterations
scenario = {"simulation.duration": 5.0}
problem = raisc.Problem("hosm", "B", set=scenario, realisations=2, seed=1)

# DE's population is popsize x dimension; maxiter generations after the first.
popsize = max(1, swarm // problem.dimension)
generations = budget // (popsize * problem.dimension) - 1
t0 = time.perf_counter()
de = differential_evolution(
    lambda X: problem.objective(X, axis=0), problem.bounds, popsize=popsize, maxiter=generations, tol=0, polish=False,
    seed=1, vectorized=True, updating="deferred",
    constraints=NonlinearConstraint(lambda X: problem.constraints(X, axis=0), -np.inf, 0.0))
de_time = time.perf_counter() - t0
de_evaluations = problem.evaluations
g = problem.constraints(de.x)

t0 = time.perf_counter()
pso = raisc.tune("hosm", "B", set=scenario, swarm=swarm, iterations=iterations, realisations=2, held_out=0, seed=1)
pso_time = time.perf_counter() - t0
row = {k: v[0] for k, v in pso.table.items()}

print(f"budget {budget} evaluations (2 realisations each) on {problem.get_name()}")
print(f"scipy DE : best {problem.objective(de.x):.5f} m/s^2, feasible {bool((g <= 0).all())}, "
      f"{de_evaluations} evaluations, {de_time:.2f} s; gains {problem.gains(de.x)}")
print(f"raisc PSO: best {float(row['objective']):.5f} m/s^2, feasible {row['feasible']}, "
      f"{int(row['evaluations'])} evaluations, {pso_time:.2f} s; gains {pso.gains_of('B')}")
