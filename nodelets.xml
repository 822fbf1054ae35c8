<library path="lib/libfloor_features_nodelets">
  <class name="floor_features/openni2_camera" type="floor_features::Openni2CameraNodelet" base_class_type="nodelet::Nodelet">
    <description>Depth frames from an OpenNI2 device or .oni recording as depth/image_raw (16UC1, mm) and depth/camera_info.</description>
  </class>
</library>
