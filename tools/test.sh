#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
cd build
ctest --output-on-failure -j"$(nproc)"
