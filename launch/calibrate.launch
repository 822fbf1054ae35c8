<!-- Calibrate the camera from the floor and save it: point the camera at open, level floor, then
     roslaunch floor_features calibrate.launch   (later: rosservice call /camera/floor_calibration/calibrate)
     Any other driver: driver:=none with its depth_topic and info_topic (see floor_features.launch). -->
<launch>
  <arg name="camera" default="camera" doc="namespace of the camera and the pipeline"/>
  <arg name="driver" default="floor_features" doc="'floor_features', 'openni2_camera' or 'none' (another driver publishes depth_topic and info_topic)"/>
  <arg name="device_id" default="" doc="'' = first device, '#N', a URI, a serial number, or an .oni file"/>
  <arg name="depth_mode" default="640x480@30" doc="depth stream mode WIDTHxHEIGHT@FPS"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images (the floor_features and openni2_camera drivers)"/>
  <arg name="camera_info_url" default="" doc="camera calibration URL; '' = intrinsics from the field of view"/>
  <arg name="input" default="depth" doc="'depth' (depth_topic + info_topic) or 'cloud' (organized PointCloud2 on points_topic)"/>
  <arg name="depth_topic" default="depth/image_raw" doc="depth images (16UC1 mm or 32FC1 m), relative to the camera namespace or absolute"/>
  <arg name="info_topic" default="depth/camera_info" doc="the depth images' camera_info"/>
  <arg name="points_topic" default="points" doc="organized PointCloud2 in the optical frame (input:=cloud)"/>
  <arg name="image_transport" default="raw" doc="depth images' transport: raw (zero copy) or an installed plugin, e.g. compressedDepth"/>
  <arg name="base_frame" default="base_footprint" doc="robot frame: z up, origin on the floor"/>
  <arg name="camera_parent_frame" default="" doc="the calibration publishes base_frame -> this frame (the top of the driver's tf chain, e.g. camera_link); '' = the parent tf knows, else the optical frame"/>
  <arg name="calibration_file" default="$(env HOME)/.ros/floor_features/calibration.yaml" doc="where the calibration is written"/>
  <arg name="frames" default="30" doc="frames accumulated for the calibration"/>
  <arg name="rviz" default="false" doc="start rviz with the calibration view"/>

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
      <arg name="base_frame" value="$(arg base_frame)"/>
      <arg name="camera_parent_frame" value="$(arg camera_parent_frame)"/>
      <arg name="calibration_file" value="$(arg calibration_file)"/>
      <arg name="ignore_saved" value="true"/>
      <arg name="calibration_frames" value="$(arg frames)"/>
      <arg name="classify" value="false"/>
    </include>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find floor_features)/rviz/calibration.rviz"/>
</launch>
