#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit tests and the coarse
# verification cases).
#   scripts/test.sh                both schemes, in build/
#   scripts/test.sh --wcsph-only   the build of the paper's scheme alone (scripts/build.sh) and its tests
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh "$@"
dir=build
[ "${1:-}" = "--wcsph-only" ] && dir=build-wcsph
cd "$dir"
ctest --output-on-failure -j "$(nproc)"
