// Confidence: see confidence.h.
#include "floor_features/classifier/stages/confidence.h"

#include <cmath>

namespace floor_features
{
namespace classifier
{
void markUnjudgeable(GridShape g, const ThesisParams& thesis, const NoiseParams& noise, const Eigen::MatrixXf& filled_m,
                     const Eigen::MatrixXf& gradient_m, const Eigen::MatrixXf& sigma_m,
                     const Eigen::MatrixXf& gradient_sigma_m, ClassMatrix& classes, Eigen::MatrixXf& hazard_codes,
                     Eigen::MatrixXf& unknown_reasons, Eigen::MatrixXf& height_sigma_m)
{
  const int rows = g.rows, cols = g.cols;
  // Confidence, last: every stage before judged with the cells' classes as found, so no noisy cell turned
  // unknown here can fake a drop edge or cut the floor's reachability. Pure noise passes both obstacle tests
  // (gradient and local step) at 6 cell sigmas in 1.6e-4 of cells: where unjudgeable_sigmas of them reach
  // obstacle_gradient_m, noise alone can make an obstacle and hide one no taller, so neither floor nor an
  // obstacle of that gradient can be told. A step this many sigmas above the noise is still an edge: gradient
  // obstacles whose gradient and local step both exceed it stay, and so does every hazard of its own test
  // (drops, holes, steep ramps: each of them judged against the noise already) but raised regions (below).
  const int n = rows * cols;
  std::uint8_t* cls = classes.data();
  const float* h = filled_m.data();
  const float* gradient = gradient_m.data();
  float* hazard = hazard_codes.data();
  float* reason = unknown_reasons.data();
  float* height_sigma = height_sigma_m.data();
  const float* sigma = sigma_m.data();
  const float* gradient_sigma = gradient_sigma_m.data();
  const float k = static_cast<float>(noise.unjudgeable_sigmas);
  const float obstacle = static_cast<float>(thesis.obstacle_gradient_m);
  for (int i = 0; i < n; ++i)
  {
    const bool data = std::isfinite(h[i]);
    height_sigma[i] = data ? sigma[i] : kNaN;
    // Whether it can be judged: the noise its gradient sees. Whether an obstacle there is an edge: its own noise,
    // at least as large, so a far noisy cell of few points is no edge where the model's correlation overrates how
    // much its neighbours share.
    if (data && k > 0.0f && k * gradient_sigma[i] > obstacle && cls[i] != kUnknownId)
    {
      const float noise_m = k * sigma[i];
      // A raised region's cells are judged by the region's mean, but its interior in cells this noisy may be
      // noise pooled (far floor of one or two points a cell): its rim stays where it is an edge.
      const bool own_hazard = cls[i] == kObstacleId && hazard[i] != static_cast<float>(HazardCode::kNone) &&
                              hazard[i] != static_cast<float>(HazardCode::kThinObject) &&
                              hazard[i] != static_cast<float>(HazardCode::kRaisedRegion);
      const bool edge =
          cls[i] == kObstacleId && gradient[i] > noise_m && localStepAt(g, h, i % rows, i / rows) > noise_m;
      if (!own_hazard && !edge)
      {
        cls[i] = kUnknownId;
        hazard[i] = static_cast<float>(HazardCode::kNone);
        reason[i] = static_cast<float>(UnknownReason::kUnjudgeable);
        continue;
      }
    }
    reason[i] = static_cast<float>(cls[i] == kUnknownId ? UnknownReason::kNoData : UnknownReason::kJudged);
  }
}

}  // namespace classifier
}  // namespace floor_features
