# What every part shares: frames and images, the grid, the floor plane, angles, the depth noise model, the
# robot's tilt, validation. Eigen only.
floor_features_library(floor_features_common SOURCES angles.cpp grid.cpp plane.cpp robot_tilt.cpp types.cpp)
