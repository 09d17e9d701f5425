#!/usr/bin/env bash
# A raisc study on a Slurm cluster (docs/scaling.md):
#
#   sbatch --nodes=4 scripts/slurm/run_study.sbatch studies/paper.yaml results/paper
#
# One MPI rank per node, each with every core of its node as OpenMP threads
# (a simulate stage's cases and a tune stage's road realisations go to any
# thread of any rank; only rank 0 writes, into OUT on the shared file
# system). Requeued jobs (preemption, node failure: --requeue) continue
# where they stopped: every run is started with --resume, which keeps each
# case the journal holds and recomputes nothing that is already written.
#
#SBATCH --job-name=raisc-study
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=raisc-%j.log
set -euo pipefail
study=${1:?usage: sbatch run_study.sbatch STUDY.yaml OUT_DIR [raisc run options]}
out=${2:?usage: sbatch run_study.sbatch STUDY.yaml OUT_DIR [raisc run options]}
shift 2
raisc=${RAISC:-build/raisc}
threads=${SLURM_CPUS_PER_TASK:-1}
export OMP_NUM_THREADS=$threads OMP_PROC_BIND=close OMP_PLACES=cores
echo "raisc: job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_JOB_NUM_NODES:-?} nodes," \
     "${SLURM_NTASKS:-?} ranks x $threads threads"
# srun starts the ranks through Slurm's PMI (PMIx with Open MPI 4); with
# --resume a first run simply starts, a requeued one goes on.
srun --cpu-bind=cores "$raisc" run "$study" --out "$out" --threads "$threads" --resume "$@"
