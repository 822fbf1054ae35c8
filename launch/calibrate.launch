<!-- Calibrate the camera from the floor and save it: point the camera at open, level floor, then
     roslaunch floor_features calibrate.launch   (later: rosservice call /camera/floor_calibration/calibrate) -->
<launch>
  <arg name="camera" default="camera" doc="namespace of the camera and the pipeline"/>
  <arg name="driver" default="floor_features" doc="'floor_features' or 'openni2_camera'"/>
  <arg name="device_id" default="" doc="'' = first device, '#N', a URI, a serial number, or an .oni file"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images"/>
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
      <arg name="depth_frame_id" value="$(arg depth_frame_id)"/>
    </include>
    <include file="$(find floor_features)/launch/includes/pipeline.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
      <arg name="calibration_file" value="$(arg calibration_file)"/>
      <arg name="ignore_saved" value="true"/>
      <arg name="calibration_frames" value="$(arg frames)"/>
      <arg name="classify" value="false"/>
    </include>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find floor_features)/rviz/calibration.rviz"/>
</launch>
