#!/usr/bin/env bash
# Benchmark of the overlay (not a test): what --overlay costs per frame at 1280x720 on
# lavapipe, headless (--benchmark) and in a window under Xvfb (vsync off), as the median
# frame time with it minus without it. Runs with and without alternate, ROUNDS times, so
# that the machine's drift and load fall on both alike; each round's difference is printed,
# then their median. Target: at most 1 ms a frame.
# Usage: bash scripts/lib/bench-overlay.sh BUILD_DIR [ROUNDS] [FRAMES]
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

build_dir=${1:?usage: bench-overlay.sh BUILD_DIR [ROUNDS] [FRAMES]}
rounds=${2:-${OVERLAY_BENCH_ROUNDS:-5}}
frames=${3:-${OVERLAY_BENCH_FRAMES:-300}}
bin=$(built_program "bench-overlay" "$build_dir" engine/crystals crystals)

source "$(dirname "$0")/xvfb.sh"

# One headless run: its median frame time (ms), then the CPU time (ms, user + system, all
# threads: lavapipe's rendering included) per frame, which the machine's load sways less.
headless_ms() {
    local out
    out=$(/usr/bin/time -f "cpu %U %S" "$bin" --benchmark --gpu llvmpipe -l 3 --frames "$frames" \
        --size 1280x720 "$@" 2>&1)
    local median cpu
    median=$(sed -n 's/.*"median_ms": \([0-9.]*\).*/\1/p' <<<"$out")
    cpu=$(awk -v n="$frames" '/^cpu / { printf "%.3f", 1000 * ($2 + $3) / n }' <<<"$out")
    echo "$median $cpu"
}
window_ms() {
    "$bin" --gpu llvmpipe --size 1280x720 --vsync off --script "Escape@$frames" "$@" 2>&1 |
        sed -n 's/.*window: .*(median \([0-9.]*\) ms.*/\1/p'
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "== overlay: $rounds rounds of $frames frames, 1280x720, lavapipe; median frame times (ms)"
headless_deltas=() cpu_deltas=() window_deltas=()
for r in $(seq "$rounds"); do
    read -r h0 c0 <<<"$(headless_ms)"
    read -r h1 c1 <<<"$(headless_ms --overlay)"
    w0=$(window_ms) w1=$(window_ms --overlay)
    [ -n "$h0" ] && [ -n "$h1" ] && [ -n "$c0" ] && [ -n "$c1" ] && [ -n "$w0" ] && [ -n "$w1" ] || {
        echo "bench-overlay: a run failed (round $r)" >&2
        exit 1
    }
    headless_deltas+=("$(awk -v a="$h1" -v b="$h0" 'BEGIN { printf "%.3f", a - b }')")
    cpu_deltas+=("$(awk -v a="$c1" -v b="$c0" 'BEGIN { printf "%.3f", a - b }')")
    window_deltas+=("$(awk -v a="$w1" -v b="$w0" 'BEGIN { printf "%.3f", a - b }')")
    printf 'round %d: headless %s -> %s (CPU %s -> %s), window %s -> %s\n' "$r" "$h0" "$h1" \
        "$c0" "$c1" "$w0" "$w1"
done
hd=$(printf '%s\n' "${headless_deltas[@]}" | median)
cd_=$(printf '%s\n' "${cpu_deltas[@]}" | median)
wd=$(printf '%s\n' "${window_deltas[@]}" | median)
awk -v h="$hd" -v c="$cd_" -v w="$wd" 'BEGIN {
    printf "overlay cost, median of the rounds: headless %.2f ms (CPU %.2f ms), window %.2f ms a frame (target <= 1 ms: %s)\n",
           h, c, w, (h <= 1 && w <= 1) ? "met" : "MISSED" }'
