#include "floor_features/ros/reconfigure.h"

namespace floor_features
{
ClassifierParams classifierParamsFromConfig(const ClassifierConfig& config, ClassifierParams params)
{
  params.grid.resolution_m = config.resolution;
  params.grid.length_x_m = config.length_x;
  params.grid.length_y_m = config.length_y;
  params.grid.center_m = Eigen::Vector2d(config.center_x, config.center_y);
  params.bump_gradient_m = config.bump_gradient;
  params.obstacle_gradient_m = config.obstacle_gradient;
  params.smoothing_window_m = config.smoothing_window;
  params.ramp_slope_min_rad = config.ramp_slope_min;
  params.ramp_slope_max_rad = config.ramp_slope_max;
  params.drop_depth_m = config.drop_depth;
  params.min_bump_cells = config.min_bump_cells;
  params.min_range_m = config.min_range;
  params.max_range_m = config.max_range;
  params.max_height_m = config.max_height;
  params.bump_max_height_m = config.bump_max_height;
  params.bump_min_height_m = config.bump_min_height;
  params.depth_noise_per_m = config.depth_noise_per_m;
  params.bump_noise_sigmas = config.bump_noise_sigmas;
  params.residual_noise_sigmas = config.residual_noise_sigmas;
  params.spread_noise_sigmas = config.spread_noise_sigmas;
  params.min_bump_area_m2 = config.min_bump_area;
  params.ramp_min_width_m = config.ramp_min_width;
  params.level_tolerance_m = config.level_tolerance;
  params.robot_half_width_m = config.robot_half_width;
  params.drop_edge_margin_m = config.drop_edge_margin;
  params.smoothing_cuts_at_bumps = config.smoothing_cuts_at_bumps;
  return params;
}

CalibrationParams calibrationParamsFromConfig(const CalibrationConfig& config, CalibrationParams params)
{
  params.smooth_constant = config.smooth_constant;
  params.angle_bins = config.angle_bins;
  params.height_bin_m = config.height_bin;
  params.min_floor_points = static_cast<std::size_t>(config.min_floor_points);
  params.min_inlier_fraction = config.min_inlier_fraction;
  params.max_rms_m = config.max_rms;
  params.min_height_m = config.min_height;
  params.max_height_m = config.max_height;
  params.min_pitch_rad = config.min_pitch;
  params.max_pitch_rad = config.max_pitch;
  params.max_abs_roll_rad = config.max_abs_roll;
  return params;
}

}  // namespace floor_features
