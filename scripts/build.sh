#!/usr/bin/env bash
# Configures and builds gravelsph (Release).
#   scripts/build.sh                both schemes, in build/
#   scripts/build.sh --wcsph-only   the paper's weakly compressible scheme alone, without PETSc, MPI,
#                                   SuiteSparse and Eigen (GRAVELSPH_WITH_ISPH=OFF), in build-wcsph/
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build options=()
if [ "${1:-}" = "--wcsph-only" ]; then
  dir=build-wcsph
  options=(-DGRAVELSPH_WITH_ISPH=OFF)
fi
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "${options[@]}" > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
cmake --build "$dir" -j "$(nproc)" >> "$dir.log" 2>&1 || { tail -50 "$dir.log"; exit 1; }
