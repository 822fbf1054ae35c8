#!/usr/bin/env bash
# The main job on its embedded input: a simulator scene streamed at 30 Hz through the real nodelet pipeline
# (calibration, classifier) in one manager; writes the calibration, the class map and a summary.
#   SCENE=fig56_stairs_top DURATION=10 bash scripts/run_demo.sh
set -euo pipefail
source "$(dirname "$0")/env.sh"
# shellcheck disable=SC1091
set +u
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
out_dir="${OUT_DIR:-$FLOOR_FEATURES_ROOT/build/demo}"
mkdir -p "$out_dir"
rm -f "$out_dir"/map*.png "$out_dir"/*.json "$out_dir"/*.yaml
echo "demo: scene ${SCENE:-fig55_four_objects}, results in $out_dir"
roslaunch --screen floor_features demo.launch scene:="${SCENE:-fig55_four_objects}" duration:="${DURATION:-10}" \
  out_dir:="$out_dir" 2>&1 | grep -vE "^\s*$|process\[|killing on exit|Loading nodelet|Unloading nodelet|waitForService|logging to|Checking log|started roslaunch|^SUMMARY|^=+|^PARAMETERS|^ \* |^NODES|^  /|^auto-starting|^setting /run_id|^process has finished|^log file|^Initiating shutdown|^shutting down|^\.\.\. shutting|^done$|ROS_MASTER_URI|^core service|REQUIRED process" || true
test -f "$out_dir/summary.json" || { echo "demo: no summary was written (see the log above)" >&2; exit 1; }
echo "demo: done. Open $out_dir/map_colour.png to see the classified floor."
