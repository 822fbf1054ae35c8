// A class grid as a map_server map (README, Files, without ROS): OUT.yaml + an 8-bit PNG of class ids +
// a colour PNG in the thesis's colours for people.
#pragma once

#include "floor_features/common/grid.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace floor_features
{
/// The image of a class grid as map_server reads it: columns along +x, rows along -y (row 0 = the +y edge),
/// so pixel (u, v) = grid cell (rows-1-u, v). `rgb` false: ids (1 byte a pixel), true: thesis colours (3 bytes).
void classMapImage(const ClassMatrix& classes, bool rgb, int& width, int& height, std::vector<std::uint8_t>& pixels);

/// Writes `yaml_path`, `<stem>.png` (ids) and `<stem>_colour.png` beside it. The YAML has image, resolution,
/// origin (x, y of the lower-left pixel in `frame`, yaw 0), negate, occupied_thresh, free_thresh, mode: raw,
/// frame and the class legend. False and why on failure.
bool writeClassMap(const std::string& yaml_path, const ClassMatrix& classes, const GridGeometry& geometry,
                   const std::string& frame, std::string* error);

}  // namespace floor_features
