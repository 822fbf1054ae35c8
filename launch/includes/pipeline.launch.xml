<!-- Calibration and classifier nodelets in the manager, reading depth/image_raw + depth/camera_info
     (or an organized cloud on `points` with input:=cloud) in the camera namespace. -->
<launch>
  <arg name="manager" doc="nodelet manager to load into"/>
  <arg name="input" default="depth" doc="'depth' (depth/image_raw + depth/camera_info) or 'cloud' (organized PointCloud2 on points)"/>
  <arg name="base_frame" default="base_footprint" doc="robot frame: z up, origin on the floor"/>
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

  <node pkg="nodelet" type="nodelet" name="floor_calibration"
        args="load floor_features/floor_calibration $(arg manager) --no-bond" output="screen">
    <param name="input" value="$(arg input)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="calibration_file" value="$(arg calibration_file)"/>
    <param name="ignore_saved" value="$(arg ignore_saved)"/>
    <param name="save_calibration" value="$(arg save_calibration)"/>
    <param name="frames" value="$(arg calibration_frames)"/>
    <param name="camera_x" value="$(arg camera_x)"/>
    <param name="camera_y" value="$(arg camera_y)"/>
    <param name="camera_yaw" value="$(arg camera_yaw)"/>
  </node>
  <node if="$(arg classify)" pkg="nodelet" type="nodelet" name="floor_classifier"
        args="load floor_features/floor_classifier $(arg manager) --no-bond" output="screen">
    <param name="input" value="$(arg input)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <!-- the calibration's latched plane with its measured noise model (sensor_profile measured) -->
    <remap from="plane" to="floor_calibration/plane"/>
  </node>
  <node if="$(eval classify and mapper)" pkg="nodelet" type="nodelet" name="floor_mapper"
        args="load floor_features/floor_mapper $(arg manager) --no-bond" output="screen">
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <rosparam param="grids">[floor_classifier/grid_map]</rosparam>
  </node>
</launch>
