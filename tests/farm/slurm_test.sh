#!/usr/bin/env bash
# The farm test (issue 9), against a real one-node Slurm on this machine: starts munged,
# slurmctld and slurmd of its own (own socket, ports, state, all in a temporary folder),
# submits a 6-frame shot in chunks of 2 with pipeline/slurm/tsun-submit and checks that every
# frame is there and equal, pixel for pixel, to the frame rendered locally with one thread; that
# the prepare job ran once, before the frames; that a resubmission after deleting two frames
# renders only those two; and that a task killed in the middle of a frame leaves nothing at the
# frame's final path while the rerun completes the sequence. Stops the daemons it started.
#   tests/farm/slurm_test.sh TSUN_BINARY SOURCE_DIR [CACHE_DIR]   (as root: it starts daemons)
# CACHE_DIR: the farm's surface caches (the tests' shared cache under ctest; else its own).
set -euo pipefail
tsun=$(realpath "$1") src=$(realpath "$2")
submit="$src/pipeline/slurm/tsun-submit"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Not root (a developer's `make test`): skipped, visibly (CTest shows it as not run); CI is root.
[ "$(id -u)" = 0 ] || { echo "SKIP: run as root: the test starts munged, slurmctld and slurmd"; exit 77; }
# Slurm and munge, installed if missing (make test's set-up has them already; idempotent).
"$src/tools/install-deps.sh" slurmctld slurmd slurm-client munge procps
for c in munged slurmctld slurmd sbatch squeue idiff; do
  command -v $c >/dev/null || [ -x /usr/sbin/$c ] || fail "$c is not installed (tools/install-deps.sh)"
done
work=$(mktemp -d /tmp/tsun_slurm.XXXXXX)
chmod 755 "$work"
cache=${3:-$work/cache}
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  [ -f "$work/munged.pid" ] && kill "$(cat "$work/munged.pid")" 2>/dev/null || true
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  if [ "${keep:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap 'keep=1; cleanup' ERR
trap cleanup EXIT

# munge, on a socket of its own.
mkdir -p "$work/munge"
chown munge:munge "$work/munge" 2>/dev/null || true
[ -f /etc/munge/munge.key ] || /usr/sbin/mungekey --create
runuser -u munge -- /usr/sbin/munged --socket="$work/munge/munge.sock" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed"
cp "$work/munge/munged.pid" "$work/munged.pid"
port=$(( 20000 + RANDOM % 20000 ))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=tsuntest
SlurmctldHost=localhost
SlurmUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
MpiDefault=none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=2000 State=UNKNOWN
PartitionName=tsun Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
/usr/sbin/slurmctld -D -c -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 & pids+=($!)
/usr/sbin/slurmd -D -N localhost -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 & pids+=($!)
for i in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { cat "$work"/slurmctld.log "$work"/slurmd.log >&2; fail "the node did not come up ($state)"; }
echo "slurm is up (port $port)"

scene="$src/samples/li_river/li_river_tsun.yaml"
submit_sets=(--set render.width=160 --set render.height=90 --set output.preview=)
run_shot() {
  timeout 600 "$submit" "$scene" --tsun "$tsun" --logs "$work/logs" --cache-dir "$cache" \
    "${submit_sets[@]}" "$@" --wait
}

# 1. The shot: 6 frames in chunks of 2.
mkdir -p "$work/farm" "$work/local"
out1=$(run_shot -f 1-6 --chunk 2 -o "$work/farm/f.####.exr") || { cat "$work"/logs/*.log >&2; fail "the shot failed"; }
echo "$out1"
for f in 1 2 3 4 5 6; do
  n=$(printf "%04d" $f)
  [ -f "$work/farm/f.$n.exr" ] || fail "frame $f is missing"
  TSUN_CACHE_DIR="$cache" "$tsun" render "$scene" "${submit_sets[@]}" -f $f --threads 1 \
    --progress none -o "$work/local/f.$n.exr" > /dev/null
  idiff -fail 0 -failpercent 0 "$work/local/f.$n.exr" "$work/farm/f.$n.exr" > "$work/idiff.log" \
    || { cat "$work/idiff.log"; fail "frame $f differs from the one-thread local render"; }
done
echo "6 frames, each equal to its one-thread local render"
prepares=( "$work"/logs/tsun-prepare_*.log )
[ ${#prepares[@]} = 1 ] || fail "the prepare job ran ${#prepares[@]} times"
done_at=$(sed -n 's/^tsun-prepare: done //p' "${prepares[0]}")
[ -n "$done_at" ] || fail "the prepare job did not finish: $(cat "${prepares[0]}")"
for log in "$work"/logs/tsun-frames_*.log; do
  started=$(sed -n 's/^tsun-task: chunk .* started //p' "$log")
  awk -v a="$done_at" -v b="$started" 'BEGIN { exit !(a < b) }' \
    || fail "$(basename "$log") started at $started, before the prepare job was done ($done_at)"
done
echo "the prepare job ran once, before every frame"

# 2. Resubmit after deleting frames 2 and 5: only those two are rendered.
rm -f "$work/farm/f.0002.exr" "$work/farm/f.0005.exr"
before=$(md5sum "$work"/farm/f.000{1,3,4,6}.exr)
out2=$(run_shot -f 1-6 --chunk 2 -o "$work/farm/f.####.exr") || fail "the resubmission failed"
job2=$(sed -n 's/^frames job \([0-9]*\).*/\1/p' <<<"$out2")
wrote=$(cat "$work"/logs/tsun-frames_"${job2}"_*.log | grep -c "^wrote .*\.exr$" || true)
[ "$wrote" = 2 ] || fail "the resubmission wrote $wrote frames, not 2"
[ "$(md5sum "$work"/farm/f.000{1,3,4,6}.exr)" = "$before" ] || fail "frames that were there changed"
for f in 2 5; do [ -f "$work/farm/f.000$f.exr" ] || fail "frame $f was not rendered again"; done
echo "the resubmission rendered only frames 2 and 5"

# 3. Kill a task in the middle of a frame (a frame big enough to take a few seconds).
mkdir -p "$work/big"
submit_sets=(--set render.width=1280 --set render.height=720 --set output.preview=)
"$submit" "$scene" --tsun "$tsun" --logs "$work/logs3" --cache-dir "$cache" \
  "${submit_sets[@]}" -f 1-2 --chunk 1 -o "$work/big/f.####.exr" > "$work/submit3.out"
for i in $(seq 300); do  # until a task reports progress inside a frame
  grep -lq "% done" "$work"/logs3/tsun-frames_*.log 2>/dev/null && break
  sleep 0.2
done
victim=$(grep -l "% done" "$work"/logs3/tsun-frames_*.log | head -1) || fail "no task got going"
pkill -KILL -f "$tsun render $scene -f 1-1x1" || pkill -KILL -f "$tsun render $scene -f 2-2x1" \
  || fail "no tsun process to kill"
while squeue -h 2>/dev/null | grep -q .; do sleep 1; done
killed=0
for f in 1 2; do
  if [ ! -f "$work/big/f.000$f.exr" ]; then killed=$((killed + 1)); fi
done
[ $killed -ge 1 ] || fail "the killed frame is at its final path"
# Every file in the folder, dot-named temporaries included (the glob f.*.exr missed them): a
# frame's name holds a complete EXR; anything else may only be a temporary of a killed write
# (.f.NNNN.exr.XXXXXX.tmp; SIGKILL cannot be caught, so it may stay until it is an hour old).
temporaries=0
shopt -s dotglob nullglob
for f in "$work"/big/*; do
  name=$(basename "$f")
  if [[ $name =~ ^f\.[0-9]{4}\.exr$ ]]; then
    "$tsun" info "$f" > /dev/null || fail "$f is there but not a complete EXR"
  elif [[ $name =~ ^\.f\.[0-9]{4}\.exr\.[A-Za-z0-9]{6}\.tmp$ ]]; then
    temporaries=$((temporaries + 1))
  else
    fail "unexpected file $name in the output folder"
  fi
done
shopt -u dotglob nullglob
echo "the killed task left no file at the frame's final path ($(basename "$victim"); $temporaries temporaries)"
"$submit" "$scene" --tsun "$tsun" --logs "$work/logs3" --cache-dir "$cache" \
  "${submit_sets[@]}" -f 1-2 --chunk 1 -o "$work/big/f.####.exr" --wait > /dev/null \
  || fail "the rerun failed"
for f in 1 2; do "$tsun" info "$work/big/f.000$f.exr" > /dev/null || fail "frame $f is not complete after the rerun"; done
echo "the rerun completed the sequence"
echo "PASS"
