# The simulator: scenes (scenes/, YAML) rendered as depth frames with their truth, drives, IMU and odometry, and a
# drive written as the file tool's input. Tests, benchmarks, floor_sim and the scene player; never the robot.
floor_features_library(floor_features_sim
                       SOURCES drive_files.cpp geometry.cpp imu.cpp motion.cpp render.cpp scene.cpp scene_objects.cpp
                               truth.cpp
                       DEPENDS floor_features_common PRIVATE_DEPENDS floor_features_io floor_features_calibration
                       yaml-cpp)
