# The OpenNI2 SDK wrapper (devices and .oni recordings): knows nothing of ROS.
find_path(FLOOR_FEATURES_OPENNI2_INCLUDE_DIR OpenNI.h PATH_SUFFIXES openni2 REQUIRED)
find_library(FLOOR_FEATURES_OPENNI2_LIBRARY NAMES OpenNI2 REQUIRED)
add_library(floor_features_openni2 depth_device.cpp)
target_compile_options(floor_features_openni2 PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_include_directories(floor_features_openni2 PUBLIC ${FLOOR_FEATURES_INCLUDE_DIR})
target_include_directories(floor_features_openni2 SYSTEM PRIVATE ${FLOOR_FEATURES_OPENNI2_INCLUDE_DIR})
target_link_libraries(floor_features_openni2 PRIVATE ${FLOOR_FEATURES_OPENNI2_LIBRARY} Threads::Threads)
target_link_options(floor_features_openni2 PRIVATE -Wl,--no-undefined)
