#!/usr/bin/env bash
# The main job on the built-in default: installs, builds, then writes
# report.pdf, the report of both shipped studies (seed 000's thin wall and
# seed 001's pose).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build/swivel report -o report.pdf
