#!/usr/bin/env bash
# Builds TopoRoot if needed and prints the benchmark measurements, one JSON
# line each. Real-data entries need ../shared/data (or --data DIR).
#   Benchmarks/run.sh [--data DIR] [--only SUBSTRING]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
# The same transparent huge pages as the CLI gives itself (see docs/user-guide.md, Command line).
export GLIBC_TUNABLES="${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}"
exec "${TOPOROOT_BUILD_DIR:-build}/bin/toporoot-bench" "$@"
