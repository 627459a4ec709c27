#!/usr/bin/env bash
# The command line's contract (cli/exit_codes.hpp, README.md):
#   contract  every command exits 0 on success, 1 on a run error, 2 on bad input (CLI11's usage errors
#             included) and 130 when interrupted; a mistyped command gets "did you mean"; --help states it
#   version   --version prints the version and the commit it was built from
#   tests/exit_codes.sh GRAVELSPH SOURCE_DIR SCENARIO
set -euo pipefail
gravelsph=$1 source=$2 scenario=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
# exits STATUS WHAT ARGS...: gravelsph ARGS exits with STATUS (output in $work/out and $work/err).
exits() {
  local want=$1 what=$2 status=0
  shift 2
  "$gravelsph" "$@" > "$work/out" 2> "$work/err" || status=$?
  [ "$status" -eq "$want" ] || fail "$what: exit $status, not $want: $(head -3 "$work/err")"
  echo "$status  $what"
}
says() { grep -qF -- "$1" "$work/$2" || fail "no '$1' in: $(head -3 "$work/$2")"; }

coarse=(--set numerics.particle_spacing=0.02 --threads 1)
still_water=$source/cases/still_water.toml

contract() {
  exits 0 "--help" --help
  says "Exit status: 0 success; 1 run error" out
  exits 0 "run --help" run --help
  exits 0 "params" params
  exits 0 "check of a good case" check "$still_water"
  exits 0 "a run" run "$still_water" --out "$work/ok" "${coarse[@]}" --set numerics.end_time=0.05

  exits 2 "no command" 
  exits 2 "a mistyped command" rnu "$still_water"
  says "'rnu' is not a gravelsph command; did you mean 'run'?" err
  exits 2 "an unknown option" run "$still_water" --bogus
  exits 2 "an option without its value" run "$still_water" --out
  exits 2 "a missing case file" check "$work/missing.toml"
  exits 2 "--threads 0" run "$still_water" --threads 0
  printf '[case\nname = "x"\n' > "$work/syntax.toml"
  exits 2 "check of a case with a syntax error" check "$work/syntax.toml"
  exits 2 "run of a case with a syntax error" run "$work/syntax.toml" --out "$work/never"
  [ ! -e "$work/never" ] || fail "a refused case created its run folder"
  exits 2 "--set of an unknown key" check "$still_water" --set numerics.cfll=0.1
  exits 2 "a run into a taken folder" run "$still_water" --out "$work/ok" "${coarse[@]}"
  exits 2 "a resume of a folder that holds no run" run --resume "$work"
  exits 2 "analyse of a folder that holds no run" analyse "$work"
  exits 2 "column of a case that is no uniform channel" column "$still_water"
  exits 2 "study of a missing file" study "$work/missing.toml"

  exits 1 "a run that diverges" run "$source/cases/standing_wave.toml" --out "$work/unstable" --threads 1 \
    --set numerics.max_density_variation=1e-4 --set numerics.end_time=0.02
  says "the solution diverged" err
  grep -q "^failed = true" "$work/unstable/summary.toml" || fail "the failed run's summary.toml says nothing"

  "$gravelsph" run "$still_water" --out "$work/interrupted" "${coarse[@]}" --set numerics.end_time=600 \
    > /dev/null 2>&1 &
  local pid=$! status=0
  for _ in $(seq 300); do
    [ -f "$work/interrupted/diagnostics.csv" ] && break
    sleep 0.1
  done
  sleep 0.5
  kill -INT "$pid"
  wait "$pid" || status=$?
  [ "$status" -eq 130 ] || fail "an interrupted run: exit $status, not 130"
  echo "130  an interrupted run"
}

version() {
  exits 0 "--version" --version
  local line
  line=$(cat "$work/out")
  [[ $line =~ ^gravelsph\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ ([^\)]+)\)$ ]] || fail "--version printed '$line'"
  local commit=${BASH_REMATCH[1]}
  if git -C "$source" rev-parse --git-dir > /dev/null 2>&1; then
    # git describe: a tag, "-N-g", then the commit's abbreviated hash; "-dirty" when files were changed.
    local hash=${commit%-dirty}
    hash=${hash##*-g}
    git -C "$source" cat-file -e "$hash^{commit}" 2> /dev/null || fail "--version names no commit of $source: $line"
  else
    [ "$commit" = unknown ] || fail "outside a git checkout the commit is 'unknown', not $commit"
  fi
  echo "--version: $line"
}

"$scenario"
