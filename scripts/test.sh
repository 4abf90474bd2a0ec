#!/usr/bin/env bash
# The test command: installs what is missing, builds (Release) and runs the whole
# CTest suite (labels `unit` and `verification`, and `validation` smoke tiers once
# campaigns exist). Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
preset="${FBVV_PRESET:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" "$@"
