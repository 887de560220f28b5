#!/usr/bin/env bash
# Installs what swivel needs (tools/install-deps.sh) and builds it in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
