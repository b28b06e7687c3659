#!/bin/sh
# scripts/sweep on its two engines, for real: GNU parallel on the local
# cores, and a Slurm job array on a one-node cluster on localhost that this
# test starts (munged, slurmctld, slurmd, in a scratch folder, on ports of
# its own) and stops. Each merged result must be the serial --table run's
# bytes, with a manifest naming the model file's hash.
set -eu
. "$(dirname "$0")/wheelsim_lib.sh"
. "$(dirname "$0")/sweep_lib.sh"
SWEEP=scripts/sweep

mc_table "$tmp/mc.csv" 24
"$WS" --model "$SWEEP_MODEL" --table "$tmp/mc.csv" --no-timing --results "$tmp/serial.csv" ||
    fail "the serial run failed"

manifest_ok() {   # manifest_ok RESULTS: the manifest names the model file's hash
    h=$(sha256sum "models/$SWEEP_MODEL.toml" | cut -d' ' -f1)
    grep -q "models/$SWEEP_MODEL.toml sha256 $h" "$1.manifest" || fail "$1.manifest: no model hash $h"
    grep -q "^options: --model $SWEEP_MODEL --no-timing$" "$1.manifest" || fail "$1.manifest: no options"
}

# GNU parallel, both cores, five slices of uneven lengths.
command -v parallel >/dev/null || fail "GNU parallel is not installed (scripts/deps test installs it)"
"$SWEEP" --engine parallel --jobs 2 --slices 5 --wheelsim "$WS" --table "$tmp/mc.csv" \
    --results "$tmp/parallel.csv" -- --model "$SWEEP_MODEL" --no-timing || fail "scripts/sweep on parallel failed"
cmp "$tmp/parallel.csv" "$tmp/serial.csv" || fail "GNU parallel's merged results differ from the serial run's"
manifest_ok "$tmp/parallel.csv"
ok "GNU parallel, 2 jobs, 5 slices: merged results are the serial run's bytes"

# A --results that is not a regular file is refused, not replaced.
mkfifo "$tmp/pipe"
if "$SWEEP" --table "$tmp/mc.csv" --results "$tmp/pipe" 2>"$tmp/err"; then fail "--results PIPE was taken"; fi
[ -p "$tmp/pipe" ] && grep -q "^sweep: --results $tmp/pipe: not a regular file$" "$tmp/err" ||
    fail "--results PIPE: $(cat "$tmp/err")"
ok "--results naming a pipe: refused, the pipe left alone"

# --sshloginfile: ":" is GNU parallel's name for this machine, so the login
# file's path through scripts/sweep runs here, without an ssh server.
printf '2/:\n' >"$tmp/logins"
"$SWEEP" --engine parallel --sshloginfile "$tmp/logins" --slices 3 --wheelsim "$WS" --table "$tmp/mc.csv" \
    --results "$tmp/logins.csv" -- --model "$SWEEP_MODEL" --no-timing || fail "scripts/sweep --sshloginfile failed"
cmp "$tmp/logins.csv" "$tmp/serial.csv" || fail "--sshloginfile's merged results differ from the serial run's"
grep -q -- "--sshloginfile $tmp/logins" "$tmp/logins.csv.manifest" || fail "the manifest names no --sshloginfile"
ok "GNU parallel through --sshloginfile (this machine as ':'): the serial run's bytes"

# Slurm: the daemons run as root (SlurmUser, SlurmdUser), munged as munge.
for tool in munged slurmctld slurmd sbatch squeue; do
    command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] ||
        fail "Slurm cannot run here: $tool is not installed (scripts/deps test installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || fail "Slurm cannot run here: a one-node cluster needs root to start slurmd and munged (as munge)"
c=$tmp/cluster
mkdir -p "$c/munge" "$c/state" "$c/spool"
chmod 755 "$tmp" "$c"
chown munge:munge "$c/munge"
# munged checks that its socket's folder is searchable by all and writable
# by munge alone.
chmod 755 "$c/munge"
# Stop the daemons by their pid files and wait until each has exited (a
# zombie has), so that none writes into the folder being removed.
stop() {
    for f in "$c/slurmd.pid" "$c/slurmctld.pid" "$c/munge/pid"; do
        [ -f "$f" ] || continue
        p=$(cat "$f")
        kill "$p" 2>/dev/null
        n=0
        while kill -0 "$p" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$p/status" 2>/dev/null &&
            [ "$n" -lt 100 ]; do
            sleep 0.1
            n=$((n + 1))
        done
    done
    rm -rf "$tmp"
}
trap stop EXIT INT TERM
su -s /bin/sh munge -c "/usr/sbin/munged --socket=$c/munge/sock --pid-file=$c/munge/pid \
    --log-file=$c/munge/log --seed-file=$c/munge/seed" ||
    fail "Slurm cannot run here: munged did not start: $(tail -n 1 "$c/munge/log")"
host=$(hostname -s)
# Ports of this test's own, so as not to meet another cluster or another
# run of this test.
port=$((20000 + ($$ % 10000) * 2))
cat >"$c/slurm.conf" <<EOF
ClusterName=wheeldyn
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$c/munge/sock
StateSaveLocation=$c/state
SlurmdSpoolDir=$c/spool
SlurmctldPidFile=$c/slurmctld.pid
SlurmdPidFile=$c/slurmd.pid
SlurmctldLogFile=$c/slurmctld.log
SlurmdLogFile=$c/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$c/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "Slurm cannot run here: slurmctld did not start: $(tail -n 1 "$c/slurmctld.log")"
slurmd -f "$SLURM_CONF" || fail "Slurm cannot run here: slurmd did not start: $(tail -n 1 "$c/slurmd.log")"
n=0
until sinfo -h -o %T 2>/dev/null | grep -q idle; do
    n=$((n + 1))
    [ "$n" -lt 60 ] || fail "Slurm cannot run here: the node never came up idle: $(sinfo 2>&1 | tail -n 1)"
    sleep 0.25
done
"$SWEEP" --engine slurm --slices 3 --wheelsim "$WS" --table "$tmp/mc.csv" \
    --results "$tmp/slurm.csv" -- --model "$SWEEP_MODEL" --no-timing || fail "scripts/sweep on Slurm failed"
cmp "$tmp/slurm.csv" "$tmp/serial.csv" || fail "Slurm's merged results differ from the serial run's"
manifest_ok "$tmp/slurm.csv"
grep -q "^engine: slurm-wlm .*a job array of 3 tasks" "$tmp/slurm.csv.manifest" || fail "the manifest names no Slurm"
ok "Slurm, a 3-task job array on a one-node cluster: merged results are the serial run's bytes"
