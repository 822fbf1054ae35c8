// File formats of the file tool, the simulator and the tests. No ROS. Every reader refuses bad files with
// a reason instead of crashing (they are fuzzed).
#pragma once

#include "floor_features/common/types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace floor_features
{
/// Organized .pcd (x y z [rgb/rgba ...], ascii/binary/binary_compressed) in the optical frame [m].
bool readPcdCloud(const std::string& path, OrganizedCloud& cloud, std::string* error);
bool writePcdCloud(const std::string& path, const OrganizedCloud& cloud, std::string* error);

/// A 16-bit single-channel depth .png or .tif/.tiff; depth_scale_m is left as the caller set it.
bool readDepthImage(const std::string& path, DepthImage16& depth, std::string* error);
bool writeDepthPng16(const std::string& path, const DepthImage16& depth, std::string* error);

/// 8-bit grey (class ids) and 8-bit rgb (colour maps) PNGs; rows top to bottom, `data` row-major.
bool writePngGray8(const std::string& path, int width, int height, const std::uint8_t* data, std::string* error);
bool writePngRgb8(const std::string& path, int width, int height, const std::uint8_t* rgb, std::string* error);
/// Reads an 8-bit grey or rgb PNG back (tests, map checks); channels is 1 or 3.
bool readPng8(const std::string& path, int& width, int& height, int& channels, std::vector<std::uint8_t>& data,
              std::string* error);

}  // namespace floor_features
