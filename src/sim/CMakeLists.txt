# The simulator: scenes (scenes/, YAML) rendered as depth frames with their truth, drives, IMU and odometry, and a
# drive written as the file tool's input. Tests, benchmarks, floor_sim and the scene player; never the robot.
# The sanitizer build adds the same simulator without the sanitizers, for the tests that only take their inputs from
# it (CMakeLists.txt, FLOOR_FEATURES_TEST_SIM).
set(FLOOR_FEATURES_SIMS floor_features_sim)
if(FLOOR_FEATURES_SANITIZE)
  list(APPEND FLOOR_FEATURES_SIMS floor_features_sim_unchecked)
endif()
foreach(sim ${FLOOR_FEATURES_SIMS})
  floor_features_library(${sim}
                         SOURCES drive_files.cpp geometry.cpp imu.cpp motion.cpp render.cpp scene.cpp scene_objects.cpp
                                 truth.cpp
                         DEPENDS floor_features_common PRIVATE_DEPENDS floor_features_io floor_features_calibration
                         yaml-cpp)
endforeach()
if(FLOOR_FEATURES_SANITIZE)
  target_compile_options(floor_features_sim_unchecked PRIVATE -fno-sanitize=all)
endif()
set(FLOOR_FEATURES_SIMS ${FLOOR_FEATURES_SIMS} PARENT_SCOPE)
