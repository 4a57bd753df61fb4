#!/usr/bin/env bash
# Install everything crutchgait needs on Debian 12 (idempotent), build it, then run one job:
#   bash scripts/bootstrap.sh demo   # the main job: a default simulation with its plots
#   bash scripts/bootstrap.sh test   # all tests: lint, ctest, pytest, then ctest under ASan + UBSan
#   bash scripts/bootstrap.sh bench  # benchmarks (heavy, not part of the tests)
#   bash scripts/bootstrap.sh build  # install and build only
set -euo pipefail
job=${1:-build}
shift || true
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

apt_packages=(build-essential pkg-config python3-dev python3-venv git
  libeigen3-dev coinor-libipopt-dev libsuitesparse-dev libtomlplusplus-dev doctest-dev nlohmann-json3-dev
  libopenblas0-pthread)
missing=()
for p in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
fi

venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
  echo "== creating the Python environment $venv"
  python3 -m venv "$venv"
fi
py="$venv/bin/python"
stamp="$venv/.requirements-installed"
if [ ! -f "$stamp" ] || [ "$root/scripts/requirements.txt" -nt "$stamp" ]; then
  echo "== installing Python packages"
  "$py" -m pip install -q --upgrade pip
  "$py" -m pip install -q -r "$root/scripts/requirements.txt"
  touch "$stamp"
fi

if [ "$job" = test ]; then
  echo "== lint (scripts/lint.sh)"
  bash "$root/scripts/lint.sh"
fi

# One persistent build tree serves pip (the Python module, the CLI) and ctest (the C++ tests).
build_dir="$root/build/pip"
echo "== building crutchgait (build tree: $build_dir)"
"$py" -m pip install -q --no-build-isolation \
  -C build-dir="$build_dir" -C cmake.define.CRUTCHGAIT_BUILD_TESTS=ON "$root"
export PATH="$venv/bin:$PATH"
# The test fixtures' Python module (built with the tests, not installed) for pytest and the benchmarks.
export CRUTCHGAIT_TEST_SUPPORT_DIR="$build_dir/test_support"

case "$job" in
  build) ;;
  demo)
    # The models, then the default crutch-gait simulation with its plots, animation and OpenSim files.
    crutchgait demo -o "$root/results/demo"
    crutchgait solve "$root/examples/swing_through_2d.toml" -o "$root/results/swing_through_2d" --overwrite "$@"
    ;;
  test)
    echo "== C++ tests (ctest)"
    ctest --test-dir "$build_dir" --output-on-failure -j 2
    echo "== Python tests (pytest)"
    (cd "$root" && "$py" -m pytest -q "$@")
    # Under the sanitizers, all but the three tests that solve whole gait cycles with Ipopt (they run above,
    # unsanitized; sanitized they would add minutes to CI for code the other tests already cover).
    bash "$root/scripts/sanitized_tests.sh" -E "^(test_gait_solve|test_gait_warm_start|test_activation_dynamics)$"
    ;;
  bench)
    if [ -f "$root/scripts/requirements-bench.txt" ]; then
      "$py" -m pip install -q -r "$root/scripts/requirements-bench.txt"
    fi
    for b in "$build_dir"/bench_*; do echo "== $b"; "$b"; done
    for b in "$root"/benchmarks/*.py; do echo "== $b"; "$py" "$b"; done
    ;;
  *)
    echo "unknown job '$job': expected one of build, demo, test, bench" >&2
    exit 2
    ;;
esac
