<!-- The depth camera driver as a nodelet in the manager: this package's own OpenNI2 nodelet, or
     openni2_camera/OpenNI2DriverNodelet where that package is installed (Ubuntu + ROS Noetic). Both publish
     depth/image_raw (16UC1, mm) and depth/camera_info in the camera's namespace. driver:=none starts no camera:
     another driver publishes (the pipeline's depth_topic and info_topic name its topics). Any other name stops the
     launch with an error that names it and the drivers. -->
<launch>
  <arg name="manager" doc="nodelet manager to load into"/>
  <arg name="driver" default="floor_features" doc="'floor_features' (floor_features/openni2_camera), 'openni2_camera' (openni2_camera/OpenNI2DriverNodelet) or 'none' (another driver publishes)"/>
  <arg name="device_id" default="" doc="'' = first device, '#N' = N-th device, a URI, a serial number, or an .oni file"/>
  <arg name="depth_mode" default="640x480@30" doc="depth stream mode WIDTHxHEIGHT@FPS (floor_features driver)"/>
  <arg name="depth_frame_id" default="camera_depth_optical_frame" doc="frame_id of the depth images"/>
  <arg name="camera_info_url" default="" doc="camera calibration (camera_info_manager URL); '' = from the field of view"/>

  <!-- roslaunch has no error tag: a failing $(eval) (a lookup of the message in an empty dict) reports the message. -->
  <arg name="drivers" value="floor_features openni2_camera none"/>
  <arg name="driver_error" value="driver:=$(arg driver) is unknown; the drivers are floor_features, openni2_camera and none (none: another driver publishes, on depth_topic and info_topic)"/>
  <arg if="$(eval driver not in drivers.split())" name="driver_check" value="$(eval dict()[driver_error])"/>

  <node if="$(eval driver == 'floor_features')" pkg="nodelet" type="nodelet" name="driver"
        args="load floor_features/openni2_camera $(arg manager) --no-bond" output="screen">
    <param name="device_id" value="$(arg device_id)"/>
    <param name="depth_mode" value="$(arg depth_mode)"/>
    <param name="depth_frame_id" value="$(arg depth_frame_id)"/>
    <param name="camera_info_url" value="$(arg camera_info_url)"/>
  </node>
  <node if="$(eval driver == 'openni2_camera')" pkg="nodelet" type="nodelet" name="driver"
        args="load openni2_camera/OpenNI2DriverNodelet $(arg manager) --no-bond" output="screen">
    <param name="device_id" value="$(eval device_id if device_id else '#1')"/>
    <param name="depth_frame_id" value="$(arg depth_frame_id)"/>
    <param name="depth_camera_info_url" value="$(arg camera_info_url)"/>
    <param name="rgb_frame_id" value="camera_rgb_optical_frame"/>
  </node>
</launch>
