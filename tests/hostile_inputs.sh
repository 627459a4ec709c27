#!/usr/bin/env bash
# The hostile-input corpus: every case file of tests/hostile/ (listed in expected.tsv with its exit
# status and a fragment of its message) is refused by `check` and by `run` alike: the expected status,
# the same message on standard error from both, holding the fragment, and no run folder left by run.
# A build without the incompressible scheme passes over the files that choose it (their message is
# about a scheme option) and counts them.
#   tests/hostile_inputs.sh GRAVELSPH SOURCE_DIR
set -euo pipefail
gravelsph=$(realpath "$1") source=$(realpath "$2")
corpus=$source/tests/hostile
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

failures=0 files=0 passed_over=0
with_isph=1
"$gravelsph" params | grep -q '^## \[isph\]' || with_isph=0
while IFS=$'\t' read -r file want fragment; do
  [[ -z $file || $file == \#* ]] && continue
  files=$((files + 1))
  if [ "$with_isph" -eq 0 ] && grep -q '^scheme *= *"isph"' "$corpus/$file"; then
    passed_over=$((passed_over + 1))
    continue
  fi
  problems=()
  check_status=0 run_status=0
  timeout 60 "$gravelsph" check "$corpus/$file" > /dev/null 2> "$work/check.err" || check_status=$?
  (cd "$work" && timeout 60 "$gravelsph" run "$corpus/$file" --out "$work/run" --threads 1 > /dev/null 2> run.err) ||
    run_status=$?
  [ "$check_status" -eq "$want" ] || problems+=("check exits $check_status, not $want")
  [ "$run_status" -eq "$want" ] || problems+=("run exits $run_status, not $want")
  grep -qF -- "$fragment" "$work/check.err" || problems+=("check does not say '$fragment'")
  cmp -s "$work/check.err" "$work/run.err" || problems+=("check and run say different things")
  [ ! -e "$work/run" ] && [ ! -e "$work/runs" ] || problems+=("run left a run folder")
  if [ ${#problems[@]} -gt 0 ]; then
    failures=$((failures + 1))
    echo "FAIL $file: $(IFS=';'; echo "${problems[*]}")"
    echo "  check: $(head -c 400 "$work/check.err")"
    echo "  run:   $(head -c 400 "$work/run.err")"
  fi
  rm -rf "$work/run" "$work/runs"
done < "$corpus/expected.tsv"

# Every file of the corpus is listed (the parts that its includes read apart).
listed=$(grep -vc '^#' "$corpus/expected.tsv")
present=$(find "$corpus" -maxdepth 1 -name '*.toml' | wc -l)
[ "$listed" -eq "$present" ] || { echo "FAIL expected.tsv lists $listed files, tests/hostile holds $present"; exit 1; }
[ "$files" -ge 100 ] || { echo "FAIL the corpus has $files files, fewer than 100"; exit 1; }
echo "$files hostile case files, $failures failed$([ "$passed_over" -gt 0 ] && echo ", $passed_over passed over (they choose the isph scheme, left out of this build)")"
[ "$failures" -eq 0 ]
