#!/usr/bin/env bash
# The report of a short coarse open channel (B1-Q90 at l0 = 20 mm for 0.4 s), as a paper test and as a
# modified case.
#   tests/report_paper_rows.sh GRAVELSPH SOURCE_DIR SCENARIO
#   paper:       the case as shipped: the paper's rows of Tables 3-5 and the experiment's depth are shown
#   modified:    Q and z_ws changed: no paper row, no experiment's depth, the title gives the run's Q
#   moving_wall: the outlet's control has not frozen in the window: the outlet-wall row says it is still
#                moving and the run is not called steady
set -euo pipefail
program=$1 source=$2 scenario=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "$*"; exit 1; }
settings=(--set numerics.particle_spacing=0.02 --set numerics.end_time=0.4 --set output.snapshot_interval=0.1
          --set analysis.window_start=0.2 --set analysis.window_end=0.4)
[ "$scenario" = modified ] && settings+=(--set flow.discharge=0.1 --set flow.water_surface=0.2273)
"$program" run "$source/cases/b1_q90.toml" "${settings[@]}" --threads 1 --out "$work/run" > /dev/null 2> "$work/run.err" ||
  fail "run failed: $(cat "$work/run.err")"
"$program" report "$work/run" > /dev/null 2> "$work/report.err" || fail "report failed: $(cat "$work/report.err")"
report=$work/run/report/report.md
has() { grep -qF -- "$1" "$report"; }
case $scenario in
  paper)
    head -1 "$report" | grep -qF "Q = 90 l/s" || fail "the title lacks the run's Q = 90 l/s: $(head -1 "$report")"
    has "| paper (B1-Q90), SPH against the experiment | 0.106 | 1.49 | 0.058 | 1.09 |" || fail "no Table 3 row of the paper"
    has "| paper (B1-Q90), SPH | 0.985 | 0.926 |" || fail "no Table 5 row of the paper"
    has "the experiment's depth (B1-Q90, Table 1): 0.2304 m" || fail "the depth is not set beside the experiment's"
    has "No paper figures" && fail "a paper case is said to have no paper figures"
    ;;
  modified)
    head -1 "$report" | grep -qF "Q = 100 l/s" || fail "the title lacks the run's Q = 100 l/s: $(head -1 "$report")"
    has "No paper figures for this case" || fail "the report does not say there are no paper figures"
    has "| paper (" && fail "a modified case shows a paper row: $(grep -F '| paper (' "$report")"
    has "experiment's depth" && fail "a modified case names the experiment's depth"
    has "against the column model at the run's z_ws" || fail "the RMSE does not say it is against the column model"
    has "the column model's normal depth for this q:" || fail "no column-model normal depth beside the run's depth"
    ;;
  moving_wall)
    grep -F "| Outlet wall |" "$report" | grep -qF "still moving" || fail "the outlet-wall row: $(grep -F 'Outlet wall' "$report")"
    grep -F "| Steady |" "$report" | grep -qF "| ✗ | Steady |" || fail "called steady: $(grep -F '| Steady |' "$report")"
    grep -F "| Steady |" "$report" | grep -qF "outlet wall still moving" || fail "the steady row does not name the wall"
    ;;
  *) fail "unknown scenario $scenario" ;;
esac
echo "report of b1_q90 ($scenario) as expected"
