<class_libraries>
  <library path="lib/libfloor_features_nodelets">
    <class name="floor_features/openni2_camera" type="floor_features::Openni2CameraNodelet" base_class_type="nodelet::Nodelet">
      <description>Depth frames from an OpenNI2 device or .oni recording as depth/image_raw (16UC1, mm) and depth/camera_info.</description>
    </class>
    <class name="floor_features/floor_calibration" type="floor_features::FloorCalibrationNodelet" base_class_type="nodelet::Nodelet">
      <description>Calibrates the camera from the floor; publishes base_footprint -> camera (tf2 static), ~plane and diagnostics.</description>
    </class>
    <class name="floor_features/floor_classifier" type="floor_features::FloorClassifierNodelet" base_class_type="nodelet::Nodelet">
      <description>Classifies a grid in front of the robot: ~grid_map, ~costmap, ~class_image, ~cloud.</description>
    </class>
    <class name="floor_features/floor_mapper" type="floor_features::FloorMapperNodelet" base_class_type="nodelet::Nodelet">
      <description>Fuses the classifiers' grids into a rolling floor map in odom: ~grid_map, ~costmap, ~costmap_updates, ~class_image, ~clear.</description>
    </class>
  </library>
  <library path="lib/libfloor_features_sim_nodelets">
    <class name="floor_features/scene_player" type="floor_features::ScenePlayerNodelet" base_class_type="nodelet::Nodelet">
      <description>Plays a simulator scene as depth/image_raw + depth/camera_info (the demo's and the tests' camera).</description>
    </class>
  </library>
</class_libraries>
