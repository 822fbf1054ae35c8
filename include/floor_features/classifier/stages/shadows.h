// Occlusion shadows, beyond the thesis: the far edge of a low object (a 2 cm mat) faces away from the camera and
// casts a shadow on the floor behind it, a band of cells with few points or none that the hole fill and a few
// scattered points bridge in steps smaller than a bump's. Along each camera ray: well-sampled cells, a sparse
// band no longer than the shadow their step casts, then well-sampled cells lower by more than the noise; also
// single sparse cells where a ray grazes an edge. The reachable floor does not go through such a band
// (regions.h), so the object's top is judged as a region and not taken for floor.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace floor_features
{
namespace classifier
{
constexpr std::uint8_t kShadowBit = 1;  ///< shadow_flags: the cell lies in an occlusion shadow
constexpr std::uint8_t kSparseBit = 2;  ///< shadow_flags: fewer than half the points level floor would give

/// Writes `shadow_flags` for every cell (all 0 without a view).
void markOcclusionShadows(GridShape g, const GridGeometry& grid, const RegionParams& regions,
                          const ViewModel* view_or_null, const Eigen::MatrixXf& filled_m,
                          const Eigen::MatrixXf& point_counts, const Eigen::MatrixXf& cell_sigma_m,
                          std::vector<std::uint8_t>& shadow_flags, Scratch& scratch);

}  // namespace classifier
}  // namespace floor_features
