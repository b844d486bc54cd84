#!/usr/bin/env bash
# Sets up and builds TopoRoot if needed, then runs the main job on the
# embedded default (generated shapes; no data needed).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
exec "${TOPOROOT_BUILD_DIR:-build}/bin/toporoot" demo "$@"
