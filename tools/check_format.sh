#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what clang-format (.clang-format)
# would write. Without git (a source tarball), every C++ file under the tree.
#   tools/check_format.sh [--self-test]
# --self-test: a mis-formatted snippet must be reported (the check can fail).
set -euo pipefail
cd "$(dirname "$0")/.."
fmt="${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format || true)}"
[ -n "$fmt" ] || { echo "check_format: clang-format not found" >&2; exit 2; }

if [ "${1:-}" = "--self-test" ]; then
  if printf 'int  f( int a ){return a;}\n' | "$fmt" --dry-run --Werror --assume-filename=core/x.cpp 2>/dev/null; then
    echo "check_format: a mis-formatted snippet passed" >&2
    exit 1
  fi
  echo "check_format: self-test OK (the snippet was reported)"
  exit 0
fi

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' '*.cc' '*.cxx')
else
  mapfile -t files < <(find . -path ./build -prune -o -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sort)
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
"$fmt" --dry-run --Werror "${existing[@]}"
echo "check_format: ${#existing[@]} file(s) formatted"
