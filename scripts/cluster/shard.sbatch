#!/usr/bin/env bash
# One task of the job array slurm_submit.sh submits: the seeds of shard SLURM_ARRAY_TASK_ID of N (testbed run
# --shard-from-env N), into SHARDS_DIR/<task id>. A requeued or resubmitted task resumes its folder.
#   usage: sbatch --array=0-(N-1) shard.sbatch TESTBED SCENARIO.yaml N SHARDS_DIR [testbed run options]
#SBATCH --job-name=testbed-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=testbed-shard-%A_%a.out
set -euo pipefail

testbed=$1 scenario=$2 shards=$3 shards_dir=$4
shift 4
: "${SLURM_ARRAY_TASK_ID:?shard.sbatch runs as a task of a job array (sbatch --array=0-$((shards - 1)))}"
# The task's index names its folder; testbed computes K the same way (task id minus SLURM_ARRAY_TASK_MIN), so an
# array submitted from another first index still gives K = 0..N-1.
k=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
echo "shard $k/$shards of $scenario on $(hostname) (job ${SLURM_ARRAY_JOB_ID:-?}_$SLURM_ARRAY_TASK_ID)"
exec "$testbed" run "$scenario" --shard-from-env "$shards" --out "$shards_dir/$k" "$@"
