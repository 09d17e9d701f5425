#!/usr/bin/env python3
"""Predicted wall time and efficiency of a raisc study on R MPI ranks.

    predict_scaling.py TIMINGS.csv [--ranks 1,2,8,64,512] [--latency-us L]
                       [--dispatch-us D] [--broadcast-us B] [--out FILE.csv]

TIMINGS.csv is what `raisc run STUDY --timings TIMINGS.csv` writes (one
stage row, one row per batch, one row per distributed task with its time).
L, D and B come from `mpirun -n 2 build/bench_mpi` (docs/scaling.md):
L = pingpong_us (one message, one way), D = the root's time to serve one
request (task_round_us - 2 L), B = broadcast_64KiB_us.

The model (assumptions listed in docs/scaling.md):
  * every rank has one thread; a task takes the time measured for it;
  * the hand-out is raisc's: tasks in index order, each to the first worker
    that asks; a worker on another rank asks the root (one message, latency
    L), waits its turn at the root's single dispatcher (service time D per
    request, first come first served), gets the reply (L) and sends its
    result with its next request; the root's own thread takes tasks
    without messages;
  * a batch ends when its last task ends; a tune batch (map) then
    broadcasts its results: B * ceil(log2 R);
  * what is not in a batch (a stage's set-up and writing, the root-only
    stages: fit-actuator, train-classifier, paper-tables) takes the time it
    took in the measured run, on every R.
"""
import argparse
import csv
import heapq
import math
import sys
from collections import OrderedDict


def read_timings(path):
    stages = OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            st = stages.setdefault(row["stage"], {"kind": row["kind"], "wall": 0.0, "batches": {}, "batch_wall": {}})
            if row["record"] == "stage":
                st["wall"] = float(row["seconds"])
            elif row["record"] == "batch":
                st["batch_wall"][int(row["batch"])] = float(row["seconds"])
            elif row["record"] == "task":
                st["batches"].setdefault(int(row["batch"]), []).append((int(row["task"]), float(row["seconds"])))
            else:
                sys.exit(f"{path}: record '{row['record']}': must be stage, batch or task")
    for st in stages.values():
        for b in st["batches"].values():
            b.sort()
    return stages


def batch_time(tasks, ranks, latency, dispatch):
    """Simulated wall time of one batch on `ranks` single-thread ranks."""
    times = [t for _, t in tasks]
    n = len(times)
    if n == 0:
        return 0.0
    if ranks == 1:
        return sum(times)
    nxt = 0
    dispatcher_free = 0.0
    finish = 0.0
    # Events: (time, kind, rank). The root (rank 0) takes tasks directly.
    events = [(0.0, 1, r) for r in range(1, ranks)]  # workers' first requests leave at 0
    root_free = 0.0
    # The root's thread and the dispatcher run side by side; interleave them
    # by always advancing the earliest event.
    heapq.heapify(events)
    heapq.heappush(events, (0.0, 0, 0))
    while events:
        t, kind, r = heapq.heappop(events)
        if kind == 0:  # the root's thread is free at t
            if nxt >= n:
                continue
            i = nxt
            nxt += 1
            done = t + times[i]
            finish = max(finish, done)
            heapq.heappush(events, (done, 0, 0))
        else:  # a worker's request leaves at t, reaches the root at t + L
            arrive = t + latency
            start = max(arrive, dispatcher_free)
            dispatcher_free = start + dispatch
            if nxt >= n:
                continue  # the reply says: no more
            i = nxt
            nxt += 1
            begin = dispatcher_free + latency
            done = begin + times[i]
            finish = max(finish, done + latency + dispatch)  # its result reaches the root
            heapq.heappush(events, (done, 1, r))
    return finish


def predict(stages, ranks, latency, dispatch, broadcast):
    total = 0.0
    for st in stages.values():
        if not st["batches"]:
            total += st["wall"]  # a root-only stage (or one with no cases left)
            continue
        serial = max(0.0, st["wall"] - sum(st["batch_wall"].values()))
        t = serial
        for b, tasks in sorted(st["batches"].items()):
            t += batch_time(tasks, ranks, latency, dispatch)
            if st["kind"] == "tune" and ranks > 1:
                t += broadcast * math.ceil(math.log2(ranks))
        total += t
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("timings")
    ap.add_argument("--ranks", default="1,2,8,64,512")
    ap.add_argument("--latency-us", type=float, default=1.0)
    ap.add_argument("--dispatch-us", type=float, default=2.0)
    ap.add_argument("--broadcast-us", type=float, default=30.0)
    ap.add_argument("--pieces", type=int, default=1,
                    help="what if: each tune task stood for this many (the same time each), as a tuning over "
                         "that many times the road realisations would")
    ap.add_argument("--out")
    a = ap.parse_args()
    stages = read_timings(a.timings)
    if a.pieces > 1:
        for st in stages.values():
            if st["kind"] == "tune":
                for b, tasks in st["batches"].items():
                    st["batches"][b] = [(i * a.pieces + k, t) for i, t in tasks for k in range(a.pieces)]
                st["wall"] += (a.pieces - 1) * sum(st["batch_wall"].values())
                st["batch_wall"] = {b: w * a.pieces for b, w in st["batch_wall"].items()}
    L, D, B = a.latency_us * 1e-6, a.dispatch_us * 1e-6, a.broadcast_us * 1e-6
    ranks = [int(x) for x in a.ranks.split(",")]
    t1 = predict(stages, 1, L, D, B)
    tasks = sum(len(b) for st in stages.values() for b in st["batches"].values())
    busy = sum(t for st in stages.values() for b in st["batches"].values() for _, t in b)
    root_only = sum(st["wall"] for st in stages.values() if not st["batches"])
    print(f"{a.timings}: {len(stages)} stages, {tasks} tasks, {busy:.1f} s in tasks, "
          f"{root_only:.1f} s in root-only stages; L {a.latency_us} us, D {a.dispatch_us} us, B {a.broadcast_us} us")
    rows = []
    print(f"{'ranks':>6} {'wall_s':>10} {'speedup':>8} {'efficiency':>10} {'distributed_part_efficiency':>28}")
    for r in ranks:
        t = predict(stages, r, L, D, B)
        # The distributed part alone: what the scheme does with what it is given.
        dist = t - root_only
        dist1 = t1 - root_only
        row = {"ranks": r, "wall_s": t, "speedup": t1 / t, "efficiency": t1 / (r * t),
               "distributed_part_efficiency": dist1 / (r * dist) if dist > 0 else 1.0}
        rows.append(row)
        print(f"{r:>6} {t:>10.2f} {row['speedup']:>8.2f} {row['efficiency']:>10.3f} "
              f"{row['distributed_part_efficiency']:>28.3f}")
    if a.out:
        with open(a.out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            for row in rows:
                w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})


if __name__ == "__main__":
    main()
