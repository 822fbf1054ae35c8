# What the ROS-free libraries build with, for the package and the fuzz targets alike.
find_package(Eigen3 REQUIRED)
# PCL's own io component drags in VTK (and on Debian a broken VTK::mpi target); the libraries only need
# pcl_common's headers and pcl_io's PCD reader, so they take those two libraries directly.
find_package(PCL REQUIRED COMPONENTS common)
find_library(FLOOR_FEATURES_PCL_IO_LIBRARY NAMES pcl_io REQUIRED)
find_package(yaml-cpp REQUIRED)
# Every JSON file the package writes (header-only).
find_package(nlohmann_json 3.2.0 REQUIRED)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
find_package(Threads REQUIRED)
