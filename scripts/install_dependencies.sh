#!/usr/bin/env bash
# Installs everything floor_features needs to build, test and demo, from Debian bookworm's own
# ROS 1 packages. Idempotent: packages already present are skipped; apt-get update runs only when
# something is missing. Run as root or through sudo.
#
# On Ubuntu with ROS Noetic use rosdep instead:
#   rosdep install --from-paths . --ignore-src -y
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config clang-format
  # libFuzzer (clang with compiler-rt) for the fuzz targets
  clang-14 libclang-rt-14-dev
  # ROS 1 core, message generation, build tool (catkin) and its Python side
  catkin python3-catkin-pkg python3-rospkg python3-empy ros-core-dev ros-environment
  python3-roslaunch python3-rostest python3-rostopic python3-rosnode python3-rosservice
  python3-rosparam python3-rosbag python3-rosmsg rosbash
  # roswtf (ros-core brings it today; the ros_tools rostest runs it), catkin_find comes with catkin
  python3-roswtf
  # the Python side of every message type the package's topics carry, so rostopic echo/hz, rosbag's Python API
  # and rospy can load them (the C++ headers alone do not)
  python3-diagnostic-msgs python3-nav-msgs python3-sensor-msgs python3-geometry-msgs python3-std-msgs
  python3-visualization-msgs python3-map-msgs python3-std-srvs python3-tf2-msgs python3-rosgraph-msgs
  # nodelets, plugins, parameters, diagnostics, tf
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools python3-nodelet pluginlib-dev libbondcpp-dev
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libdiagnostic-updater-dev libdiagnostic-msgs-dev libstd-srvs-dev ros-std-srvs
  libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev python3-tf2-ros
  libsensor-msgs-dev libnav-msgs-dev libvisualization-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
  libmap-msgs-dev ros-map-msgs
  libcamera-info-manager-dev libimage-transport-dev librosbag-dev librostest-dev
  # point clouds, camera, maths, files
  libpcl-dev libpcl-conversions-dev libopenni2-dev libeigen3-dev libyaml-cpp-dev
  libpng-dev libtiff-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # rviz headless for the screenshot tests
  rviz xvfb xauth libgl1-mesa-dri imagemagick python3-pil
)

if [ ! -r /etc/os-release ]; then
  echo "install_dependencies: cannot read /etc/os-release; this script supports Debian 12 (bookworm)." >&2
  exit 1
fi
. /etc/os-release
if [ "${ID:-}" != "debian" ] || [ "${VERSION_CODENAME:-}" != "bookworm" ]; then
  echo "install_dependencies: this is ${PRETTY_NAME:-an unknown system}; the script installs Debian bookworm's" >&2
  echo "ROS 1 packages only. On Ubuntu with ROS Noetic run: rosdep install --from-paths . --ignore-src -y" >&2
  exit 1
fi

SUDO=""
if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
  else
    echo "install_dependencies: run as root or install sudo." >&2
    exit 1
  fi
fi

missing=()
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#PACKAGES[@]} packages are installed."
  exit 0
fi

echo "install_dependencies: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install_dependencies: done."
