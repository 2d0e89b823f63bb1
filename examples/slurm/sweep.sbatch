#!/usr/bin/env bash
# One shard of a boomdyn sweep per Slurm array task (issue 14, "Past one machine").
#
# Submit N tasks, K = 0..N-1, each running the cases of shard K of N; then merge:
#   sbatch --array=0-99 examples/slurm/sweep.sbatch OUT_DIR [SWEEP OPTIONS...]
#   boomdyn sweep merge OUT_DIR          # -> OUT_DIR/sweep.csv, as one process would write it
# e.g.  sbatch --array=0-3 examples/slurm/sweep.sbatch runs/grid --file examples/sweep.toml
# Task K runs `boomdyn sweep SWEEP OPTIONS --shard K/N --threads C --out OUT_DIR` and writes
# OUT_DIR/sweep.K-of-N.csv (which cases a shard owns is boomdyn's rule: see `boomdyn sweep
# --help`). Every task must get the same SWEEP OPTIONS: they define the case list.
#
# Shard K owns the cases with index i mod N == K; a task rerun with the same options resumes
# its shard (rows already in OUT_DIR/sweep.K-of-N.csv are skipped).
#
# Environment:
#   BOOMDYN  the boomdyn binary (default: `boomdyn` on PATH; e.g. target/release/boomdyn)
#   SHARDS   N, when resubmitting a subset of the tasks (default: the array's task count), e.g.
#            sbatch --array=7,12 --export=ALL,SHARDS=100 examples/slurm/sweep.sbatch OUT ...
#
# Resources: a closed-form case takes well under 1 ms and little memory; one core per task is
# the unit to scale (raise --cpus-per-task for threads inside a task). Adjust --time to
# cases / N / (cases per second per core), with margin. Options given to sbatch on the command
# line override these lines.
#SBATCH --job-name=boomdyn-sweep
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=512M
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [[ $# -lt 1 ]]; then
    echo "usage: sbatch --array=0-(N-1) $0 OUT_DIR [SWEEP OPTIONS...]" >&2
    exit 2
fi
out_dir=$1
shift
boomdyn=${BOOMDYN:-boomdyn}

if [[ -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
    echo "sweep.sbatch: not an array task (submit with sbatch --array=0-(N-1))" >&2
    exit 2
fi
shard=$SLURM_ARRAY_TASK_ID
shards=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
if [[ -z ${SHARDS:-} && ( ${SLURM_ARRAY_TASK_MIN:-0} != 0 || ${SLURM_ARRAY_TASK_MAX:-} != $((shards - 1)) ) ]]; then
    echo "sweep.sbatch: the array must be 0-(N-1) (got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?}," \
        "$shards tasks); for a subset set SHARDS=N" >&2
    exit 2
fi
if (( shard < 0 || shard >= shards )); then
    echo "sweep.sbatch: task $shard outside 0..$((shards - 1))" >&2
    exit 2
fi
if ! "$boomdyn" sweep --help 2>/dev/null | grep -q -- '--shard'; then
    echo "sweep.sbatch: $boomdyn has no 'sweep --shard' (issue 14); cannot run shard $shard/$shards" >&2
    exit 3
fi

mkdir -p "$out_dir"
echo "boomdyn sweep shard $shard/$shards on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} CPU(s) -> $out_dir"
exec "$boomdyn" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$shards" --out "$out_dir"
