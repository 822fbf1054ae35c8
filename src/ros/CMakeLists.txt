# ROS glue: message <-> core conversions (in pairs), the calibration's tf, diagnostics and state, the classifier's
# input bookkeeping, IMU input, the parameter table behind dynamic_reconfigure. Shared by the nodelets and the ROS
# tools.
add_library(floor_features_ros
            calibration_diagnostics.cpp calibration_outputs.cpp calibration_state.cpp classifier_input_state.cpp
            conversions.cpp depth_image_input.cpp grid_conversions.cpp imu_input.cpp latest_intrinsics.cpp
            low_priority_worker.cpp reconfigure.cpp)
target_compile_options(floor_features_ros PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_include_directories(floor_features_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(floor_features_ros PUBLIC ${FLOOR_FEATURES_CORE_LIBRARIES} ${catkin_LIBRARIES})
target_link_options(floor_features_ros PRIVATE -Wl,--no-undefined)
add_dependencies(floor_features_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
