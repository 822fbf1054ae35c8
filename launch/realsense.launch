<!-- An Intel RealSense D4xx through realsense2_camera: the pipeline with driver:=none on the topics and frames that
     realsense2_camera's rs_camera.launch uses by default (namespace camera, depth/image_rect_raw 16UC1 mm and
     depth/camera_info, frame camera_depth_optical_frame under camera_link -> camera_depth_frame), the D4xx noise
     model, and the calibration's transform to the top of the driver's tf chain (camera_link).
     With the driver started elsewhere:  roslaunch realsense2_camera rs_camera.launch  then
       roslaunch floor_features realsense.launch
     or both in one manager (zero copy; needs realsense2_camera installed):
       roslaunch floor_features realsense.launch start_driver:=true -->
<launch>
  <arg name="camera" default="camera" doc="realsense2_camera's camera (namespace and tf prefix)"/>
  <arg name="start_driver" default="false" doc="also start realsense2_camera's rs_camera.launch, its nodelet in this pipeline's manager"/>
  <arg name="serial_no" default="" doc="start_driver: the camera's serial number; '' = the first one"/>
  <arg name="depth_topic" default="depth/image_rect_raw" doc="realsense2_camera's depth images (16UC1 mm), in the camera namespace"/>
  <arg name="info_topic" default="depth/camera_info" doc="their camera_info"/>
  <arg name="image_transport" default="raw" doc="depth images' transport: raw (zero copy) or an installed plugin, e.g. compressedDepth"/>
  <arg name="sensor_profile" default="auto" doc="depth noise model: auto (the calibration's measured one, else kinect_v1), realsense_d4xx, measured, kinect_v1, tof, custom"/>
  <arg name="camera_parent_frame" default="" doc="'' = the calibration attaches base_frame to the top of the camera frame's tf chain (camera_link with realsense2_camera), whichever comes first; or a frame of that chain"/>
  <arg name="base_frame" default="base_footprint" doc="robot frame: z up, origin on the floor"/>
  <arg name="calibration_file" default="$(env HOME)/.ros/floor_features/calibration.yaml" doc="saved floor calibration"/>
  <arg name="ignore_saved" default="false" doc="calibrate at start-up even when calibration_file exists"/>
  <arg name="camera_x" default="0.0" doc="optical centre ahead of base_footprint's origin [m]"/>
  <arg name="camera_y" default="0.0" doc="optical centre left of base_footprint's origin [m]"/>
  <arg name="camera_yaw" default="0.0" doc="optical axis yaw relative to base_footprint's x axis [rad]"/>
  <arg name="mapper" default="true" doc="fuse the grids into a floor map in odom (needs tf odom -> base_footprint)"/>
  <arg name="odom_frame" default="odom" doc="the mapper's fixed frame"/>
  <arg name="rviz" default="false" doc="start rviz with the classification view"/>

  <include file="$(find floor_features)/launch/floor_features.launch">
    <arg name="camera" value="$(arg camera)"/>
    <arg name="driver" value="none"/>
    <arg name="depth_topic" value="$(arg depth_topic)"/>
    <arg name="info_topic" value="$(arg info_topic)"/>
    <arg name="image_transport" value="$(arg image_transport)"/>
    <arg name="sensor_profile" value="$(arg sensor_profile)"/>
    <arg name="camera_parent_frame" value="$(arg camera_parent_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="calibration_file" value="$(arg calibration_file)"/>
    <arg name="ignore_saved" value="$(arg ignore_saved)"/>
    <arg name="camera_x" value="$(arg camera_x)"/>
    <arg name="camera_y" value="$(arg camera_y)"/>
    <arg name="camera_yaw" value="$(arg camera_yaw)"/>
    <arg name="mapper" value="$(arg mapper)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <!-- rs_camera.launch makes its own namespace $(arg camera); its nodelet joins floor_features.launch's manager there -->
  <include if="$(arg start_driver)" file="$(find realsense2_camera)/launch/rs_camera.launch">
    <arg name="camera" value="$(arg camera)"/>
    <arg name="serial_no" value="$(arg serial_no)"/>
    <arg name="external_manager" value="true"/>
    <arg name="manager" value="floor_features_manager"/>
  </include>
</launch>
