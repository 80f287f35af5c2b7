#!/usr/bin/env bash
# Benchmark of frame sequences (not a test), 1280x720 with the blur effect and the three
# animations (F, G, H pressed), in one run:
#   - 600 frames without output (the last frame only) against 600 to a PNG pattern, interleaved
#     over ROUNDS rounds: the wall of each and their ratio (target <= 1.25), with the blur and
#     then without effects (--effects none: the frame renders fastest, the encoder shows most)
#   - peak memory (RSS) of the PNG pattern for 600 and for LONG frames (target <= 200 MiB)
#   - four processes of 150 frames (--first-frame) under GNU parallel against one of 600
#   - --out anim.mp4 for 600 frames: wall and size
#   - a finished piece of 600 frames run again with --skip-existing against rendering it: the
#     time of the re-run as a share of the render's (target < 5%)
# Usage: bash scripts/lib/bench-anim.sh BUILD_DIR
#   (ANIM_ROUNDS=2, ANIM_FRAMES=600 (a multiple of 4), ANIM_LONG_FRAMES=6000;
#   ANIM_ONLY=resume runs only the last part)
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

rounds=${ANIM_ROUNDS:-2}
long=${ANIM_LONG_FRAMES:-6000}
frames=${ANIM_FRAMES:-600}
quarter=$((frames / 4))
bin=$(benchmark_program bench-anim engine/crystals crystals "$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene=(--headless --size 1280x720 --effects blur --events "F@0,G@30,H@60" -l 3)

# calc EXPRESSION: awk's arithmetic (bc is not in a minimal Debian).
calc() { awk "BEGIN { printf \"%.2f\", $1 }"; }

# timed LABEL ARGS...: runs crystals, prints "LABEL: W s wall, C s CPU, M MiB peak" and sets
# $wall, $cpu, $peak. CPU time says what the wall cannot on a machine others load.
timed() {
    local label=$1
    shift
    /usr/bin/time -o "$tmp/time" -f "%e %M %U %S" "$bin" "${scene[@]}" "$@"
    read -r wall peak_kib user sys <"$tmp/time"
    peak=$((peak_kib / 1024))
    cpu=$(calc "$user + $sys")
    echo "$label: $wall s wall, $cpu s CPU, $peak MiB peak"
}

# A finished piece run again with --skip-existing (every frame checked and kept, none drawn)
# against rendering it.
bench_resume() {
    echo "== a finished piece of $frames frames run again with --skip-existing"
    rm -rf "$tmp/resume" && mkdir "$tmp/resume"
    timed "rendering it" --frames "$frames" --out "$tmp/resume/f-%04d.png"
    local render_wall=$wall render_cpu=$cpu
    timed "running it again" --frames "$frames" --out "$tmp/resume/f-%04d.png" --skip-existing
    echo "re-run / render: $(calc "100 * $wall / $render_wall") % wall," \
        "$(calc "100 * $cpu / $render_cpu") % CPU (target < 5 %)"
    rm -rf "$tmp/resume"
}
if [ "${ANIM_ONLY:-}" = resume ]; then
    bench_resume
    exit 0
fi

# ratio_rounds EFFECTS: no output against a PNG pattern, $rounds interleaved rounds.
ratio_rounds() {
    local fx=$1 sum_none=0 sum_png=0 cpu_none=0 cpu_png=0 r
    echo "== $frames frames, --effects $fx: no output (last frame only) against a PNG pattern," \
        "$rounds rounds"
    for r in $(seq "$rounds"); do
        # --effects none first: the scene's blur is replaced, not doubled.
        timed "round $r, no output" --frames "$frames" --out "$tmp/last.png" \
            --effects none --effects "$fx"
        sum_none=$(calc "$sum_none + $wall")
        cpu_none=$(calc "$cpu_none + $cpu")
        rm -rf "$tmp/png" && mkdir "$tmp/png"
        timed "round $r, PNG pattern" --frames "$frames" --out "$tmp/png/f-%04d.png" \
            --effects none --effects "$fx"
        sum_png=$(calc "$sum_png + $wall")
        cpu_png=$(calc "$cpu_png + $cpu")
        echo "  $(du -sm "$tmp/png" | cut -f1) MiB of PNGs"
    done
    echo "ratio PNG pattern / no output, --effects $fx: $(calc "$sum_png / $sum_none") wall" \
        "(target <= 1.25), $(calc "$cpu_png / $cpu_none") CPU"
    rm -rf "$tmp/png"
}
ratio_rounds blur
ratio_rounds none

echo "== peak memory of $long frames to a PNG pattern (files removed as they land)"
mkdir "$tmp/long"
(while true; do find "$tmp/long" -name 'f-*.png' -delete 2>/dev/null; sleep 1; done) &
sweeper=$!
timed "$long frames, PNG pattern" --frames "$long" --out "$tmp/long/f-%05d.png"
kill "$sweeper"
rm -rf "$tmp/long"

echo "== four processes of $quarter frames under GNU parallel against one of $frames"
mkdir "$tmp/one" "$tmp/four"
start=$(date +%s.%N)
"$bin" "${scene[@]}" --frames "$frames" --out "$tmp/one/f-%04d.png"
echo "one process of $frames: $(calc "$(date +%s.%N) - $start") s wall"
start=$(date +%s.%N)
parallel --will-cite --halt now,fail=1 -j 4 "$bin" "${scene[@]}" --first-frame {} --frames "$quarter" \
    --out "$tmp/four/f-%04d.png" ::: 0 "$quarter" $((2 * quarter)) $((3 * quarter))
echo "four processes of $quarter (parallel -j 4): $(calc "$(date +%s.%N) - $start") s wall"
cmp -s <(cat "$tmp"/one/*.png) <(cat "$tmp"/four/*.png) && echo "  the same $frames files" ||
    echo "  THE FILES DIFFER"
rm -rf "$tmp/one" "$tmp/four"

echo "== --out anim.mp4, $frames frames"
timed "mp4" --frames "$frames" --out "$tmp/anim.mp4"
echo "  $(du -k "$tmp/anim.mp4" | cut -f1) KiB"

bench_resume
