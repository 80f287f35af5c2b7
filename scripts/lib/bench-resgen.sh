#!/usr/bin/env bash
# Benchmark of the resgen tool (not a test): packs 1,000 files totalling 1 GiB and compares the
# time with cat concatenating them, then unpacks the archive; prints wall times and peak
# memory (maximum resident set size). Usage: bash scripts/lib/bench-resgen.sh BUILD_DIR
# Targets: packing within 1.5x the time of cat; peak memory under 64 MiB.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/bench-common.sh"

files=${RESGEN_BENCH_FILES:-1000}
total=${RESGEN_BENCH_BYTES:-1073741824}
runs=${RESGEN_BENCH_RUNS:-5}
resgen=$(benchmark_program bench-resgen resgen/resgen resgen "$@")

work=$(mktemp -d /tmp/resgen-bench.XXXXXX)
cleanup() { rm -rf "$work"; }
trap cleanup EXIT

# measure LABEL COMMAND...: runs it, appends "LABEL SECONDS PEAK_KIB" to $work/results.
measure() {
    local label=$1
    shift
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -f '%e %M' -o "$work/time.txt" "$@"
        read -r secs kib <"$work/time.txt"
    else
        # No GNU time: poll the child's VmHWM (peak resident set) while it runs.
        local start end pid hwm=0 v
        start=$(date +%s.%N)
        "$@" &
        pid=$!
        while [ -e "/proc/$pid/status" ]; do
            v=$(awk '/^VmHWM:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
            [ -n "$v" ] && [ "$v" -gt "$hwm" ] && hwm=$v
            sleep 0.01
        done
        wait "$pid"
        end=$(date +%s.%N)
        secs=$(echo "$end - $start" | bc)
        kib=$hwm
    fi
    echo "$label $secs $kib" >>"$work/results"
}

echo "bench-resgen: creating $files files, $total bytes in all, in $work" >&2
mkdir -p "$work/in"
head -c "$total" /dev/urandom >"$work/all"
(cd "$work/in" && split -n "$files" -a 4 -d "$work/all" f)
rm "$work/all"
mapfile -t names < <(cd "$work/in" && ls)
cat "$work/in"/* >/dev/null  # warm the page cache so that every run starts alike

: >"$work/results"
for _ in $(seq "$runs"); do
    rm -f "$work/cat.out" "$work/out.res"
    measure cat sh -c 'cat "$@" > "$0"' "$work/cat.out" "${names[@]/#/$work/in/}"
    rm -f "$work/cat.out"
    measure pack "$resgen" -o "$work/out.res" -C "$work/in" "${names[@]}"
done
for _ in $(seq "$runs"); do
    rm -rf "$work/unpacked"
    measure unpack "$resgen" unpack "$work/out.res" -C "$work/unpacked"
done
measure verify "$resgen" verify "$work/out.res" >/dev/null

# The unpacked files are the inputs.
for n in "${names[@]}"; do cat "$work/unpacked/$n"; done | cmp -s - <(cat "$work/in"/*) ||
    { echo "bench-resgen: unpacked files differ from the inputs" >&2; exit 1; }

awk -v files="$files" -v total="$total" -v size="$(stat -c %s "$work/out.res")" '
    { n[$1]++; t = $2 + 0; m = $3 / 1024
      if (!($1 in best) || t < best[$1]) best[$1] = t
      if (m > peak[$1]) peak[$1] = m
      all[$1] = all[$1] sprintf(" %.2f", t) }
    END {
      printf "resgen benchmark: %d files, %.0f MiB in all, archive %d bytes\n", files, total / 1048576, size
      printf "%-8s %10s %12s  %s\n", "step", "best (s)", "peak (MiB)", "all runs (s)"
      split("cat pack unpack verify", order, " ")
      for (i = 1; i <= 4; i++) { k = order[i]
        printf "%-8s %10.2f %12.1f %s\n", k, best[k], peak[k], all[k] }
      ratio = best["pack"] / best["cat"]
      printf "pack / cat time: %.2fx (target <= 1.5x: %s)\n", ratio, ratio <= 1.5 ? "met" : "MISSED"
      worst = peak["pack"] > peak["unpack"] ? peak["pack"] : peak["unpack"]
      if (peak["verify"] > worst) worst = peak["verify"]
      printf "peak memory of resgen: %.1f MiB (target < 64 MiB: %s)\n", worst, worst < 64 ? "met" : "MISSED"
      printf "throughput: cat %.0f MiB/s, pack %.0f MiB/s, unpack %.0f MiB/s\n",
             total / 1048576 / best["cat"], total / 1048576 / best["pack"], total / 1048576 / best["unpack"]
    }' "$work/results"
