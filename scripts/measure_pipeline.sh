#!/usr/bin/env bash
# Runs launch/demo.launch (report:=false) and measures it for DURATION seconds (default 60) at 30 Hz with
# scripts/measure_pipeline.py, then stops the launch.
# usage: FLOOR_FEATURES_BUILD=... scripts/measure_pipeline.sh [SCENE] [DURATION]
set -euo pipefail
source "$(dirname "$0")/env.sh"
set +u
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
scene="${1:-fig55_four_objects}"
duration="${2:-60}"
out_dir="$(mktemp -d /tmp/floor_features_measure.XXXXXX)"
port=$((11400 + RANDOM % 500))
export ROS_MASTER_URI="http://localhost:$port"
roslaunch -p "$port" floor_features demo.launch report:=false scene:="$scene" rate:=30 out_dir:="$out_dir" \
  >"$out_dir/launch.log" 2>&1 &
launch_pid=$!
trap 'kill -INT "$launch_pid" 2>/dev/null; wait "$launch_pid" 2>/dev/null || true' EXIT
python3 "$(dirname "$0")/measure_pipeline.py" --duration "$duration" --rate 30
