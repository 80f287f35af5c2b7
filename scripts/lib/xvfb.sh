# Sourced by the window benchmarks: a private Xvfb (displays :200-:240) unless DISPLAY is set,
# stopped when the script exits. The figures are for Xvfb: set DISPLAY to measure another server.
xvfb_pid=
crystals_stop_xvfb() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true; }
trap crystals_stop_xvfb EXIT
if [ -z "${DISPLAY:-}" ]; then
    for n in $(seq 200 240); do
        [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] && continue
        # -noreset: a server that resets when its last client leaves refuses connections
        # meanwhile (and may not come back), between two window tests.
        Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp -noreset >/dev/null 2>&1 &
        xvfb_pid=$!
        export DISPLAY=":$n"
        for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
        break
    done
fi
