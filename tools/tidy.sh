#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over the library sources, using the compile commands
# of a configured build tree. Exits non-zero when clang-tidy reports anything.
#   tools/tidy.sh                      # core/ and components/
#   tools/tidy.sh core/base core/network/network.cpp   # folders or files
# Environment: BUILD_DIR (default build; configured with
# -DCMAKE_EXPORT_COMPILE_COMMANDS=ON, the default of this project),
# CLANG_TIDY (default clang-tidy-14, else clang-tidy), JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
tidy="${CLANG_TIDY:-$(command -v clang-tidy-14 || command -v clang-tidy || true)}"
[ -n "$tidy" ] || { echo "tidy: clang-tidy not found (Debian: apt-get install clang-tidy)" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] ||
  { echo "tidy: $build/compile_commands.json missing: configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON" >&2; exit 2; }

targets=("$@")
((${#targets[@]})) || targets=(core components)
mapfile -t files < <(for t in "${targets[@]}"; do
  if [ -d "$t" ]; then find "$t" -name '*.cpp' | sort; else echo "$t"; fi
done)
((${#files[@]})) || { echo "tidy: no .cpp files in ${targets[*]}" >&2; exit 2; }

# GCC-only warning flags in the compile commands are not clang's business.
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${files[@]}" |
  xargs -0 -n 1 -P "${JOBS:-$(nproc)}" "$tidy" -p "$build" --quiet --warnings-as-errors='*' \
    --extra-arg=-Wno-unknown-warning-option >"$log" 2>&1 || status=$?
# Keep the findings, drop clang-tidy's "N warnings generated" chatter.
grep -v -E '^[0-9]+ warnings?( and [0-9]+ errors?)? generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter|^Use -system-headers' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "tidy: findings in ${#files[@]} file(s) checked (see above)" >&2
  exit 1
fi
echo "tidy: ${#files[@]} file(s), no findings"
