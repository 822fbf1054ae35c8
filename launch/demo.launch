<!-- The demo: no hardware. A simulator scene is streamed at 30 Hz through the real pipeline (calibration,
     classifier) in one manager; floor_demo_report writes the calibration, the class map and a summary to
     out_dir after `duration` seconds and ends the launch.
     roslaunch floor_features demo.launch [scene:=fig56_stairs_top] [rviz:=true] [scene:=imu/level_floor_imu imu:=true] -->
<launch>
  <arg name="scene" default="fig55_four_objects" doc="a scene of src/sim/scenes (name without .yaml)"/>
  <arg name="scene_file" default="$(find floor_features)/src/sim/scenes/$(arg scene).yaml" doc="or any scene file"/>
  <arg name="rate" default="30" doc="frames per second the scene is played at [Hz]"/>
  <arg name="duration" default="10" doc="seconds to watch the pipeline after the first map [s]"/>
  <arg name="out_dir" default="$(env PWD)/floor_features_demo" doc="where the report is written"/>
  <arg name="rviz" default="false" doc="start rviz with the classification view"/>
  <arg name="report" default="true" doc="write the report and stop after duration (false: run until stopped)"/>
  <arg name="mapper" default="true" doc="fuse the grids into the floor map in odom (the scene player's odometry)"/>
  <arg name="imu" default="false" doc="the scene's accelerometer on camera/imu (scenes in src/sim/scenes/imu/)"/>

  <group ns="camera">
    <include file="$(find floor_features)/launch/includes/manager.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
    </include>
    <node pkg="nodelet" type="nodelet" name="scene_player"
          args="load floor_features/scene_player floor_features_manager --no-bond" output="screen">
      <param name="scene" value="$(arg scene_file)"/>
      <param name="rate" value="$(arg rate)"/>
      <!-- the robot's odometry for the mapper: a drive's, or standing still -->
      <param name="still_odometry" value="$(arg mapper)"/>
      <param name="imu" value="$(arg imu)"/>
    </node>
    <include file="$(find floor_features)/launch/includes/pipeline.launch.xml">
      <arg name="manager" value="floor_features_manager"/>
      <arg name="calibration_file" value="$(arg out_dir)/calibration.yaml"/>
      <arg name="ignore_saved" value="true"/>
      <arg name="mapper" value="$(arg mapper)"/>
    </include>
    <node if="$(arg report)" pkg="floor_features" type="floor_demo_report" name="floor_demo_report" output="screen"
          required="true">
      <param name="out_dir" value="$(arg out_dir)"/>
      <param name="duration" value="$(arg duration)"/>
    </node>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find floor_features)/rviz/classification.rviz"/>
</launch>
