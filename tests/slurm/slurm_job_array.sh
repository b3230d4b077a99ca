#!/usr/bin/env bash
# Issue 21, item 4: a batch split over a Slurm job array (docs/slurm/ocpaudit_array.sbatch)
# on a single-node Slurm started here on localhost, its services stopped on every way out.
# Oracle: the shards' JSON Lines, put back in list order, are the one-machine batch's,
# line for line. Usage: slurm_job_array.sh OCPAUDIT REPO_ROOT. Exit 77 (skipped) when
# Slurm or MUNGE is not installed (Debian: apt-get install slurm-wlm).
set -euo pipefail
ocpaudit=$(realpath "$1")
root=$(realpath "$2")
for tool in munged slurmctld slurmd sbatch sinfo scontrol; do
    if ! command -v "$tool" > /dev/null; then
        echo "skipped: $tool not found (Debian: apt-get install slurm-wlm)"
        exit 77
    fi
done

d=$(mktemp -d /tmp/ocpaudit-slurm.XXXXXX)
chmod 755 "$d"
pids=()
cleanup() {
    local status=$?
    SLURM_CONF="$d/slurm.conf" scontrol shutdown > /dev/null 2>&1 || true
    for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
    for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
    if [ "$status" -ne 0 ]; then
        for log in "$d"/*.log; do echo "--- $log"; tail -n 20 "$log"; done
    fi
    rm -rf "$d"
    exit "$status"
}
trap cleanup EXIT

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# MUNGE, Slurm's authentication, with a key and socket of this run only.
dd if=/dev/urandom of="$d/munge.key" bs=1024 count=1 status=none
chmod 400 "$d/munge.key"
munged --force --foreground --key-file="$d/munge.key" --socket="$d/munge.socket" \
    --pid-file="$d/munged.pid" --log-file="$d/munged.log" --seed-file="$d/munged.seed" 2>> "$d/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$d/munge.socket" ] && break; sleep 0.1; done

node=$(hostname -s)
user=$(id -un)
mkdir -p "$d/state" "$d/spool"
cat > "$d/slurm.conf" <<CONF
ClusterName=ocpaudit-test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$d/munge.socket
CredType=cred/munge
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$d/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" > "$d/slurmctld.stdout.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" > "$d/slurmd.stdout.log" 2>&1 &
pids+=($!)
ready=
for _ in $(seq 150); do
    state=$(sinfo -h -n "$node" -o %T 2> /dev/null || true)
    if [ "$state" = idle ]; then ready=1; break; fi
    sleep 0.2
done
[ -n "$ready" ] || { echo "Slurm did not come up (node state: '${state:-none}')"; exit 1; }

# A list of 9 files: passes, fails, a bad file; the same file twice is audited twice.
printf 'not a solution' > "$d/bad.h5"
{
    for f in earth_mars_flyby/flyby_16.h5 synodic_cycler/ps_cycler_primer_bracket.h5 earth_mars_rendezvous/rendezvous_40.h5 \
             earth_mars_flyby/flyby_40.h5 earth_mars_flyby/flyby_16.h5 mars_earth_rendezvous/rendezvous_40.h5; do
        echo "$root/cases/$f"
    done
    echo "$d/bad.h5"
    echo "$root/cases/earth_mars_rendezvous/rendezvous_60.h5"
    echo "$root/cases/earth_mars_flyby/flyby_40.h5"
} > "$d/files.txt"
while read -r f; do [ -f "$f" ] || { echo "missing test file $f"; exit 1; }; done < "$d/files.txt"
shards=4

job=$(sbatch --parsable --array=1-$shards --chdir="$d" --output="$d/task_%a.log" \
    --export=ALL,OCPAUDIT="$ocpaudit",LIST="$d/files.txt",OUT="$d/shards",SHARDS=$shards \
    "$root/docs/slurm/ocpaudit_array.sbatch")
# NOTE: squeue, not sbatch --wait, whose polling backs off to tens of seconds.
for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$job" -t PD,R,CG,CF 2> /dev/null)" ] && break
    sleep 0.2
done
[ -z "$(squeue -h -j "$job" -t PD,R,CG,CF)" ] || { echo "job array $job did not finish within 120 s"; exit 1; }
# Each task's exit status, as Slurm recorded it (completed jobs stay in the
# controller for MinJobAge, 300 s by default).
scontrol -o show job "$job" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*ExitCode=\([0-9]*\):.*/\1 \2/p' | sort -n > "$d/exit_codes.txt"
echo "array task exit statuses (task status):"; cat "$d/exit_codes.txt"

"$ocpaudit" check --files-from "$d/files.txt" --jsonl "$d/whole.jsonl" -j 2 > "$d/whole.txt" || true
python3 - "$d" "$shards" <<'PY'
import json, pathlib, sys
d, n = pathlib.Path(sys.argv[1]), int(sys.argv[2])
whole = (d / "whole.jsonl").read_text().splitlines()
merged = [None] * len(whole)
for k in range(1, n + 1):
    part = (d / "shards" / f"shard_{k}_of_{n}.jsonl").read_text().splitlines()
    expected = len(range(k - 1, len(whole), n))
    assert len(part) == expected, f"shard {k}: {len(part)} lines, expected {expected}"
    for j, line in enumerate(part):
        merged[k - 1 + j * n] = line
for i, (a, b) in enumerate(zip(merged, whole)):
    assert a == b, f"line {i}: the shard's report differs from the one-machine batch's"
verdicts = [json.loads(l)["verdict"] for l in whole]
assert verdicts.count("error") == 1 and "pass" in verdicts and "fail" in verdicts, verdicts
print(f"{len(whole)} reports from {n} array tasks, equal to the one-machine batch's: {verdicts}")
PY
# The shards merged into one report by `ocpaudit report` (issue 21, item 4): the same
# table as the one-machine batch's reports give, every file once.
"$ocpaudit" report "$d"/shards/shard_*_of_${shards}.jsonl --csv "$d/merged.csv" > /dev/null || true
"$ocpaudit" report "$d/whole.jsonl" --csv "$d/whole.csv" > /dev/null || true
# NOTE: every column but where each row was read from (source, duplicates).
python3 - "$d" <<'PY'
import csv, pathlib, sys
d = pathlib.Path(sys.argv[1])
def table(name):
    rows = list(csv.DictReader(open(d / name, newline="")))
    return [{k: v for k, v in r.items() if k not in ("source", "duplicates")} for r in rows]
# NOTE: a table lists files in the order first seen, which is shard order for the
# merge: compared as sets of rows (each row is one file x phase x integrator x interpolant).
key = lambda r: (r["file"], r["phase"], r["integrator"], r["interpolant"])
merged, whole = sorted(table("merged.csv"), key=key), sorted(table("whole.csv"), key=key)
assert merged == whole, "the merged shards' table differs from the one-machine batch's"
files = {r["file"] for r in merged}
print(f"ocpaudit report of the shards: the one-machine batch's table, {len(merged)} rows, {len(files)} distinct files")
PY
# NOTE: shard K holds positions K-1 and K+3 (and K+7): the failing cycler
# (position 1) is in shard 2, which exits 1; the bad file (position 6) in shard 3,
# which exits 2; shards 1 and 4 pass (0).
expected=$'1 0\n2 1\n3 2\n4 0'
[ "$(cat "$d/exit_codes.txt")" = "$expected" ] || { echo "expected task exit statuses:"; echo "$expected"; exit 1; }
echo "slurm job array: ok"
