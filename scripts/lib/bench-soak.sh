#!/usr/bin/env bash
# Soak benchmark (not a test): does memory grow over long runs? Two runs of the full scene with
# the blur effect and the three animations on lavapipe:
#   - headless: SOAK_HEADLESS_FRAMES (6,000) frames, 1280x720, --benchmark
#   - window under Xvfb: SOAK_WINDOW_FRAMES (3,000) frames, vsync off, SOAK_RESIZES (200) window
#     resizes spread over the run (--script size=WxH@FRAME), cycling through five sizes
# (0 frames leaves a run out).
# The resident set (VmRSS of /proc/PID/status) is sampled every SOAK_INTERVAL (0.2) s (slower
# on a loaded machine: each sample forks). Between the first SOAK_WARMUP (20) % of the samples
# and the last 1 % (teardown), a least-squares line of RSS against time is fitted; its slope
# over the run's frame rate (what the program reports) is the growth in KiB per frame.
# Target: below 1 KiB per frame in each run. SOAK_SAMPLES=DIR keeps the samples (TIME KIB).
# Usage: bash scripts/lib/bench-soak.sh BUILD_DIR
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

headless_frames=${SOAK_HEADLESS_FRAMES:-6000}
window_frames=${SOAK_WINDOW_FRAMES:-3000}
resizes=${SOAK_RESIZES:-200}
interval=${SOAK_INTERVAL:-0.2}
warmup=${SOAK_WARMUP:-20}
bin=$(benchmark_program bench-soak engine/crystals crystals "$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene=(--gpu llvmpipe --size 1280x720 --effects blur)  # the window logs its figures at level 1

source "$(dirname "$0")/xvfb.sh"
trap 'rm -rf "$tmp"; crystals_stop_xvfb' EXIT

# sampled SAMPLES_FILE LOG_FILE ARGS...: runs crystals in the background, writes "SECONDS KIB"
# lines (time since start, VmRSS) to SAMPLES_FILE until it exits; fails with its exit status.
sampled() {
    local samples=$1 log=$2
    shift 2
    "$bin" "$@" >"$log" 2>&1 &
    local pid=$! start rss now
    start=$(date +%s.%N)
    : >"$samples"
    while rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null) && [ -n "$rss" ]; do
        now=$(date +%s.%N)
        awk -v n="$now" -v s="$start" -v r="$rss" 'BEGIN { printf "%.3f %d\n", n - s, r }' \
            >>"$samples"
        sleep "$interval"
    done
    local status=0
    wait "$pid" || status=$?
    if [ "$status" -ne 0 ]; then
        cat "$log" >&2
        echo "bench-soak: crystals $* failed (exit $status)" >&2
        return 1
    fi
}

# report LABEL SAMPLES_FILE FRAMES_PER_SECOND: start and peak RSS, the fitted slope, pass/fail.
report() {
    awk -v label="$1" -v fps="$3" -v warmup="$warmup" '
        { t[NR] = $1; r[NR] = $2; if ($2 > peak) peak = $2 }
        END {
            if (NR < 10 || fps <= 0) { printf "%s: too few samples (%d) or no frame rate\n", label, NR; exit 1 }
            first = int(NR * warmup / 100) + 1
            last = NR - int(NR / 100) - 1
            n = last - first + 1
            for (i = first; i <= last; ++i) { st += t[i]; sr += r[i] }
            mt = st / n; mr = sr / n
            for (i = first; i <= last; ++i) { sxy += (t[i] - mt) * (r[i] - mr); sxx += (t[i] - mt) ^ 2 }
            perSecond = sxx > 0 ? sxy / sxx : 0
            perFrame = perSecond / fps
            printf "%s: %d samples over %.0f s; RSS %.1f MiB at sample %d (after warm-up), %.1f MiB at sample %d, %.1f MiB peak\n",
                label, NR, t[NR], r[first] / 1024, first, r[last] / 1024, last, peak / 1024
            printf "%s: %.1f frames/s; RSS slope after warm-up %.1f KiB/s = %.4f KiB per frame (target < 1: %s)\n",
                label, fps, perSecond, perFrame, (perFrame < 1) ? "met" : "MISSED"
            exit perFrame < 1 ? 0 : 3
        }' "$2"
}

keep() { if [ -n "${SOAK_SAMPLES:-}" ]; then mkdir -p "$SOAK_SAMPLES" && cp "$@" "$SOAK_SAMPLES/"; fi; }

status=0
if [ "$headless_frames" -gt 0 ]; then
    echo "== soak, headless: $headless_frames frames, 1280x720, blur, F G H animating"
    sampled "$tmp/headless.rss" "$tmp/headless.log" --headless --benchmark "${scene[@]}" -l 3 \
        --frames "$headless_frames" --events "F@0,G@30,H@60"
    fps=$(sed -n 's/.*"fps": \([0-9.]*\).*/\1/p' "$tmp/headless.log" | tail -1)
    keep "$tmp/headless.rss"
    report headless "$tmp/headless.rss" "${fps:-0}" || status=1
fi
[ "$window_frames" -gt 0 ] || exit $status

echo "== soak, window: $window_frames frames, vsync off, $resizes resizes, Xvfb ($DISPLAY)"
sizes=(1280x720 640x360 1600x900 800x800 333x197)
script="F@0,G@30,H@60"
step=$((window_frames / (resizes + 1)))
for i in $(seq 1 "$resizes"); do script+=",size=${sizes[i % ${#sizes[@]}]}@$((i * step))"; done
script+=",Escape@$window_frames"
sampled "$tmp/window.rss" "$tmp/window.log" "${scene[@]}" --vsync off --script "$script"
grep -o 'window: .*' "$tmp/window.log" | tail -1 ||
    { cat "$tmp/window.log" >&2; echo "bench-soak: no \"window:\" line in the log" >&2; exit 1; }
fps=$(sed -n 's/.* \([0-9.]*\) frames\/s after the first.*/\1/p' "$tmp/window.log" | tail -1)
keep "$tmp/window.rss"
report window "$tmp/window.rss" "${fps:-0}" || status=1
exit $status
