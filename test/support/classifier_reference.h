// Literal, slow implementations of the thesis's steps 2-4, written straight from the text, as oracles
// for the fast ones in classifier/thesis_steps.h.
#pragma once

#include "floor_features/classifier/thesis_steps.h"

#include <Eigen/Core>

namespace floor_features
{
namespace test
{
/// Step 2: full scans, each iteration from a copy of the previous map, until nothing changes.
Eigen::MatrixXf referenceFill(const Eigen::MatrixXf& elevation, int max_iterations);
/// Step 3, cell by cell.
Eigen::MatrixXf referenceGradient(const Eigen::MatrixXf& height);
/// Step 4, cell by cell over each window. kTwoLegPaths: a cell counts once for each order (x then y, y then
/// x) whose two straight legs from the centre cross no obstacle or cell without data (the definition
/// floorOnlyMean implements). kWindowFloodFill: the thesis's figure 51 read as a flood fill from the centre
/// confined to the window (for comparison).
enum class MaskRule
{
  kTwoLegPaths,
  kWindowFloodFill
};
Eigen::MatrixXf referenceFloorOnlyMean(const Eigen::MatrixXf& height, const ClassMatrix& classes, int half_window_cells,
                                       MaskRule rule, bool bumps_cut = false);

}  // namespace test
}  // namespace floor_features
