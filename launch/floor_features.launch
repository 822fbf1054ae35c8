<!-- On the robot: manager, depth camera, calibration, classifier, floor mapper (all nodelets, zero copy).
     The mapper needs the robot's odometry as tf odom -> base_footprint (mapper:=false without one).
     roslaunch floor_features floor_features.launch [driver:=openni2_camera] [rviz:=true] -->
<launch>
  <arg name="camera" default="camera" doc="namespace of the camera and the pipeline"/>
  <arg name="driver" default="floor_features" doc="'floor_features' (own OpenNI2 nodelet) or 'openni2_camera' (ros-drivers' nodelet)"/>
  <arg name="device_id" default="" doc="'' = first device, '#N', a URI, a serial number, or an .oni file"/>
  <arg name="depth_mode" default="640x480@30" doc="depth stream mode WIDTHxHEIGHT@FPS"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images"/>
  <arg name="camera_info_url" default="" doc="camera calibration URL; '' = intrinsics from the field of view"/>
  <arg name="calibration_file" default="$(env HOME)/.ros/floor_features/calibration.yaml" doc="saved floor calibration"/>
  <arg name="ignore_saved" default="false" doc="calibrate at start-up even when calibration_file exists"/>
  <arg name="camera_x" default="0.0" doc="optical centre ahead of base_footprint's origin [m]"/>
  <arg name="camera_y" default="0.0" doc="optical centre left of base_footprint's origin [m]"/>
  <arg name="camera_yaw" default="0.0" doc="optical axis yaw relative to base_footprint's x axis [rad]"/>
  <arg name="mapper" default="true" doc="fuse the grids into a floor map in odom (needs tf odom -> base_footprint)"/>
  <arg name="odom_frame" default="odom" doc="the mapper's fixed frame"/>
  <arg name="rviz" default="false" doc="start rviz with the classification view"/>

  <group ns="$(arg camera)">
    <include file="$(find floor_features)/launch/includes/manager.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
    </include>
    <include file="$(find floor_features)/launch/includes/camera.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
      <arg name="driver" value="$(arg driver)"/>
      <arg name="device_id" value="$(arg device_id)"/>
      <arg name="depth_mode" value="$(arg depth_mode)"/>
      <arg name="depth_frame_id" value="$(arg depth_frame_id)"/>
      <arg name="camera_info_url" value="$(arg camera_info_url)"/>
    </include>
    <include file="$(find floor_features)/launch/includes/pipeline.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
      <arg name="calibration_file" value="$(arg calibration_file)"/>
      <arg name="ignore_saved" value="$(arg ignore_saved)"/>
      <arg name="camera_x" value="$(arg camera_x)"/>
      <arg name="camera_y" value="$(arg camera_y)"/>
      <arg name="camera_yaw" value="$(arg camera_yaw)"/>
      <arg name="mapper" value="$(arg mapper)"/>
      <arg name="odom_frame" value="$(arg odom_frame)"/>
    </include>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find floor_features)/rviz/classification.rviz"/>
</launch>
