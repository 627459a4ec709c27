#!/usr/bin/env bash
# The default job: installs what is missing, builds, runs the paper's case B1-Q90 (the open channel
# over bed B1 at Q = 90 l/s) at l0 = 20 mm for 20 s of flow (about 3 minutes on 2 cores), and writes
# its report: steadiness, uniformity, discharge, mass balance, profiles against the column model, the
# fits of Eqs. 9-10 and the noise figures, with the paper's figures mirrored.
# The paper's resolution (l0 = 5 mm, 45 s) is `build/gravelsph run cases/b1_q90.toml` (README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
dir=$(build/gravelsph run cases/b1_q90.toml --set numerics.particle_spacing=0.02 --set numerics.end_time=20 \
  --set analysis.window_start=10 --set analysis.window_end=20 "$@")
build/gravelsph report "$dir" > /dev/null   # its path is in the line below
echo "report in $dir/report/report.md (open $dir/particles.xdmf in ParaView)"
