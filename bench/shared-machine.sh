#!/usr/bin/env bash
# Two runs at once on this machine, the documented way to split a tier: how long the
# pair takes with 1 thread each, with 2 threads each (threads adapt to the load, the
# default), and with 2 threads each held fixed (simulation.adapt_threads = false, the
# behaviour before the thread budget). Prints the wall time of each pair; the adaptive
# pair should take no longer than the 1-thread pair. Run it on an otherwise idle
# machine (docs/performance.md, "Shared machine").
#
# Usage: bench/shared-machine.sh [--case FILE]
# Environment: FBVV (the fbvv binary, default build/release/fbvv), WORK (scratch
# directory, default out/shared-machine).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
case_file="$root/bench/shared_machine/settling-7000-2d.toml"
while (($#)); do
  case "$1" in
    --case) case_file="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "shared-machine: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
fbvv="${FBVV:-$root/build/release/fbvv}"
[ -x "$fbvv" ] || { echo "shared-machine: build fbvv first (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
[ -f "$case_file" ] || { echo "shared-machine: no case file $case_file" >&2; exit 2; }
work="${WORK:-$root/out/shared-machine}"
mkdir -p "$work"
fixed="$work/$(basename "$case_file" .toml)-fixed.toml"
# The same case with the thread count held fixed.
sed 's/^\[simulation\]$/[simulation]\nadapt_threads = false/' "$case_file" > "$fixed"

pair() {  # pair <threads> <case> <label>: two runs at once, prints the wall time
  local t="$1" c="$2" label="$3" start end
  start=$(date +%s.%N)
  OMP_NUM_THREADS="$t" "$fbvv" run -q "$c" -o "$work/$label-a" >/dev/null &
  local a=$!
  OMP_NUM_THREADS="$t" "$fbvv" run -q "$c" -o "$work/$label-b" >/dev/null &
  local b=$!
  wait "$a" && wait "$b"
  end=$(date +%s.%N)
  awk -v s="$start" -v e="$end" -v l="$label" 'BEGIN{printf "%-34s %8.1f s\n", l, e - s}'
}
printf '%-34s %10s\n' "two runs at once" "wall time"
pair 1 "$case_file" "1 thread each"
pair 2 "$case_file" "2 threads each, adaptive"
pair 2 "$fixed" "2 threads each, fixed"
