# The robot's nodelets (camera, calibration, classifier, mapper): one plugin library, no simulator in it.
add_library(floor_features_nodelets
            openni2_camera_nodelet.cpp floor_calibration_nodelet.cpp floor_classifier_nodelet.cpp
            floor_mapper_nodelet.cpp)
target_compile_options(floor_features_nodelets PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_link_libraries(floor_features_nodelets floor_features_ros floor_features_openni2 ${catkin_LIBRARIES})
target_link_options(floor_features_nodelets PRIVATE -Wl,--no-undefined)
add_dependencies(floor_features_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

# The simulator's scene player (the demo's and the tests' camera): a plugin library of its own.
add_library(floor_features_sim_nodelets scene_player_nodelet.cpp)
target_compile_options(floor_features_sim_nodelets PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_link_libraries(floor_features_sim_nodelets floor_features_ros floor_features_sim ${catkin_LIBRARIES})
target_link_options(floor_features_sim_nodelets PRIVATE -Wl,--no-undefined)
add_dependencies(floor_features_sim_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
