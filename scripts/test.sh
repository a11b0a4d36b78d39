#!/usr/bin/env bash
# README command (2): build (warnings as errors) and run the whole test suite.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh" --if-missing
# The sources follow .clang-format; scripts/check-format.sh --fix reformats them.
"$root/scripts/check-format.sh" || { echo "test.sh: sources not formatted (scripts/check-format.sh --fix)" >&2; exit 1; }
KICKTRACK_CMAKE_ARGS="-DKICKTRACK_WERROR=${KICKTRACK_WERROR:-ON}" "$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)"
