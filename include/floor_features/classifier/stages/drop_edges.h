// Drops and the view's edges, beyond the thesis: where the floor ends without a shadow to explain it.
// - markDropEdges: an empty cell beside drivable ones, where the camera's rays would sample level floor densely
//   (drop_min_sampling; more sparsely where the cell lies on a long empty run along a ray that ends lower than it
//   began, the run less 3 sigma_z), inside the image the sensor covers and beyond its near limit, is a drop edge
//   (obstacle, kDropEdge) unless something between the eye (or the structured-light projector) and the cell
//   shadows it: something tall, or a drivable object (a cable, a mat) only where the floor comes back beyond
//   the gap, level or a bump lower, within the shadow it can cast; or an active-stereo texture hole (level floor
//   again within texture_hole_max_m, and the first pixels beyond the gap not off that level). The drivable cells across
//   the edge join it for drop_edge_margin_m (round its corners), and as long as they hold fewer points than level floor
//   would.
// - guardViewBorder: an obstacle that reaches the ragged border of the image goes on beyond it: floor and ramp
//   cells beside it within the border join it, two cells along the border.
#pragma once

#include "floor_features/classifier/stages/frame.h"

#include <Eigen/Core>

namespace floor_features
{
namespace classifier
{
struct FramePixels;  // pixel_bumps.h

/// `highest_m`: the height map's highest cell (HeightMap::highestM()), so the rays are followed only where
/// something could block them. `pixels` (may be null): the frame's depth image or cloud, read beyond an active-stereo
/// texture hole (where it runs into the grid's side the floor beyond it is only in the image).
void markDropEdges(GridShape g, const ClassifierParams& params, const ViewModel& view, const Eigen::MatrixXf& filled_m,
                   const Eigen::MatrixXf& point_counts, const Eigen::MatrixXf& sigma_m, double highest_m,
                   const FramePixels* pixels, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes, Scratch& scratch);
void guardViewBorder(GridShape g, const GridGeometry& grid, const DropParams& drops, const ViewModel& view,
                     ClassMatrix& classes, Eigen::MatrixXf& hazard_codes, Scratch& scratch);

}  // namespace classifier
}  // namespace floor_features
