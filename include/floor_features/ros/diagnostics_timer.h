// The timer that publishes a nodelet's diagnostics.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

namespace floor_features
{
/// A timer on `nh` that publishes `updater`'s diagnostics once every `period_s`. It forces each update: update()
/// waits a whole period from its last run, so a tick a little early would skip (every other second); the timer is
/// the period. `updater` must outlive the timer.
inline ros::Timer diagnosticsTimer(ros::NodeHandle& nh, diagnostic_updater::Updater& updater, double period_s = 1.0)
{
  return nh.createTimer(ros::Duration(period_s), [&updater](const ros::TimerEvent&) { updater.force_update(); });
}
}  // namespace floor_features
