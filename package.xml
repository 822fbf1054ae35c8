<?xml version="1.0"?>
<package format="3">
  <name>floor_features</name>
  <version>0.1.0</version>
  <description>
    Floor features for smart wheelchairs: a tilted depth camera (Kinect, PrimeSense, Xtion through OpenNI2)
    calibrates itself from the floor (pitch, roll, height) and classifies a grid in front of the robot as
    level floor, ramp, bump, obstacle or unknown at the camera's frame rate, in a zero-copy nodelet pipeline.
    After S. Cockrell, "Using the Xbox Kinect to detect features of the floor surface", CWRU 2013.
  </description>
  <maintainer email="floor-features@example.org">floor_features developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>camera_info_manager</depend>
  <depend>image_transport</depend>
  <depend>rosbag</depend>
  <depend>eigen</depend>
  <depend>libpcl-all-dev</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <depend>libpng-dev</depend>
  <depend>libtiff-dev</depend>
  <depend>libopenni2-dev</depend>

  <exec_depend>rosbash</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>google-mock</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostopic</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
