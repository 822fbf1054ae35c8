// Literal, slow implementations of the thesis's steps 2-4, written straight from the text, as oracles
// for the fast ones in classification_steps.h.
#pragma once

#include "floor_features/core/classification_steps.h"

#include <Eigen/Core>

namespace floor_features
{
namespace test
{
/// Step 2: full scans, each iteration from a copy of the previous map, until nothing changes.
Eigen::MatrixXf referenceFill(const Eigen::MatrixXf& elevation, int max_iterations);
/// Step 3, cell by cell.
Eigen::MatrixXf referenceGradient(const Eigen::MatrixXf& height);
/// Step 4: for each candidate, the window summed cell by cell over the candidates that a flood fill
/// from the centre reaches without crossing an obstacle or a cell without data. `window_only` confines
/// the flood to the window (the thesis's figure 51 read literally); false floods the whole grid (the
/// definition FloorClassifier implements).
Eigen::MatrixXf referenceFloorOnlyMean(const Eigen::MatrixXf& height, const classification::ClassMatrix& classes,
                                       int half_window_cells, bool window_only);

}  // namespace test
}  // namespace floor_features
