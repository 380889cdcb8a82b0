#!/usr/bin/env bash
# One-step set-up on Debian 12: installs the missing Debian packages, configures
# and builds hydronet (Release) in build/. Safe to run again: it only installs
# what is missing and rebuilds what changed.
#   HYDRONET_WERROR=ON tools/setup.sh   # warnings as errors (CI)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libeigen3-dev libsuitesparse-dev nlohmann-json3-dev
          libcli11-dev libudunits2-dev libgtest-dev libbenchmark-dev ngspice python3-matplotlib
          python3-jsonschema libopenmpi-dev openmpi-bin
          graphviz  # hydronet draw --format svg|png runs its dot
          python3-dev python3-numpy python3-pytest pybind11-dev clang-format clang-tidy
          libsundials-dev  # IDA + SUNLinSol_KLU: hydronet transient
          clang libclang-rt-14-dev)  # the last two: tools/sanitize.sh, tools/fuzz.sh
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# Debian's python3-* packages serve /usr/bin/python3 (not a pyenv or venv python3 on PATH).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHYDRONET_WERROR="${HYDRONET_WERROR:-OFF}" \
      -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build build -j"$(nproc)" >&2
