#!/usr/bin/env bash
# Installs the Debian 12 packages bouncekit needs, and only those that are missing.
# Usage: ./setup.sh            (run as root, or with sudo available)
set -euo pipefail

packages=(
  build-essential      # g++ 12, make
  cmake                # >= 3.25 (Debian 12 ships 3.25.1)
  git                  # version stamp in every output
  libeigen3-dev        # Eigen3: dense/sparse linear algebra (cfd/)
  libfftw3-dev         # FFTW 3.3: the DCT of the separable p' solver (cfd/)
  pkg-config           # finds FFTW
  libsundials-dev      # SUNDIALS 6.4: CVODE (reduced/); pulls in ~110 packages
  libgsl-dev           # GSL 2.7: splines, fits, root finding
  libboost-test-dev    # Boost.Test 1.74 (tests/)
  libtomlplusplus-dev  # toml++ 3.3: case files
  libcli11-dev         # CLI11 2.1: command line
  nlohmann-json3-dev   # JSON output (summary.json, --json)
  gnuplot-nox          # report figures (optional at run time)
  libxml2-utils        # xmllint: the tests validate the JUnit XML against its schema
  clang                # fuzz/: the libFuzzer targets (clang 14), replayed in ctest
  libclang-rt-14-dev   # fuzz/: libFuzzer and the sanitizer runtimes for clang
  libhypre-dev         # optional: bench/bench_pressure only (hypre 2.26; pulled in by libsundials-dev anyway)
  libopenmpi-dev       # optional: bench/bench_pressure only (MPI for hypre; likewise)
  slurm-wlm            # the ctest label slurm: campaigns on a real single-node Slurm (tests/campaign)
  munge                # Slurm's authentication, started by that test in a temporary folder
  python3-dev          # the Python module bouncekit (python/; pybind11)
  pybind11-dev         # pybind11 2.10
  python3-numpy        # the module's arrays
  python3-pytest       # its tests (ctest -L python)
  python3-setuptools   # pip install --no-build-isolation . (python/README: no network needed)
  python3-pip
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${#missing[@]} missing package(s): ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
