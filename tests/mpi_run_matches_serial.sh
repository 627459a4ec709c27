#!/usr/bin/env bash
# The whole program under mpirun: still water with the isph scheme and the PETSc solver on 2 MPI ranks
# gives the diagnostics of the same run on one rank (to 1e-8, the solver's tolerance carried through
# the steps), and only the first rank writes.
#   tests/mpi_run_matches_serial.sh GRAVELSPH MPIRUN SOURCE_DIR
set -euo pipefail
gravelsph=$1 mpirun=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(run "$source/cases/still_water.toml" --threads 1 --set 'numerics.scheme="isph"'
      --set 'isph.linear_solver="petsc"' --set numerics.particle_spacing=0.01 --set numerics.end_time=0.5
      --set output.snapshot_interval=0.5)
"$gravelsph" "${args[@]}" --out "$work/one" > /dev/null 2>&1
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$gravelsph" "${args[@]}" --out "$work/two" > "$work/stdout" 2> /dev/null
[ "$(ls -d "$work"/two* | wc -l)" -eq 1 ] || { echo "more than one run folder written"; exit 1; }
[ "$(wc -l < "$work/stdout")" -eq 1 ] || { echo "expected one line on standard output, got:"; cat "$work/stdout"; exit 1; }
grep -q "2 MPI rank" "$work/two/log.txt" || { echo "the solve did not run on 2 ranks"; exit 1; }
paste -d, "$work/one/diagnostics.csv" "$work/two/diagnostics.csv" | awk -F, -v n="$(head -2 "$work/one/diagnostics.csv" | tail -1 | awk -F, '{print NF}')" '
  NR <= 2 { next }
  { for (i = 1; i <= n; ++i) { a = $i; b = $(i + n); d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a) + 1e-12;
      if (d > 1e-8 * s + 1e-12) { printf "row %d column %d: %s against %s\n", NR, i, a, b; bad = 1 } } ++rows }
  END { if (bad || rows < 10) exit 1; printf "%d rows of diagnostics agree on 1 and 2 ranks\n", rows }'
