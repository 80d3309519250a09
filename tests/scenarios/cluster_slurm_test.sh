#!/usr/bin/env bash
# The cluster recipes of scripts/cluster/ end to end on the tiny furniture scenario (4 seeds):
#  - Kubernetes: the container commands of k8s_indexed_job.yaml and k8s_merge_job.yaml, run here with
#    JOB_COMPLETION_INDEX=k for each index (no SLURM_* variables), merge into the same summary as one local run;
#  - Slurm: a private single-node cluster (its own munged, slurmctld and slurmd, config, ports, state and logs in a
#    temporary folder), slurm_submit.sh with 2 array tasks and the dependent merge job: the same summary again.
# "The same" is every field of summary.json but wall_s, command and the wall-clock metrics ("timings": timing_*,
# real_time_factor), plus runs.jsonl's seeds and seeds/<seed>.json. Exits 77 (skipped) when the Slurm part cannot
# run: not root, or slurm-wlm / munge not installed (the Kubernetes part has run and passed by then). Stops only the
# daemons it started, by pid.
#   usage: cluster_slurm_test.sh TESTBED_EXECUTABLE SCRATCH_DIR
set -u

testbed=${1:?usage: cluster_slurm_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
scratch=${2:?usage: cluster_slurm_test.sh TESTBED_EXECUTABLE SCRATCH_DIR}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
python=/usr/bin/python3
started=$SECONDS

rm -rf "$scratch"
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd)
testbed=$(realpath "$testbed")
fail() { echo "FAIL: $*"; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }
"$python" -c "import yaml" 2>/dev/null || fail "$python cannot import yaml (Debian's python3-yaml) to read the manifests"
# This test may itself run inside a Slurm job: its variables must not pick the shards below.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_JOB_ID JOB_COMPLETION_INDEX

source "$repo/tests/scenarios/test_support/tiny_furniture_scenario.sh"
tiny_furniture_scenario test/cluster "$repo/scenes/living_room.xml" 4 0 >"$scratch/tiny.yaml"
"$testbed" run "$scratch/tiny.yaml" --out "$scratch/local" >"$scratch/local.txt" 2>&1 \
  || { tail -5 "$scratch/local.txt"; fail "the local run exited $?"; }

# Same summary as the local run (see the header), and every seed's record.
compare_with_local() {
  "$python" - "$scratch/local" "$1" <<'PY'
import json, os, sys
local_dir, other_dir = sys.argv[1], sys.argv[2]
wall = lambda k: k.startswith("timing_") or k == "real_time_factor"
def comparable(d):
    s = json.load(open(os.path.join(d, "summary.json")))
    for k in ("wall_s", "command", "timings"):  # "timings": the wall-clock metrics' own section
        s.pop(k, None)
    s["metrics"] = {k: v for k, v in s["metrics"].items() if not wall(k)}
    s["intervals"] = {k: v for k, v in s["intervals"].items() if not wall(k)}
    return s
local, other = comparable(local_dir), comparable(other_dir)
assert local["seeds"] == [1, 2, 3, 4], local["seeds"]
assert local["metrics"] and local["criteria"] and local["intervals"], local
diff = {k: (local.get(k), other.get(k)) for k in set(local) | set(other) if local.get(k) != other.get(k)}
assert not diff, (other_dir, diff)
seeds = [json.loads(l)["seed"] for l in open(os.path.join(other_dir, "runs.jsonl"))]
assert seeds == [1, 2, 3, 4], (other_dir, seeds)
for s in seeds:
    assert os.path.exists(os.path.join(other_dir, "seeds", f"{s}.json")), (other_dir, s)
print(f"{other_dir}: the local run's summary (passed={local['passed']}, {len(local['metrics'])} metrics,"
      f" {len(local['criteria'])} criteria)")
PY
}

# --- Kubernetes: each pod's command with its JOB_COMPLETION_INDEX, then the merge job's command.
"$python" - "$repo/scripts/cluster" "$scratch/k8s.env" <<'PY' || fail "the Kubernetes manifests are not what this test runs"
import shlex, sys, yaml
here, env_file = sys.argv[1], sys.argv[2]
shard_job = [d for d in yaml.safe_load_all(open(f"{here}/k8s_indexed_job.yaml")) if d["kind"] == "Job"][0]
merge_job = [d for d in yaml.safe_load_all(open(f"{here}/k8s_merge_job.yaml")) if d["kind"] == "Job"][0]
spec = shard_job["spec"]
assert spec["completionMode"] == "Indexed", spec
pods = []
for job in (shard_job, merge_job):
    pod = job["spec"]["template"]["spec"]
    (container,) = pod["containers"]
    env = {e["name"]: e["value"] for e in container["env"]}
    mount = {m["name"]: m["mountPath"] for m in container["volumeMounts"]}
    claim = {v["name"]: v["persistentVolumeClaim"]["claimName"] for v in pod["volumes"]}
    assert mount == {"results": env["RESULTS"]} and claim == {"results": "testbed-results"}, (mount, claim, env)
    assert container["command"] == ["/bin/sh", "-c"] and len(container["args"]) == 1, container
    pods.append((env, container["args"][0]))
(shard_env, shard_cmd), (merge_env, merge_cmd) = pods
# One pod per shard, all shards merged: completions, the shards' N and the merge's N agree.
assert int(shard_env["SHARDS"]) == spec["completions"] == int(merge_env["SHARDS"]), (spec, shard_env, merge_env)
assert 1 <= spec["parallelism"] <= spec["completions"], spec
assert "--shard-from-env" in shard_cmd and "$JOB_COMPLETION_INDEX" in shard_cmd, shard_cmd
with open(env_file, "w") as f:
    f.write(f"k8s_shard_cmd={shlex.quote(shard_cmd)}\nk8s_merge_cmd={shlex.quote(merge_cmd)}\n")
PY
source "$scratch/k8s.env"
# The manifests' paths and sizes swapped for this machine's; the commands are the manifests' own.
k8s_env=(TESTBED="$testbed" SCENARIO="$scratch/tiny.yaml" SHARDS=2 RESULTS="$scratch/k8s" TESTBED_OPTIONS=)
for k in 0 1; do
  env "${k8s_env[@]}" JOB_COMPLETION_INDEX=$k /bin/sh -c "$k8s_shard_cmd" >"$scratch/k8s_pod$k.txt" 2>&1 \
    || { tail -5 "$scratch/k8s_pod$k.txt"; fail "pod $k's command exited $?"; }
done
"$python" -c "import json, sys; m = json.load(open(sys.argv[1])); assert m['slice'] == [2, 4] and m['shards'] == 2, m" \
  "$scratch/k8s/shards/1/manifest.json" || fail "JOB_COMPLETION_INDEX=1 did not run shard 1/2 (seeds 2 and 4)"
env "${k8s_env[@]}" /bin/sh -c "$k8s_merge_cmd" >"$scratch/k8s_merge.txt" 2>&1 \
  || { tail -5 "$scratch/k8s_merge.txt"; fail "the merge job's command exited $?"; }
compare_with_local "$scratch/k8s/merged" || fail "the Kubernetes shards merged differ from the local run"

# --- Slurm: can it run here?
[[ $(id -u) -eq 0 ]] || skip "the Slurm part starts munged, slurmctld and slurmd as root; this is uid $(id -u)"
for c in munged munge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v $c >/dev/null || skip "$c not found: apt-get install --no-install-recommends slurm-wlm munge"
done
# slurmd (Debian's 22.05) initialises its cgroup plugin even with proctrack/linuxproc and task/none, and exits when no
# cgroup file system is mounted (a chroot that bind-mounted /sys without its submounts, some containers).
mountpoint -q /sys/fs/cgroup || skip "no cgroup file system at /sys/fs/cgroup: slurmd cannot start here"

# Everything of this cluster lives in $cluster (short: it holds the munge socket, and socket paths are short).
cluster=$(mktemp -d /tmp/testbed-slurm.XXXXXX)
daemons=()  # pids of what this test started, stopped in reverse order
jobs_submitted=""
stop_cluster() {
  if [[ -n $jobs_submitted ]]; then scancel ${jobs_submitted//,/ } 2>/dev/null; sleep 1; fi
  for ((i = ${#daemons[@]} - 1; i >= 0; --i)); do kill "${daemons[i]}" 2>/dev/null; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$cluster"
}
trap stop_cluster EXIT
trap 'exit 143' TERM INT  # so that the EXIT trap runs
show_logs() { for f in "$cluster"/log/*; do echo "--- $f"; tail -15 "$f"; done; }
mkdir -p "$cluster/state" "$cluster/spool" "$cluster/log"

# A munged of our own (own key and socket): a munged already running is left alone either way.
head -c 1024 /dev/urandom >"$cluster/munge.key" && chmod 600 "$cluster/munge.key"
munged --force --socket="$cluster/munge.socket" --key-file="$cluster/munge.key" --pid-file="$cluster/munged.pid" \
  --seed-file="$cluster/munge.seed" --log-file="$cluster/log/munged.log" || { show_logs; fail "munged did not start"; }
daemons+=("$(cat "$cluster/munged.pid")")
munge -S "$cluster/munge.socket" -n | unmunge -S "$cluster/munge.socket" >/dev/null || fail "munge cannot decode its own credential"

read -r ctld_port slurmd_port < <("$python" -c "
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(('127.0.0.1', 0))
print(*[s.getsockname()[1] for s in ss])")
node=$(hostname -s)
export SLURM_CONF="$cluster/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=testbed
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$cluster/munge.socket
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D >"$cluster/log/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D >"$cluster/log/slurmd.out" 2>&1 &
daemons+=($!)
for _ in $(seq 1 60); do
  [[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]] && break
  sleep 0.5
done
[[ $(sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]] || { show_logs; fail "the node did not come up idle"; }
echo "a single-node Slurm cluster is up ($node, slurmctld port $ctld_port) after $((SECONDS - started)) s"

# --- Slurm: 2 array tasks and the merge job.
TESTBED="$testbed" bash "$repo/scripts/cluster/slurm_submit.sh" "$scratch/tiny.yaml" 2 "$scratch/slurm" \
  >"$scratch/submit.txt" 2>&1 || { cat "$scratch/submit.txt"; fail "slurm_submit.sh exited $?"; }
array_job=$(sed -n 's/^array_job=\([0-9]*\)$/\1/p' "$scratch/submit.txt")
merge_job=$(sed -n 's/^merge_job=\([0-9]*\)$/\1/p' "$scratch/submit.txt")
[[ -n $array_job && -n $merge_job ]] || { cat "$scratch/submit.txt"; fail "slurm_submit.sh printed no job ids"; }
jobs_submitted="$array_job,$merge_job"
job_state() { scontrol -o show job "$1" | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' '; }
wait_for_jobs() {
  for _ in $(seq 1 240); do
    [[ -z $(squeue -h -j "$jobs_submitted" 2>/dev/null) ]] && return 0
    sleep 0.5
  done
  squeue; show_logs; return 1
}
logs() { for f in "$scratch/$1"/logs/*; do echo "--- $f"; tail -5 "$f"; done; }
wait_for_jobs || fail "the jobs did not end within 120 s"
echo "the array and merge jobs ended after $((SECONDS - started)) s"
[[ $(job_state "$array_job") == "JobState=COMPLETED " ]] || { logs slurm; fail "array tasks: $(job_state "$array_job")"; }
[[ $(job_state "$merge_job") == "JobState=COMPLETED " ]] || { logs slurm; fail "merge job: $(job_state "$merge_job")"; }
[[ $(ls "$scratch"/slurm/logs/shard-"$array_job"_*.out | wc -l) -eq 2 ]] || { logs slurm; fail "not one log per array task"; }
for k in 0 1; do
  grep -q "^shard $k/2 of $scratch/tiny.yaml" "$scratch/slurm/logs/shard-${array_job}_$k.out" || { logs slurm; fail "task $k ran no shard $k/2"; }
done
compare_with_local "$scratch/slurm/merged" || fail "the Slurm shards merged differ from the local run"

# A task that fails (here: its shard folder's path is taken by a file) still gets its merge job (afterany), which
# fails with exit code 2 naming the task's first seed.
mkdir -p "$scratch/broken/shards" && echo "not a folder" >"$scratch/broken/shards/1"
TESTBED="$testbed" bash "$repo/scripts/cluster/slurm_submit.sh" "$scratch/tiny.yaml" 2 "$scratch/broken" \
  >"$scratch/submit_broken.txt" 2>&1 || { cat "$scratch/submit_broken.txt"; fail "slurm_submit.sh exited $?"; }
array_job=$(sed -n 's/^array_job=\([0-9]*\)$/\1/p' "$scratch/submit_broken.txt")
merge_job=$(sed -n 's/^merge_job=\([0-9]*\)$/\1/p' "$scratch/submit_broken.txt")
jobs_submitted="$array_job,$merge_job"
wait_for_jobs || fail "the jobs with a failing task did not end within 120 s"
scontrol -o show job "${array_job}_1" | grep -q 'JobState=FAILED' || fail "task 1: $(job_state "${array_job}_1"), expected FAILED"
[[ $(job_state "${array_job}_0") == "JobState=COMPLETED " ]] || fail "task 0: $(job_state "${array_job}_0")"
scontrol -o show job "$merge_job" | grep -q 'JobState=FAILED .*ExitCode=2:0' \
  || { scontrol -o show job "$merge_job"; logs broken; fail "the merge of a failed task did not exit 2"; }
grep -q "seed 2 is missing" "$scratch/broken/logs/merge-$merge_job.out" || { logs broken; fail "the merge did not name seed 2"; }
[[ -e $scratch/broken/merged ]] && fail "a refused merge left an output folder"

echo "Slurm (2 array tasks + merge job) and Kubernetes (JOB_COMPLETION_INDEX) shards merge into the local run's" \
     "summary; test took $((SECONDS - started)) s"
