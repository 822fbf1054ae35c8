// Confidence, last of the decisions: a cell where unjudgeable_sigmas of its predicted noise exceed
// obstacle_gradient_m cannot tell level floor from an obstacle (pure noise passes both obstacle tests at 6
// sigmas in 1.6e-4 of cells), so it is unknown (UnknownReason::kUnjudgeable), unless it is an obstacle whose
// gradient and local step both exceed that noise (a real edge) or one of a hazard test of its own (drop, hole,
// steep ramp). Last, so no noisy cell turned unknown here can fake a drop edge or cut the floor's reachability.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

namespace floor_features
{
namespace classifier
{
/// Writes `unknown_reasons` (UnknownReason) and `height_sigma_m` (`sigma_m` where there is data, NaN elsewhere) for
/// every cell; turns the unjudgeable cells unknown (hazard kNone). The test reads the noise the gradient and the local
/// step see, `gradient_sigma_m` (CellNoise).
void markUnjudgeable(GridShape g, const ThesisParams& thesis, const NoiseParams& noise, const Eigen::MatrixXf& filled_m,
                     const Eigen::MatrixXf& gradient_m, const Eigen::MatrixXf& sigma_m,
                     const Eigen::MatrixXf& gradient_sigma_m, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes,
                     Eigen::MatrixXf& unknown_reasons, Eigen::MatrixXf& height_sigma_m);

}  // namespace classifier
}  // namespace floor_features
