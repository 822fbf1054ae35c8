// Floor classification (thesis chapter 5, then beyond it): every cell of a robot-centric grid becomes
// level floor, ramp, bump, obstacle or unknown. FloorClassifier is the orchestrator of the stages (stages/).
#pragma once

#include "floor_features/classifier/layers.h"
#include "floor_features/classifier/params.h"
#include "floor_features/common/robot_tilt.h"
#include "floor_features/common/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <memory>

namespace floor_features
{
namespace classifier
{
struct FramePixels;
}

/// Classifies frames: the orchestrator of the stages in include/floor_features/classifier/stages/ (one call per
/// stage, in the order of the README's "How it classifies"; doc/architecture.md). Holds preallocated buffers:
/// after the first frame of a given geometry, no heap allocation per frame. Not thread-safe; one per thread.
class FloorClassifier
{
public:
  /// Throws std::invalid_argument with ClassifierParams::validate()'s text when the parameters are bad.
  explicit FloorClassifier(const ClassifierParams& params = ClassifierParams());
  ~FloorClassifier();
  FloorClassifier(const FloorClassifier& other);
  FloorClassifier& operator=(const FloorClassifier& other);
  FloorClassifier(FloorClassifier&& other) noexcept;
  FloorClassifier& operator=(FloorClassifier&& other) noexcept;

  void setParams(const ClassifierParams& params);  ///< same contract as the constructor
  const ClassifierParams& params() const;

  /// Points in the optical frame, `base_from_camera` from the calibration.
  /// Against gravity: `tilt` = robotTilt(base_from_camera, the IMU's "up" now, its reference) measures the
  /// slopes, the ramps (slope and direction layers) and the cross slopes against gravity, in the gravity-level frame
  /// (x the heading); the grid, its heights and every other test stay in base_footprint, relative to the floor the
  /// robot stands on. Null, or a tilt whose angle is NaN (no valid reading): relative to that floor, as without an IMU.
  const ClassifiedGrid& classify(const OrganizedCloud& cloud, const Eigen::Isometry3d& base_from_camera,
                                 const RobotTilt* tilt = nullptr);
  /// A depth image straight to classes, without building a cloud.
  const ClassifiedGrid& classify(const DepthImageView& depth, const CameraIntrinsics& intrinsics,
                                 const Eigen::Isometry3d& base_from_camera, const RobotTilt* tilt = nullptr);
  /// Steps 2-5 and the hazards on a given height map (rows x cols of params().grid, NaN = no data), e.g.
  /// analytic maps in tests. Without a view the ray-based stages (drop edges, noise model) are skipped.
  const ClassifiedGrid& classifyElevation(const Eigen::MatrixXf& elevation_m, const ViewModel* view = nullptr,
                                          const RobotTilt* tilt = nullptr);
  /// All cells unknown (stale input, bad data): the safe answer.
  const ClassifiedGrid& unknownGrid();

  const ClassifiedGrid& result() const { return grid_; }

private:
  struct Stages;    // the stages' own buffers (src/classifier/classifier.cpp)
  void allocate();  // sizes every buffer for params_.grid (the only allocation)
  /// The speckle test's copy of a depth image of `depth_bytes` and its pixel list.
  void reserveSpeckleBuffers(std::size_t depth_bytes);
  /// Glossy floors' speckle in `frame` (a DepthImageView or an OrganizedCloud) just mapped: found (`intrinsics` as
  /// classifier::findSpeckle takes them) and left out of the height map, the view and `pixels`' frame. Returns whether
  /// the view is still usable.
  template <typename Frame>
  bool leaveOutSpeckle(const Frame& frame, const CameraIntrinsics* intrinsics,
                       const Eigen::Isometry3d& base_from_camera, classifier::FramePixels& pixels);
  /// `pixels`: the frame's depth image or cloud, for the stages that go back to the pixels (null: none).
  void runStages(const ViewModel* view, const RobotTilt* tilt, const classifier::FramePixels* pixels);

  ClassifierParams params_;
  ClassifiedGrid grid_;
  ViewModel view_;
  std::unique_ptr<Stages> stages_;
};

}  // namespace floor_features
