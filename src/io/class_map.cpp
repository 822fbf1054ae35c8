#include "floor_features/io/class_map.h"

#include "floor_features/common/types.h"
#include "floor_features/io/frame_files.h"
#include "floor_features/mapper/costmap.h"

#include <filesystem>
#include <fstream>
#include <iomanip>

namespace floor_features
{
void classMapImage(const ClassMatrix& classes, bool rgb, int& width, int& height, std::vector<std::uint8_t>& pixels)
{
  const int rows = static_cast<int>(classes.rows());  // along x, row 0 at max x
  const int cols = static_cast<int>(classes.cols());  // along y, col 0 at max y
  width = rows;
  height = cols;
  const int channels = rgb ? 3 : 1;
  pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels, 0);
  for (int v = 0; v < height; ++v)  // image row v = grid column v (row 0 = +y edge)
  {
    for (int u = 0; u < width; ++u)  // image column u grows with x: grid row rows-1-u
    {
      const std::uint8_t id = classes(rows - 1 - u, v);
      std::uint8_t* out = &pixels[(static_cast<std::size_t>(v) * width + u) * channels];
      if (!rgb)
      {
        out[0] = id;
        continue;
      }
      const Rgb colour = floorClassColour(static_cast<FloorClass>(id < kNumFloorClasses ? id : 0));
      out[0] = colour.r;
      out[1] = colour.g;
      out[2] = colour.b;
    }
  }
}

bool writeClassMap(const std::string& yaml_path, const ClassMatrix& classes, const GridGeometry& geometry,
                   const std::string& frame, std::string* error)
{
  if (classes.rows() != geometry.rows() || classes.cols() != geometry.cols())
  {
    if (error)
      *error = "class grid is " + std::to_string(classes.rows()) + "x" + std::to_string(classes.cols()) +
               ", its geometry " + std::to_string(geometry.rows()) + "x" + std::to_string(geometry.cols());
    return false;
  }
  const std::filesystem::path parent = std::filesystem::path(yaml_path).parent_path();
  std::error_code mkdir_error;
  if (!parent.empty())
    std::filesystem::create_directories(parent, mkdir_error);
  if (mkdir_error)
  {
    if (error)
      *error = "cannot create '" + parent.string() + "': " + mkdir_error.message();
    return false;
  }
  std::string stem = yaml_path;
  const std::size_t dot = stem.rfind('.');
  const std::size_t slash = stem.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    stem.erase(dot);
  const std::string ids_path = stem + ".png";
  const std::string colour_path = stem + "_colour.png";
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;
  classMapImage(classes, false, width, height, pixels);
  if (!writePngGray8(ids_path, width, height, pixels.data(), error))
    return false;
  classMapImage(classes, true, width, height, pixels);
  if (!writePngRgb8(colour_path, width, height, pixels.data(), error))
    return false;

  std::ofstream yaml(yaml_path);
  const std::string image_name = ids_path.substr(slash == std::string::npos ? 0 : slash + 1);
  const OccupancyLayout layout = occupancyLayout(geometry);  // the lower-left corner, as the costmap's
  const double origin_x = layout.origin_x_m;
  const double origin_y = layout.origin_y_m;
  yaml << std::setprecision(9);
  yaml << "# floor_features class map (map_server format). Pixel values are class ids, not occupancy.\n"
       << "image: " << image_name << "\n"
       << "resolution: " << geometry.resolution_m << "\n"
       << "origin: [" << origin_x << ", " << origin_y << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n"
       << "mode: raw\n"
       << "frame: " << frame << "\n"
       << "colour_image: " << colour_path.substr(slash == std::string::npos ? 0 : slash + 1) << "\n"
       << "classes:\n";
  for (int c = 0; c < kNumFloorClasses; ++c)
    yaml << "  " << c << ": " << floorClassName(static_cast<FloorClass>(c)) << "\n";
  yaml.close();
  if (!yaml)
  {
    if (error)
      *error = "cannot write " + yaml_path;
    return false;
  }
  return true;
}

}  // namespace floor_features
