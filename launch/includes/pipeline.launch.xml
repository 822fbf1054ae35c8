<!-- Calibration and classifier nodelets in the manager, reading depth/image_raw + depth/camera_info in the camera
     namespace (or what depth_topic and info_topic name), or an organized cloud on `points` (points_topic) with
     input:=cloud. A wrong input, sensor_profile or image_transport name stops the launch with an error naming it. -->
<launch>
  <arg name="manager" doc="nodelet manager to load into"/>
  <arg name="input" default="depth" doc="'depth' (depth_topic + info_topic) or 'cloud' (organized PointCloud2 on points_topic)"/>
  <arg name="depth_topic" default="depth/image_raw" doc="depth images (16UC1 mm or 32FC1 m), relative to the camera namespace or absolute"/>
  <arg name="info_topic" default="depth/camera_info" doc="the depth images' camera_info"/>
  <arg name="points_topic" default="points" doc="organized PointCloud2 in the optical frame (input:=cloud)"/>
  <arg name="image_transport" default="raw" doc="depth images' transport: raw (zero copy in the manager) or an installed plugin, e.g. compressedDepth"/>
  <arg name="sensor_profile" default="auto" doc="the classifier's depth noise model: auto (the calibration's measured one, else kinect_v1), kinect_v1, realsense_d4xx, tof, measured (the calibration's), custom"/>
  <arg name="base_frame" default="base_footprint" doc="robot frame: z up, origin on the floor"/>
  <arg name="camera_parent_frame" default="" doc="the calibration publishes base_frame -> this frame (a parent of the optical frame in the driver's tf); '' = the parent tf knows, else the optical frame"/>
  <arg name="calibration_file" default="$(env HOME)/.ros/floor_features/calibration.yaml" doc="saved calibration: loaded at start-up, written after each calibration"/>
  <arg name="ignore_saved" default="false" doc="calibrate at start-up even when calibration_file exists"/>
  <arg name="save_calibration" default="true" doc="write each new calibration to calibration_file (false: read only)"/>
  <arg name="calibration_frames" default="10" doc="frames accumulated per calibration"/>
  <arg name="camera_x" default="0.0" doc="optical centre ahead of base_footprint's origin [m]"/>
  <arg name="camera_y" default="0.0" doc="optical centre left of base_footprint's origin [m]"/>
  <arg name="camera_yaw" default="0.0" doc="optical axis yaw relative to base_footprint's x axis [rad]"/>
  <arg name="classify" default="true" doc="load the classifier (false: calibration only)"/>
  <arg name="mapper" default="false" doc="load the floor mapper: the classifier's grids fused in odom (needs tf odom -> base_footprint)"/>
  <arg name="odom_frame" default="odom" doc="the mapper's fixed frame (REP 105)"/>

  <!-- Names checked here, so a typo stops the launch with the name and the choices instead of a quiet pipeline.
       roslaunch has no error tag: a failing $(eval) (a lookup of the message in an empty dict) reports the message. -->
  <arg name="inputs" value="depth cloud"/>
  <arg name="input_error" value="input:=$(arg input) is unknown; the inputs are: depth, cloud"/>
  <arg if="$(eval input not in inputs.split())" name="input_check" value="$(eval dict()[input_error])"/>
  <!-- in the order of cfg/Classifier.cfg's sensor_profile enum: the parameter is its number -->
  <arg name="sensor_profiles" value="kinect_v1 realsense_d4xx tof measured custom auto"/>
  <arg name="sensor_profile_error" value="sensor_profile:=$(arg sensor_profile) is unknown; the profiles are: kinect_v1, realsense_d4xx, tof, measured, custom, auto"/>
  <arg if="$(eval sensor_profile not in sensor_profiles.split())" name="sensor_profile_check" value="$(eval dict()[sensor_profile_error])"/>
  <arg name="sensor_profile_number" value="$(eval sensor_profiles.split().index(sensor_profile))"/>

  <node pkg="nodelet" type="nodelet" name="floor_calibration"
        args="load floor_features/floor_calibration $(arg manager) --no-bond" output="screen">
    <param name="input" value="$(arg input)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="camera_parent_frame" value="$(arg camera_parent_frame)"/>
    <param name="calibration_file" value="$(arg calibration_file)"/>
    <param name="ignore_saved" value="$(arg ignore_saved)"/>
    <param name="save_calibration" value="$(arg save_calibration)"/>
    <param name="frames" value="$(arg calibration_frames)"/>
    <param name="camera_x" value="$(arg camera_x)"/>
    <param name="camera_y" value="$(arg camera_y)"/>
    <param name="camera_yaw" value="$(arg camera_yaw)"/>
    <remap from="depth/image_raw" to="$(arg depth_topic)"/>
    <remap from="depth/camera_info" to="$(arg info_topic)"/>
    <remap from="points" to="$(arg points_topic)"/>
  </node>
  <node if="$(arg classify)" pkg="nodelet" type="nodelet" name="floor_classifier"
        args="load floor_features/floor_classifier $(arg manager) --no-bond" output="screen">
    <param name="input" value="$(arg input)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="sensor_profile" value="$(arg sensor_profile_number)"/>
    <remap from="depth/image_raw" to="$(arg depth_topic)"/>
    <remap from="depth/camera_info" to="$(arg info_topic)"/>
    <remap from="points" to="$(arg points_topic)"/>
    <!-- the calibration's latched plane with its measured noise model (sensor_profile auto and measured) -->
    <remap from="plane" to="floor_calibration/plane"/>
  </node>
  <node if="$(eval classify and mapper)" pkg="nodelet" type="nodelet" name="floor_mapper"
        args="load floor_features/floor_mapper $(arg manager) --no-bond" output="screen">
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <rosparam param="grids">[floor_classifier/grid_map]</rosparam>
  </node>
</launch>
