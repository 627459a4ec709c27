#!/usr/bin/env bash
# Short reference runs of both schemes, for telling whether a change moves the numbers:
#   scripts/reference_runs.sh BINARY OUT      runs them with BINARY into OUT/<name>/
#   scripts/reference_runs.sh --compare A B   compares the series of two such folders byte for byte (every
#                                             dataset of A's snapshots must be in B's, equal)
# The runs: the default job's case (B1-Q90 at 20 mm, 1.5 s, so the outlet control acts once), the dam
# break, the uniform channel, the standing wave and still water with the particle pressure equation and
# shifting, each with WCSPH and ISPH where the case runs with both, on 2 threads. What is compared: every
# CSV series and the snapshots' particle data (not the timings of summary.toml and log.txt).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

if [ "${1:-}" = "--compare" ]; then
  a=$2 b=$3 status=0
  for run in "$a"/*/; do
    name=$(basename "$run")
    for f in "$run"*.csv; do
      [ -e "$f" ] || continue
      if cmp -s "$f" "$b/$name/$(basename "$f")"; then :; else echo "differs: $name/$(basename "$f")"; status=1; fi
    done
    for f in "$run"particles_*.h5; do
      [ -e "$f" ] || continue
      if ! /usr/bin/python3 -c '
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
def same(x, y):
    if isinstance(x, h5py.Dataset):
        return isinstance(y, h5py.Dataset) and np.array_equal(x[()], y[()], equal_nan=x.dtype.kind == "f")
    return all(k in y and same(x[k], y[k]) for k in x if k != "case")  # the case text is not particle data
sys.exit(0 if same(a, b) else 1)' "$f" "$b/$name/$(basename "$f")" 2>/dev/null; then
        echo "differs: $name/$(basename "$f")"
        status=1
      fi
    done
  done
  [ $status -eq 0 ] && echo "identical: every series and snapshot of $(ls -d "$a"/*/ | wc -l) runs"
  exit $status
fi

bin=$(realpath "$1")
out=$2
mkdir -p "$out"
run() {
  local name=$1 case=$2
  shift 2
  rm -rf "${out:?}/$name"
  "$bin" run "$here/cases/$case" --out "$out/$name" --threads 2 "$@" >/dev/null
  echo "$name"
}
channel=(--set numerics.particle_spacing=0.02 --set numerics.end_time=1.5 --set outflow.control_interval=1
         --set output.snapshot_interval=0.5)
run b1_q90_wcsph b1_q90.toml "${channel[@]}"
run b1_q90_isph b1_q90.toml "${channel[@]}" --set 'numerics.scheme="isph"'
run dam_break_wcsph dam_break.toml --set numerics.end_time=0.1
run dam_break_isph dam_break.toml --set numerics.end_time=0.1 --set 'numerics.scheme="isph"'
run dam_break_particle_ppe dam_break.toml --set numerics.end_time=0.1 --set 'numerics.scheme="isph"' \
  --set 'isph.pressure_equation="particle"'
uniform=(--set numerics.particle_spacing=0.01 --set numerics.end_time=0.2 --set output.snapshot_interval=0.1)
run uniform_wcsph b1_q90_uniform.toml "${uniform[@]}"
run uniform_isph b1_q90_uniform.toml "${uniform[@]}" --set 'numerics.scheme="isph"'
run standing_wave_wcsph standing_wave.toml --set numerics.end_time=0.3
run standing_wave_isph standing_wave.toml --set numerics.end_time=0.3 --set 'numerics.scheme="isph"'
run still_water_particle_ppe still_water.toml --set numerics.end_time=0.3 --set 'numerics.scheme="isph"' \
  --set 'isph.pressure_equation="particle"' --set 'shifting.type="optimised"'
run porous_box_wcsph porous_box.toml --set numerics.end_time=0.2
