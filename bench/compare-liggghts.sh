#!/usr/bin/env bash
# Runs fbvv and LIGGGHTS (Debian package `liggghts`, 3.8) on the same benchmark cases
# from the same settled state, in alternation on this machine, and prints per case and
# thread count the particle-steps per second of both, their ratio (fbvv / LIGGGHTS),
# and the physics after the run (kinetic energy, highest particle centre) side by side.
# LIGGGHTS runs "2 threads" as 2 MPI ranks (mpirun) when OpenMPI is installed.
#
# Usage: bench/compare-liggghts.sh [--cases 'settled-2d agitated-2d'] [--threads '1 2'] [--steps N]
# Environment: FBVV (the fbvv binary, default build/release/fbvv), WORK (scratch
# directory, default out/liggghts).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cases="settled-2d agitated-2d hertz-2d settled-3d-7k"
threads="1 2"
steps=""
while (($#)); do
  case "$1" in
    --cases) cases="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "compare-liggghts: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
command -v liggghts >/dev/null || { echo "compare-liggghts: liggghts is not installed (apt-get install liggghts)" >&2; exit 2; }
fbvv="${FBVV:-$root/build/release/fbvv}"
[ -x "$fbvv" ] || { echo "compare-liggghts: build fbvv first (cmake --preset release && cmake --build --preset release)" >&2; exit 2; }
work="${WORK:-$root/out/liggghts}"
mkdir -p "$work"
deck_for() {
  case "$1" in
    settled-2d|agitated-2d) echo "$root/bench/liggghts/linear-2d.in" ;;
    hertz-2d) echo "$root/bench/liggghts/hertz-2d.in" ;;
    settled-3d-*) echo "$root/bench/liggghts/linear-3d.in" ;;
    *) echo "" ;;
  esac
}
default_steps() { case "$1" in settled-3d-112k) echo 2000 ;; settled-3d-*) echo 5000 ;; *) echo 20000 ;; esac; }

printf '%-16s %3s %7s %13s %13s %7s %11s %11s %10s %10s\n' case thr steps fbvv_p-s/s liggghts_p-s/s ratio KE_fbvv KE_liggghts top_fbvv top_lig
for c in $cases; do
  deck=$(deck_for "$c")
  [ -n "$deck" ] || { echo "compare-liggghts: no deck for case $c" >&2; exit 2; }
  "$fbvv" bench --case "$c" --export-liggghts "$work" >/dev/null
  n=$(awk '/ atoms$/{print $1; exit}' "$work/$c.data")
  s=${steps:-$(default_steps "$c")}
  for t in $threads; do
    # fbvv (its own timing of the stepping loop only)
    line=$("$fbvv" bench --case "$c" --threads "$t" --steps "$s" -o "$work/fbvv-results" | awk -v c="$c" '$1==c')
    f_rate=$(echo "$line" | awk '{print $5}')
    f_ke=$(echo "$line" | awk '{print $10}')
    f_top=$(echo "$line" | awk '{print $12}')
    # LIGGGHTS (its "Loop time" covers the stepping loop only)
    if [ "$t" = 1 ]; then launcher=(); else launcher=(mpirun --allow-run-as-root --oversubscribe -np "$t"); fi
    log="$work/$c-t$t.log"
    (cd "$work" && OMP_NUM_THREADS=1 "${launcher[@]}" liggghts -echo none -log none -var data "$c.data" \
        -var vars "$c.vars" -var steps "$s" -in "$deck") > "$log" 2>&1 || {
      echo "compare-liggghts: LIGGGHTS failed on $c (see $log)" >&2; exit 1; }
    loop=$(awk '/^Loop time of/{print $4}' "$log" | tail -1)
    l_rate=$(awk -v n="$n" -v s="$s" -v t="$loop" 'BEGIN{printf "%.4g", n*s/t}')
    last=$(awk '/^ *Step /{f=1; next} /^Loop time/{f=0} f&&NF>=5{l=$0} END{print l}' "$log")
    l_ke=$(echo "$last" | awk '{printf "%.4g", $3+$4}')
    l_top=$(echo "$last" | awk '{printf "%.4f", 1e3*$5}')
    ratio=$(awk -v a="$f_rate" -v b="$l_rate" 'BEGIN{printf "%.2f", a/b}')
    printf '%-16s %3s %7s %13s %13s %7s %11s %11s %10s %10s\n' "$c" "$t" "$s" "$f_rate" "$l_rate" "$ratio" "$f_ke" "$l_ke" "$f_top" "$l_top"
  done
done
echo "(KE in J after the run; top = highest particle centre in mm; ratio = fbvv / LIGGGHTS)"
