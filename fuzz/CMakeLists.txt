# libFuzzer targets: the file readers and the message -> core conversion, built with clang,
# -fsanitize=fuzzer,address,undefined. Configured by scripts/fuzz.sh into build/fuzz; a project of its own
# so the sanitizer and fuzzer flags never reach the catkin or core builds.
cmake_minimum_required(VERSION 3.16)
project(floor_features_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(FLOOR_FEATURES_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# The code under test is instrumented for coverage (fuzzer-no-link); only the targets link libFuzzer's main.
set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
add_link_options(${FUZZ_SANITIZERS})

include(${FLOOR_FEATURES_ROOT}/cmake/floor_features_dependencies.cmake)

# The ROS-free libraries the readers and the conversion reach, compiled again with the fuzz flags (static).
set(FLOOR_FEATURES_FUZZ ON)
set(FLOOR_FEATURES_INCLUDE_DIR ${FLOOR_FEATURES_ROOT}/include)
include(${FLOOR_FEATURES_ROOT}/cmake/floor_features_library.cmake)
foreach(part common imu calibration classifier mapper io)
  add_subdirectory(${FLOOR_FEATURES_ROOT}/src/${part} ${part})
endforeach()
add_library(fuzz_core INTERFACE)
target_link_libraries(fuzz_core INTERFACE floor_features_io floor_features_calibration floor_features_classifier
                      floor_features_mapper floor_features_imu floor_features_common Threads::Threads)

foreach(target pcd_reader depth_image_reader calibration_reader)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzzer.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The message -> core conversion: ROS message headers are header-only; the glue needs rostime and
# roscpp_serialization (ros::Time, the message traits), not a master or roscpp.
find_path(FUZZ_ROS_INCLUDE_DIR sensor_msgs/Image.h PATHS /opt/ros/noetic/include /usr/include)
find_library(FUZZ_ROSTIME_LIBRARY NAMES rostime PATHS /opt/ros/noetic/lib)
find_library(FUZZ_ROSCPP_SERIALIZATION_LIBRARY NAMES roscpp_serialization PATHS /opt/ros/noetic/lib)
find_library(FUZZ_CPP_COMMON_LIBRARY NAMES cpp_common PATHS /opt/ros/noetic/lib)
if(FUZZ_ROS_INCLUDE_DIR AND FUZZ_ROSTIME_LIBRARY AND FUZZ_ROSCPP_SERIALIZATION_LIBRARY AND FUZZ_CPP_COMMON_LIBRARY)
  add_library(fuzz_ros_glue STATIC ${FLOOR_FEATURES_ROOT}/src/ros/conversions.cpp)
  target_include_directories(fuzz_ros_glue SYSTEM PUBLIC ${FUZZ_ROS_INCLUDE_DIR})
  target_link_libraries(fuzz_ros_glue PUBLIC fuzz_core ${FUZZ_ROSCPP_SERIALIZATION_LIBRARY} ${FUZZ_ROSTIME_LIBRARY}
                        ${FUZZ_CPP_COMMON_LIBRARY})
  foreach(target depth_message cloud_message)
    add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE fuzz_ros_glue)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
else()
  message(WARNING "ROS message headers or rostime not found: the message conversion fuzz targets are not built")
endif()
