// Shared by the simulator's tests (simulator_test, simulator_sensors_test): a scene from YAML text that must load,
// a pixel's index in a frame, and the floor's depth at a pixel from its plane alone.
#pragma once

#include "floor_features/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace floor_features
{
namespace test
{
constexpr double kDeg = M_PI / 180.0;

/// The scene `yaml` describes; one that does not load fails the calling test.
inline Scene loadOrDie(const std::string& yaml)
{
  Scene scene;
  std::string error;
  EXPECT_TRUE(loadSceneString(yaml, scene, &error)) << error;
  return scene;
}

/// Pixel (u, v)'s index in the frame's row-major images.
inline std::size_t index(const SimulatedFrame& f, int u, int v)
{
  return static_cast<std::size_t>(v) * f.intrinsics.width + u;
}

/// Depth of the floor plane seen through pixel (u, v), from the plane alone: n·(z·r) + d = 0.
inline double analyticFloorDepth(const Plane& plane, const CameraIntrinsics& k, int u, int v)
{
  const Eigen::Vector3d r((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
  return -plane.d / plane.normal.dot(r);
}

/// A level floor, the camera 1 m above it and pitched 40 deg down.
inline const char* const kPlainFloor = R"(
name: plain
camera: {height_m: 1.0, pitch_deg: 40}
)";

}  // namespace test
}  // namespace floor_features
