// When the floor map's input degrades, what it remembers near the robot stops being drivable.
//
// Why: the map keeps drivable floor for memory_s (30 s) so a stair edge stays known out of view. That memory is
// only as good as its inputs: with no fresh grid the floor ahead may have changed (a person stepped in); without
// odometry the robot's place in the map is unknown; with a knocked camera (the calibration's fault on ~plane) the
// grids came from a pose that no longer holds. A planner must then stop or go slowly on unknown, not drive on
// floor remembered from before.
//
// The rules (MapperInputHealthParams, SI units, times on one clock the caller chooses):
// - The calibration reports a fault (a non-empty FloorPlane::fault): degraded at once, ERROR; drivable floor within
//   forget_radius_m of the robot is forgotten.
// - No transform odom -> base for tf_lost_s since the last good one (after there was one): degraded, ERROR; all
//   drivable floor is forgotten (where the robot stands in the map is unknown).
// - No grid fused for stale_s since the last (after there was one): degraded, WARN; drivable floor within
//   forget_radius_m of the robot is forgotten.
// - The first of these in that order is the reason. Before the first grid or transform: waiting, nothing is
//   remembered yet. Input back (a grid fused, the transform found, the fault cleared by a new calibration): fresh.
// Hazards are never forgotten (FloorMap::forgetDrivable): a degraded input can only make the map more careful.
#pragma once

#include <map>
#include <string>

namespace floor_features
{
struct MapperInputHealthParams
{
  double stale_s = 0.5;          ///< no grid fused this long: the map is stale [s]
  double tf_lost_s = 0.5;        ///< no transform odom -> base this long: odometry lost [s]
  double forget_radius_m = 3.0;  ///< stale or faulted: drivable floor this near the robot turns unknown (0: all) [m]

  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

class MapperInputHealth
{
public:
  enum class Level
  {
    kOk,
    kWarn,
    kError
  };
  enum class Forget
  {
    kNothing,
    kNearRobot,  ///< drivable floor within forget_radius_m of the robot (all of it when the radius is 0)
    kAll,        ///< all drivable floor
  };
  struct Verdict
  {
    bool degraded = false;
    Level level = Level::kOk;
    std::string reason;  ///< empty when fresh; else what degraded and for how long, for people
    Forget forget = Forget::kNothing;
    double forget_radius_m = 0.0;  ///< with kNearRobot [m]; 0: the whole map
  };

  /// Throws std::invalid_argument with validate()'s text when the parameters are bad.
  explicit MapperInputHealth(const MapperInputHealthParams& params = MapperInputHealthParams());
  void setParams(const MapperInputHealthParams& params);
  const MapperInputHealthParams& params() const { return params_; }

  /// What the transform is called in the reasons ("tf odom -> base_footprint").
  void setTransformName(const std::string& name) { transform_name_ = name; }

  /// A grid was fused at `now_s`.
  void gridFused(double now_s);
  /// A transform odom -> base was found at `now_s` (at a grid's stamp, or the latest one, fresh).
  void transformFound(double now_s);
  /// The state of one calibration (`source_name`, e.g. its ~plane topic) from its ~plane: `fault` empty, it holds.
  /// Each camera's calibration is its own: one that holds does not clear another's fault.
  void calibrationFault(const std::string& source_name, const std::string& fault);
  Verdict check(double now_s) const;

private:
  MapperInputHealthParams params_;
  std::string transform_name_ = "tf odom -> base_footprint";
  bool had_grid_ = false;
  bool had_transform_ = false;
  double last_grid_s_ = 0.0;
  double last_transform_s_ = 0.0;
  std::map<std::string, std::string> faults_;  // per calibration source, only those with a fault
};

/// "OK", "WARN", "ERROR".
const char* levelName(MapperInputHealth::Level level);

}  // namespace floor_features
