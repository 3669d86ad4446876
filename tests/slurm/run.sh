#!/usr/bin/env bash
# `make test-slurm`: a real one-node Slurm cluster (Debian's slurm-wlm and munge) on
# 127.0.0.1 runs `babble sweep`, and the merged results must be the bits of a local,
# unsharded `babble compare`:
#   1. both environments, 4 strategies × 2 seeds × 5 updates in 4 array tasks
#      (`babble sweep --submit`), merged by the job that waits for the array (afterok);
#   2. a sweep in which one array task fails (its output path is a folder) and one is
#      cancelled before it starts: the merge must not run, `babble sweep --status` must
#      name those two shards, and the line it prints must redo them and merge again;
#   3. a shard lost after the merge, then the merge, redone by `babble sweep --resubmit`;
#   4. one comparison of the study's grid (docs/curiosity/study.py with SWEEP set).
# Everything lives in one temporary folder: the munge key and socket, slurm.conf, the
# daemons' state, spool and logs. The daemons run in the foreground as children of this
# script and are stopped on exit, whatever happens. Needs root (SlurmUser=root).
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin" # the daemons and mungekey live there
cd "$(dirname "$0")/../.."
B=${BABBLE:-$PWD/target/release/babble}
TIMEOUT=60 # seconds for each wait while the cluster starts
[ "$(id -u)" = 0 ] || { echo "test-slurm: run as root (the test cluster runs with SlurmUser=root)" >&2; exit 1; }
for tool in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$tool" >/dev/null || { echo "test-slurm: $tool is missing (make setup-slurm installs it)" >&2; exit 1; }
done
[ -x "$B" ] || { echo "test-slurm: $B is missing (cargo build --release -p babble-cli)" >&2; exit 1; }

T=$(mktemp -d /tmp/babble-slurm.XXXXXX)
chmod 755 "$T" # munged wants its socket's folder searchable by all
PIDS=()
started=$(date +%s)
cleanup() {
  local rc=$?
  set +e
  if [ ${#PIDS[@]} -gt 1 ]; then
    timeout 20 scancel --quiet --user=root 2>/dev/null
    for _ in $(seq 50); do [ -z "$(timeout 5 squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  # Stop the daemons in reverse order (slurmd, slurmctld, munged), each by its pid.
  for ((k = ${#PIDS[@]} - 1; k >= 0; k--)); do
    kill "${PIDS[k]}" 2>/dev/null
    for _ in $(seq 50); do kill -0 "${PIDS[k]}" 2>/dev/null || break; sleep 0.1; done
    kill -9 "${PIDS[k]}" 2>/dev/null
    wait "${PIDS[k]}" 2>/dev/null
  done
  if [ "$rc" != 0 ]; then
    echo "test-slurm: FAILED; the daemons' and jobs' logs:" >&2
    for f in "$T"/log/* "$T"/*/logs/*; do [ -f "$f" ] && { echo "== $f" >&2; tail -n 15 "$f" >&2; }; done
  fi
  rm -rf "$T"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() { echo "test-slurm: $*" >&2; exit 1; }
# wait_for WHAT COMMAND…: runs COMMAND every 0.5 s until it succeeds, at most $TIMEOUT s,
# and fails at once when a daemon has died.
wait_for() {
  local what=$1; shift
  local end=$(($(date +%s) + TIMEOUT)) p
  until "$@"; do
    for p in "${PIDS[@]}"; do kill -0 "$p" 2>/dev/null || fail "a daemon died (pid $p) while waiting for $what"; done
    [ "$(date +%s)" -lt "$end" ] || fail "no $what after $TIMEOUT s"
    sleep 0.5
  done
}
# Two free ports on 127.0.0.1, distinct (both held open while they are chosen).
free_ports() {
  python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))'
}

# --- the cluster -------------------------------------------------------------------
mkdir -p "$T/log" "$T/state" "$T/spool/babble0"
mungekey --create --keyfile="$T/munge.key"
munged --foreground --key-file="$T/munge.key" --socket="$T/munge.sock" --pid-file="$T/munged.pid" \
  --seed-file="$T/munge.seed" --log-file="$T/log/munged.log" >"$T/log/munged.out" 2>&1 &
PIDS+=($!)
wait_for "munge socket" test -S "$T/munge.sock"

HOST=$(uname -n)
HOST=${HOST%%.*} # slurmctld compares its short host name with SlurmctldHost
read -r CTLD_PORT SLURMD_PORT < <(free_ports)
cat >"$T/slurm.conf" <<EOF
ClusterName=babbletest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool/%n
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MailProg=/bin/true
NodeName=babble0 NodeAddr=127.0.0.1 NodeHostname=$HOST CPUs=2 State=UNKNOWN
PartitionName=babble Nodes=babble0 Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
ctld_up() { scontrol ping 2>/dev/null | grep -q UP; }
wait_for "slurmctld answering" ctld_up
slurmd -D -N babble0 -f "$SLURM_CONF" >"$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
node_idle() { [ "$(sinfo -h -n babble0 -o %t 2>/dev/null)" = idle ]; }
wait_for "idle node" node_idle
echo "test-slurm: a one-node cluster is up ($(sinfo -h -o '%P %c CPUs %t'), $(($(date +%s) - started)) s)"

TIMEOUT=${SLURM_TEST_TIMEOUT:-300} # seconds for each wait on jobs
SWEEP=(--seeds 2 --updates 5)
gone() { [ -z "$(squeue -h -j "$1" 2>/dev/null)" ]; }
same() { # same DIR LOCAL-PREFIX: the merged files are the local comparison's, byte for byte
  for f in compare.json summary.json fig4.svg; do
    cmp "$1/$f" "$2.$f" || fail "$1/$f differs from the local, unsharded comparison"
  done
}

# --- 1. both environments, submitted by babble sweep ---------------------------------
declare -A MERGE
for env in arm vocal; do
  "$B" compare --env "$env" "${SWEEP[@]}" --jobs 2 --out "$T/$env.compare.json" \
    --summary "$T/$env.summary.json" --svg "$T/$env.fig4.svg" 2>/dev/null
  out=$("$B" sweep --env "$env" "${SWEEP[@]}" --shards 4 --partition babble --time 0:10:00 \
    --cpus-per-task 1 --dir "$T/$env" --submit)
  echo "test-slurm: $env: $out"
  [[ $out =~ ^array\ job\ ([0-9]+)\ \(4\ tasks\),\ merge\ job\ ([0-9]+)\ after\ it$ ]] || fail "sweep --submit printed: $out"
  MERGE[$env]=${BASH_REMATCH[2]}
done
for env in arm vocal; do
  wait_for "merge of $env" gone "${MERGE[$env]}"
  [ -f "$T/$env/compare.json" ] || fail "$env: the merge job ended without compare.json"
  same "$T/$env" "$T/$env"
  for i in 0 1 2 3; do [ -f "$T/$env/shards/$i.json" ] || fail "$env: no shards/$i.json"; done
  echo "test-slurm: $env: 4 array tasks merged = the local compare, byte for byte (compare.json, summary.json, fig4.svg)"
done
st=$("$B" sweep --status "$T/arm")
grep -q "4 shards, 4 done, 0 queued or running, 0 missing or failed" <<<"$st" || fail "status of a finished sweep: $st"

# --- 2. one task fails, one is cancelled; --status; the printed line redoes them -------
D=$T/arm-redo
mkdir -p "$D/shards/2.json" # task 2 cannot write its result: it fails
scontrol update PartitionName=babble State=DOWN # nothing starts until task 3 is cancelled
out=$("$B" sweep --env arm "${SWEEP[@]}" --shards 4 --dir "$D" --submit)
[[ $out =~ ^array\ job\ ([0-9]+)\ .*merge\ job\ ([0-9]+) ]] || fail "sweep --submit printed: $out"
array=${BASH_REMATCH[1]} merge=${BASH_REMATCH[2]}
scancel "${array}_3"
scontrol update PartitionName=babble State=UP
tasks_ended() { [ -z "$(squeue -h -j "$array" 2>/dev/null)" ]; }
wait_for "end of the array's tasks" tasks_ended
never() { squeue -h -j "$merge" -o %r | grep -q DependencyNeverSatisfied; }
wait_for "merge job $merge marked DependencyNeverSatisfied" never
[ ! -e "$D/compare.json" ] || fail "the merge ran although tasks 2 and 3 did not finish"
rmdir "$D/shards/2.json"
st=$("$B" sweep --status "$D")
echo "$st" | sed 's/^/test-slurm: status: /'
grep -q "4 shards, 2 done, 0 queued or running, 2 missing or failed" <<<"$st" || fail "status did not count 2 missing shards"
grep -q "shard 2: missing.*Is a directory" <<<"$st" || fail "status did not show task 2's error from its log"
grep -q "shard 3: missing" <<<"$st" || fail "status did not name shard 3"
grep -q "merge job $merge: PENDING (DependencyNeverSatisfied)" <<<"$st" || fail "status did not show the stuck merge job"
line=$(tail -n 1 <<<"$st")
[[ $line == "scancel $merge; "*"sbatch --parsable --array=2-3 $D/shard.sbatch"* ]] ||
  fail "status printed no scancel of the old merge and sbatch --array=2-3 line: $line"
new_merge=$(bash -c "$line" | tail -n 1)
wait_for "merge after the redo" gone "$new_merge"
gone "$merge" || fail "the old merge job $merge is still queued"
[ -f "$D/compare.json" ] || fail "the redone merge ended without compare.json"
same "$D" "$T/arm"
echo "test-slurm: a failed and a cancelled task redone by --status's line, merge = the local compare, byte for byte"

# --- 3. a lost shard, resubmitted by babble sweep --resubmit ---------------------------
rm "$T/vocal/shards/1.json" "$T/vocal/compare.json"
out=$("$B" sweep --resubmit "$T/vocal" | tail -n 1)
[[ $out =~ ^resubmitted:\ array\ job\ ([0-9]+)\ \(tasks\ 1\),\ merge\ job\ ([0-9]+)\ after\ it$ ]] || fail "--resubmit printed: $out"
wait_for "merge after --resubmit" gone "${BASH_REMATCH[2]}"
same "$T/vocal" "$T/vocal"
st=$("$B" sweep --status "$T/vocal")
grep -q "4 shards, 4 done" <<<"$st" && grep -q "^merged: " <<<"$st" || fail "status after --resubmit: $st"
rm "$T/vocal/compare.json" # every shard there, the merge lost: --resubmit merges again
out=$("$B" sweep --resubmit "$T/vocal" | tail -n 1)
[[ $out =~ ^resubmitted:\ merge\ job\ ([0-9]+)$ ]] || fail "--resubmit of a merge printed: $out"
wait_for "merge after --resubmit" gone "${BASH_REMATCH[1]}"
same "$T/vocal" "$T/vocal"
echo "test-slurm: a lost shard, then a lost merge, resubmitted by --resubmit, merge = the local compare, byte for byte"
# --- 4. one comparison of the study's grid as a sweep (docs/curiosity/study.py, SWEEP) ---
study() { # study RUNS [SWEEP]: the study's SAGG-RIAC with the tree model, box ×4, 2 seeds × 5 updates
  SWEEP=${2:-} BABBLE=$B PYTHONDONTWRITEBYTECODE=1 python3 - "$1" <<'PY'
import sys
sys.path.insert(0, "docs/curiosity")
import study
study.RUNS = sys.argv[1]
print("stored:", study.compare("t", "vocal", "tree", 4, ["sagg-riac"], 2, 0, 5))
PY
}
local_run=$(study "$T/study-local" 2>/dev/null | tail -n 1)
out=$(study "$T/study-slurm" "$T/study-sweeps" 2>/dev/null)
[[ $out =~ merge\ job\ ([0-9]+)\ after\ it ]] && [[ $out == *"stored: None"* ]] || fail "the study's sweep printed: $out"
wait_for "the study's merge" gone "${BASH_REMATCH[1]}"
cluster_run=$(study "$T/study-slurm" "$T/study-sweeps" 2>/dev/null | tail -n 1)
[ "$local_run" = "stored: $T/study-local/t-vocal-tree-x4.json" ] && [ "$cluster_run" = "stored: $T/study-slurm/t-vocal-tree-x4.json" ] ||
  fail "the study stored: $local_run / $cluster_run"
cmp "$T/study-local/t-vocal-tree-x4.json" "$T/study-slurm/t-vocal-tree-x4.json" || fail "the study's swept comparison differs from its local one"
echo "test-slurm: the study's comparison swept (SWEEP) = its local run, byte for byte"
echo "test-slurm: passed in $(($(date +%s) - started)) s"
