#!/usr/bin/env bash
# Benchmark (not a test): this build against the release build of another commit, in the same
# run, so that a change is measured as a ratio on a machine whose speed drifts. REV is built in
# a scratch folder outside the source tree (a detached git worktree under a temporary folder,
# removed at the end, whatever the outcome), then both builds run in alternating rounds (the
# other first in odd rounds, this one first in even rounds) at 1280x720 on lavapipe:
# headless frames/s without effects and with the blur (--benchmark), the window's frames/s
# without effects and with the blur (Xvfb, vsync off, its "window: ..." closing line), the
# window's peak RSS (with the blur), and the one-frame headless run's wall time and peak RSS
# (process start to PNG written, /usr/bin/time). Prints each round, then the medians and the
# ratio this build / REV of each figure (frames/s: above 1 is faster; seconds and KiB: below
# 1 is better).
# Usage: bash scripts/lib/bench-compare.sh BUILD_DIR REV [ROUNDS] [FRAMES]
#   (defaults: 3 rounds of 600 frames; BENCH_COMPARE_ROUNDS, BENCH_COMPARE_FRAMES)
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

usage="usage: scripts/bench compare REV [ROUNDS] [FRAMES]"
build_dir=${1:?usage: bench-compare.sh BUILD_DIR REV [ROUNDS] [FRAMES]}
rev=${2:?$usage}
rounds=${3:-${BENCH_COMPARE_ROUNDS:-3}}
frames=${4:-${BENCH_COMPARE_FRAMES:-600}}
for n in "$rounds" "$frames"; do
    [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "bench compare: '$n' is not a positive count; $usage" >&2; exit 2; }
done
current=$(built_program "bench compare" "$build_dir" engine/crystals crystals)
root=$(cd "$(dirname "$0")/../.." && pwd)
commit=$(git -C "$root" rev-parse --verify --quiet "$rev^{commit}") ||
    { echo "bench compare: '$rev' is not a commit of $root; $usage" >&2; exit 2; }

source "$(dirname "$0")/xvfb.sh"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/crystals-compare-XXXXXX")
cleanup() {
    git -C "$root" worktree remove --force "$scratch/src" >/dev/null 2>&1 || true
    git -C "$root" worktree prune >/dev/null 2>&1 || true
    rm -rf "$scratch"
    crystals_stop_xvfb
}
trap cleanup EXIT
trap 'exit 130' INT TERM  # the cleanup runs on an interrupt too

short=$(git -C "$root" rev-parse --short "$commit")
echo "== compare: building $rev ($short), release preset, in $scratch/src" >&2
git -C "$root" worktree add --detach --quiet "$scratch/src" "$commit"
if command -v ccache >/dev/null 2>&1; then
    # The objects this tree shares with ours: paths relative to the scratch folder hash as
    # those of a checkout built with base_dir set to the folder above it.
    export CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache
    export CCACHE_BASEDIR=$scratch
fi
(cd "$scratch/src" && cmake --preset release && cmake --build --preset release --target crystals) \
    >"$scratch/build.log" 2>&1 || {
    tail -n 30 "$scratch/build.log" >&2
    echo "bench compare: the build of $rev failed (its log's end above)" >&2
    exit 1
}
other="$scratch/src/build/release/engine/crystals"

# measure BIN: one line of the figures, in the order of $names.
names=("headless, no effect (frames/s)" "headless, blur (frames/s)" "window, no effect (frames/s)"
    "window, blur (frames/s)" "window, blur: peak RSS (KiB)" "one frame: wall (s)"
    "one frame: peak RSS (KiB)")
measure() {
    local bin=$1 out=() log effects
    for effects in none blur; do
        log=$("$bin" --benchmark --gpu llvmpipe --frames "$frames" --size 1280x720 --effects "$effects" -l 3)
        out+=("$(sed -n 's/.*"fps": \([0-9.]*\).*/\1/p' <<<"$log")")
    done
    for effects in none blur; do
        log=$(/usr/bin/time -f 'peak %M' -o "$scratch/time" "$bin" --gpu llvmpipe --size 1280x720 \
            --vsync off --script "Escape@$frames" --effects "$effects" -l 2 2>&1) ||
            { echo "$log" >&2; echo "bench compare: the window run of $bin failed" >&2; exit 1; }
        out+=("$(sed -n 's/.* \([0-9.]*\) frames\/s after the first.*/\1/p' <<<"$log" | tail -n 1)")
    done
    out+=("$(sed -n 's/^peak //p' "$scratch/time")")
    /usr/bin/time -f '%e %M' -o "$scratch/time" "$bin" --headless --gpu llvmpipe --effects blur \
        --out "$scratch/first.png" -l 3
    read -r wall peak <"$scratch/time"
    out+=("$wall" "$peak")
    echo "${out[*]}"
}

echo "== compare: this build against $rev ($short): $rounds rounds of $frames frames, 1280x720," \
    "lavapipe, window on Xvfb ($DISPLAY)"
for round in $(seq "$rounds"); do
    order=(other current)
    [ $((round % 2)) -eq 0 ] && order=(current other)
    for which in "${order[@]}"; do
        bin=$other
        [ "$which" = current ] && bin=$current
        figures=$(measure "$bin")
        echo "$figures" >>"$scratch/$which"
        printf 'round %d, %-8s %s\n' "$round" "$which:" "$figures"
    done
done

# The median of column $1 of file $2.
median() { cut -d' ' -f"$1" "$2" | sort -g | awk '{ v[NR] = $1 } END {
    print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
printf '%-32s %12s %12s %10s\n' "median of $rounds rounds" "$short" "this build" "this/$short"
for i in "${!names[@]}"; do
    a=$(median $((i + 1)) "$scratch/other")
    b=$(median $((i + 1)) "$scratch/current")
    awk -v n="${names[$i]}" -v a="$a" -v b="$b" 'BEGIN {
        printf "%-32s %12s %12s %9.3fx\n", n, a, b, (a > 0) ? b / a : 0 }'
done
