#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, then builds a downstream code
# against it with find_package(spheroid) and runs both executables.
#   check_install.sh BUILD_DIR WORKDIR DOWNSTREAM_SOURCE
set -euo pipefail
build=$1 work=$2 downstream=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in bin/spheroid include/spheroid/core/simulator.h \
         lib/cmake/spheroid/spheroidConfig.cmake; do
  [[ -e $work/prefix/$f ]] || { echo "FAILED: $f was not installed"; exit 1; }
done
"$work/prefix/bin/spheroid" --version
cmake -S "$downstream" -B "$work/downstream" -DCMAKE_PREFIX_PATH="$work/prefix" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/downstream" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
# (The downstream executable finds the library through the loader's path,
# as it would under a system prefix.)
LD_LIBRARY_PATH="$work/prefix/lib" "$work/downstream/downstream" | grep -q "^spheroid " ||
  { echo "FAILED: the downstream code did not run"; exit 1; }
echo "installed; a downstream code builds and links against it"
