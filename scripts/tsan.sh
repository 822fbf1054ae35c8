#!/usr/bin/env bash
# ThreadSanitizer run of the nodelets (a manual step, too slow for the test command): builds the
# nodelet library with -fsanitize=thread into build/tsan, and a manager of our own with it (test/tsan/manager.cpp:
# Debian's nodelet binary exports uninstrumented shared_ptr counting, which hid every message's release from
# TSan), starts the scene-player pipeline in it, drives the reconfigure storm and the unload/reload rounds
# of test/rostest/pipeline/faults.cpp at it, stops the manager with SIGINT and prints the ThreadSanitizer reports
# that name this package's code. Needs the test binaries of a normal catkin build:
#   bash scripts/build.sh all tests && bash scripts/tsan.sh   (FLOOR_FEATURES_BUILD picks another build)
# Exits non-zero when a report names floor_features code or the manager does not exit cleanly.
# Symbolize a report's frames with `addr2line -Cfpi -e build/tsan/devel/lib/libfloor_features_nodelets.so ADDR`.
set -uo pipefail
source "$(dirname "$0")/env.sh"
cd "$FLOOR_FEATURES_ROOT"
tsan=build/tsan
tests_devel="$FLOOR_FEATURES_BUILD/devel"
mkdir -p "$tsan"
cmake -S . -B "$tsan" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_DEVEL_PREFIX="$FLOOR_FEATURES_ROOT/$tsan/devel" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATKIN_ENABLE_TESTING=ON \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  >"$tsan/configure.log" 2>&1 || { tail -n 30 "$tsan/configure.log"; exit 1; }
cmake --build "$tsan" -j"${JOBS:-1}" --target floor_features_nodelets >"$tsan/build.log" 2>&1 ||
  { tail -n 30 "$tsan/build.log"; exit 1; }
mkdir -p "$tsan/devel/lib/floor_features"
g++ -std=c++17 -O1 -g -fsanitize=thread -fno-omit-frame-pointer -Wl,--export-dynamic test/tsan/manager.cpp \
  -o "$tsan/devel/lib/floor_features/tsan_manager" -lnodeletlib -lroscpp -lrosconsole -lroscpp_serialization \
  -lrostime -lboost_system -lboost_thread || exit 1
[ -x "$tests_devel/lib/floor_features/rostest_faults" ] || { echo "build the tests first (see above)"; exit 1; }

# shellcheck disable=SC1091
set +u
source "$tsan/devel/setup.bash"
set -u
export ROS_MASTER_URI=http://localhost:${TSAN_MASTER_PORT:-11391}
log="$tsan/manager.log"
cat >"$tsan/storm.launch" <<LAUNCH
<launch>
  <group ns="camera">
    <node pkg="floor_features" type="tsan_manager" name="manager" output="screen"
          launch-prefix="env TSAN_OPTIONS=second_deadlock_stack=1:report_signal_unsafe=0:history_size=4:external_symbolizer_path=$(command -v llvm-symbolizer)"/>
    <node pkg="nodelet" type="nodelet" name="scene_player" args="load floor_features/scene_player manager --no-bond">
      <param name="scene" value="$FLOOR_FEATURES_ROOT/src/sim/scenes/level_floor.yaml"/>
      <param name="rate" value="30"/>
      <param name="frames" value="1"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="floor_calibration" args="load floor_features/floor_calibration manager --no-bond">
      <param name="calibration_file" value=""/>
      <param name="frames" value="10"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="floor_classifier" args="load floor_features/floor_classifier manager --no-bond"/>
  </group>
</launch>
LAUNCH
roslaunch -p "${TSAN_MASTER_PORT:-11391}" "$tsan/storm.launch" >"$log" 2>&1 &
launch_pid=$!
sleep 5
# The storm and the reloads, from the normal build's test node (it only talks to the manager).
"$tests_devel/lib/floor_features/rostest_faults" \
  --gtest_filter='Faults.ClassifyingAtAll:Faults.ReconfigureStormWhileFramesFlow:Faults.ClassifierUnloadedAndReloaded' \
  | tee "$tsan/faults.log" | grep -E "^\[ *(OK|FAILED|PASSED) *\]"
faults=${PIPESTATUS[0]}
kill -INT "$launch_pid"
wait "$launch_pid"
reports=$(grep -c "WARNING: ThreadSanitizer" "$log")
# roscpp, nodelet and boost are not instrumented, so TSan misses their synchronization (shared_ptr counts,
# queue locks) and reports races deep inside them; a report is ours when one of the two accesses has this
# package's code in its top two frames.
ours=$(awk '/WARNING: ThreadSanitizer/{hit=0; top=0}
  /^  (Write|Read|Previous|Atomic)/{top=2; next}
  top > 0 && /^ +#[0-9]/{if ($0 ~ /floor_features/) hit=1; top--}
  /^SUMMARY: ThreadSanitizer/{n += hit}
  END{print n+0}' "$log")
echo "tsan: faults test exit $faults; $reports ThreadSanitizer reports, $ours naming floor_features code (log: $log)"
grep -E "terminate called|lock_error" "$log" && exit 1
[ "$faults" -eq 0 ] && [ "$ours" -eq 0 ]
