#!/usr/bin/env bash
# The performance figures of docs/performance.md in one run, each beside the reference loop of
# ../shared/yardstick measured just before and just after it (the machine's speed drifts by 10 to 30 %
# from run to run, so only the ratio holds): the plain dam break (bench_dambreak) and the paper's B1-Q90
# at l0 = 5 mm (bench_flume) with WCSPH and ISPH, on 1 and 2 threads.
#   bench/run_benchmarks.sh [BUILD]      (default build/; the reference loop is built into BUILD/)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "${1:-$here/build}")
yardstick=$here/../shared/yardstick/reference_loop.cpp
reference=$build/reference_loop
if [ ! -x "$reference" ] || [ "$yardstick" -nt "$reference" ]; then
  g++ -O3 -march=x86-64-v3 -fopenmp -std=c++20 "$yardstick" -o "$reference"
fi
export OMP_WAIT_POLICY=active

field() { sed -n "s|.*$1=\([^ ]*\).*|\1|p" | tail -1; }
reference_rate() { OMP_NUM_THREADS=$1 "$reference" 250 400 50 | field particle-steps/s; }

rows=()
declare -A ratio
measure() {  # name threads command...
  local name=$1 threads=$2
  shift 2
  local before after out rate ref
  before=$(reference_rate "$threads")
  out=$("$@")
  after=$(reference_rate "$threads")
  rate=$(echo "$out" | grep "^bench_" | field rate)
  ref=$(echo "$before $after" | awk '{print ($1 + $2) / 2}')
  ratio[$name,$threads]=$(echo "$rate $ref" | awk '{printf "%.2f", $1 / $2}')
  local hours bytes
  hours=$(echo "$out" | grep "^bench_" | field hours45)
  bytes=$(echo "$out" | grep "^bench_" | field bytes)
  rows+=("$(printf '| %s | %d | %.3g M | %.3g M | %sx | %s | %s |' "$name" "$threads" \
    "$(echo "$rate" | awk '{print $1 / 1e6}')" "$(echo "$ref" | awk '{print $1 / 1e6}')" "${ratio[$name,$threads]}" \
    "${hours:+$(printf '%.2f h' "$hours")}" "$bytes")")
  echo "$out" | grep -v "^bench_" >&2
}

for threads in 1 2; do
  measure "dam break (bench_dambreak)" "$threads" "$build/bench/bench_dambreak" --threads "$threads"
  measure "B1-Q90 5 mm, WCSPH (bench_flume)" "$threads" "$build/bench/bench_flume" --scheme wcsph --threads "$threads"
  measure "B1-Q90 5 mm, ISPH (bench_flume)" "$threads" "$build/bench/bench_flume" --scheme isph --threads "$threads" \
    --warmup 20 --steps 40
done

echo
echo "| benchmark | threads | particle-steps/s | reference loop | ratio | 45 s of flow | bytes/particle |"
echo "|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
for name in "dam break (bench_dambreak)" "B1-Q90 5 mm, WCSPH (bench_flume)" "B1-Q90 5 mm, ISPH (bench_flume)"; do
  echo "$name: 2-thread ratio / 1-thread ratio = $(echo "${ratio[$name,2]} ${ratio[$name,1]}" | awk '{printf "%.2f", $1 / $2}') (above 1: it gains more from the second thread than the reference loop)"
done
