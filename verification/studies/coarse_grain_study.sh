#!/usr/bin/env bash
# Coarse-graining study (docs/coarse-grain.md): the coarse-grain case's cohesive cone bed
# run through `fbvv run` at l = 1, 2, 4 with both cohesion rules and several seeds, then
# the table of packed Delta P, bed voidage, u_ms (defluidization branch) and pressure
# overshoot per l and rule, with the seed spread and the drift relative to l = 1.
#
# Usage: verification/studies/coarse_grain_study.sh [FBVV] [OUT] [SEEDS...]
#   FBVV   the fbvv binary (default build/release/fbvv)
#   OUT    folder for the runs (default /tmp/coarse_grain_study); finished runs are kept
#          and not re-run
#   SEEDS  default 1 2 3
# The case text is coarse_grain.toml.in next to this script; verification/cases/
# coarse_grain.cpp embeds the same text (keep the two in step).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
fbvv="${1:-build/release/fbvv}"
out="${2:-/tmp/coarse_grain_study}"
shift $(( $# > 2 ? 2 : $# )) || true
seeds=("$@")
[ ${#seeds[@]} -eq 0 ] && seeds=(1 2 3)
mkdir -p "$out"

# One run: factor, rule, seed. 1728 real particles' worth at every l; the DEM step grows
# with l (Hertz contact time ~ l at the same material and speed), the gas step stays
# 1.6e-4 s.
run() {
  local l=$1 rule=$2 seed=$3
  local count=$((1728 / (l * l * l)))
  local dt sub
  case $l in
    1) dt=8e-6; sub=20 ;;
    2) dt=1.6e-5; sub=10 ;;
    4) dt=3.2e-5; sub=5 ;;
    *) echo "factor $l not in the study" >&2; exit 2 ;;
  esac
  local name="l${l}_${rule}_s${seed}"
  [ -f "$out/$name/metrics.json" ] && return 0
  sed -e "s/@L@/$l/g" -e "s/@RULE@/$rule/g" -e "s/@SEED@/$seed/g" -e "s/@COUNT@/$count/g" \
      -e "s/@DT@/$dt/g" -e "s/@SUB@/$sub/g" "$here/coarse_grain.toml.in" > "$out/$name.toml"
  echo "run $name" >&2
  "$fbvv" run "$out/$name.toml" -o "$out/$name" > "$out/$name.log" 2>&1
}

for seed in "${seeds[@]}"; do
  run 1 tensile_strength "$seed"   # l = 1: the rules coincide
  for l in 2 4; do
    for rule in tensile_strength bond_number; do run $l $rule "$seed"; done
  done
done
python3 "$here/coarse_grain_table.py" "$out" "${seeds[@]}"
