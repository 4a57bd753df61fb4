#!/usr/bin/env bash
# The C++ tests (ctest) under AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer, in their own
# build tree build/asan (CRUTCHGAIT_SANITIZE=ON, no Python module, no benchmarks). Any finding fails the
# test that made it. Run by `bash scripts/bootstrap.sh test`, or alone once the environment exists:
#   bash scripts/sanitized_tests.sh [ctest arguments]   # e.g. -R test_contact
# No leak is suppressed: the whole suite, Ipopt/MUMPS and cppad_lib included, runs without a leak report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
venv="$root/.venv"
build_dir="$root/build/asan"
jobs=2
export PATH="$venv/bin:$PATH"

echo "== sanitized build (build tree: $build_dir)"
# -O1 -g1: a third of the compile time of -O2 -g (measured on one source file), still file:line in stacks.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DPython_EXECUTABLE="$venv/bin/python" -DCRUTCHGAIT_SANITIZE=ON -DCRUTCHGAIT_BUILD_TESTS=ON \
  -DCRUTCHGAIT_BUILD_PYTHON=OFF -DCRUTCHGAIT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs"

# halt_on_error makes the first finding end the test with a non-zero status (UBSan would otherwise print
# and go on); print_stacktrace gives UBSan's findings their stack, as ASan's always have.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
echo "== C++ tests under ASan + UBSan (ctest)"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
