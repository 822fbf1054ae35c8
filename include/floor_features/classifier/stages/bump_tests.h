// The bump tests beyond the thesis's gradient: what is an object small enough to drive over, and what is noise.
// - suppressSmallBumps: bump blobs smaller than minBumpCells() that touch no obstacle are the thesis's noise.
// - markResiduals: a floor cell standing out of the floor-only mean by more than max(bump_min_height_m,
//   residual_noise_sigmas of its noise) is a bump (an object whose edges leak into the floor), by more than
//   bump_max_height_m an obstacle (kRaisedRegion); a bump well below the floor is a hole's rim (kBelowFloor).
// - markBlockSteps: far away one cell's noise hides a 2 cm step; means over blocks of cells either side of a
//   level floor cell average it down, so the rim of a mat is found where no single cell can show it.
// - dilateBumps: an object covering part of a cell moves its mean by that part only, so floor cells within
//   bump_margin_m of a bump become bump (still drivable; the planner sees the object's full extent).
#pragma once

#include "floor_features/classifier/stages/cell_noise.h"
#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

namespace floor_features
{
namespace classifier
{
void suppressSmallBumps(GridShape g, const GridGeometry& grid, const ThesisParams& thesis, ClassMatrix& classes,
                        Scratch& scratch);
void markResiduals(GridShape g, const ClassifierParams& params, const Eigen::MatrixXf& filled_m,
                   const Eigen::MatrixXf& smooth_m, const Eigen::MatrixXf& slope_rad, const Eigen::MatrixXf& sigma_m,
                   ClassMatrix& classes, Eigen::MatrixXf& hazard_codes);
/// Only level floor whose threshold the noise raised is tested; only floor becomes bump, never obstacle.
void markBlockSteps(GridShape g, const ClassifierParams& params, const Eigen::MatrixXf& filled_m,
                    const Eigen::MatrixXf& smooth_m, const CellNoise& noise, ClassMatrix& classes, Scratch& scratch);
void dilateBumps(GridShape g, const GridGeometry& grid, const BumpTestParams& bumps, ClassMatrix& classes,
                 Scratch& scratch);

}  // namespace classifier
}  // namespace floor_features
