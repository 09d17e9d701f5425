#!/usr/bin/env bash
# Strong scaling on this machine, in one run (docs/scaling.md):
#   scripts/bench_mpi.sh [OUT_DIR]
# the paper study's quick profile and a tune (hosm, class B, 20 x 30, 2 road
# realisations, 10 s) on 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x
# 1 thread; the MPI costs (bench_mpi); the prediction for 8, 64 and 512
# ranks from the 2-rank run's timings. Writes OUT_DIR/strong_scaling.csv and
# OUT_DIR/predicted_*.csv (default results/scaling). This machine's timings
# vary by 10-20 % from one minute to the next (a shared VM): each
# configuration runs ROUNDS times (default 2), interleaved, and the fastest
# counts (wall times include mpirun's start-up).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build="${RAISC_BUILD_DIR:-build}"
out="${1:-results/scaling}"
rounds="${ROUNDS:-2}"
[ -x "$build/bench_mpi" ] || { echo "bench_mpi.sh: this build has no MPI (install libopenmpi-dev openmpi-bin, rerun scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
raisc=$(realpath "$build/raisc")
now() { date +%s.%N; }
echo "job,config,ranks,threads,wall_s" > "$work/scaling.csv"
run() {  # job config ranks threads command...
  local job=$1 config=$2 ranks=$3 threads=$4; shift 4
  local t0 t1
  t0=$(now)
  if [ "$ranks" -eq 1 ]; then "$@" --threads "$threads" > /dev/null 2>&1
  else mpirun -n "$ranks" --bind-to core "$@" --threads "$threads" > /dev/null 2>&1; fi
  t1=$(now)
  echo "$job,$config,$ranks,$threads,$(echo "$t1 - $t0" | bc -l)" >> "$work/scaling.csv"
  echo "bench_mpi.sh: $job $config: $(echo "$t1 - $t0" | bc -l | cut -c1-6) s" >&2
}
for round in $(seq 1 "$rounds"); do
for config in "1x1 1 1" "1x2 1 2" "2x1 2 1"; do
  set -- $config
  rm -rf "$work/paper_$1" "$work/tune_$1"
  timings=$work/quick_$1.csv
  run paper_quick "$1" "$2" "$3" "$raisc" run studies/paper.yaml --profile quick --out "$work/paper_$1" --timings "$timings"
  mkdir -p "$work/tune_$1"
  (cd "$work/tune_$1" && run tune_hosm_B "$1" "$2" "$3" "$raisc" tune --controller hosm --road B --swarm 20 \
     --iterations 30 --realisations 2 --held-out 2 --duration 10 --out db.yaml --metrics metrics.csv --display off)
done
done
cmp -s "$work/tune_1x1/metrics.csv" "$work/tune_2x1/metrics.csv" || { echo "bench_mpi.sh: tune on 2 ranks differs" >&2; exit 1; }
python3 - "$work/scaling.csv" "$out/strong_scaling.csv" <<'PY'
import csv, sys
best = {}
for r in csv.DictReader(open(sys.argv[1])):  # the fastest of the rounds
    k = (r["job"], r["config"])
    if k not in best or float(r["wall_s"]) < float(best[k]["wall_s"]):
        best[k] = r
rows = list(best.values())
base = {r["job"]: float(r["wall_s"]) for r in rows if r["config"] == "1x1"}
with open(sys.argv[2], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["job", "config", "ranks", "threads", "wall_s", "speedup_vs_1x1", "efficiency"])
    for r in rows:
        t = float(r["wall_s"]); p = int(r["ranks"]) * int(r["threads"])
        w.writerow([r["job"], r["config"], r["ranks"], r["threads"], f"{t:.3f}", f"{base[r['job']] / t:.3f}",
                    f"{base[r['job']] / t / p:.3f}"])
        print(f"{r['job']:>12} {r['config']}: {t:7.2f} s  speedup {base[r['job']] / t:5.2f}  efficiency {base[r['job']] / t / p:5.2f}")
PY
mpirun -n 2 "$build/bench_mpi" 2000 | tee "$out/mpi_costs.txt"
L=$(awk '/^pingpong_us/ {print $2}' "$out/mpi_costs.txt")
R=$(awk '/^task_round_us/ {print $2}' "$out/mpi_costs.txt")
B=$(awk '/^broadcast_64KiB_us/ {print $2}' "$out/mpi_costs.txt")
D=$(echo "d = $R - 2 * $L; if (d < 0.5) d = 0.5; d" | bc -l)
cp "$work/quick_2x1.csv" "$out/timings_paper_quick_2x1.csv"
python3 scripts/scaling/predict_scaling.py "$work/quick_2x1.csv" --ranks 1,2,8,64,512 --latency-us "$L" \
  --dispatch-us "$D" --broadcast-us "$B" --out "$out/predicted_paper_quick.csv"
