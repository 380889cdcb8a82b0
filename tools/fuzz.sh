#!/usr/bin/env bash
# Fuzzes the readers with libFuzzer (tests/fuzz/README.md).
#   tools/fuzz.sh TARGET SECONDS     one target (netlist, vehicle, system, golden,
#                                    checkpoint, sweep_result, road_table, expression)
#   tools/fuzz.sh all SECONDS        every target, SECONDS each
# Configures and builds a clang fuzz build in $FUZZ_BUILD_DIR (default build-fuzz/:
# -DHYDRONET_FUZZ=ON, ASan+UBSan, -O1 -g) when needed. Per target, under
# $FUZZ_BUILD_DIR/fuzz/TARGET/: corpus/ (seeded from the shipped files and
# tests/fuzz/corpus|regressions/TARGET, grows run by run), findings/ (crashes,
# timeouts, out-of-memory inputs) and log. Exits 1 when a run found something:
# keep the input in tests/fuzz/regressions/TARGET/open/, and move it up to
# regressions/TARGET/ with the fix (ctest fuzz.TARGET runs it from then on).
# Environment: FUZZ_PARALLEL=N runs N targets at once (all; default 1);
# FUZZ_KEEP_GOING=1 goes on after a finding (libFuzzer -fork=1) to collect several.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

usage() {
  echo "usage: tools/fuzz.sh TARGET|all SECONDS" >&2
  exit 2
}
[ $# -eq 2 ] || usage
what=$1 seconds=$2
[[ $seconds =~ ^[0-9]+$ ]] && [ "$seconds" -gt 0 ] || usage
build=${FUZZ_BUILD_DIR:-build-fuzz}
case $build in /*) ;; *) build=$root/$build ;; esac

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DHYDRONET_FUZZ=ON \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
        -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
fi
grep -q '^HYDRONET_FUZZ:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "fuzz: $build is not a -DHYDRONET_FUZZ=ON build" >&2; exit 2; }

all_targets=(netlist vehicle system golden checkpoint sweep_result road_table expression)
if [ "$what" = all ]; then
  targets=("${all_targets[@]}")
  cmake --build "$build" -j"$(nproc)" --target fuzz_all >&2
else
  [[ " ${all_targets[*]} " == *" $what "* ]] || { echo "fuzz: unknown target '$what'" >&2; usage; }
  targets=("$what")
  cmake --build "$build" -j"$(nproc)" --target "fuzz_$what" >&2
fi

# Longest input and slowest run that still count as normal, per target.
max_len() {
  case $1 in
    golden) echo 32768 ;; netlist | vehicle) echo 16384 ;; sweep_result) echo 8192 ;;
    expression) echo 256 ;; road_table) echo 2048 ;; *) echo 4096 ;;
  esac
}
timeout_s() { case $1 in golden) echo 60 ;; system) echo 30 ;; *) echo 10 ;; esac; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# fuzz_one TARGET: exit status 0 (nothing found) or 1; one summary line on stdout.
fuzz_one() {
  local t=$1 work=$build/fuzz/$1
  mkdir -p "$work/corpus" "$work/findings" "$work/tmp" "$work/seeds"
  # Seeds: the files listed by the build (tests/fuzz/CMakeLists.txt) and the reproducers.
  while IFS= read -r f; do
    [ -n "$f" ] && cp -f "$f" "$work/seeds/$(basename "$(dirname "$f")")_$(basename "$f")"
  done <"$build/tests/fuzz/seeds/$t.txt"
  if [ -d "tests/fuzz/regressions/$t" ]; then
    for f in tests/fuzz/regressions/"$t"/*; do [ -f "$f" ] && cp -f "$f" "$work/seeds/"; done
  fi
  # A dictionary of the seeds' JSON keys and strings, and JSON's own tokens.
  {
    printf 'kw="%s"\n' '{' '}' '[' ']' ':' ',' 'null' 'true' 'false' '1e308' '-0' '$' '\"'
    cat "$work"/seeds/* 2>/dev/null | grep -aoE '"[A-Za-z_$][A-Za-z0-9_.:/$ -]{0,40}"' | sort -u |
      sed 's/"/\\"/g; s/.*/kw="&"/'
  } >"$work/dict"
  local before after rc=0 extra=()
  before=$(find "$work/findings" -type f | wc -l)
  [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  TMPDIR=$work/tmp "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len="$(max_len "$t")" \
    -timeout="$(timeout_s "$t")" -rss_limit_mb=2048 -dict="$work/dict" -print_final_stats=1 \
    -artifact_prefix="$work/findings/" "${extra[@]}" "$work/corpus" "$work/seeds" \
    </dev/null >"$work/log" 2>&1 || rc=$?
  after=$(find "$work/findings" -type f | wc -l)
  local execs corpus_size
  execs=$(grep -aoE 'stat::number_of_executed_units: [0-9]+' "$work/log" | tail -1 | grep -oE '[0-9]+$' || true)
  [ -n "$execs" ] || execs=$(grep -aoE '^#[0-9]+' "$work/log" | tail -1 | tr -d '#' || true)
  corpus_size=$(find "$work/corpus" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    echo "fuzz $t: FINDING (exit $rc, $((after - before)) new in $work/findings; $work/log) after ${execs:-?} runs in ${seconds} s"
    grep -aE 'ERROR: |SUMMARY: |hydronet fuzz finding|runtime error' "$work/log" | head -5 | sed 's/^/  /'
    return 1
  fi
  echo "fuzz $t: ok, ${execs:-?} runs in ${seconds} s, corpus $corpus_size files"
}

status=0
if [ "${FUZZ_PARALLEL:-1}" -gt 1 ] && [ ${#targets[@]} -gt 1 ]; then
  # N at a time; each prints its summary when done.
  for t in "${targets[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$FUZZ_PARALLEL" ]; do sleep 1; done
    rm -f "$build/fuzz/$t.rc"
    (
      rc=0
      fuzz_one "$t" || rc=$?
      echo $rc >"$build/fuzz/$t.rc"
    ) &
  done
  wait
  for t in "${targets[@]}"; do [ "$(cat "$build/fuzz/$t.rc" 2>/dev/null)" = 0 ] || status=1; done
else
  for t in "${targets[@]}"; do fuzz_one "$t" || status=1; done
fi
exit $status
