#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every gtest, rostest and launch check of the
# catkin package, then the core's gtests again under AddressSanitizer + UndefinedBehaviorSanitizer, and
# prints one summary line "N passed, N failed". Exits non-zero on any failure or error.
set -uo pipefail
source "$(dirname "$0")/env.sh"
cd "$FLOOR_FEATURES_ROOT"
mkdir -p build
start=$(date +%s)

bash scripts/install_dependencies.sh || exit 1
bash scripts/build.sh || exit 1

results="$FLOOR_FEATURES_BUILD/test_results"
rm -rf "$results" build/sanitize/test_results build/fuzz/test_results
cmake --build "$FLOOR_FEATURES_BUILD" -j"${JOBS:-2}" --target tests || exit 1
# catkin's setup scripts read unset variables.
set +u
# shellcheck disable=SC1091
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
# rostests start their own master; one at a time (they share ports and the two cores).
cmake --build "$FLOOR_FEATURES_BUILD" -j1 --target run_tests 2>&1 | tee build/run_tests.log | grep -E "^\[ROSTEST\]|^\[ RUN|FAILED|\[  PASSED|SUMMARY|Error"
run_tests_status=${PIPESTATUS[0]}
# The result files to expect: catkin registers every gtest, rostest, launch check and Python test with ctest.
(cd "$FLOOR_FEATURES_BUILD" && ctest --show-only=json-v1) >build/catkin-tests.json 2>build/catkin-tests.err

# The core's unit tests again, under ASan + UBSan (plain CMake, no ROS).
sanitize_ok=1
cmake -S . -B build/sanitize -DFLOOR_FEATURES_CORE_ONLY=ON -DFLOOR_FEATURES_SANITIZE=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >build/sanitize-configure.log 2>&1 || { cat build/sanitize-configure.log; sanitize_ok=0; }
if [ $sanitize_ok = 1 ]; then
  cmake --build build/sanitize -j"${JOBS:-2}" || sanitize_ok=0
fi
if [ $sanitize_ok = 1 ]; then
  mkdir -p build/sanitize/test_results
  (cd build/sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure --output-junit test_results/ctest-junit.xml -j1) 2>&1 | tee build/sanitize-tests.log | tail -n 15
fi
(cd build/sanitize && ctest --show-only=json-v1) >build/sanitize-tests.json 2>build/sanitize-tests.err

# The libFuzzer targets (fuzz/), FUZZ_SECONDS each; a crash or sanitizer report fails the suite.
bash scripts/fuzz.sh run "${FUZZ_SECONDS:-15}" 2>&1 | tee build/fuzz-tests.log | grep -E "^fuzz |ERROR|SUMMARY" || true

# Every fuzz target (fuzz/<target>_fuzzer.cpp) must have a result.
fuzz_targets=$(for f in fuzz/*_fuzzer.cpp; do basename "$f" _fuzzer.cpp; done)
# shellcheck disable=SC2086
/usr/bin/python3 scripts/test_summary.py \
  --catkin "$results" --catkin-tests build/catkin-tests.json --run-tests-status "$run_tests_status" \
  --sanitize build/sanitize/test_results --sanitize-tests build/sanitize-tests.json --sanitize-built $sanitize_ok \
  --fuzz build/fuzz/test_results --fuzz-targets $fuzz_targets
status=$?
echo "test time: $(( $(date +%s) - start )) s"
exit $status
