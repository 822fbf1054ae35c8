# Sourced by the scripts: the environment ROS tools need on this machine.
# Debian's ROS tools are Python 3 programs that need Debian's python3 (with catkin_pkg and rospkg),
# not another python3 that may come first on PATH.
export PATH="/usr/bin:/bin:$PATH"
FLOOR_FEATURES_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FLOOR_FEATURES_BUILD="${FLOOR_FEATURES_BUILD:-$FLOOR_FEATURES_ROOT/build/catkin}"
export FLOOR_FEATURES_ROOT FLOOR_FEATURES_BUILD
export ROS_HOME="${ROS_HOME:-$FLOOR_FEATURES_ROOT/build/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
