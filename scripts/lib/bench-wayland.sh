#!/usr/bin/env bash
# Benchmark of the window on Wayland (not a test): bench-window.sh's runs (1280x720, vsync
# off, lavapipe, with and without the blur) under a headless Weston 10 of its own (pixman
# renderer, desktop shell, a 1920x1080 output) with Debian's Wayland GLFW unpacked into
# build/wayland-glfw (scripts/lib/common.sh, crystals_fetch_wayland_glfw); two rounds,
# interleaved. Besides frames/s, the CPU time per frame of crystals (a run of one frame is
# subtracted: start-up) and of Weston, which shares the cores.
# Usage: bash scripts/lib/bench-wayland.sh BUILD_DIR [FRAMES [X11_BLUR_FPS X11_NONE_FPS]]
# Given the X11 image path's frames/s, checks that Wayland keeps at least 0.9x of each.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

build_dir=${1:?usage: bench-wayland.sh BUILD_DIR [FRAMES [X11_BLUR_FPS X11_NONE_FPS]]}
frames=${2:-300}
x11_blur=${3:-}
x11_none=${4:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(built_program "bench-wayland" "$build_dir" engine/crystals crystals)
glfw="$root/build/wayland-glfw/lib"
# GLFW 3.4 (Debian 13): the installed libglfw3 has Wayland, nothing unpacked.
source "$root/scripts/lib/common.sh"
if crystals_glfw_has_wayland; then glfw=; fi
[ -z "$glfw" ] || [ -e "$glfw/libglfw.so.3" ] || {
    echo "bench-wayland: no Wayland GLFW in $glfw (scripts/lib/common.sh:" \
        "crystals_fetch_wayland_glfw)" >&2
    exit 2
}
command -v weston >/dev/null || { echo "bench-wayland: weston is not installed" >&2; exit 2; }

runtime=$(mktemp -d)
chmod 700 "$runtime"
socket="crystals-bench-$$"
XDG_RUNTIME_DIR=$runtime weston --backend=headless-backend.so --use-pixman --width=1920 \
    --height=1080 --socket="$socket" --no-config --idle-time=0 >"$runtime/weston.log" 2>&1 &
weston_pid=$!
stop_weston() { kill "$weston_pid" 2>/dev/null || true; rm -rf "$runtime"; }
trap stop_weston EXIT
for _ in $(seq 100); do [ -e "$runtime/$socket" ] && break; sleep 0.1; done
[ -e "$runtime/$socket" ] || { cat "$runtime/weston.log" >&2; exit 1; }
sleep 1  # the desktop shell's client

ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz=$(getconf CLK_TCK)

# window N ARGS...: a run of N frames on Weston; prints "fps frames cpu_s weston_s".
window() {
    local n=$1 log w0 w1
    shift
    w0=$(ticks "$weston_pid")
    log=$(env -u DISPLAY XDG_RUNTIME_DIR="$runtime" WAYLAND_DISPLAY="$socket" \
        LD_LIBRARY_PATH="$glfw" /usr/bin/time -f 'cpu %U %S' "$bin" --gpu llvmpipe \
        --size 1280x720 --vsync off --script "Escape@$n" "$@" 2>&1) || {
        echo "$log" >&2
        echo "bench-wayland: the window run failed" >&2
        exit 1
    }
    w1=$(ticks "$weston_pid")
    awk -v hz="$hz" -v w="$((w1 - w0))" '
        /window: [0-9]+ frames presented/ {
            for (i = 1; i <= NF; ++i) {
                if ($i == "presented,") frames = $(i - 2)
                if ($i == "frames/s") fps = $(i - 1)
            }
        }
        /^cpu / { cpu = $2 + $3 }
        END { printf "%s %s %s %s\n", fps, frames, cpu, w / hz }' <<<"$log"
}

# run LABEL ARGS...: one measured run; prints the line, echoes frames/s.
run() {
    local label=$1 full start
    shift
    start=$(window 2 "$@")
    full=$(window "$frames" "$@")
    awk -v label="$label" -v full="$full" -v start="$start" 'BEGIN {
        split(full, f, " "); split(start, s, " ")
        n = f[2] - s[2]
        printf "%-24s %6.1f frames/s, per frame: crystals %.1f ms CPU, weston %.1f ms CPU\n",
            label, f[1], 1000 * (f[3] - s[3]) / n, 1000 * f[4] / f[2] > "/dev/stderr"
        print f[1] }'
}

echo "== Wayland: $frames frames, 1280x720, vsync off, headless Weston 10 (pixman), lavapipe" >&2
declare -a blur none
for round in 1 2; do
    blur+=("$(run "blur, round $round" --effects blur)")
    none+=("$(run "no effect, round $round" --effects none)")
done
[ -n "$x11_blur" ] && [ -n "$x11_none" ] || exit 0
awk -v b1="${blur[0]}" -v b2="${blur[1]}" -v n1="${none[0]}" -v n2="${none[1]}" \
    -v xb="$x11_blur" -v xn="$x11_none" 'BEGIN {
    b = (b1 + b2) / 2; n = (n1 + n2) / 2
    printf "Wayland against X11 images: blur %.2fx, no effect %.2fx (target >= 0.9x: %s)\n",
        b / xb, n / xn, (b >= 0.9 * xb && n >= 0.9 * xn) ? "met" : "MISSED" }'
