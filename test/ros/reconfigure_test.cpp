// The dynamic_reconfigure defaults (cfg/*.cfg) are the core's defaults: a nodelet started without
// parameters behaves exactly as floor_tool and the core tests do.
#include "floor_features/ros/reconfigure.h"

#include <gtest/gtest.h>

namespace floor_features
{
TEST(Reconfigure, ClassifierDefaultsAreTheCoreDefaults)
{
  const ClassifierParams core;
  const ClassifierParams from_config =
      classifierParamsFromConfig(ClassifierConfig::__getDefault__(), ClassifierParams());
  EXPECT_DOUBLE_EQ(from_config.grid.resolution_m, core.grid.resolution_m);
  EXPECT_DOUBLE_EQ(from_config.grid.length_x_m, core.grid.length_x_m);
  EXPECT_DOUBLE_EQ(from_config.grid.length_y_m, core.grid.length_y_m);
  EXPECT_DOUBLE_EQ(from_config.grid.center_m.x(), core.grid.center_m.x());
  EXPECT_DOUBLE_EQ(from_config.grid.center_m.y(), core.grid.center_m.y());
  EXPECT_DOUBLE_EQ(from_config.thesis.bump_gradient_m, core.thesis.bump_gradient_m);
  EXPECT_DOUBLE_EQ(from_config.thesis.obstacle_gradient_m, core.thesis.obstacle_gradient_m);
  EXPECT_DOUBLE_EQ(from_config.thesis.smoothing_window_m, core.thesis.smoothing_window_m);
  EXPECT_DOUBLE_EQ(from_config.ramps.ramp_slope_min_rad, core.ramps.ramp_slope_min_rad);
  EXPECT_DOUBLE_EQ(from_config.ramps.ramp_slope_max_rad, core.ramps.ramp_slope_max_rad);
  EXPECT_DOUBLE_EQ(from_config.ramps.max_cross_slope_rad, core.ramps.max_cross_slope_rad);
  EXPECT_DOUBLE_EQ(from_config.regions.drop_depth_m, core.regions.drop_depth_m);
  EXPECT_EQ(from_config.thesis.min_bump_cells, core.thesis.min_bump_cells);
  EXPECT_DOUBLE_EQ(from_config.height_map.min_range_m, core.height_map.min_range_m);
  EXPECT_DOUBLE_EQ(from_config.height_map.max_range_m, core.height_map.max_range_m);
  EXPECT_DOUBLE_EQ(from_config.height_map.max_height_m, core.height_map.max_height_m);
  EXPECT_DOUBLE_EQ(from_config.regions.bump_max_height_m, core.regions.bump_max_height_m);
  EXPECT_DOUBLE_EQ(from_config.bumps.bump_min_height_m, core.bumps.bump_min_height_m);
  EXPECT_DOUBLE_EQ(from_config.noise.custom.b_per_m, core.noise.custom.b_per_m);
  EXPECT_DOUBLE_EQ(from_config.bumps.bump_noise_sigmas, core.bumps.bump_noise_sigmas);
  EXPECT_DOUBLE_EQ(from_config.bumps.residual_noise_sigmas, core.bumps.residual_noise_sigmas);
  EXPECT_DOUBLE_EQ(from_config.bumps.spread_noise_sigmas, core.bumps.spread_noise_sigmas);
  EXPECT_DOUBLE_EQ(from_config.thesis.min_bump_area_m2, core.thesis.min_bump_area_m2);
  EXPECT_DOUBLE_EQ(from_config.ramps.ramp_min_width_m, core.ramps.ramp_min_width_m);
  EXPECT_DOUBLE_EQ(from_config.regions.level_tolerance_m, core.regions.level_tolerance_m);
  EXPECT_DOUBLE_EQ(from_config.regions.robot_half_width_m, core.regions.robot_half_width_m);
  EXPECT_DOUBLE_EQ(from_config.drops.drop_edge_margin_m, core.drops.drop_edge_margin_m);
  EXPECT_EQ(from_config.thesis.smoothing_cuts_at_bumps, core.thesis.smoothing_cuts_at_bumps);
  EXPECT_EQ(from_config.validate(), "");
}

TEST(Reconfigure, CalibrationDefaultsAreTheCoreDefaults)
{
  const CalibrationParams core;
  const CalibrationParams from_config = calibrationParamsFromConfig(CalibrationConfig::__getDefault__());
  EXPECT_EQ(from_config.smooth_constant, core.smooth_constant);
  EXPECT_EQ(from_config.angle_bins, core.angle_bins);
  EXPECT_DOUBLE_EQ(from_config.height_bin_m, core.height_bin_m);
  EXPECT_EQ(from_config.min_floor_points, core.min_floor_points);
  EXPECT_DOUBLE_EQ(from_config.min_inlier_fraction, core.min_inlier_fraction);
  EXPECT_DOUBLE_EQ(from_config.max_rms_m, core.max_rms_m);
  EXPECT_DOUBLE_EQ(from_config.min_height_m, core.min_height_m);
  EXPECT_DOUBLE_EQ(from_config.max_height_m, core.max_height_m);
  EXPECT_DOUBLE_EQ(from_config.min_pitch_rad, core.min_pitch_rad);
  EXPECT_DOUBLE_EQ(from_config.max_pitch_rad, core.max_pitch_rad);
  EXPECT_DOUBLE_EQ(from_config.max_abs_roll_rad, core.max_abs_roll_rad);
  EXPECT_EQ(from_config.validate(), "");
}

TEST(Reconfigure, ConfigValuesReachTheParameters)
{
  ClassifierConfig config = ClassifierConfig::__getDefault__();
  config.resolution = 0.04;
  config.obstacle_gradient = 0.05;
  const ClassifierParams params = classifierParamsFromConfig(config);
  EXPECT_DOUBLE_EQ(params.grid.resolution_m, 0.04);
  EXPECT_DOUBLE_EQ(params.thesis.obstacle_gradient_m, 0.05);
}

}  // namespace floor_features
