#!/usr/bin/env bash
# Faults of a run and its folder, one scenario per ctest entry, each on the still-water case at
# l0 = 20 mm (337 particles, a second of flow in about a second):
#   full_disk            the disk fills during the run (a 1 MB tmpfs; skipped, exit 77, where none can
#                        be mounted): exit 1 naming the file and the reason, no crash, every file whole,
#                        and once there is room the resumed run gives the uninterrupted one bit-for-bit
#   kill_in_checkpoint   SIGKILL while a checkpoint is being written: the resume gives the uninterrupted run
#   damaged_checkpoint   a corrupted, then a truncated checkpoint.h5: the resume falls back to the one
#                        before and gives the uninterrupted run; with both bad it is refused (exit 2)
#   locked_folder        a resume, a new run and an --overwrite into the folder of a running run are
#                        refused (exit 2); once it is killed, the resume goes on
#   overwrite_foreign    --overwrite of a folder with the user's files refuses and removes nothing
#   edited_case          a resolved.toml edited in a key a resume may not change is refused, naming it
#   too_many_threads     --threads and OMP_NUM_THREADS beyond the machine are refused before anything runs
#   tests/run_folder_faults.sh GRAVELSPH SOURCE_DIR SCENARIO
set -euo pipefail
gravelsph=$1 source=$2 scenario=$3
work=$(mktemp -d)
cleanup() {
  if mountpoint -q "$work/disk" 2> /dev/null; then umount "$work/disk"; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
case_file=$source/cases/still_water.toml
coarse=(--set numerics.particle_spacing=0.02 --threads 1)

# expect STATUS WHAT COMMAND...: runs it (standard error to $work/err) and checks its exit status.
expect() {
  local want=$1 what=$2 status=0
  shift 2
  "$@" > "$work/out" 2> "$work/err" || status=$?
  [ "$status" -eq "$want" ] || fail "$what: exit $status, not $want: $(cat "$work/err")"
}
# says FRAGMENT WHAT: the last command's standard error holds FRAGMENT.
says() { grep -qF -- "$1" "$work/err" || fail "$2: no '$1' in: $(cat "$work/err")"; }

# A run killed with SIGKILL once its folder holds FILE: start_killed DIR FILE ARGS...
start_killed() {
  local dir=$1 file=$2
  shift 2
  "$gravelsph" run "$case_file" --out "$dir" "${coarse[@]}" "$@" > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 300); do
    [ -f "$dir/$file" ] && break
    sleep 0.1
  done
  sleep 0.2
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  [ -f "$dir/$file" ] || fail "no $file in $dir after 30 s"
  [ ! -f "$dir/summary.toml" ] || fail "the run in $dir finished before it was killed"
}

# same_run A B: two run folders hold the same series, byte for byte, and the same snapshots.
same_run() {
  for series in "$1"/*.csv; do
    cmp -s "$series" "$2/${series##*/}" || fail "${series##*/} differs from the uninterrupted run's"
  done
  /usr/bin/python3 - "$1" "$2" << 'EOF'
import pathlib, sys
import h5py, numpy as np
a, b = (pathlib.Path(p) for p in sys.argv[1:3])
names = sorted(p.name for p in a.glob("particles_*.h5"))
if names != sorted(p.name for p in b.glob("particles_*.h5")):
    sys.exit(f"FAIL: snapshot files differ: {len(names)} against {len(list(b.glob('particles_*.h5')))}")
for name in names:
    with h5py.File(a / name) as fa, h5py.File(b / name) as fb:
        for key in fa:
            if key != "case" and not np.array_equal(np.asarray(fa[key]), np.asarray(fb[key])):
                sys.exit(f"FAIL: {name}/{key} differs from the uninterrupted run's")
print(f"{len(names)} snapshots identical")
EOF
}

# whole DIR: every CSV ends with a whole row, and the XDMF index lists only snapshots that open.
whole() {
  for series in "$1"/*.csv; do
    [ -z "$(tail -c 1 "$series")" ] || fail "${series##*/} ends with a row cut short"
    awk -F, '!/^#/ { if (n && NF != n) exit 1; n = NF }' "$series" || fail "${series##*/} has a garbled row"
  done
  /usr/bin/python3 - "$1" << 'EOF'
import pathlib, re, sys
import h5py
d = pathlib.Path(sys.argv[1])
listed = re.findall(r'<Grid Name="(particles_\d+)"', (d / "particles.xdmf").read_text())
for name in listed:
    with h5py.File(d / f"{name}.h5") as f:
        f["position"][...]
print(f"{len(listed)} snapshots listed, each whole")
EOF
}

full_disk() {
  mkdir "$work/disk"
  if ! mount -t tmpfs -o size=1m tmpfs "$work/disk" 2> /dev/null; then
    echo "SKIPPED: cannot mount a tmpfs here (needs root); the injected failures of test_failed_writes cover the writers"
    exit 77
  fi
  local args=(--set numerics.end_time=1.5 --set output.snapshot_interval=0.01 --set output.checkpoint_interval=0.05)
  expect 0 "the uninterrupted run" "$gravelsph" run "$case_file" --out "$work/whole" "${coarse[@]}" "${args[@]}"
  local status=0
  "$gravelsph" run "$case_file" --out "$work/disk/run" "${coarse[@]}" "${args[@]}" > /dev/null 2> "$work/err" ||
    status=$?
  [ "$status" -eq 1 ] || fail "a full disk: exit $status, not 1: $(tail -3 "$work/err")"
  says "No space left on device" "a full disk"
  grep -q "^error: $work/disk/run/[a-z_0-9.]*: " "$work/err" || fail "the error names no file: $(tail -2 "$work/err")"
  ! grep -qi "segmentation\|core dumped" "$work/err" || fail "crashed: $(tail -3 "$work/err")"
  echo "full disk: $(grep '^error:' "$work/err" | head -1)"
  whole "$work/disk/run"
  if [ -f "$work/disk/run/summary.toml" ]; then
    grep -q "^failed = true" "$work/disk/run/summary.toml" || fail "summary.toml does not say the run failed"
  fi
  [ -f "$work/disk/run/checkpoint.h5" ] || fail "no checkpoint kept"
  mount -o remount,size=64m "$work/disk"
  expect 0 "the resume once the disk has room" "$gravelsph" run --resume "$work/disk/run" --threads 1
  same_run "$work/whole" "$work/disk/run"
}

kill_in_checkpoint() {
  local args=(--set numerics.end_time=0.5 --set output.checkpoint_interval=0.002)
  expect 0 "the uninterrupted run" "$gravelsph" run "$case_file" --out "$work/whole" "${coarse[@]}" "${args[@]}"
  # Checkpoints every 2 ms of wall time take most of the run's time: a kill lands in one soon.
  local caught=""
  for attempt in $(seq 40); do
    local dir=$work/killed-$attempt
    "$gravelsph" run "$case_file" --out "$dir" "${coarse[@]}" "${args[@]}" > /dev/null 2>&1 &
    local pid=$!
    for _ in $(seq 300); do
      [ -f "$dir/checkpoint.previous.h5" ] && break
      sleep 0.01
    done
    sleep "0.$((RANDOM % 5))"
    kill -KILL "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
    if [ ! -f "$dir/summary.toml" ] && ls "$dir"/checkpoint*.tmp > /dev/null 2>&1; then
      caught=$dir
      break
    fi
  done
  [ -n "$caught" ] || fail "no kill landed in a checkpoint write in 40 attempts"
  echo "killed in a checkpoint write (left $(cd "$caught" && ls checkpoint*.tmp))"
  expect 0 "the resume" "$gravelsph" run --resume "$caught" --threads 1
  same_run "$work/whole" "$caught"
}

damaged_checkpoint() {
  local args=(--set numerics.end_time=2 --set output.checkpoint_interval=0.2 --set output.snapshot_interval=0.5)
  expect 0 "the uninterrupted run" "$gravelsph" run "$case_file" --out "$work/whole" "${coarse[@]}" "${args[@]}"
  # Eight porosities of -4 in the newest checkpoint, written as a stray program would.
  start_killed "$work/corrupt" checkpoint.previous.h5 "${args[@]}"
  /usr/bin/python3 -c "
import h5py, sys
with h5py.File(sys.argv[1], 'r+') as f:
    f['state/particles/phi'][0:8] = -4.0
" "$work/corrupt/checkpoint.h5"
  expect 0 "the resume from a corrupted checkpoint" "$gravelsph" run --resume "$work/corrupt" --threads 1
  says "'state/particles/phi' does not match its checksum" "the resume from a corrupted checkpoint"
  says "resuming from checkpoint.previous.h5" "the resume from a corrupted checkpoint"
  [ -f "$work/corrupt/checkpoint.rejected.h5" ] || fail "the damaged checkpoint is not kept aside"
  same_run "$work/whole" "$work/corrupt"
  echo "corrupted: $(grep -m1 'passed over' "$work/corrupt/log.txt")"
  # Cut to half its length.
  start_killed "$work/truncated" checkpoint.previous.h5 "${args[@]}"
  truncate -s "$(($(stat -c %s "$work/truncated/checkpoint.h5") / 2))" "$work/truncated/checkpoint.h5"
  expect 0 "the resume from a truncated checkpoint" "$gravelsph" run --resume "$work/truncated" --threads 1
  says "resuming from checkpoint.previous.h5" "the resume from a truncated checkpoint"
  same_run "$work/whole" "$work/truncated"
  echo "truncated: $(grep -m1 'passed over' "$work/truncated/log.txt")"
  # Both bad: refused, and the folder as it was.
  start_killed "$work/both" checkpoint.previous.h5 "${args[@]}"
  truncate -s 1000 "$work/both/checkpoint.h5" "$work/both/checkpoint.previous.h5"
  expect 2 "the resume with no good checkpoint" "$gravelsph" run --resume "$work/both" --threads 1
  says "no checkpoint of $work/both can be resumed from" "the resume with no good checkpoint"
  echo "both damaged: $(cat "$work/err")"
}

locked_folder() {
  local dir=$work/live
  "$gravelsph" run "$case_file" --out "$dir" "${coarse[@]}" --set numerics.end_time=600 \
    --set output.checkpoint_interval=0.2 > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 300); do
    [ -f "$dir/checkpoint.h5" ] && break
    sleep 0.1
  done
  [ -f "$dir/checkpoint.h5" ] || fail "no checkpoint after 30 s"
  expect 2 "a resume of a running run" "$gravelsph" run --resume "$dir" --threads 1
  says "another gravelsph (process $pid) is writing $dir" "a resume of a running run"
  echo "resume while running: $(cat "$work/err")"
  expect 2 "a new run into a running run's folder" "$gravelsph" run "$case_file" --out "$dir" "${coarse[@]}"
  says "is writing $dir" "a new run into a running run's folder"
  expect 2 "an --overwrite of a running run's folder" "$gravelsph" run "$case_file" --out "$dir" "${coarse[@]}" \
    --overwrite
  says "is writing $dir" "an --overwrite of a running run's folder"
  kill -KILL "$pid"
  wait "$pid" 2> /dev/null || true
  expect 0 "the resume once the run is killed" "$gravelsph" run --resume "$dir" --threads 1 \
    --set numerics.end_time=0.05
}

overwrite_foreign() {
  local p=$work/P
  mkdir "$p"
  cp "$case_file" "$p/case.toml"
  echo x > "$p/notes.txt"
  mkdir "$p/data"
  expect 2 "--overwrite of the user's folder" "$gravelsph" run "$p/case.toml" --out "$p" --overwrite "${coarse[@]}"
  says "holds no manifest.txt" "--overwrite of the user's folder"
  [ -f "$p/notes.txt" ] && [ -d "$p/data" ] && [ -f "$p/case.toml" ] || fail "the user's files were removed"
  echo "user's folder: $(cat "$work/err")"
  local q=$work/Q
  expect 0 "a run" "$gravelsph" run "$case_file" --out "$q" "${coarse[@]}" --set numerics.end_time=0.05
  echo x > "$q/notes.txt"
  mkdir "$q/data"
  expect 2 "--overwrite of a run folder with the user's files" "$gravelsph" run "$case_file" --out "$q" \
    --overwrite "${coarse[@]}" --set numerics.end_time=0.05
  says "holds what its run did not write: data/, notes.txt" "--overwrite of a run folder with the user's files"
  [ -f "$q/notes.txt" ] && [ -f "$q/summary.toml" ] || fail "the refused overwrite removed files"
  echo "run folder with the user's files: $(cat "$work/err")"
  rm -r "$q/notes.txt" "$q/data"
  expect 0 "--overwrite of a run folder" "$gravelsph" run "$case_file" --out "$q" --overwrite "${coarse[@]}" \
    --set numerics.end_time=0.05
}

edited_case() {
  local dir=$work/run
  start_killed "$dir" checkpoint.h5 --set numerics.end_time=60 --set output.checkpoint_interval=0.2
  sed -i 's/^particle_spacing = 0.02$/particle_spacing = 0.01/' "$dir/resolved.toml"
  grep -q "^particle_spacing = 0.01$" "$dir/resolved.toml" || fail "the test did not edit resolved.toml"
  expect 2 "a resume with an edited resolved.toml" "$gravelsph" run --resume "$dir" --threads 1
  says "numerics.particle_spacing = 0.02 in the checkpoint, 0.01 in resolved.toml" "an edited resolved.toml"
  says "a resume may change only numerics.end_time and output.checkpoint_interval" "an edited resolved.toml"
  echo "edited resolved.toml: $(cat "$work/err")"
  sed -i 's/^particle_spacing = 0.01$/particle_spacing = 0.02/; s/^end_time = 60.0$/end_time = 0.05/' "$dir/resolved.toml"
  grep -q "^end_time = 0.05$" "$dir/resolved.toml" || fail "the test did not edit the end time"
  expect 0 "a resume with another end time in resolved.toml" "$gravelsph" run --resume "$dir" --threads 1
  grep -q "end time 0.05 s" "$dir/log.txt" || fail "the resume did not take the end time of resolved.toml"
}

too_many_threads() {
  expect 2 "--threads 100000" "$gravelsph" run "$case_file" --out "$work/t" --threads 100000
  says "100000 threads are more than this machine can run" "--threads 100000"
  [ ! -e "$work/t" ] || fail "--threads 100000 created its run folder"
  echo "run --threads 100000: $(head -1 "$work/err")"
  expect 2 "OMP_NUM_THREADS=100000" env OMP_NUM_THREADS=100000 "$gravelsph" run "$case_file" --out "$work/t"
  says "OMP_NUM_THREADS: 100000 threads are more than" "OMP_NUM_THREADS=100000"
  expect 2 "study --threads 100000" "$gravelsph" study "$source/studies/standing_wave.toml" --out "$work/s" \
    --threads 100000
  says "100000 threads are more than this machine can run" "study --threads 100000"
}

"$scenario"
