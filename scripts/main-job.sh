#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release), runs every verification
# case, the bubbling-bed and conical spouted-bed examples and the campaigns' smoke tiers,
# renders the report from the results and prints where it is.
# Exit code: that of `fbvv verify` (0 all checks passed, 1 some failed) unless the
# build or the report itself failed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
fbvv=build/release/fbvv
out=out
rm -rf "$out/results/verification"
set +e
"$fbvv" verify -o "$out/results/verification"
verify_rc=$?
set -e
# The bubbling-bed example (Kuwagi's column, no sintering): its Delta P(t) in the report.
"$fbvv" run examples/kuwagi_bubbling_2d.toml -o "$out/results/run/kuwagi-bubbling-2d"
# The conical spouted bed (about 5 minutes on 2 cores): its Delta P-u ramp in the report,
# its particles as VTK snapshots for ParaView.
"$fbvv" run examples/conical_spouted_bed.toml -o "$out/results/run/conical-spouted-bed"
# The smoke tier of every validation campaign (resumes: complete cases are skipped).
set +e
for c in validation/*/campaign.toml; do
  name=$(basename "$(dirname "$c")")
  "$fbvv" validate "$name" --tier smoke -o "$out/results/validation" || verify_rc=1
done
set -e
"$fbvv" report -i "$out/results" -o "$out/report" --title "fbvv verification report"
echo
echo "report: $(pwd)/$out/report/index.html"
echo "summary: $(pwd)/$out/report/summary.md"
exit "$verify_rc"
