#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the
# asan preset (CMakePresets.json: g++ -O1, warnings as errors) built into
# build-asan/, then ctest over it. An ASan report (a leak too) or a UBSan one
# (-fno-sanitize-recover) ends the process that made it, so its test fails.
# The Python module is not built under the sanitizers: no python_* tests here.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
"$root/scripts/install-deps.sh" --if-missing
cmake --preset asan ${KICKTRACK_CMAKE_ARGS:-} >/dev/null
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"
