<!-- On the robot: manager, depth camera, calibration, classifier, floor mapper (all nodelets, zero copy).
     The mapper needs the robot's odometry as tf odom -> base_footprint (mapper:=false without one).
     roslaunch floor_features floor_features.launch [driver:=openni2_camera] [rviz:=true]
     Any other driver: start it yourself and name its topics, e.g.
     roslaunch floor_features floor_features.launch driver:=none depth_topic:=depth/image_rect_raw sensor_profile:=tof
     (launch/realsense.launch does this for realsense2_camera). -->
<launch>
  <arg name="camera" default="camera" doc="namespace of the camera and the pipeline"/>
  <arg name="driver" default="floor_features" doc="'floor_features' (own OpenNI2 nodelet), 'openni2_camera' (ros-drivers' nodelet) or 'none' (another driver publishes depth_topic and info_topic)"/>
  <arg name="device_id" default="" doc="'' = first device, '#N', a URI, a serial number, or an .oni file"/>
  <arg name="depth_mode" default="640x480@30" doc="depth stream mode WIDTHxHEIGHT@FPS"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images (the floor_features and openni2_camera drivers)"/>
  <arg name="camera_info_url" default="" doc="camera calibration URL; '' = intrinsics from the field of view"/>
  <arg name="input" default="depth" doc="'depth' (depth_topic + info_topic) or 'cloud' (organized PointCloud2 on points_topic, e.g. from depth_image_proc or a driver's ordered cloud)"/>
  <arg name="depth_topic" default="depth/image_raw" doc="depth images (16UC1 mm or 32FC1 m), relative to the camera namespace or absolute"/>
  <arg name="info_topic" default="depth/camera_info" doc="the depth images' camera_info"/>
  <arg name="points_topic" default="points" doc="organized PointCloud2 in the optical frame (input:=cloud)"/>
  <arg name="image_transport" default="raw" doc="depth images' transport: raw (zero copy) or an installed plugin, e.g. compressedDepth"/>
  <arg name="sensor_profile" default="auto" doc="depth noise model: auto (the calibration's measured one, else kinect_v1), kinect_v1, realsense_d4xx, tof, measured (the calibration's), custom"/>
  <arg name="base_frame" default="base_footprint" doc="robot frame: z up, origin on the floor"/>
  <arg name="camera_parent_frame" default="" doc="the calibration publishes base_frame -> this frame (the top of the driver's tf chain, e.g. camera_link); '' = the parent tf knows, else the optical frame"/>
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
      <arg name="input" value="$(arg input)"/>
      <arg name="depth_topic" value="$(arg depth_topic)"/>
      <arg name="info_topic" value="$(arg info_topic)"/>
      <arg name="points_topic" value="$(arg points_topic)"/>
      <arg name="image_transport" value="$(arg image_transport)"/>
      <arg name="sensor_profile" value="$(arg sensor_profile)"/>
      <arg name="base_frame" value="$(arg base_frame)"/>
      <arg name="camera_parent_frame" value="$(arg camera_parent_frame)"/>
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
