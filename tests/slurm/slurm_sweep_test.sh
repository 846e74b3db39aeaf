#!/usr/bin/env bash
# A real Slurm on this machine (ctest label slurm): starts munged, slurmctld and slurmd with a
# generated slurm.conf (this host, 2 CPUs, proctrack/pgid, task/none, no accounting), submits a
# sweep of 6 shards at most 2 at once with scripts/slurm/submit, one shard made to fail; checks
# that status names it, that the merge job waits, that resubmit completes the sweep, that the
# merged result is byte for byte the single process's and that no more than 2 tasks ran at once.
# Stops the daemons it started, by their pids, whatever happens. A daemon that cannot start fails
# the test with its log.
#
#   tests/slurm/slurm_sweep_test.sh SMART_BINARY PROJECT_DIR
set -euo pipefail
smart=${1:?usage: slurm_sweep_test.sh SMART_BINARY PROJECT_DIR}
project=${2:?usage: slurm_sweep_test.sh SMART_BINARY PROJECT_DIR}
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in munged slurmctld slurmd sbatch squeue scancel; do
  command -v "$tool" >/dev/null || fail "$tool not installed (scripts/setup installs slurmctld slurmd slurm-client munge)"
done
[ "$(id -u)" -eq 0 ] || fail "the daemons are started as root (slurmd must be): run as root"

t=$(mktemp -d /tmp/smart-slurm.XXXXXX)
chmod 755 "$t"
pids=()
stop() {
  local pid_file pid
  for pid_file in "$t/slurmd.pid" "$t/slurmctld.pid" "$t/munge/munged.pid"; do
    [ -s "$pid_file" ] || continue
    pid=$(cat "$pid_file")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  [ "${SMART_KEEP_SLURM_TEST:-}" ] || rm -rf "$t"
}
trap stop EXIT

# munged as the munge user, socket and state in the test's folder (the socket's folder must be
# reachable by everyone, the key readable by munge only).
mkdir -p "$t/munge" && chown munge:munge "$t/munge" && chmod 755 "$t/munge"
su -s /bin/sh munge -c "munged --socket=$t/munge/socket --pid-file=$t/munge/munged.pid \
  --log-file=$t/munge/munged.log --seed-file=$t/munge/munged.seed" ||
  fail "munged did not start: $(tail -3 "$t/munge/munged.log" 2>/dev/null)"
munge -S "$t/munge/socket" -n | unmunge -S "$t/munge/socket" >/dev/null ||
  fail "munge cannot encode and decode a credential: $(tail -3 "$t/munge/munged.log")"

# Two ports nothing listens on.
free_port() {
  local p
  while :; do
    p=$((20000 + RANDOM % 20000))
    (echo >"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
  done
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$slurmd_port" != "$ctld_port" ] || slurmd_port=$((ctld_port + 1))
host=$(hostname -s)
mkdir -p "$t/state" "$t/spool" "$t/log"
cat >"$t/slurm.conf" <<CONF
ClusterName=smarttest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$t/munge/socket
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/log/slurmctld.log
SlurmdLogFile=$t/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=smart Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$t/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start: $(tail -5 "$t/log/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start: $(tail -5 "$t/log/slurmd.log" 2>/dev/null)"
for _ in $(seq 100); do
  [ "$(sinfo -h -o '%T' 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o '%T' 2>/dev/null)" = idle ] ||
  fail "the node is not idle 20 s after start ($(sinfo -h -o '%T %E' 2>&1)): $(tail -5 "$t/log/slurmd.log")"
echo "slurm up: $(sinfo -h -o '%P %D %T %C')"

# Waits until none of the given jobs is queued (at most $2 s).
wait_jobs() {
  local jobs=$1 limit=$2 start=$SECONDS
  while [ -n "$(squeue -h -j "$jobs" -t PENDING,RUNNING,CONFIGURING,COMPLETING -o '%i %r' 2>/dev/null |
    grep -v DependencyNeverSatisfied)" ]; do
    [ $((SECONDS - start)) -lt "$limit" ] || fail "jobs $jobs still queued after $limit s: $(squeue)"
    sleep 1
  done
}

work=(eval table1 --images 6)
"$smart" "${work[@]}" --out "$t/single" >/dev/null 2>"$t/single.log" || fail "single run: $(tail -1 "$t/single.log")"

sweep="$t/sweep"
mkdir -p "$sweep/parts"
touch "$sweep/parts/3"  # shard 3's --out is a file: that task fails
"$project/scripts/slurm/submit" --parts 6 --at-once 2 --smart "$smart" "$sweep" -- "${work[@]}"
array=$(tail -1 "$sweep/slurm/array_jobs")
merge=$(cat "$sweep/slurm/merge_job")
wait_jobs "$array" 120
set +e
status=$("$project/scripts/slurm/status" "$sweep")
code=$?
set -e
echo "$status"
[ "$code" -eq 1 ] || fail "status exit code $code with a failed shard, expected 1"
grep -q "5 done, 0 queued, 1 failed" <<<"$status" || fail "status does not count 5 done, 1 failed"
grep -q "shard 3/6 failed: smart: error: --out: .*parts/3: a file, expected a folder" <<<"$status" ||
  fail "status does not name shard 3 and its error"
[ ! -e "$sweep/table1.json" ] || fail "merged although a shard failed"
squeue -h -j "$merge" -o '%T %r' | grep -q '^PENDING Dependency' ||
  fail "merge job $merge is not waiting on the failed shard: $(squeue -h -j "$merge" -o '%T %r')"

rm "$sweep/parts/3"
resubmit=$("$project/scripts/slurm/resubmit" "$sweep")
echo "$resubmit"
grep -q "resubmitting 1 failed shard(s): 3" <<<"$resubmit" || fail "resubmit does not resubmit shard 3 alone"
squeue -h -j "$merge" 2>/dev/null | grep -q . && fail "the old merge job $merge is still queued"
wait_jobs "$(tail -1 "$sweep/slurm/array_jobs"),$(cat "$sweep/slurm/merge_job")" 120
"$project/scripts/slurm/status" "$sweep" || fail "status after the resubmission: not merged"
for f in table1.json table1.md fig11_scan_paths.png; do
  cmp "$t/single/$f" "$sweep/$f" || fail "$f merged from the Slurm shards differs from the single process's"
done

# At most 2 tasks at once: the tasks' start and end times, as their logs give them.
most=$(cat "$sweep"/logs/task-*.log | awk '$1 == "task" && $5 == "start" { print $6, 1 }
                                          $1 == "task" && $3 == "end" { print $4, -1 }' |
       sort -n | awk '{ n += $2; if (n > most) most = n } END { print most + 0 }')
[ "$most" -ge 1 ] && [ "$most" -le 2 ] || fail "$most tasks ran at once (at most 2 asked)"
echo "PASS: 6 shards through Slurm (at most $most at once), shard 3 failed, resubmitted, merged equal"
