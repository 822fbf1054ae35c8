// Gravity from an IMU's samples: "up" in the camera's optical frame, smoothed, with whether the robot
// is at rest and whether the IMU still speaks.
//
// Why: an accelerometer reads the reaction to gravity plus every acceleration of the robot. Only at rest is the
// reading "up"; while the chair drives, brakes or rolls over a sill it is not. The calibration takes gravity only
// at rest; the classifier takes the smoothed reading and trusts it less than the floor (a tilt is a slow thing).
// An IMU that stops publishing must not leave an old tilt in use: after imu_timeout_s it is "lost".
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace floor_features
{
struct GravityEstimatorParams
{
  /// The robot is at rest when, over this window, nothing below moved [s]. 0.5 s holds several samples of any
  /// IMU (100-400 Hz for camera IMUs, 50 Hz and more for robot IMUs) and is short against a stop.
  double rest_window_s = 0.5;
  /// At rest: every sample's rotation rate below this [rad/s]. A MEMS gyro's noise is ~0.005 rad/s; a chair
  /// turning on the spot, 0.3 rad/s and more.
  double max_rest_rate_rad_s = 0.05;
  /// At rest: every sample's acceleration within this of g [m/s^2]. A chair starting or braking accelerates at
  /// 0.5-1.5 m/s^2; a MEMS accelerometer's noise is ~0.02 m/s^2 per sample.
  double max_rest_accel_error_m_s2 = 0.25;
  /// At rest: the samples' directions within this of the window's mean, rms [rad] (a chair rocking on its seat;
  /// a MEMS accelerometer's per-sample noise, ~0.002 rad, is far below).
  double max_rest_spread_rad = 0.01;
  /// No sample for this long: the IMU is lost [s].
  double imu_timeout_s = 0.5;
  /// Smoothing of "up" for the classifier: a first-order low pass with this time constant [s] (0 = none).
  double smoothing_s = 0.2;
  double gravity_m_s2 = 9.80665;

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// One sample, already rotated into the camera's optical frame.
struct ImuSample
{
  double stamp_s = 0.0;
  Eigen::Vector3d accel_optical = Eigen::Vector3d::Zero();  ///< the reading [m/s^2] (reaction to gravity)
  Eigen::Vector3d rate_optical = Eigen::Vector3d::Zero();   ///< [rad/s]
  /// False when the IMU has no gyro (sensor_msgs/Imu angular_velocity_covariance[0] = -1): the sample is then
  /// judged on its acceleration alone.
  bool rate_known = true;
};

/// Not thread-safe; one per consumer. Allocates only while the window's sample count grows.
class GravityEstimator
{
public:
  /// Throws std::invalid_argument with validate()'s text when the parameters are bad.
  explicit GravityEstimator(const GravityEstimatorParams& params = GravityEstimatorParams());

  void setParams(const GravityEstimatorParams& params);  ///< same contract as the constructor
  /// Adds a sample. Returns false (and why) when it is unusable: not finite, far from any gravity (< g/2 or > 2 g),
  /// or older than the last one (then the window starts again: a bag looping).
  bool add(const ImuSample& sample, std::string* why = nullptr);
  void reset();

  /// Whether any sample came, and none is older than imu_timeout_s at now_s.
  bool received() const { return samples_seen_ > 0; }
  bool fresh(double now_s) const;
  /// Fresh and the window not yet full (rest_window_s of samples): too early to tell rest, no sign of motion.
  bool settling(double now_s) const;
  /// Fresh, the window full (rest_window_s of samples) and every sample in it still.
  bool atRest(double now_s) const;
  /// The unit "up" (optical frame): the low-passed reading; zero before the first sample.
  Eigen::Vector3d up() const;
  /// The unit mean of the window's readings: "up" as the calibration takes it (meaningful when atRest).
  Eigen::Vector3d restUp() const;
  /// Why not at rest (empty when at rest): "no IMU sample", "IMU lost (no sample for 0.8 s)", "moving: ...".
  std::string notAtRestReason(double now_s) const;
  double lastStampS() const { return last_stamp_s_; }
  std::size_t samplesSeen() const { return samples_seen_; }

private:
  GravityEstimatorParams params_;
  std::vector<ImuSample> window_;  // the samples of the last rest_window_s, oldest first
  Eigen::Vector3d smoothed_ = Eigen::Vector3d::Zero();
  double last_stamp_s_ = 0.0;
  std::size_t samples_seen_ = 0;
};

/// Gravity for one calibration, from the IMU's state at each of its frames (the calibration nodelet's rule). It
/// counts when the robot was at rest at the last frame and never seen moving at the others; the IMU's first half
/// second (settling, too short to tell) is no motion. An IMU off the camera (on the robot: it reaches the optical
/// frame only through the calibration's own transform) gives none.
class GravityCollector
{
public:
  /// The IMU at one frame of the calibration.
  struct Frame
  {
    bool received = false;  ///< any IMU sample so far
    bool on_camera = true;  ///< the IMU's frame hangs below the camera in tf
    bool at_rest = false;
    bool settling = false;
    Eigen::Vector3d rest_up = Eigen::Vector3d::Zero();  ///< the rest window's mean (when at_rest)
    std::string not_at_rest;                            ///< why not (when neither at rest nor settling)
    std::string frame_id;                               ///< the IMU's frame, for the note
  };

  void reset() { *this = GravityCollector(); }
  void add(const Frame& frame);
  /// The frames are in but the IMU is still settling with nothing against it: worth waiting (half a second).
  bool waiting() const { return settling_last_ && !ruled_out_; }
  /// "Up" for FloorCalibrator::setGravity, unit; zero when gravity does not count.
  Eigen::Vector3d up() const;
  /// For diagnostics: used, or why not.
  std::string note() const;

private:
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  int rest_frames_ = 0;
  bool received_ = false;
  bool rest_last_ = false;
  bool settling_last_ = false;
  bool ruled_out_ = false;  // seen moving, or the IMU is not on the camera
  std::string why_not_;
};

}  // namespace floor_features
