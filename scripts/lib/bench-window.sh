#!/usr/bin/env bash
# Benchmark of the window (not a test): frames/s presented in a 1280x720 window under Xvfb on
# lavapipe, vsync off, the full scene with the blur effect and without effects, as the program
# measures it (the "window: ..." line it logs at exit: frames/s after the first frame, median and
# p95 frame times), with the camera still and with it turned every frame (a mouse drag of 3:1
# pixels each frame through --script, as ../shared/tools/side-by-side drives it: the sky is then
# drawn anew every frame). The headless figures of the same frames (--turn 3:1 for the turning
# camera) are printed beside them. The targets are issue 33's ratios to the 2014 demo side by
# side (still 2.2x / 2.55x, turning 1.5x / 2.0x, no effect / blur) times the 2014 demo's 85.7 and
# 36.4 frames/s on the team's quiet 2-core machine; only side-by-side measures the ratios.
# Then the same window on Wayland (bench-wayland.sh: headless Weston, with the CPU time per
# frame of crystals and Weston), which must keep >= 0.9x the X11 images' frames/s.
# Usage: bash scripts/lib/bench-window.sh BUILD_DIR [FRAMES]
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

build_dir=${1:?usage: bench-window.sh BUILD_DIR [FRAMES]}
frames=${2:-${WINDOW_BENCH_FRAMES:-600}}
bin=$(built_program "bench-window" "$build_dir" engine/crystals crystals)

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

# A drag of 3:1 pixels at every frame after the first, then Escape.
turning="$(seq 1 $((frames - 1)) | sed 's/.*/drag=3:1@&/' | paste -sd, -),Escape@$frames"

echo "== window: $frames frames, 1280x720, vsync off, Xvfb ($DISPLAY), lavapipe"
echo "   (--present auto: X11 images for a CPU device on a server without DRI3)"
blur_fps=$(run "blur" --effects blur)
none_fps=$(run "no effect" --effects none)
echo "== the camera turning every frame (a drag of 3:1 pixels each frame)" >&2
turn_blur_fps=$(run "blur, turning" --effects blur --script "$turning")
turn_none_fps=$(run "no effect, turning" --effects none --script "$turning")
echo "== the same through Mesa's swapchain (--present swapchain)" >&2
run "blur, swapchain" --effects blur --present swapchain >/dev/null
run "no effect, swapchain" --effects none --present swapchain >/dev/null
echo "== headless, same frames, for comparison" >&2
for fx in blur none; do
    "$bin" --benchmark --gpu llvmpipe --frames "$frames" --size 1280x720 --effects $fx >&2
    "$bin" --benchmark --gpu llvmpipe --frames "$frames" --size 1280x720 --effects $fx \
        --turn 3:1 >&2
done
awk -v sb="$blur_fps" -v sn="$none_fps" -v tb="$turn_blur_fps" -v tn="$turn_none_fps" '
    function line(label, fps, ratio, demo) {
        printf "window frames/s, %-22s %6.1f (target >= %.0f: %s)\n", label ":", fps,
            ratio * demo, (fps >= ratio * demo) ? "met" : "MISSED" }
    BEGIN {
        line("still, blur", sb, 2.55, 36.4); line("still, no effect", sn, 2.2, 85.7)
        line("turning, blur", tb, 2.0, 36.4); line("turning, no effect", tn, 1.5, 85.7)
        print "(targets: issue 33 ratios x the 2014 demo on a quiet 2-core machine; the ratios" \
            " themselves: ../shared/tools/side-by-side)" }'
bash "$(dirname "$0")/bench-wayland.sh" "$build_dir" "$frames" "$blur_fps" "$none_fps" ||
    echo "bench-window: the Wayland part did not run (its reason above)" >&2
