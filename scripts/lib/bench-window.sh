#!/usr/bin/env bash
# Benchmark of the window (not a test): frames/s presented in a 1280x720 window under Xvfb on
# lavapipe, vsync off, the full scene with the blur effect, as the program measures it (the
# "window: ..." line it logs at exit: frames/s after the first frame, median and p95 frame
# times). The headless figure of the same frames is printed beside it. Target: >= 80 frames/s.
# Then the same window on Wayland (bench-wayland.sh: headless Weston, with the CPU time per
# frame of crystals and Weston), which must keep >= 0.9x the X11 images' frames/s.
# Usage: bash scripts/lib/bench-window.sh BUILD_DIR [FRAMES]
set -euo pipefail

build_dir=${1:?usage: bench-window.sh BUILD_DIR [FRAMES]}
frames=${2:-${WINDOW_BENCH_FRAMES:-600}}
bin="$build_dir/engine/crystals"
[ -x "$bin" ] || { echo "bench-window: $bin not found: build the crystals target" >&2; exit 2; }

source "$(dirname "$0")/xvfb.sh"

# run LABEL ARGS...: one window run of $frames frames, ended by the --script hook's Escape.
run() {
    local label=$1
    shift
    local log
    log=$("$bin" --gpu llvmpipe --size 1280x720 --vsync off --script "Escape@$frames" "$@" 2>&1) || {
        echo "$log" >&2
        echo "bench-window: the window run failed" >&2
        exit 1
    }
    local line fps
    line=$(grep -o 'window: .*' <<<"$log" | tail -1)
    fps=$(sed -n 's/.* \([0-9.]*\) frames\/s after the first.*/\1/p' <<<"$line")
    printf '%-28s %s\n' "$label" "$line" >&2
    echo "$fps"  # the caller's value
}

echo "== window: $frames frames, 1280x720, vsync off, Xvfb ($DISPLAY), lavapipe"
echo "   (--present auto: X11 images for a CPU device on a server without DRI3)"
blur_fps=$(run "blur" --effects blur)
none_fps=$(run "no effect" --effects none)
echo "== the same through Mesa's swapchain (--present swapchain)" >&2
run "blur, swapchain" --effects blur --present swapchain >/dev/null
run "no effect, swapchain" --effects none --present swapchain >/dev/null
echo "== headless, same frames, for comparison" >&2
"$bin" --benchmark --gpu llvmpipe --frames "$frames" --size 1280x720 --effects blur >&2
awk -v fps="$blur_fps" 'BEGIN {
    printf "window frames/s with blur: %.1f (target >= 80: %s)\n", fps, (fps >= 80) ? "met" : "MISSED" }'
bash "$(dirname "$0")/bench-wayland.sh" "$build_dir" "$frames" "$blur_fps" "$none_fps" ||
    echo "bench-window: the Wayland part did not run (its reason above)" >&2
