#!/usr/bin/env bash
# Configures and builds the catkin package into build/catkin (devel space build/catkin/devel).
set -euo pipefail
source "$(dirname "$0")/env.sh"
jobs="${JOBS:-2}"
mkdir -p "$FLOOR_FEATURES_ROOT/build"
# catkin writes the environment of its tests (catkin_generated/setup_cached.sh, which every test runs in) at
# configure time, with the devel space's Python directory only if it exists then. On a fresh clone it does not yet
# (the build makes it), and every Python test node then fails to import this package's messages. So make it first.
mkdir -p "$FLOOR_FEATURES_BUILD/devel/lib/python3/dist-packages"
cmake -S "$FLOOR_FEATURES_ROOT" -B "$FLOOR_FEATURES_BUILD" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_DEVEL_PREFIX="$FLOOR_FEATURES_BUILD/devel" \
  -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-RelWithDebInfo}" >"$FLOOR_FEATURES_ROOT/build/cmake-configure.log" 2>&1 || {
  cat "$FLOOR_FEATURES_ROOT/build/cmake-configure.log" >&2
  exit 1
}
cmake --build "$FLOOR_FEATURES_BUILD" -j"$jobs" -- "${@}"
