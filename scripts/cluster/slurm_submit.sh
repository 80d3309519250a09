#!/usr/bin/env bash
# Submits a scenario's seeds to Slurm as a job array (one `testbed run --shard-from-env N` per task) and a merge job
# that runs after every task has ended, failed ones included (afterany), so a lost seed is reported by `testbed merge`
# (exit 2 naming it) instead of leaving the merge pending for ever. See scripts/cluster/README.md.
#   usage: slurm_submit.sh SCENARIO.yaml N OUT_DIR [testbed run options: --ci, --seed 1-8, --gl egl, ...]
#   env:   TESTBED   the testbed executable, on a path every node sees (default: build/testbed)
#          SBATCH_*  sbatch's own variables (SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT, ...) override the
#                    job scripts' #SBATCH defaults, for both jobs
# Prints array_job=ID and merge_job=ID. Shards land in OUT_DIR/shards/<k>, the merged run in OUT_DIR/merged, the
# jobs' output in OUT_DIR/logs. Submitting again with the same arguments resumes: finished seeds are skipped.
set -euo pipefail

usage() { echo "usage: slurm_submit.sh SCENARIO.yaml N OUT_DIR [testbed run options]" >&2; exit 2; }
[[ $# -ge 3 ]] || usage
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
scenario=$1 shards=$2 out=$3
shift 3

[[ -f $scenario ]] || { echo "slurm_submit.sh: $scenario: no such scenario file" >&2; exit 2; }
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "slurm_submit.sh: N: expected a positive number of array tasks, got '$shards'" >&2; exit 2; }
for opt in "$@"; do
  case $opt in
    --out|--out=*|--shard|--shard=*|--shard-from-env|--shard-from-env=*|--jobs|--jobs=*|--baseline|--baseline=*)
      echo "slurm_submit.sh: $opt: the job array sets shards and folders (--baseline: run testbed merge with it afterwards)" >&2; exit 2 ;;
  esac
done
testbed=${TESTBED:-$repo/build/testbed}
[[ -x $testbed ]] || { echo "slurm_submit.sh: TESTBED: $testbed is not an executable (build it or set TESTBED)" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "slurm_submit.sh: sbatch not found (not a Slurm submit host?)" >&2; exit 2; }

# The jobs start in other working directories, maybe on other nodes: every path they get is absolute.
testbed=$(realpath "$testbed")
scenario=$(realpath "$scenario")
mkdir -p "$out"
out=$(realpath "$out")
mkdir -p "$out/shards" "$out/logs"  # Slurm does not create the folders of --output

# --parsable prints "ID" or "ID;CLUSTER".
array_id=$(sbatch --parsable --array=0-$((shards - 1)) --job-name=testbed-shard \
             --output="$out/logs/shard-%A_%a.out" \
             "$here/shard.sbatch" "$testbed" "$scenario" "$shards" "$out/shards" "$@")
array_id=${array_id%%;*}
merge_id=$(sbatch --parsable --dependency=afterany:"$array_id" --job-name=testbed-merge \
             --output="$out/logs/merge-%j.out" \
             "$here/merge.sbatch" "$testbed" "$shards" "$out")
merge_id=${merge_id%%;*}

echo "array_job=$array_id"
echo "merge_job=$merge_id"
echo "slurm_submit.sh: $shards tasks of $(basename "$scenario") -> $out/shards, merged into $out/merged by job" \
     "$merge_id; watch with: squeue -j $array_id,$merge_id" >&2
