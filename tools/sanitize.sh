#!/usr/bin/env bash
# The sanitizer stage of CI (.ci/run runs it after the Release build, ctest and
# clang-tidy); docs/reliability.md. Three steps, each timed:
#   1. build-asan/: clang, AddressSanitizer + UndefinedBehaviorSanitizer (the
#      first report aborts), -O1, line tables, assertions, libFuzzer coverage
#      (-DHYDRONET_FUZZ=ON); the whole ctest suite, fuzz.* reproducers included.
#   2. build-tsan/: ThreadSanitizer; the sweep tests (the only threaded code)
#      and the CLI they run.
#   3. every fuzz target for FUZZ_SECONDS (default 60) on the build-asan
#      binaries, two at a time (tools/fuzz.sh).
#   tools/sanitize.sh [asan] [tsan] [fuzz]     (default: all three)
# Needs clang and libclang-rt-14-dev (tools/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(asan tsan fuzz)
jobs=$(nproc)

# Same options as the CI release build; the sanitizer ones here.
common=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" -DPython3_EXECUTABLE=/usr/bin/python3
        -DHYDRONET_BUILD_BENCHMARKS=OFF -DHYDRONET_WERROR="${HYDRONET_WERROR:-OFF}")
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

t0=$SECONDS
stage() {  # stage NAME COMMAND...: runs it and prints its wall time
  local name=$1 start=$SECONDS
  shift
  echo "sanitize: $name ..." >&2
  "$@"
  echo "sanitize: $name: $((SECONDS - start)) s" >&2
}

for step in "${steps[@]}"; do
  case $step in
    asan)
      stage "asan configure" cmake -S . -B build-asan "${common[@]}" -DHYDRONET_FUZZ=ON
      stage "asan build" cmake --build build-asan -j"$jobs"
      stage "asan ctest" ctest --test-dir build-asan --output-on-failure -j"$jobs"
      ;;
    tsan)
      stage "tsan configure" cmake -S . -B build-tsan "${common[@]}" -DHYDRONET_SANITIZE=thread
      stage "tsan build" cmake --build build-tsan -j"$jobs" --target hydronet_sweep_tests hydronet_sweep_cli_tests
      # The tests find netlists/ from the source tree (as ctest runs them).
      stage "tsan sweep tests" build-tsan/tests/hydronet_sweep_tests
      stage "tsan sweep CLI tests" build-tsan/tests/hydronet_sweep_cli_tests
      ;;
    fuzz)
      stage "fuzz (${FUZZ_SECONDS:-60} s a target)" \
        env FUZZ_BUILD_DIR=build-asan FUZZ_PARALLEL="$jobs" tools/fuzz.sh all "${FUZZ_SECONDS:-60}"
      ;;
    *)
      echo "usage: tools/sanitize.sh [asan] [tsan] [fuzz]" >&2
      exit 2
      ;;
  esac
done
echo "sanitize: done in $((SECONDS - t0)) s" >&2
