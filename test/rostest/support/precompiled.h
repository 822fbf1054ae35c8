// Precompiled for every ROS test (test/ros and test/rostest; cmake/floor_features_test_build.cmake): the external
// headers they all parse, roscpp and GoogleTest above all. Each test still includes what it uses.
#pragma once

#include <gtest/gtest.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>
