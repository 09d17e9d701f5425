#!/usr/bin/env bash
# MPI runs against the single-process run, byte for byte (docs/scaling.md):
#   check_mpi.sh RAISC MPIEXEC WORK MODE
# MODE study:  tests/mpi/mpi_study.yaml on 1 process (2 threads), then on
#              2 ranks x 2 threads, 2 and 3 ranks x 1 thread (--oversubscribe:
#              more ranks than cores); every output file (sidecars aside)
#              identical.
#              Also: rank 1 started where the output directory does not
#              exist: it never creates or reads it.
# MODE tune:   raisc tune on 1, 2 and 3 ranks: identical tables, log, gains.
# MODE pareto: raisc pareto on 1, 2 and 3 ranks: identical front, summary, log.
# MODE resume: 3 ranks, one rank killed (SIGKILL) once the journal holds
#              cases, then --resume on 2 ranks: no finished case lost, the
#              files identical to the single-process run.
# MODE more-ranks: 4 ranks on a stage of 2 cases: the message, and the files.
# MODE bad-input: a one-process subcommand, a bad study, a locked output
#              directory, each on 2 ranks: exit 2, the message once.
# MODE math-library: two ranks whose C math libraries give other bits
#              (glibc's variants without FMA on one): refused, exit 2, the
#              message once; skipped where the variants agree.
# Running as root needs Open MPI's consent: OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM).
set -euo pipefail
raisc=$1 mpiexec=$2 work=$3 mode=$4
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Containers often forbid the cross-memory attach Open MPI's shared-memory
# transport uses for large messages: fall back to copies (same results).
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi() { local n=$1; shift; "$mpiexec" -n "$n" --oversubscribe "$@"; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"

same_files() {  # every file of $1 (sidecars and the lock aside) equal in $2
  local a=$1 b=$2 n=0
  for f in $(cd "$a" && ls | grep -v '\.json$'); do
    cmp -s "$a/$f" "$b/$f" || { echo "FAIL: $b/$f differs from $a/$f"; exit 1; }
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || { echo "FAIL: $a has no files"; exit 1; }
  echo "$b: $n files identical to $a"
}

case "$mode" in
study)
  "$raisc" run "$here/mpi_study.yaml" --out one --threads 2 2> one.log
  # Rank 1 started in another directory, where the relative --out names a
  # directory that does not exist: the run works and rank 1 never creates,
  # writes or reads anything there (the root sends it the stages' inputs).
  mkdir -p root_side other_side
  "$mpiexec" --oversubscribe -n 1 --wdir root_side "$raisc" run "$here/mpi_study.yaml" --out out --threads 1 : \
    -n 1 --wdir other_side "$raisc" run "$here/mpi_study.yaml" --out out --threads 1 2> split.log
  [ ! -e other_side/out ] || { echo "FAIL: rank 1 touched its view of the output directory"; exit 1; }
  same_files one root_side/out
    # 2 ranks x 2 threads too: neither the rank nor the thread count shows.
  mpi 2 "$raisc" run "$here/mpi_study.yaml" --out r2t2 --threads 2 2> r2t2.log
  same_files one r2t2
  for n in 2 3; do
    mpi "$n" "$raisc" run "$here/mpi_study.yaml" --out "r$n" --threads 1 2> "r$n.log"
    same_files one "r$n"
    grep -q '"mpi_ranks": '"$n" "r$n/evaluate.csv.json" || { echo "FAIL: r$n sidecar does not say $n ranks"; exit 1; }
    grep -q '"busy_s_per_rank"' "r$n/evaluate.csv.json" || { echo "FAIL: r$n sidecar has no load"; exit 1; }
  done
  ;;
tune)
  for n in 1 2 3; do
    mkdir "t$n"
    (cd "t$n" && mpi "$n" "$raisc" tune --controller skyhook --road B,C --swarm 6 --iterations 4 --duration 2 \
       --realisations 2 --held-out 2 --threads 1 --out db.yaml --metrics metrics.csv --log log.csv --table gains.csv 2> tune.log)
  done
  for n in 2 3; do
    for f in metrics.csv log.csv gains.csv; do
      cmp -s "t1/$f" "t$n/$f" || { echo "FAIL: t$n/$f differs from 1 rank's"; exit 1; }
    done
    # The database differs in its provenance only (time, ranks, load).
    diff <(sed -n '/provenance:/q;p' t1/db.yaml) <(sed -n '/provenance:/q;p' "t$n/db.yaml") > /dev/null ||
      { echo "FAIL: t$n/db.yaml's sets differ"; exit 1; }
    echo "tune on $n ranks: identical gains, tables and log"
  done
  ;;
pareto)
  for n in 1 2 3; do
    mkdir "p$n"
    (cd "p$n" && mpi "$n" "$raisc" pareto --controller skyhook --road B,C --population 8 --generations 2 --duration 2 \
       --realisations 2 --threads 1 --out front.csv --summary summary.csv --log log.csv 2> pareto.log)
  done
  for n in 2 3; do
    for f in front.csv summary.csv log.csv; do
      cmp -s "p1/$f" "p$n/$f" || { echo "FAIL: p$n/$f differs from 1 rank's"; exit 1; }
    done
    echo "pareto on $n ranks: identical front, summary and log"
  done
  ;;
resume)
  "$raisc" run "$here/mpi_study.yaml" --profile long --out one --threads 2 2> one.log
  mpi 3 "$raisc" run "$here/mpi_study.yaml" --profile long --out killed --threads 1 2> killed.log &
  launcher=$!
  journal=killed/.journal/evaluate.csv
  for _ in $(seq 1 1200); do  # up to 120 s for 6 journaled cases of the second stage
    [ -f "$journal" ] && [ "$(wc -l < "$journal")" -ge 7 ] && break
    sleep 0.1
  done
  [ -f "$journal" ] || { echo "FAIL: no journal appeared"; kill "$launcher" || true; exit 1; }
  victim=""
  for p in $(pgrep -f "raisc run $here/mpi_study.yaml --profile long --out killed"); do
    tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$p
  done
  [ -n "$victim" ] || { echo "FAIL: rank 1 not found"; kill "$launcher" || true; exit 1; }
  kill -9 "$victim"
  wait "$launcher" && { echo "FAIL: the job went on after a rank was killed"; exit 1; }
  kept=$(($(wc -l < "$journal") - 1))
  echo "rank 1 killed; the journal kept $kept cases"
  mpi 2 "$raisc" run "$here/mpi_study.yaml" --profile long --out killed --threads 1 --resume 2> resumed.log
  # No journaled case is lost or run again: the resumed stage takes every one.
  grep -q "stage evaluate \[simulate\] 96 cases ($kept from the journal)" resumed.log ||
    { echo "FAIL: the resumed run did not take the journal's $kept cases"; cat resumed.log; exit 1; }
  same_files one killed
  ;;
more-ranks)
  cat > small.yaml <<'YAML'
raisc: study
name: small
seed: 5
base: {simulation: {duration: 1, settle_time: 0.2}}
stages:
  - {name: two, sweep: {grid: {road.class: [A, B]}}}
YAML
  "$raisc" run small.yaml --out one 2> one.log
  mpi 4 "$raisc" run small.yaml --out four --threads 1 2> four.log
  grep -q "2 cases to run on 4 MPI ranks: 2 of them will have nothing to do" four.log ||
    { echo "FAIL: no message about idle ranks"; cat four.log; exit 1; }
  same_files one four
  ;;
bad-input)
  # A subcommand that runs on one process only: exit 2 and why, said once.
  set +e
  mpi 2 "$raisc" simulate --duration 1 > sim.out 2> sim.err
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: simulate on 2 ranks exited $rc"; cat sim.err; exit 1; }
  [ "$(grep -c 'runs on one process; launched on 2 MPI ranks' sim.err)" -eq 1 ] ||
    { echo "FAIL: simulate on 2 ranks: message missing or repeated"; cat sim.err; exit 1; }
  # A study with an error: every rank finds it, the root alone says where.
  printf 'raisc: study\nname: bad\nstages:\n  - {name: a, sweep: {grid: {road.clas: [A]}}}\n' > bad.yaml
  set +e
  mpi 2 "$raisc" run bad.yaml --out bad_out > bad.out 2> bad.err
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: bad study on 2 ranks exited $rc"; cat bad.err; exit 1; }
  [ "$(grep -c 'bad.yaml:4' bad.err)" -eq 1 ] || { echo "FAIL: bad study: location missing or repeated"; cat bad.err; exit 1; }
  [ ! -e bad_out ] || { echo "FAIL: bad study wrote bad_out"; exit 1; }
  # The output directory locked by another run: the root finds it, every rank stops.
  mkdir locked
  flock locked/.lock -c 'sleep 20' &
  holder=$!
  sleep 0.5
  set +e
  mpi 2 "$raisc" run "$here/mpi_study.yaml" --out locked > lock.out 2> lock.err
  rc=$?
  set -e
  kill "$holder" 2> /dev/null || true
  [ "$rc" -eq 2 ] || { echo "FAIL: a locked directory on 2 ranks exited $rc"; cat lock.err; exit 1; }
  grep -q "locked" lock.err || { echo "FAIL: a locked directory: no message"; cat lock.err; exit 1; }
  ;;
math-library)
  # Rank 1 with the C library's math variants without FMA (glibc's
  # tunables), rank 0 with this CPU's: their bits differ, so the launch is
  # refused, exit 2, the message once, nothing written. On a CPU whose
  # variants are the same either way there is nothing to refuse.
  tun=glibc.cpu.hwcaps=-AVX2,-FMA
  if [ "$("$raisc" --version)" = "$(GLIBC_TUNABLES=$tun "$raisc" --version)" ]; then
    echo "skipped: this CPU's C math library gives the same bits with and without $tun"
    exit 0
  fi
  set +e
  "$mpiexec" --oversubscribe -n 1 "$raisc" run "$here/mpi_study.yaml" --out mixed : \
    -n 1 env GLIBC_TUNABLES=$tun "$raisc" run "$here/mpi_study.yaml" --out mixed > mixed.out 2> mixed.err
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: ranks with other math libraries exited $rc"; cat mixed.err; exit 1; }
  [ "$(grep -c "MPI rank 1's C math library is not rank 0's" mixed.err)" -eq 1 ] ||
    { echo "FAIL: mixed math libraries: message missing or repeated"; cat mixed.err; exit 1; }
  [ ! -e mixed ] || { echo "FAIL: mixed math libraries wrote mixed/"; exit 1; }
  # Both ranks with the same variants (both without FMA): accepted.
  GLIBC_TUNABLES=$tun mpi 2 "$raisc" run "$here/mpi_study.yaml" --out same --threads 1 2> same.log
  [ -e same/evaluate.csv ] || { echo "FAIL: ranks with one math library did not run"; cat same.log; exit 1; }
  ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac
echo "PASS $mode"
