# Files: organized PCDs, depth images, calibration files, class maps, the parameter table and parameter files.
floor_features_library(floor_features_io
                       SOURCES calibration_file.cpp class_map.cpp depth_images.cpp param_files.cpp param_lookup.cpp
                               param_rows.cpp pcd.cpp
                       DEPENDS floor_features_calibration floor_features_classifier floor_features_mapper
                               floor_features_imu floor_features_common
                       PRIVATE_DEPENDS ${PCL_COMMON_LIBRARIES} ${FLOOR_FEATURES_PCL_IO_LIBRARY} yaml-cpp nlohmann_json::nlohmann_json
                                       ${PNG_LIBRARIES} ${TIFF_LIBRARIES})
target_include_directories(floor_features_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS} ${TIFF_INCLUDE_DIRS})
target_compile_definitions(floor_features_io PRIVATE ${PCL_DEFINITIONS})
