#!/usr/bin/env bash
# Formats every C++ file of the project with the repository's .clang-format.
set -e
cd "$(dirname "$0")/.."
find include source app tests -name '*.h' -o -name '*.cc' | xargs clang-format -i
