#!/usr/bin/env bash
# Installs what spheroid needs from Debian 12's archive (only what is
# missing), then configures and builds it in Release mode in ./build.
# Idempotent: a second call only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

# libopenblas0-pthread: the sparse direct solver (MUMPS) spends its time in
# dense BLAS kernels, and the optimised BLAS makes each factorisation about
# five times faster than Debian's reference BLAS (it takes over libblas.so.3
# through update-alternatives).
# python3-matplotlib: the reports (scripts/report-*.py) draw their figures.
# libceres-dev: Ceres Solver, the optimiser of the fits (subsection Fit).
# libmumps-dev: MUMPS, which the solid calls directly for its symmetric
# tangent (deal.II's Trilinos brings it too).
# git: the build records the commit it was made from (spheroid --version).
packages=(libdeal.ii-dev cmake make g++ numdiff openmpi-bin ccache libopenblas0-pthread
          python3-matplotlib libceres-dev libmumps-dev git)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Running MPI programs as root (containers, CI) needs Open MPI's consent.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >build/configure.log 2>&1 || {
  cat build/configure.log; exit 1; }
cmake --build build -j "$(nproc)"
