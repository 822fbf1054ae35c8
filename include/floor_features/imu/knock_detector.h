// A knocked camera: the live floor moved against the calibration while gravity says the robot did not.
//
// Why: the drift check alone cannot tell a knocked camera from a robot that rolled onto a ramp: both move the
// floor in the camera's view. Gravity tells them apart. A robot on a ramp tilts with the floor under it (gravity
// moves in the camera's frame, the floor does not); a knocked camera turns against the robot and the robot's IMU
// (the floor moves, gravity read through the robot does not). A camera's own accelerometer turns with the camera,
// so for it a knock reads as a tilt: not a knock here, and the classifier levels the view with it.
#pragma once

#include <string>

namespace floor_features
{
struct KnockDetectorParams
{
  /// The floor must have moved more than this from the calibration [rad] (the drift warning's 2 deg: beyond the
  /// plane fit's own wander on a live frame, ~0.3 deg).
  double min_floor_drift_rad = 0.035;
  /// ... while gravity moved less than this share of the floor's drift (0.5: a knock of 3 deg with 1.5 deg of IMU
  /// bias or rocking is still a knock; a robot on a 3 deg ramp moves gravity by all of it).
  double max_gravity_share = 0.5;
  /// Checks in a row that must agree: one jolt over a door sill is not a knock.
  int confirmations = 2;

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Not thread-safe. Once knocked, it stays so until reset() (a new calibration).
class KnockDetector
{
public:
  /// Throws std::invalid_argument with validate()'s text when the parameters are bad.
  explicit KnockDetector(const KnockDetectorParams& params = KnockDetectorParams());
  void setParams(const KnockDetectorParams& params);  ///< same contract; keeps the state

  /// One check: the angle between the calibrated and the live floor normals [rad], and between "up" at the
  /// calibration and "up" now, both in the optical frame [rad]. Returns knocked().
  bool check(double floor_drift_rad, double gravity_move_rad);
  bool knocked() const { return knocked_; }
  /// Why, for people (empty while not knocked).
  const std::string& reason() const { return reason_; }
  void reset();

private:
  KnockDetectorParams params_;
  int in_a_row_ = 0;
  bool knocked_ = false;
  std::string reason_;
};

}  // namespace floor_features
