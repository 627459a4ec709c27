#!/usr/bin/env bash
# `gravelsph study` on a tiny study (two variants of the standing wave, a few steps each): the table
# has both rows with the expected columns, the report exists, a second invocation runs nothing and
# one with other parameters refuses the earlier runs' folders.
# A failing variant is marked failed and does not stop the other; --only selects variants by name and
# --threads sets the threads of each run.
# A study interrupted with SIGINT while its run writes checkpoints resumes that run.
# A variant whose run is killed by a signal (a crash) is reported failed, with the signal.
#   tests/study_runs_variants.sh GRAVELSPH SOURCE_DIR
set -euo pipefail
gravelsph=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "$*"; exit 1; }
# refused ERR_FILE MESSAGE WHAT STUDY_ARGS...: the study must fail, saying MESSAGE on standard error.
refused() {
  local err=$1 message=$2 what=$3
  shift 3
  if "$gravelsph" study "$@" > /dev/null 2> "$err"; then fail "$what ran instead of being refused"; fi
  grep -q -- "$message" "$err" || fail "no error for $what: $(cat "$err")"
}

cat > "$work/tiny.toml" <<TOML
[study]
name = "tiny"
set = ["numerics.end_time=0.05", "output.snapshot_interval=0.05"]

[[variant]]
name = "wcsph"
case = "$source/cases/standing_wave.toml"

[[variant]]
name = "isph"
case = "$source/cases/standing_wave.toml"
set = ['numerics.scheme="isph"']
TOML

"$gravelsph" study "$work/tiny.toml" --out "$work/out" --jobs 2 > /dev/null 2> "$work/first.err" ||
  { cat "$work/first.err"; fail "the study failed"; }
table=$work/out/table.csv
[ -f "$table" ] || fail "no table.csv"
[ -f "$work/out/report.md" ] || fail "no report.md"
header=$(head -1 "$table")
for column in variant status scheme "steps" "wall_seconds [s]" "mass_drift [-]" "pressure_noise [-]" \
  "rmse_u_roughness [m/s]" "rmse_u_free [m/s]" "log_law_relative_z_d [-]" "sigmoid_alpha [-]" "period_error [-]" \
  "energy_rate_kinetic [1/s]" "energy_rate_viscous_bulk [1/s]"; do
  [[ ",$header," == *",$column,"* ]] || fail "table.csv has no column '$column': $header"
done
[ "$(wc -l < "$table")" -eq 3 ] || fail "table.csv should have a header and two rows: $(cat "$table")"
grep -q "^wcsph,finished,standing_wave,standing_wave,wcsph," "$table" || fail "no finished wcsph row: $(cat "$table")"
grep -q "^isph,finished,standing_wave,standing_wave,isph," "$table" || fail "no finished isph row: $(cat "$table")"
grep -q "| wcsph | finished |" "$work/out/report.md" || fail "report.md has no wcsph row"
echo "first invocation: $(grep -c 'done ' "$work/first.err") variants run"

"$gravelsph" study "$work/tiny.toml" --out "$work/out" > /dev/null 2> "$work/second.err" ||
  { cat "$work/second.err"; fail "the second invocation failed"; }
grep -q "0 to run" "$work/second.err" || fail "the second invocation ran again: $(cat "$work/second.err")"
[ "$(grep -c 'finished already' "$work/second.err")" -eq 2 ] || fail "both variants should be skipped"
echo "second invocation: both variants skipped"
refused "$work/changed.err" "holds a run with other parameters" "a study whose parameters changed" \
  "$work/tiny.toml" --out "$work/out" --set numerics.end_time=0.06
echo "changed parameters: refused"

# A variant that fails (WCSPH stopped as unstable at once) is marked failed; the other still runs.
cat > "$work/broken.toml" <<TOML
[study]
name = "broken"
set = ["numerics.end_time=0.02", "output.snapshot_interval=0.02"]

[[variant]]
name = "unstable"
case = "$source/cases/standing_wave.toml"
set = ["numerics.max_density_variation=1e-4"]

[[variant]]
name = "isph"
case = "$source/cases/standing_wave.toml"
set = ['numerics.scheme="isph"']
TOML
status=0
"$gravelsph" study "$work/broken.toml" --out "$work/broken" --jobs 1 > /dev/null 2> "$work/broken.err" || status=$?
[ "$status" -eq 1 ] || fail "a study with a failed variant should end with 1, not $status: $(cat "$work/broken.err")"
grep -q "FAILED unstable" "$work/broken.err" || fail "no progress line for the failed variant: $(cat "$work/broken.err")"
grep -q "^unstable,failed," "$work/broken/table.csv" || fail "the failed variant is not marked: $(cat "$work/broken/table.csv")"
grep -q "^isph,finished," "$work/broken/table.csv" || fail "the other variant did not run: $(cat "$work/broken/table.csv")"
echo "failed variant marked failed, the other finished"

# --only runs the variants whose names contain the text; the table still lists the others.
"$gravelsph" study "$work/tiny.toml" --out "$work/only" --only is --threads 2 > /dev/null 2> "$work/only.err" ||
  { cat "$work/only.err"; fail "the study with --only failed"; }
grep -q "^isph,finished," "$work/only/table.csv" || fail "--only is: isph did not run: $(cat "$work/only/table.csv")"
grep -q "^wcsph,new," "$work/only/table.csv" || fail "--only is: wcsph should be listed, not run: $(cat "$work/only/table.csv")"
[ ! -d "$work/only/wcsph" ] || fail "--only is: wcsph has a run folder"
refused "$work/none.err" "no variant" "--only matching no variant" "$work/tiny.toml" --out "$work/only" --only nothing
echo "--only: selected variant run, the other listed"
grep -q "at once with 2 threads each" "$work/only.err" || fail "--threads 2: not two threads a run: $(cat "$work/only.err")"
grep -q "^threads = 2$" "$work/only/isph/summary.toml" || fail "--threads 2: the run did not use 2 threads: $(grep threads "$work/only/isph/summary.toml")"
echo "--threads: the run used 2 threads"

# Interrupted after its first checkpoint, the run is resumed by the next invocation.
cat > "$work/long.toml" <<TOML
[study]
name = "long"
set = ["numerics.end_time=1.5", "output.checkpoint_interval=0.2", "output.snapshot_interval=0.5"]

[[variant]]
name = "wcsph"
case = "$source/cases/standing_wave.toml"
TOML
"$gravelsph" study "$work/long.toml" --out "$work/long" > /dev/null 2> "$work/long.err" &
pid=$!
for _ in $(seq 300); do
  [ -f "$work/long/wcsph/checkpoint.h5" ] && break
  sleep 0.1
done
kill -INT "$pid"
wait "$pid" && fail "the interrupted study ended with 0" || true
grep -q "interrupted" "$work/long.err" || fail "the study did not report the interruption: $(cat "$work/long.err")"
"$gravelsph" study "$work/long.toml" --out "$work/long" > /dev/null 2> "$work/resumed.err" ||
  { cat "$work/resumed.err"; fail "the resumed study failed"; }
grep -q "start wcsph (resumed from its checkpoint" "$work/resumed.err" || fail "not resumed: $(cat "$work/resumed.err")"
grep -q "^wcsph,finished," "$work/long/table.csv" || fail "the resumed run did not finish: $(cat "$work/long/table.csv")"
echo "interrupted study resumed: $(grep 'resumed from t' "$work/long/wcsph/log.txt")"

# A variant whose run crashes (SIGSEGV sent to it) is failed, with the signal's name, not interrupted.
ulimit -c 0
"$gravelsph" study "$work/long.toml" --out "$work/crash" > /dev/null 2> "$work/crash.err" &
pid=$!
for _ in $(seq 300); do
  [ -f "$work/crash/wcsph/checkpoint.h5" ] && break
  sleep 0.1
done
run_pid=$(pgrep -P "$pid" -f "run .*--out $work/crash/wcsph") || fail "no run of the study to crash"
kill -SEGV "$run_pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 1 ] || fail "a study with a crashed variant should end with 1, not $status: $(cat "$work/crash.err")"
grep -q "FAILED wcsph (killed by SIGSEGV (Segmentation fault))" "$work/crash.err" ||
  fail "the crash is not reported with its signal: $(cat "$work/crash.err")"
grep -q "^wcsph,failed," "$work/crash/table.csv" || fail "the crashed variant is not failed: $(cat "$work/crash/table.csv")"
echo "crashed variant: $(grep 'FAILED wcsph' "$work/crash.err")"
