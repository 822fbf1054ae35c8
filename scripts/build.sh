#!/usr/bin/env bash
# Configures and builds the catkin package into build/catkin (devel space build/catkin/devel).
set -euo pipefail
source "$(dirname "$0")/env.sh"
jobs="${JOBS:-2}"
mkdir -p "$FLOOR_FEATURES_ROOT/build"
cmake -S "$FLOOR_FEATURES_ROOT" -B "$FLOOR_FEATURES_BUILD" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_DEVEL_PREFIX="$FLOOR_FEATURES_BUILD/devel" \
  -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-RelWithDebInfo}" >"$FLOOR_FEATURES_ROOT/build/cmake-configure.log" 2>&1 || {
  cat "$FLOOR_FEATURES_ROOT/build/cmake-configure.log" >&2
  exit 1
}
cmake --build "$FLOOR_FEATURES_BUILD" -j"$jobs" -- "${@}"
