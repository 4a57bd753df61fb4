#!/usr/bin/env bash
# Style checks with the pinned tools of the project's Python environment (scripts/requirements.txt):
#   bash scripts/lint.sh        # ruff check, ruff format --check (Python); clang-format --dry-run (C++)
#   bash scripts/lint.sh --fix  # apply ruff's fixes and both formatters instead
# Configuration: [tool.ruff] in pyproject.toml, .clang-format. Exit status 1 if anything needs fixing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

fix=false
case "${1:-}" in
  "") ;;
  --fix) fix=true ;;
  *)
    echo "scripts/lint.sh: unknown argument '$1': expected no argument (check) or --fix" >&2
    exit 2
    ;;
esac

venv="$root/.venv"
ruff="$venv/bin/ruff"
clang_format="$venv/bin/clang-format"
for tool in "$ruff" "$clang_format"; do
  if [ ! -x "$tool" ]; then
    echo "scripts/lint.sh: $tool not found: run 'bash scripts/bootstrap.sh build' first" \
      "(it installs scripts/requirements.txt into $venv)" >&2
    exit 2
  fi
done

python_dirs=(python tests benchmarks scripts)
mapfile -t cpp_files < <(find cpp tests benchmarks examples -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)

if $fix; then
  "$ruff" check --fix "${python_dirs[@]}"
  "$ruff" format "${python_dirs[@]}"
  "$clang_format" -i "${cpp_files[@]}"
  exit 0
fi

failed=0
echo "== ruff check"
"$ruff" check "${python_dirs[@]}" || failed=1
echo "== ruff format --check"
"$ruff" format --check "${python_dirs[@]}" || failed=1
echo "== clang-format --dry-run (${#cpp_files[@]} files)"
drifting=()
for f in "${cpp_files[@]}"; do
  "$clang_format" --dry-run -Werror "$f" >/dev/null 2>&1 || drifting+=("$f")
done
if [ ${#drifting[@]} -gt 0 ]; then
  printf '%s\n' "${drifting[@]}"
  echo "${#drifting[@]} C++ files need formatting (the diff: $clang_format --dry-run FILE)"
  failed=1
fi
if [ $failed -ne 0 ]; then
  echo "lint failed: run 'bash scripts/lint.sh --fix' to apply the fixes" >&2
fi
exit $failed
