// Precompiled for every core test (cmake/floor_features_test_build.cmake): the external headers they all parse,
// GoogleTest and Eigen above all. Only headers from outside the package, so that a change to the package's own
// headers rebuilds no precompiled header; each test still includes what it uses.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>
