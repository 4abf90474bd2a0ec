#!/usr/bin/env bash
# Installs every Debian package fbvv needs to build, test and render reports.
# Idempotent: only missing packages are installed. Run as root (or with sudo).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libsundials-dev libgsl-dev libssl-dev
  libtoml11-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  # `mpirun fbvv validate` (docs/validation.md "Across cores and machines") and its test
  openmpi-bin libopenmpi-dev
  # the fuzz targets (docs/fuzzing.md): clang 16 (14 cannot compile the C++20 code) and
  # its runtime libraries, which hold libFuzzer and the sanitizers
  clang-16 libclang-rt-16-dev libomp-16-dev
  # the test that opens the HTML report in a headless browser
  chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
