#!/usr/bin/env bash
# The merge job slurm_submit.sh submits after the array (afterany): testbed merge of OUT_DIR/shards/0..N-1 into
# OUT_DIR/merged. A task that failed makes the merge exit 2 with one line naming what is missing (the seed of a
# shard folder never made, or the shard that did not finish), which is this job's exit code (ExitCode=2:0).
#   usage: sbatch --dependency=afterany:ARRAY_ID merge.sbatch TESTBED N OUT_DIR [testbed merge options]
#SBATCH --job-name=testbed-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=testbed-merge-%j.out
set -euo pipefail

testbed=$1 shards=$2 out=$3
shift 3
# The shards by index, not a glob (10 sorts after 9); one never made is left out, so merge names its first seed.
dirs=()
for ((k = 0; k < shards; ++k)); do
  if [[ -d $out/shards/$k ]]; then dirs+=("$out/shards/$k"); fi
done
if [[ ${#dirs[@]} -eq 0 ]]; then
  echo "merge.sbatch: $out/shards: no shard folder 0..$((shards - 1)): every task of the array failed to start" >&2
  exit 2
fi
exec "$testbed" merge "${dirs[@]}" --out "$out/merged" "$@"
