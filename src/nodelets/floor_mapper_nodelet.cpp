// floor_features/floor_mapper: the classifiers' grids fused into a rolling floor map in odom (mapper/floor_map.h):
// ~grid_map (layers class, elevation, variance, age, evidence), ~costmap (nav_msgs/OccupancyGrid in odom) and
// ~costmap_updates (map_msgs/OccupancyGridUpdate, for costmap_2d's static layer with subscribe_to_updates),
// ~class_image, diagnostics, a ~clear service, dynamic_reconfigure for its rules (cfg/Mapper.cfg).
// Inputs: ~grids, a list of grid_map topics of floor_classifier nodelets (default [floor_classifier/grid_map]),
// each in base_footprint, and tf odom -> base_footprint at each grid's stamp. The inputs are always subscribed:
// the map must be built while nobody looks, so it knows the hazards when somebody does.
// Degraded input (mapper/input_health.h): no grid for stale_timeout, no tf for tf_lost_timeout, or a fault on a
// calibration's ~plane (~planes) turns the remembered drivable floor near the robot unknown, published at once,
// and the diagnostics say why until the input is back.
#include "floor_features/FloorPlane.h"
#include "floor_features/GridMap.h"
#include "floor_features/mapper/floor_map.h"
#include "floor_features/mapper/input_health.h"
#include "floor_features/ros/diagnostics_timer.h"
#include "floor_features/ros/grid_conversions.h"
#include "floor_features/ros/log_throttle.h"
#include "floor_features/ros/reconfigure.h"
#include "floor_features/ros/startup_wait.h"
#include "floor_features/ros/topic_wait.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace floor_features
{
namespace
{
// The input's health is checked this often; degraded input turns the floor unknown within its timeout plus this
// period [s].
constexpr double kHealthCheckPeriodS = 0.1;

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

class FloorMapperNodelet : public nodelet::Nodelet
{
public:
  ~FloorMapperNodelet() override
  {
    // Stop every source of callbacks before the members they use go (see the classifier nodelet).
    diagnostics_timer_.stop();
    health_timer_.stop();
    for (ros::Subscriber& sub : grid_subs_)
      sub.shutdown();
    for (ros::Subscriber& sub : plane_subs_)
      sub.shutdown();
    clear_service_.shutdown();
    grid_map_pub_.shutdown();
    costmap_pub_.shutdown();
    updates_pub_.shutdown();
    class_image_pub_.shutdown();
    reconfigure_.reset();
    tf_listener_.reset();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param<std::string>("base_frame", base_frame_, "base_footprint");
    pnh.param("tf_timeout", tf_timeout_s_, 0.05);
    std::vector<std::string> grids;
    pnh.param("grids", grids, std::vector<std::string> { "floor_classifier/grid_map" });
    if (grids.empty())
      grids = { "floor_classifier/grid_map" };
    // Where each camera stands on the robot, for occlusion: the optical frame of each grid's camera (optional,
    // parallel to ~grids); without it the camera's foot is base_footprint's origin.
    pnh.param("camera_frames", camera_frames_, std::vector<std::string>());
    camera_frames_.resize(grids.size());
    // The calibrations' latched ~plane topics: a fault there (a knocked camera) makes the remembered floor unknown.
    std::vector<std::string> planes;
    pnh.param("planes", planes, std::vector<std::string> { "floor_calibration/plane" });
    health_.setTransformName("tf " + odomFrame() + " -> " + base_frame_);

    tf_buffer_.reset(new tf2_ros::Buffer);
    tf_listener_.reset(new tf2_ros::TransformListener(*tf_buffer_, nh));
    reconfigure_.reset(new dynamic_reconfigure::Server<MapperConfig>(reconfigure_mutex_, pnh));
    reconfigure_->setCallback([this](MapperConfig& config, uint32_t level) { reconfigure(config, level); });

    diagnostics_.reset(new diagnostic_updater::Updater(nh, pnh, getName()));
    diagnostics_->setHardwareID("floor mapper");
    diagnostics_->add("mapper", this, &FloorMapperNodelet::diagnose);
    diagnostics_timer_ = diagnosticsTimer(nh, *diagnostics_);

    grid_map_pub_ = pnh.advertise<GridMap>("grid_map", 1);
    costmap_pub_ = pnh.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
    updates_pub_ = pnh.advertise<map_msgs::OccupancyGridUpdate>("costmap_updates", 10);
    class_image_pub_ = pnh.advertise<sensor_msgs::Image>("class_image", 1);
    clear_service_ = pnh.advertiseService("clear", &FloorMapperNodelet::onClear, this);
    for (std::size_t i = 0; i < grids.size(); ++i)
    {
      grid_subs_.push_back(
          nh.subscribe<GridMap>(grids[i], 2, [this, i](const GridMap::ConstPtr& msg) { onGrid(msg, i); }));
      NODELET_INFO("fusing %s into the floor map in %s", grid_subs_.back().getTopic().c_str(), odomFrame().c_str());
    }
    for (const std::string& plane : planes)
    {
      const std::string topic = nh.resolveName(plane);
      plane_waits_.emplace_back(new TopicWait(15.0, 60.0));  // a calibration from scratch may take its timeout, 15 s
      plane_waits_.back()->subscribed(topic,
                                      "the calibration has not published one (still calibrating, refused?) or ~planes "
                                      "does not name the calibrations' ~plane topics; until one comes the mapper "
                                      "cannot tell a knocked camera",
                                      ros::WallTime::now().toSec());
      TopicWait* wait = plane_waits_.back().get();
      plane_subs_.push_back(nh.subscribe<FloorPlane>(topic, 1,
                                                     [this, topic, wait](const FloorPlane::ConstPtr& msg)
                                                     {
                                                       wait->received();
                                                       onPlane(topic, *msg);
                                                     }));
    }
    health_timer_ =
        nh.createTimer(ros::Duration(kHealthCheckPeriodS), [this](const ros::TimerEvent&) { checkHealth(); });
  }

  std::string odomFrame()
  {
    std::lock_guard<std::mutex> lock(config_mutex_);
    return odom_frame_;
  }

  void reconfigure(MapperConfig& config, uint32_t /*level*/)
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    FloorMapParams params = mapperParamsFromConfig(config, params_);
    const std::string why = params.validate();
    if (!why.empty())
    {
      NODELET_ERROR("reconfigure refused, keeping the previous parameters: %s", why.c_str());
      return;
    }
    MapperInputHealthParams health = health_.params();
    health.stale_s = config.stale_timeout;
    health.tf_lost_s = config.tf_lost_timeout;
    health.forget_radius_m = config.degraded_forget_radius;
    const std::string health_why = health.validate();
    if (!health_why.empty())
    {
      NODELET_ERROR("reconfigure refused, keeping the previous parameters: %s", health_why.c_str());
      return;
    }
    health_.setParams(health);
    params_ = params;
    if (map_)
      map_->setParams(params_);  // a new size clears the map
    std::lock_guard<std::mutex> config_lock(config_mutex_);
    if (!config.odom_frame.empty() && config.odom_frame != odom_frame_)
    {
      odom_frame_ = config.odom_frame;
      health_.setTransformName("tf " + odom_frame_ + " -> " + base_frame_);
      if (map_)
        map_->clear();  // the map's cells are in the old frame
    }
    publish_period_s_ = config.publish_rate > 0.0 ? 1.0 / config.publish_rate : 0.0;
    full_period_s_ = config.full_rate > 0.0 ? 1.0 / config.full_rate : 0.0;
    window_step_m_ = config.window_step;
  }

  bool onClear(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response)
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (map_)
      map_->clear();
    last_event_ = "cleared by ~clear";
    ++clears_;
    NODELET_INFO("floor map cleared (~clear service)");
    response.success = true;
    response.message = "floor map cleared";
    return true;
  }

  void onGrid(const GridMap::ConstPtr& msg, std::size_t source)
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    ++grids_received_;
    last_input_address_ = reinterpret_cast<std::uintptr_t>(msg.get());
    GridObservation obs;
    std::string why = fromGridMapMessage(*msg, base_frame_, obs);
    Pose2D pose;
    const std::string odom_frame = odomFrame();
    bool no_odometry = false;
    if (why.empty())
    {
      why = lookupPose(odom_frame, msg->info.header, pose);
      no_odometry = !why.empty();
      if (!no_odometry)
        health_.transformFound(msg->info.header.stamp.toSec());
    }
    if (why.empty() && !camera_frames_[source].empty())
      cameraFoot(camera_frames_[source], msg->info.header.frame_id, obs);
    if (!why.empty())
    {
      // Not fused: the map holds what it knew (never drivable from missing data: it only loses evidence).
      ++grids_refused_;
      if (no_odometry && !had_odometry_)
      {
        // The normal start: odometry's first transforms are not in yet. Said once; a WARN if it lasts.
        const StartupWait::Say say = odometry_wait_.tick();
        if (say == StartupWait::Say::kInfo)
          NODELET_INFO("waiting for the odometry (tf %s -> %s): nothing fused until it comes", odom_frame.c_str(),
                       msg->info.header.frame_id.c_str());
        else if (say == StartupWait::Say::kWarn)
          NODELET_WARN("still waiting for the odometry after %.0f s: %s", odometry_wait_.waitedS(), why.c_str());
        last_error_.clear();
        waiting_for_odometry_ = true;
        return;
      }
      last_error_ = why;
      if (log_throttle_.pass("refused", 5.0))
        NODELET_ERROR("grid not fused, the map holds: %s", why.c_str());
      return;
    }
    had_odometry_ = true;
    waiting_for_odometry_ = false;
    last_error_.clear();
    try
    {
      if (!map_ || map_->params().resolution_m != obs.geometry.resolution_m)
      {
        FloorMapParams params = params_;
        params.resolution_m = obs.geometry.resolution_m;  // the classifiers' cells
        params_ = params;
        map_.reset(new FloorMap(params_));
      }
      const FuseResult result = map_->fuse(obs, pose, msg->info.header.stamp.toSec());
      ++grids_fused_;
      health_.gridFused(ros::Time::now().toSec());
      last_fuse_ms_ = result.fuse_ms;
      last_fused_wall_ = ros::WallTime::now();
      if (result.cleared)
      {
        ++clears_;
        last_event_ = result.clear_reason;
        NODELET_WARN("%s", result.clear_reason.c_str());
      }
    }
    catch (const std::exception& e)
    {
      ++grids_refused_;
      last_error_ = std::string("fusion failed: ") + e.what();
      if (log_throttle_.pass("fuse", 5.0))
        NODELET_ERROR("%s", last_error_.c_str());
      return;
    }
    // Still degraded (a faulted calibration): what this grid added near the robot is not to be trusted either.
    applyHealthLocked(health_.check(ros::Time::now().toSec()), pose);
    publishLocked(msg->info.header.stamp, odom_frame, true);
  }

  void onPlane(const std::string& topic, const FloorPlane& plane)
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    health_.calibrationFault(topic, plane.fault);
  }

  /// The health timer: the latest odometry (it runs whether grids come or not), the verdict, the forgetting, and
  /// the map published when that changed it.
  void checkHealth()
  {
    for (std::size_t i = 0; i < plane_waits_.size(); ++i)
    {
      const std::string warning =
          plane_waits_[i]->check(ros::WallTime::now().toSec(), static_cast<int>(plane_subs_[i].getNumPublishers()));
      if (!warning.empty())
        NODELET_WARN("%s", warning.c_str());
    }
    const std::string odom_frame = odomFrame();
    bool have_pose = false;
    Pose2D robot;
    ros::Time transform_stamp;
    try
    {
      const geometry_msgs::TransformStamped t =
          tf_buffer_->lookupTransform(odom_frame, base_frame_, ros::Time(0), ros::Duration(0.0));
      robot.x_m = t.transform.translation.x;
      robot.y_m = t.transform.translation.y;
      robot.yaw_rad = yawOf(t.transform.rotation);
      transform_stamp = t.header.stamp;
      have_pose = true;
    }
    catch (const tf2::TransformException&)
    {
      // none yet, or not connected: the verdict says so once there was one
    }
    bool changed = false;
    {
      std::lock_guard<std::mutex> lock(map_mutex_);
      const ros::Time now = ros::Time::now();
      if (have_pose)
        health_.transformFound(transform_stamp.isZero() ? now.toSec() : transform_stamp.toSec());  // zero: static
      const MapperInputHealth::Verdict verdict = health_.check(now.toSec());
      changed = applyHealthLocked(verdict, have_pose ? robot : (map_ ? map_->lastPose() : Pose2D())) > 0;
      if (changed && map_)
        publishLocked(std::max(now, ros::Time(map_->lastStamp())), odom_frame, false);
    }
  }

  /// Forgets what the verdict says (hazards stay), near `robot`; says when the input degrades and when it is back.
  /// Returns the cells that lost their drivable evidence.
  int applyHealthLocked(const MapperInputHealth::Verdict& verdict, const Pose2D& robot)
  {
    if (verdict.degraded != health_verdict_.degraded || verdict.level != health_verdict_.level ||
        verdict.forget != health_verdict_.forget)
    {
      if (verdict.degraded && verdict.level == MapperInputHealth::Level::kError)
        NODELET_ERROR("input degraded: %s", verdict.reason.c_str());
      else if (verdict.degraded)
        NODELET_WARN("input degraded: %s", verdict.reason.c_str());
      else
        NODELET_INFO("input back (was: %s)", health_verdict_.reason.c_str());
    }
    health_verdict_ = verdict;
    if (!map_ || map_->empty() || verdict.forget == MapperInputHealth::Forget::kNothing)
      return 0;
    const int forgotten = verdict.forget == MapperInputHealth::Forget::kAll || verdict.forget_radius_m <= 0.0
                              ? map_->forgetDrivable()
                              : map_->forgetDrivable(robot.x_m, robot.y_m, verdict.forget_radius_m);
    cells_forgotten_ += static_cast<unsigned long>(forgotten);
    return forgotten;
  }

  std::string lookupPose(const std::string& odom_frame, const std_msgs::Header& header, Pose2D& pose)
  {
    try
    {
      // Until odometry's first transform, a grid does not wait tf_timeout for it at its stamp: a robot whose
      // odometry is not up yet would hold the callback that long on every grid. Once any is in, the wait covers
      // odometry that runs a little behind the grids.
      std::string why_not;
      if (!had_odometry_ && !tf_buffer_->canTransform(odom_frame, header.frame_id, ros::Time(0), &why_not))
        return "no transform " + odom_frame + " <- " + header.frame_id + " yet (odometry?): " + why_not;
      const geometry_msgs::TransformStamped t =
          tf_buffer_->lookupTransform(odom_frame, header.frame_id, header.stamp, ros::Duration(tf_timeout_s_));
      pose.x_m = t.transform.translation.x;
      pose.y_m = t.transform.translation.y;
      pose.yaw_rad = yawOf(t.transform.rotation);
      return std::string();
    }
    catch (const tf2::TransformException& e)
    {
      return "no transform " + odom_frame + " <- " + header.frame_id + " at the grid's stamp (odometry?): " + e.what();
    }
  }

  void cameraFoot(const std::string& camera_frame, const std::string& base_frame, GridObservation& obs)
  {
    try
    {
      const geometry_msgs::TransformStamped t =
          tf_buffer_->lookupTransform(base_frame, camera_frame, ros::Time(0), ros::Duration(0.0));
      obs.camera_xy_m = Eigen::Vector2d(t.transform.translation.x, t.transform.translation.y);
    }
    catch (const tf2::TransformException&)
    {
      // not calibrated yet: the default foot, base_footprint's origin
    }
  }

  /// `from_grid`: the map of a grid just fused (its latency is measured), else the health timer's.
  void publishLocked(const ros::Time& stamp, const std::string& odom_frame, bool from_grid)
  {
    const bool any = grid_map_pub_.getNumSubscribers() > 0 || costmap_pub_.getNumSubscribers() > 0 ||
                     updates_pub_.getNumSubscribers() > 0 || class_image_pub_.getNumSubscribers() > 0;
    const double period_s = publish_period_s_;
    if (!any || (period_s > 0.0 && (ros::WallTime::now() - last_publish_wall_).toSec() < period_s))
      return;
    last_publish_wall_ = ros::WallTime::now();
    map_->snapshot(stamp.toSec(), snapshot_);
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = odom_frame;
    if (grid_map_pub_.getNumSubscribers() > 0)
      grid_map_pub_.publish(toGridMapMessage(snapshot_, header));
    if (class_image_pub_.getNumSubscribers() > 0)
      class_image_pub_.publish(toClassImage(snapshot_, header));
    if (costmap_pub_.getNumSubscribers() > 0 || updates_pub_.getNumSubscribers() > 0)
      publishCostmapLocked(header);
    if (!from_grid)
      return;
    latencies_ms_.push_back((ros::Time::now() - stamp).toSec() * 1000.0);
    if (latencies_ms_.size() > 300)
      latencies_ms_.erase(latencies_ms_.begin(), latencies_ms_.begin() + 150);
  }

  // costmap_2d's static layer (subscribe_to_updates) takes ~costmap whenever one comes and applies
  // ~costmap_updates to it: the full map only when the window moves and at full_rate, the changed cells between.
  // Without an updates subscriber every costmap is full.
  void publishCostmapLocked(const std_msgs::Header& header)
  {
    costmap_window_ = costmapWindow(occupancyLayout(snapshot_.geometry), costmap_window_, window_step_m_);
    floor_features::toOccupancyGrid(snapshot_, costmap_window_, CostmapValues(), costmap_cells_);
    costmap_stream_.setFullPeriod(updates_pub_.getNumSubscribers() > 0 ? full_period_s_.load() : 0.0);
    const CostmapStream::Message message = costmap_stream_.next(costmap_window_, costmap_cells_, header.stamp.toSec());
    if (message.send == CostmapStream::Send::kFull)
    {
      costmap_pub_.publish(occupancyGridOf(costmap_window_, header, costmap_cells_));
      ++costmaps_full_;
    }
    else if (message.send == CostmapStream::Send::kUpdate)
    {
      map_msgs::OccupancyGridUpdatePtr update(new map_msgs::OccupancyGridUpdate);
      update->header = header;
      update->x = message.box.x;
      update->y = message.box.y;
      update->width = static_cast<std::uint32_t>(message.box.width);
      update->height = static_cast<std::uint32_t>(message.box.height);
      cellsOf(costmap_cells_, costmap_window_.width, message.box, update->data);
      updates_pub_.publish(update);
      ++costmap_updates_;
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(map_mutex_);
    using diagnostic_msgs::DiagnosticStatus;
    const double since_s = grids_fused_ ? (ros::WallTime::now() - last_fused_wall_).toSec() : -1.0;
    // The verdict the timer last applied: a reason said here has been acted on (the map published).
    if (health_verdict_.degraded)
      status.summary(health_verdict_.level == MapperInputHealth::Level::kError || !last_error_.empty()
                         ? DiagnosticStatus::ERROR
                         : DiagnosticStatus::WARN,
                     health_verdict_.reason + (last_error_.empty() ? std::string() : "; " + last_error_));
    else if (!last_error_.empty())
      status.summary(DiagnosticStatus::ERROR, last_error_);
    else if (waiting_for_odometry_)
      status.summary(DiagnosticStatus::OK, "waiting for the odometry (tf odom -> base_footprint)");
    else if (grids_fused_ == 0)
      status.summary(DiagnosticStatus::OK, "waiting for grids");
    else
      status.summary(DiagnosticStatus::OK, "mapping");
    status.add("input", health_verdict_.degraded ? health_verdict_.reason : std::string("fresh"));
    status.add("cells forgotten (degraded input)", cells_forgotten_);
    status.add("grids received", grids_received_);
    status.add("grids fused", grids_fused_);
    status.add("grids refused", grids_refused_);
    status.add("rate [Hz]", static_cast<double>(grids_fused_ - fused_at_last_diagnosis_));
    fused_at_last_diagnosis_ = grids_fused_;
    status.add("map clears", clears_);
    status.add("costmaps sent in full", costmaps_full_);
    status.add("costmap updates sent", costmap_updates_);
    status.add("odometry", last_event_.empty() ? std::string("no jump seen") : "last clear: " + last_event_);
    status.add("map age [s]", since_s);
    status.add("fuse time [ms]", last_fuse_ms_);
    if (!latencies_ms_.empty())
    {
      std::vector<double> sorted = latencies_ms_;
      std::sort(sorted.begin(), sorted.end());
      status.add("latency median [ms]", sorted[sorted.size() / 2]);
      status.add("latency p99 [ms]", sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)]);
    }
    // In one manager this is the address of the classifier's own message: zero copy (rostest checks it).
    status.add("last input address", std::to_string(last_input_address_));
    if (map_ && !snapshot_.layers.empty())
      for (int c = 0; c < kNumFloorClasses; ++c)
        status.add(std::string("cells ") + floorClassName(static_cast<FloorClass>(c)), snapshot_.class_counts[c]);
  }

  std::string base_frame_;
  double tf_timeout_s_ = 0.05;
  std::vector<std::string> camera_frames_;

  std::mutex config_mutex_;  // odom_frame_
  std::string odom_frame_ = "odom";
  std::atomic<double> publish_period_s_ { 0.0 };
  std::atomic<double> full_period_s_ { 1.0 };
  std::atomic<double> window_step_m_ { 0.5 };
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<MapperConfig>> reconfigure_;

  std::mutex map_mutex_;  // everything below
  FloorMapParams params_;
  std::unique_ptr<FloorMap> map_;  // made with the first grid's resolution
  FusedGrid snapshot_;
  OccupancyLayout costmap_window_;  // where ~costmap is; width 0: none yet
  std::vector<std::int8_t> costmap_cells_;
  CostmapStream costmap_stream_;
  unsigned long costmaps_full_ = 0, costmap_updates_ = 0;
  LogThrottle log_throttle_;
  std::string last_error_;
  std::string last_event_;
  StartupWait odometry_wait_;  // before the first transform: expected, not an error
  bool had_odometry_ = false;
  bool waiting_for_odometry_ = false;
  unsigned long grids_received_ = 0, grids_fused_ = 0, grids_refused_ = 0, fused_at_last_diagnosis_ = 0, clears_ = 0;
  double last_fuse_ms_ = 0.0;
  ros::WallTime last_fused_wall_, last_publish_wall_;
  std::uintptr_t last_input_address_ = 0;
  std::vector<double> latencies_ms_;
  MapperInputHealth health_;
  MapperInputHealth::Verdict health_verdict_;  // the last one applied
  unsigned long cells_forgotten_ = 0;

  std::vector<ros::Subscriber> grid_subs_;
  std::vector<std::unique_ptr<TopicWait>> plane_waits_;  // parallel to plane_subs_
  std::vector<ros::Subscriber> plane_subs_;
  ros::ServiceServer clear_service_;
  ros::Publisher grid_map_pub_, costmap_pub_, updates_pub_, class_image_pub_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Timer diagnostics_timer_;
  ros::Timer health_timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace floor_features

PLUGINLIB_EXPORT_CLASS(floor_features::FloorMapperNodelet, nodelet::Nodelet)
