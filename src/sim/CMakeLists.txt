# The simulator: scenes (scenes/, YAML) rendered as depth frames with their truth, drives, IMU and odometry, and a
# drive written as the file tool's input. Tests, benchmarks, floor_sim and the scene player; never the robot.
set(FLOOR_FEATURES_SIM_SOURCES drive_files.cpp geometry.cpp imu.cpp motion.cpp render.cpp scene.cpp scene_objects.cpp
                               truth.cpp)
floor_features_library(floor_features_sim SOURCES ${FLOOR_FEATURES_SIM_SOURCES}
                       DEPENDS floor_features_common PRIVATE_DEPENDS floor_features_io floor_features_calibration
                       yaml-cpp)
if(FLOOR_FEATURES_SANITIZE)
  # The same simulator without the sanitizers, for the tests that only take their inputs from it (CMakeLists.txt,
  # FLOOR_FEATURES_TEST_SIM).
  floor_features_library(floor_features_sim_unchecked SOURCES ${FLOOR_FEATURES_SIM_SOURCES}
                         DEPENDS floor_features_common PRIVATE_DEPENDS floor_features_io floor_features_calibration
                         yaml-cpp)
  target_compile_options(floor_features_sim_unchecked PRIVATE -fno-sanitize=all)
endif()
