#!/usr/bin/env bash
# Sets up (Debian packages), builds and runs the whole test suite with ctest.
#   bash scripts/test.sh              the normal build in build/
#   bash scripts/test.sh --sanitize   the ASan+UBSan build in build-asan/
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
if [ "${1:-}" = "--sanitize" ]; then
  export GLIM_BUILD_DIR="${GLIM_BUILD_DIR:-$root/build-asan}"
  bash "$root/scripts/build.sh" -DGLIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # llvmpipe's JIT and Mesa's loader leak a little by design; glim's own code is not exempt.
  export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
else
  export GLIM_BUILD_DIR="${GLIM_BUILD_DIR:-$root/build}"
  bash "$root/scripts/build.sh"
fi
cd "$GLIM_BUILD_DIR"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600
