# The floor plane from depth frames (thesis chapter 4, appendix B): pitch, roll, height, the measured noise.
floor_features_library(floor_features_calibration
                       SOURCES calibration.cpp calibration_fits.cpp calibration_gravity.cpp calibration_search.cpp
                       DEPENDS floor_features_common PRIVATE_DEPENDS ${PCL_COMMON_LIBRARIES})
target_include_directories(floor_features_calibration SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(floor_features_calibration PRIVATE ${PCL_DEFINITIONS})
