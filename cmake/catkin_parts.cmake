# catkin side of the package, part 1: messages, dynamic_reconfigure, catkin_package().
# Included from CMakeLists.txt before any target is defined.

add_message_files(DIRECTORY msg FILES GridMapInfo.msg GridMap.msg FloorPlane.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

file(GLOB FLOOR_FEATURES_CFG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfg/*.cfg)
if(FLOOR_FEATURES_CFG_FILES)
  generate_dynamic_reconfigure_options(${FLOOR_FEATURES_CFG_FILES})
endif()

set(FLOOR_FEATURES_RUN_DEPENDS ${FLOOR_FEATURES_CATKIN_COMPONENTS})
list(REMOVE_ITEM FLOOR_FEATURES_RUN_DEPENDS message_generation)
list(APPEND FLOOR_FEATURES_RUN_DEPENDS message_runtime)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES floor_features_common floor_features_imu floor_features_calibration floor_features_classifier
            floor_features_mapper floor_features_io floor_features_ros
  CATKIN_DEPENDS ${FLOOR_FEATURES_RUN_DEPENDS}
)
