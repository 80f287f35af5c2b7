# Sourced by the benchmarks of scripts/lib: what they share.

# built_program NAME BUILD_DIR PATH TARGET: prints BUILD_DIR/PATH, the program a benchmark runs,
# or fails with status 2 naming the target to build (bin=$(built_program ...) under set -e).
built_program() {
    local program="$2/$3"
    [ -x "$program" ] || { echo "$1: $program not found: build the $4 target" >&2; exit 2; }
    printf '%s\n' "$program"
}

# benchmark_program NAME PATH TARGET [BUILD_DIR]: built_program for a benchmark whose one
# argument is BUILD_DIR; without it, "usage: NAME.sh BUILD_DIR" and status 1.
benchmark_program() {
    [ -n "${4:-}" ] || { echo "usage: $1.sh BUILD_DIR" >&2; exit 1; }
    built_program "$1" "$4" "$2" "$3"
}
