#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every gtest, rostest and launch check of the
# catkin package, then the core's gtests again under AddressSanitizer + UndefinedBehaviorSanitizer, and
# prints one summary line "N passed, N failed". Exits non-zero on any failure or error.
set -uo pipefail
source "$(dirname "$0")/env.sh"
cd "$FLOOR_FEATURES_ROOT"
mkdir -p build
start=$(date +%s)
# The wall time of each phase, printed beside the total: where the test time goes.
phases=""
phase_start=$start
phase() {
  local now
  now=$(date +%s)
  phases="$phases, $1 $((now - phase_start)) s"
  phase_start=$now
}

bash scripts/install_dependencies.sh || exit 1
bash scripts/build.sh || exit 1
phase build

results="$FLOOR_FEATURES_BUILD/test_results"
rm -rf "$results" build/sanitize/test_results build/fuzz/test_results build/catkin-ctest-*.xml
cmake --build "$FLOOR_FEATURES_BUILD" -j"${JOBS:-2}" --target tests || exit 1
phase "test build"

# The sanitizer build (the core's unit tests again under ASan + UBSan, plain CMake, no ROS; it links the tests from
# the catkin build's objects, built above), the fuzz build, the sanitizer tests and the fuzzing need nothing more of
# the catkin build: they run in the background, one after the other, at the lowest priority, while the catkin tests
# run. The rostests mostly wait on their frames' timers, and the kernel gives them the CPU first whenever they want
# it; what is left when the rostests end runs on alone. Line tables only (-g1) are all a sanitizer's report needs,
# and build a third faster than full debug information. Each step's status and wall time go to build/background.*.
background_work() {
  local step_start
  step_start=$(date +%s)
  cmake -S . -B build/sanitize -DFLOOR_FEATURES_CORE_ONLY=ON -DFLOOR_FEATURES_SANITIZE=ON -DFLOOR_FEATURES_TESTS=ON \
    -DFLOOR_FEATURES_TEST_OBJECTS_FROM="$FLOOR_FEATURES_BUILD" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    >build/sanitize-configure.log 2>&1 &&
    cmake --build build/sanitize -j"${JOBS:-2}" >build/sanitize-build.log 2>&1
  echo $? >build/sanitize-build.status
  bash scripts/fuzz.sh build >build/fuzz-build.log 2>&1
  echo "sanitizer and fuzz builds $(( $(date +%s) - step_start )) s" >build/background.times
  if [ "$(cat build/sanitize-build.status)" = 0 ]; then
    step_start=$(date +%s)
    mkdir -p build/sanitize/test_results
    (cd build/sanitize && FLOOR_FEATURES_SWEEP_SEED=$sweep_seed ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
      UBSAN_OPTIONS=print_stacktrace=1 ctest "${ctest_output[@]}" --output-junit test_results/ctest-junit.xml \
      -j"${JOBS:-2}") >build/sanitize-tests.log 2>&1
    echo $? >build/sanitize-tests.status
    echo "sanitizer tests $(( $(date +%s) - step_start )) s" >>build/background.times
  fi
  step_start=$(date +%s)
  # The libFuzzer targets (fuzz/), FUZZ_SECONDS each; a crash or sanitizer report fails the suite.
  bash scripts/fuzz.sh run "${FUZZ_SECONDS:-15}" >build/fuzz-tests.log 2>&1
  echo "fuzz $(( $(date +%s) - step_start )) s" >>build/background.times
}
rm -f build/sanitize-build.status build/sanitize-tests.status build/background.times
JOBS_TESTS=${JOBS:-2}
ctest_output=(--output-on-failure --test-output-size-passed 4194304 --test-output-size-failed 4194304)
# One case of each sweep (test/support/sweep.h) under the sanitizers, another each run: the seed is printed so a run
# can be repeated.
sweep_seed=${FLOOR_FEATURES_SWEEP_SEED:-$(( $(date +%s) / 60 ))}
nice -n 19 bash -c "$(declare -p sweep_seed ctest_output); $(declare -f background_work); background_work" &
background_pid=$!
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
# The tests catkin registers, through ctest (the same run_tests.py commands as the run_tests target). The ones
# without a ROS master (gtests, launch checks, the summary's own test) two at a time, one per core; then the
# rostests one at a time and alone: they start their own master, share its port, and measure rates.
# Each run writes ctest's verdict on every test (--output-junit, with the whole output of each test: the summary
# looks for sanitizer reports in it) beside its console log (build/run_tests.log: "The following tests FAILED:"
# says how each failed, e.g. Timeout); the summary weighs them and ctest's exit status against the result files.
: >build/tests_started.stamp  # the summary reads the ROS logs written after it
(cd "$FLOOR_FEATURES_BUILD" && ctest -j"$JOBS_TESTS" -E '_rostest_' "${ctest_output[@]}" \
  --output-junit "$FLOOR_FEATURES_ROOT/build/catkin-ctest-unit.xml") 2>&1 | tee build/run_tests.log |
  grep -E "Test +#|tests passed|tests failed|Total Test time|^\s+[0-9]+ - "
unit_status=${PIPESTATUS[0]}
phase "unit tests"
(cd "$FLOOR_FEATURES_BUILD" && ctest -j1 -R '_rostest_' "${ctest_output[@]}" \
  --output-junit "$FLOOR_FEATURES_ROOT/build/catkin-ctest-rostest.xml") 2>&1 | tee -a build/run_tests.log |
  grep -E "Test +#|tests passed|tests failed|Total Test time|^\s+[0-9]+ - "
rostest_status=${PIPESTATUS[0]}
phase rostests
# The result files to expect: catkin registers every gtest, rostest, launch check and Python test with ctest.
(cd "$FLOOR_FEATURES_BUILD" && ctest --show-only=json-v1) >build/catkin-tests.json 2>build/catkin-tests.err

# The sanitizer tests and the fuzzing, once the background work is done.
wait "$background_pid"
phase "sanitizer builds, tests and fuzzing (after the catkin tests)"
sanitize_ok=1
sanitize_status=0
if [ "$(cat build/sanitize-build.status 2>/dev/null)" != 0 ]; then
  sanitize_ok=0
  tail -n 40 build/sanitize-configure.log build/sanitize-build.log
else
  echo "sanitizer tests: one case a sweep, FLOOR_FEATURES_SWEEP_SEED=$sweep_seed"
  tail -n 15 build/sanitize-tests.log
  sanitize_status=$(cat build/sanitize-tests.status 2>/dev/null || echo 1)
fi
(cd build/sanitize && ctest --show-only=json-v1) >build/sanitize-tests.json 2>build/sanitize-tests.err
grep -E "^fuzz |ERROR|SUMMARY" build/fuzz-tests.log || true

# Every fuzz target (fuzz/<target>_fuzzer.cpp) must have a result.
fuzz_targets=$(for f in fuzz/*_fuzzer.cpp; do basename "$f" _fuzzer.cpp; done)
# The summary also fails each node killed by a signal in the rostests' ROS logs (written after the stamp), said
# near the end because CI shows only the end of the log.
# shellcheck disable=SC2086
/usr/bin/python3 scripts/test_summary.py \
  --catkin "$results" --catkin-tests build/catkin-tests.json \
  --catkin-ctest build/catkin-ctest-unit.xml "$unit_status" --catkin-ctest build/catkin-ctest-rostest.xml "$rostest_status" \
  --catkin-log build/run_tests.log \
  --sanitize build/sanitize/test_results --sanitize-tests build/sanitize-tests.json --sanitize-built $sanitize_ok \
  --sanitize-status "$sanitize_status" --sanitize-log build/sanitize-tests.log \
  --ros-log "$ROS_LOG_DIR" --ros-log-since build/tests_started.stamp \
  --fuzz build/fuzz/test_results --fuzz-targets $fuzz_targets
status=$?
background_times=$(paste -sd, build/background.times 2>/dev/null | sed 's/,/, /g')
echo "test time: $(( $(date +%s) - start )) s (${phases#, }; in the background: ${background_times:-none})"
exit $status
