#!/usr/bin/env bash
# A sweep on a Slurm cluster: one MPI rank per case at a time, rank 0 handing
# out the cases (study/sweep_mpi.h). Build first on the cluster (scripts/setup.sh:
# the build must find OpenMPI), from a folder on the shared file system.
#
#   sbatch --ntasks=32 scripts/slurm_sweep.sh data/studies/table2.xml results/table2 [--fidelity reduced] [--resume]
#
# A full-fidelity case runs its FE on two threads: give it two cores per rank
# (sbatch --cpus-per-task=2). The sweep folder can be finished later with
# --resume after a time-out.
#SBATCH --job-name=catapult-sweep
#SBATCH --ntasks=8
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=catapult-sweep-%j.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"
study="${1:?usage: slurm_sweep.sh STUDY.xml OUT_DIR [catapult sweep options]}"
out="${2:?usage: slurm_sweep.sh STUDY.xml OUT_DIR [catapult sweep options]}"
shift 2
# mpirun inside the allocation takes its ranks and hosts from Slurm; each
# rank keeps its cores unbound (rank 0 also runs cases beside the dispatcher).
exec mpirun --bind-to none build/catapult sweep "$study" --out "$out" "$@"
