#!/usr/bin/env bash
# Regenerates every picture of the README (doc/images) from the current code; run it after scripts/build.sh
# whenever the output changes, then look at them and commit them.
#   bash scripts/make_pictures.sh               # all of them
#   bash scripts/make_pictures.sh maps fused    # some: maps (the demo's class maps), rviz (the screenshots the
#                                               # rviz rostests take), fused (a fused map beside a single frame)
# Work files go to build/pictures.
set -euo pipefail
# shellcheck disable=SC1091
source "$(dirname "$0")/env.sh"
set +u
# shellcheck disable=SC1091
source "$FLOOR_FEATURES_BUILD/devel/setup.bash"
set -u
images="$FLOOR_FEATURES_ROOT/doc/images"
work="$FLOOR_FEATURES_ROOT/build/pictures"
bin="$FLOOR_FEATURES_BUILD/devel/lib/floor_features"
mkdir -p "$images" "$work"
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(maps rviz fused)

# The class maps of the top of the README: `make demo` on three of the thesis's scenes, its map_colour.png.
make_maps() {
  local scene
  for scene in fig55_four_objects fig56_stairs_top fig59_ramp_up; do
    OUT_DIR="$work/demo_$scene" SCENE="$scene" bash "$FLOOR_FEATURES_ROOT/scripts/run_demo.sh" >"$work/demo_$scene.log" 2>&1 || {
      cat "$work/demo_$scene.log" >&2
      echo "make_pictures: the demo on $scene failed" >&2
      exit 1
    }
    cp "$work/demo_$scene/map_colour.png" "$images/map_$scene.png"
    echo "make_pictures: doc/images/map_$scene.png (demo on $scene)"
  done
}

# The rviz views: the rviz_<view> rostests run Debian's rviz headless on the demo, check the screenshot and keep
# it in $ROS_HOME/floor_features_rviz_<view>.png.
make_rviz() {
  local view shot
  for view in classification calibration; do
    shot="$ROS_HOME/floor_features_rviz_$view.png"
    rm -f "$shot"
    rostest floor_features "rviz_$view.test" >"$work/rviz_$view.log" 2>&1 || {
      tail -40 "$work/rviz_$view.log" >&2
      echo "make_pictures: rostest rviz_$view.test failed (its screenshot is not taken)" >&2
      exit 1
    }
    cp "$shot" "$images/rviz_$view.png"
    echo "make_pictures: doc/images/rviz_$view.png (rostest rviz_$view.test)"
  done
}

# Floor memory: the drive toward stairs going down (stopping with the edge 0.35 m ahead, in the blind zone), fused
# by floor_tool fuse, beside floor_tool classify on its last frame alone; the same window around the robot
# (1 m behind to 3.5 m ahead, 1.5 m to each side), the robot's footprint outlined in white.
make_fused() {
  local dir="$work/fused" drive="$work/fused/drive" last
  rm -rf "$dir"
  mkdir -p "$dir"
  "$bin/floor_sim" drive "$FLOOR_FEATURES_ROOT/src/sim/scenes/drives/stairs_down_approach.yaml" --out "$drive" >"$dir/sim.log"
  "$bin/floor_tool" fuse "$drive/SEQUENCE.csv" --calibration "$drive/calibration.json" \
    --intrinsics "$(cat "$drive/intrinsics.txt")" --map "$dir/fused.yaml" >"$dir/fused.json"
  last=$(tail -n 1 "$drive/SEQUENCE.csv" | cut -d, -f1)
  "$bin/floor_tool" classify "$drive/$last" --calibration "$drive/calibration.json" \
    --intrinsics "$(cat "$drive/intrinsics.txt")" --map "$dir/single.yaml" >"$dir/single.json"
  /usr/bin/python3 - "$drive/SEQUENCE.csv" "$dir/fused.yaml" "$dir/single.yaml" "$images/fused_vs_single_stairs.png" <<'EOF'
import csv
import sys

import yaml
from PIL import Image, ImageDraw

sequence, fused_yaml, single_yaml, out = sys.argv[1:]
with open(sequence) as f:
    last = list(csv.DictReader(f))[-1]
x_r, y_r, yaw = float(last['x']), float(last['y']), float(last['yaw'])
if abs(yaw) > 1e-6:
    sys.exit('make_pictures: the drive must end heading along odom x (yaw %g)' % yaw)
BEHIND, AHEAD, SIDE, SCALE = 1.0, 3.5, 1.5, 2  # window around base_footprint [m]; pixels per cell
UNKNOWN = (0, 0, 110)  # floorClassColour(unknown), src/common/types.cpp


def window(map_yaml, dx, dy):
    """The map's colour image cut to the window; (dx, dy) = the robot's position in the map's frame."""
    with open(map_yaml) as f:
        info = yaml.safe_load(f)
    image = Image.open(map_yaml.rsplit('/', 1)[0] + '/' + info['colour_image']).convert('RGB')
    res, (ox, oy) = info['resolution'], info['origin'][:2]
    top = oy + image.height * res  # row 0 is the +y edge (map_server)
    cols, rows = int(round((BEHIND + AHEAD) / res)), int(round(2 * SIDE / res))
    canvas = Image.new('RGB', (cols, rows), UNKNOWN)
    left, upper = int(round((dx - BEHIND - ox) / res)), int(round((top - (dy + SIDE)) / res))
    canvas.paste(image, (-left, -upper))
    canvas = canvas.resize((cols * SCALE, rows * SCALE), Image.NEAREST)
    px = lambda x, y: ((x + BEHIND) / res * SCALE, (SIDE - y) / res * SCALE)  # base_footprint -> pixel
    ImageDraw.Draw(canvas).rectangle([px(-0.8, 0.35), px(0.3, -0.35)], outline=(255, 255, 255), width=2)
    return canvas


fused, single = window(fused_yaml, x_r, y_r), window(single_yaml, 0.0, 0.0)
gap = 8
picture = Image.new('RGB', (fused.width + gap + single.width, fused.height), (255, 255, 255))
picture.paste(fused, (0, 0))
picture.paste(single, (fused.width + gap, 0))
picture.save(out)
EOF
  echo "make_pictures: doc/images/fused_vs_single_stairs.png (floor_tool fuse vs. classify, stairs_down_approach)"
}

for part in "${parts[@]}"; do
  case "$part" in
    maps) make_maps ;;
    rviz) make_rviz ;;
    fused) make_fused ;;
    *)
      echo "make_pictures: unknown part '$part' (maps, rviz, fused)" >&2
      exit 2
      ;;
  esac
done
