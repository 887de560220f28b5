#!/usr/bin/env bash
# The main job on the built-in default: installs, builds, then runs swivel's
# analysis of an example pose (the eight IK solutions at psi = 0.3 rad).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
build/swivel ik --position 0.5,0.1,0.6 --rpy 3.14159,0,0 --psi 0.3 --gc all
