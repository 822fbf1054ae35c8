#!/usr/bin/env bash
# Steady-state latency of the whole pipeline (a benchmark to run and read, not a test): launch/demo.launch at
# 30 Hz, RUNS times for DURATION seconds each, every run with a master of its own. Per run, from the demo's
# summary.json (floor_demo_report, another process, so serialization and TCP are in): p50 / p99 / max of depth
# stamp -> classified grid and depth stamp -> fused map, after the calibration's plane; and the load average. Then,
# for each, in how many runs p99 <= 12 ms and max <= 30 ms (issue 32's targets).
#   scripts/latency_benchmark.sh [SCENE] [RUNS] [DURATION]     (defaults: fig55_four_objects 3 8)
# The scene player renders in the same manager; on a machine shared with builds, read the load beside the figures.
set -euo pipefail
source "$(dirname "$0")/env.sh"
set +u
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
scene="${1:-fig55_four_objects}"
runs="${2:-3}"
duration="${3:-8}"
work="$(mktemp -d /tmp/floor_features_latency.XXXXXX)"
echo "latency benchmark: demo.launch scene:=$scene rate:=30, $runs runs of $duration s (logs in $work)"
for run in $(seq 1 "$runs"); do
  out_dir="$work/run$run"
  mkdir -p "$out_dir"
  port=$((11400 + RANDOM % 500))
  load_before="$(cut -d' ' -f1 /proc/loadavg)"
  ROS_MASTER_URI="http://localhost:$port" roslaunch -p "$port" floor_features demo.launch scene:="$scene" rate:=30 \
    duration:="$duration" out_dir:="$out_dir" >"$out_dir/launch.log" 2>&1 || true
  if [ ! -f "$out_dir/summary.json" ]; then
    echo "run $run: no summary.json (see $out_dir/launch.log)" >&2
    exit 1
  fi
  python3 - "$out_dir/summary.json" "$run" "$load_before" "$(cut -d' ' -f1 /proc/loadavg)" "$work/targets" <<'EOF'
import json, sys
summary = json.load(open(sys.argv[1]))
# Issue 32's targets for a run: p99 <= 12 ms and max <= 30 ms; one line a run and map, read by the summary below.
with open(sys.argv[5], 'a') as targets:
    for name, latency in (('classified', summary['latency_ms']), ('fused', (summary.get('fused') or {}).get('latency_ms'))):
        if latency and latency.get('maps', 0) > 0:
            targets.write('%s %d\n' % (name, latency['p99'] <= 12.0 and latency['max'] <= 30.0))
def line(name, latency):
    if not latency or latency.get('maps', 0) == 0:
        return '%-10s none' % name
    return '%-10s p50 %5.1f ms  p99 %5.1f ms  max %6.1f ms  (%d maps)' % (
        name, latency['median'], latency['p99'], latency['max'], latency['maps'])
fused = summary.get('fused') or {}
print('run %s (load %s -> %s): %s | %s' % (sys.argv[2], sys.argv[3], sys.argv[4],
      line('classified', summary['latency_ms']), line('fused', fused.get('latency_ms'))))
EOF
done
for name in classified fused; do
  met="$(grep -c "^$name 1" "$work/targets" || true)"
  of="$(grep -c "^$name " "$work/targets" || true)"
  [ "$of" -gt 0 ] && echo "$name: p99 <= 12 ms and max <= 30 ms in $met of $of runs"
done
