#!/usr/bin/env bash
# libFuzzer targets of fuzz/, built with clang++ -fsanitize=fuzzer,address,undefined in build/fuzz.
#   scripts/fuzz.sh build            configure + build the targets
#   scripts/fuzz.sh run [SECONDS]    build, then fuzz each target for SECONDS (default 20) from the seed
#                                    corpus; writes build/fuzz/test_results/fuzz.xml (JUnit, one case per
#                                    target); exits non-zero on a crash, a sanitizer report or a build failure
#   FUZZ_TARGETS="pcd_reader ..."    only these targets; FUZZ_JOBS=N parallel fuzzing processes per target;
#   FUZZ_PARALLEL=N                  targets fuzzed at a time (default 2)
# A crashing input is kept in build/fuzz/artifacts/; once fixed, add it to fuzz/regressions/<target>/.
set -uo pipefail
source "$(dirname "$0")/env.sh"
cd "$FLOOR_FEATURES_ROOT"
mode="${1:-run}"
seconds="${2:-20}"
build=build/fuzz
results="$build/test_results"
# Every fuzz/<target>_fuzzer.cpp (the test summary expects a result for each).
all_targets=$(for f in fuzz/*_fuzzer.cpp; do basename "$f" _fuzzer.cpp; done | tr '\n' ' ')
targets="${FUZZ_TARGETS:-$all_targets}"
mkdir -p "$build" "$results"

junit_case() {  # name, seconds, failure message (empty = pass), output file
  local message="${3//&/&amp;}"
  message="${message//</&lt;}"
  printf '  <testcase classname="fuzz" name="%s" time="%s">' "$1" "$2"
  [ -n "$3" ] && printf '<failure message="%s"/>' "$message"
  printf '<system-out><![CDATA[%s]]></system-out></testcase>\n' "$(tail -c 4000 "$4" 2>/dev/null | tr -cd '\11\12\15\40-\176' | sed 's/]]>/]] >/g')"
}

build_targets() {
  # Line tables only: all a sanitizer's report needs, and a faster build than full debug information.
  CXX=clang++-14 cmake -S fuzz -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" >"$build/configure.log" 2>&1 &&
    cmake --build "$build" -j"${JOBS:-2}" >"$build/build.log" 2>&1
}

if ! build_targets; then
  tail -n 40 "$build/configure.log" "$build/build.log"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<testsuite name="fuzz" tests="1" failures="1">'
    junit_case build 0 "the fuzz targets did not build (build/fuzz/build.log)" "$build/build.log"
    echo '</testsuite>'
  } >"$results/fuzz.xml"
  exit 1
fi
[ "$mode" = build ] && exit 0

rm -rf "$build/seeds"
/usr/bin/python3 fuzz/make_seeds.py "$build/seeds" "$FLOOR_FEATURES_ROOT" || exit 1
parallel=()
# -jobs forks workers that log to fuzz-N.log in the working directory: only when asked for.
[ "${FUZZ_JOBS:-1}" -gt 1 ] && parallel=(-jobs="$FUZZ_JOBS" -workers="$FUZZ_JOBS")

# One target: its JUnit case into $build/$target.case, 1 into $build/$target.failed when it failed.
fuzz_one() {
  local target=$1 binary="$build/fuzz_$1" log="$build/$1.log" corpus="$build/corpus/$1" start rc runs message
  rm -f "$build/$target.case" "$build/$target.failed"
  mkdir -p "$corpus" "$build/artifacts"
  start=$(date +%s)
  if [ ! -x "$binary" ]; then
    junit_case "$target" 0 "fuzz_$target was not built" /dev/null >"$build/$target.case"
    echo 1 >"$build/$target.failed"
    return
  fi
  # The corpus grows across runs in build/fuzz/corpus; the seeds (and the regressions) are read every run.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$binary" -max_total_time="$seconds" -max_len=16384 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$target-" "${parallel[@]}" "$corpus" "$build/seeds/$target" >"$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{s += $2} END {print s + 0}')
  echo "fuzz $target: $runs executions in $(( $(date +%s) - start )) s, exit $rc"
  message=""
  if [ $rc -ne 0 ] || [ "$runs" -eq 0 ]; then
    message="fuzz_$target exit $rc after $runs executions (see $log, build/fuzz/artifacts)"
    grep -E "ERROR: |SUMMARY: |runtime error" "$log" | head -n 5
    echo 1 >"$build/$target.failed"
  fi
  junit_case "$target" $(( $(date +%s) - start )) "$message" "$log" >"$build/$target.case"
}

# FUZZ_PARALLEL targets at a time (default 2: one per core; each fuzzer is one process).
running=0
for target in $targets; do
  fuzz_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "${FUZZ_PARALLEL:-2}" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait
status=0
cases=""
for target in $targets; do
  [ -e "$build/$target.failed" ] && status=1
  if [ -e "$build/$target.case" ]; then
    cases+="$(cat "$build/$target.case")"$'\n'
  else
    cases+="$(junit_case "$target" 0 "fuzz_$target left no result" /dev/null)"$'\n'
    status=1
  fi
done
{
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo "<testsuite name=\"fuzz\" tests=\"$(echo "$targets" | wc -w)\">"
  printf '%s' "$cases"
  echo '</testsuite>'
} >"$results/fuzz.xml"
exit $status
