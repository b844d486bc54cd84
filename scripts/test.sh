#!/usr/bin/env bash
# Sets up and builds TopoRoot if needed, then runs every test through ctest
# (core GoogleTest suites, their ASan+UBSan build, Python, CLI and pvpython
# plugin tests) and prints the summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir="${TOPOROOT_BUILD_DIR:-build}"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" "$@"
