#!/usr/bin/env bash
# Two builds of one benchmark, run in turn (A B A B ...) so that both see the same drift of the
# machine's speed; prints each pair's rate ratio B/A and their median. The benchmark must print a
# line `bench_... rate=R` (bench_flume, bench_dambreak, bench_channel do).
#   bench/compare_builds.sh A_BINARY B_BINARY [ROUNDS] -- [BENCHMARK OPTIONS]
# e.g. bench/compare_builds.sh /tmp/bench_flume_old build/bench/bench_flume 5 -- --threads 2 --steps 200
set -euo pipefail
a=$1 b=$2
shift 2
rounds=5
if [ "${1:-}" != "--" ] && [ $# -gt 0 ]; then
  rounds=$1
  shift
fi
[ "${1:-}" = "--" ] && shift
export OMP_WAIT_POLICY=active

rate() { "$@" | sed -n 's/^bench_.* rate=\([^ ]*\).*/\1/p' | tail -1; }

ratios=()
for ((i = 1; i <= rounds; ++i)); do
  ra=$(rate "$a" "$@")
  rb=$(rate "$b" "$@")
  r=$(awk -v a="$ra" -v b="$rb" 'BEGIN { printf "%.3f", b / a }')
  ratios+=("$r")
  printf 'round %d: A %.4g, B %.4g particle-steps/s, B/A %s\n' "$i" "$ra" "$rb" "$r"
done
median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
echo "median B/A over $rounds rounds: $median"
