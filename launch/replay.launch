<!-- Replay a bag of depth/image_raw + depth/camera_info (recorded from the camera namespace) through the
     pipeline:  roslaunch floor_features replay.launch bag:=/path/to/frames.bag -->
<launch>
  <arg name="bag" doc="bag with /camera/depth/image_raw and /camera/depth/camera_info"/>
  <arg name="camera" default="camera" doc="namespace the bag's topics are in"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="loop" default="true" doc="play the bag in a loop"/>
  <arg name="calibration_file" default="$(env HOME)/.ros/floor_features/calibration.yaml" doc="saved floor calibration"/>
  <arg name="ignore_saved" default="false" doc="calibrate from the bag even when calibration_file exists"/>
  <arg name="rviz" default="false" doc="start rviz with the classification view"/>

  <param name="use_sim_time" value="true"/>
  <node if="$(arg loop)" pkg="rosbag" type="play" name="player" args="--clock --loop --rate $(arg rate) $(arg bag)" output="screen"/>
  <node unless="$(arg loop)" pkg="rosbag" type="play" name="player" args="--clock --rate $(arg rate) $(arg bag)" output="screen"/>
  <group ns="$(arg camera)">
    <include file="$(find floor_features)/launch/includes/manager.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
    </include>
    <include file="$(find floor_features)/launch/includes/pipeline.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
      <arg name="calibration_file" value="$(arg calibration_file)"/>
      <arg name="ignore_saved" value="$(arg ignore_saved)"/>
    </include>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find floor_features)/rviz/classification.rviz"/>
</launch>
