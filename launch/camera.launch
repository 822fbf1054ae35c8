<!-- The OpenNI2 camera nodelet alone, in its own manager (see floor_features.launch for the pipeline). -->
<launch>
  <arg name="device_id" default="" doc="'' = first device, '#N' = N-th device, a URI, a serial number, or an .oni file"/>
  <arg name="depth_mode" default="640x480@30" doc="depth stream mode WIDTHxHEIGHT@FPS"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images"/>
  <arg name="camera_info_url" default="" doc="camera calibration file (camera_info_manager URL); '' = from the field of view"/>
  <arg name="manager" default="camera_manager" doc="name of the nodelet manager to start"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="camera" args="load floor_features/openni2_camera $(arg manager) --no-bond"
        output="screen">
    <param name="device_id" value="$(arg device_id)"/>
    <param name="depth_mode" value="$(arg depth_mode)"/>
    <param name="depth_frame_id" value="$(arg depth_frame_id)"/>
    <param name="camera_info_url" value="$(arg camera_info_url)"/>
  </node>
</launch>
