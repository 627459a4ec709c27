#!/usr/bin/env bash
# `cmake --install` into a temporary prefix P, then P/bin/gravelsph run from another folder checks, runs,
# analyses and reports a coarse open channel with what it installed: its cases, its report script and
# the Python package beside it (a stand-in for the installed report.py runs it and notes which package
# it imported).
#   tests/installed_program_reports.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "$*"; exit 1; }
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "install failed"; }
share=$prefix/share/gravelsph
for f in bin/gravelsph share/gravelsph/scripts/report.py share/gravelsph/scripts/study_report.py \
         share/gravelsph/python/gravelsph/__init__.py share/gravelsph/cases/b1_q90.toml \
         share/gravelsph/cases/beds share/gravelsph/data/reference; do
  [ -e "$prefix/$f" ] || fail "the install lacks $f"
done
[ -x "$share/scripts/report.py" ] || fail "the installed report.py is not executable"
pth=$(find "$prefix/lib" -name gravelsph.pth)
[ "$(cat "$pth")" = "$share/python" ] || fail "$pth does not name $share/python: $(cat "$pth")"

mv "$share/scripts/report.py" "$share/scripts/installed_report.py"
cat > "$share/scripts/report.py" <<'PY'
#!/usr/bin/python3
import pathlib, runpy, sys
try:
    runpy.run_path(str(pathlib.Path(__file__).with_name("installed_report.py")), run_name="__main__")
finally:
    pathlib.Path(sys.argv[1], "installed_report_ran").write_text(sys.modules["gravelsph"].__file__)
PY

mkdir "$work/elsewhere"
cd "$work/elsewhere"
case=$share/cases/b1_q90.toml
settings=(--set numerics.particle_spacing=0.02 --set numerics.end_time=0.6 --set output.snapshot_interval=0.1
          --set analysis.window_start=0.2 --set analysis.window_end=0.6)
"$prefix/bin/gravelsph" check "$case" "${settings[@]}" > check.out || fail "check failed: $(cat check.out)"
grep -q "valid" check.out || fail "check did not validate the case: $(cat check.out)"
dir=$("$prefix/bin/gravelsph" run "$case" "${settings[@]}" --threads 1 2> run.err) || fail "run failed: $(cat run.err)"
[ "$dir" = runs/b1_q90 ] || fail "the run went to '$dir', not runs/b1_q90 of the current folder"
"$prefix/bin/gravelsph" report "$dir" > report.out 2> report.err || fail "report failed: $(cat report.err)"
[ -f "$dir/installed_report_ran" ] || fail "the program did not run the installed report.py"
[ "$(cat "$dir/installed_report_ran")" = "$share/python/gravelsph/__init__.py" ] ||
  fail "the report used the package at $(cat "$dir/installed_report_ran"), not the installed one"
grep -q "^# Run report: b1_q90" "$dir/report/report.md" || fail "no report: $(cat report.err)"
[ "$(cat report.out)" = "$dir/report/report.md" ] || fail "report printed '$(cat report.out)', not the report's path once"
[ -f "$dir/report/fig05_velocity.png" ] || fail "the report drew no snapshot figure"
echo "installed in $prefix; check, run and report of b1_q90 from $PWD"
