#include "floor_features/common/grid.h"

#include "floor_features/common/validation.h"

#include <cmath>
#include <stdexcept>

namespace floor_features
{
std::string GridGeometry::validate() const
{
  Reasons why;
  why.within(resolution_m, kMinCellM, kMaxCellM, "resolution", "m");
  if (!(std::isfinite(length_x_m) && length_x_m > 0.0 && length_x_m <= 50.0) ||
      !(std::isfinite(length_y_m) && length_y_m > 0.0 && length_y_m <= 50.0))
    why.add() << "lengths must be within 0..50 m (" << length_x_m << " x " << length_y_m << " m)";
  why.check(center_m.allFinite(), "centre must be finite");
  if (why.empty())
    why.check(rows() >= 3 && cols() >= 3, "the grid must be at least 3x3 cells");
  return why.str();
}

int GridGeometry::rows() const
{
  return static_cast<int>(std::lround(length_x_m / resolution_m));
}

int GridGeometry::cols() const
{
  return static_cast<int>(std::lround(length_y_m / resolution_m));
}

const Eigen::MatrixXf& LayeredGrid::layer(const std::string& name) const
{
  for (std::size_t i = 0; i < layer_names.size(); ++i)
    if (layer_names[i] == name)
      return layers[i];
  throw std::out_of_range("no layer '" + name + "'");
}

}  // namespace floor_features
