// floor_sim drive: a scene's trajectory as a SEQUENCE.csv of depth PNGs with poses, for floor_tool fuse.
#include "commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace floor_features
{
namespace sim_tool
{
namespace
{
int runDrive(const std::vector<std::string>& args_in)
{
  std::vector<std::string> args = args_in;
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h"))
  {
    std::printf(
        "floor_sim drive SCENE.yaml --out DIR [--rate HZ (30)] [--seconds S (the trajectory's)] [--no-truth]\n"
        "                [--ideal] [--seed N]\n"
        "Renders frame i at t = i / rate (noise frame index i) with the robot and the objects where the scene's\n"
        "trajectory has them, and writes into DIR:\n"
        "  SEQUENCE.csv           file,stamp,x,y,yaw: the frame's depth PNG, t [s], base_footprint in odom as the\n"
        "                         odometry reports it (the scene's odometry: drift and noise) [m, m, rad]\n"
        "  frame_NNNN_depth.png   16-bit depth [mm], 0 = no return\n"
        "  calibration.json       the exact calibration; intrinsics.txt: fx,fy,cx,cy\n"
        "  TRUTH.csv              the true pose of base_footprint in odom per frame\n"
        "  frame_NNNN_truth.yaml  the frame's visible truth in base_footprint (map_server map + PNGs; not with\n"
        "                         --no-truth)\n"
        "  truth_odom.yaml        every cell's true class in odom at the last frame, over the path + 3.5 m\n"
        "odom is the world frame at the start pose: base_footprint starts at (0, 0, 0).\n"
        "Then: floor_tool fuse DIR/SEQUENCE.csv --calibration DIR/calibration.json --intrinsics $(cat "
        "DIR/intrinsics.txt) ...\n");
    return 0;
  }
  const SceneOptions options = takeSceneOptions(args);
  const std::string out_dir = takeOption(args, "--out");
  if (out_dir.empty())
    throw std::invalid_argument("missing --out DIR");
  DriveRecordingOptions recording;
  const std::string rate_text = takeOption(args, "--rate");
  if (!rate_text.empty())
    recording.rate_hz = tool_common::parseNumber(rate_text, "--rate");
  const std::string seconds_text = takeOption(args, "--seconds");
  if (!seconds_text.empty())
  {
    recording.seconds = tool_common::parseNumber(seconds_text, "--seconds");
    if (recording.seconds < 0.0)
      throw std::invalid_argument("--seconds must not be negative");
  }
  const auto no_truth = std::find(args.begin(), args.end(), "--no-truth");
  if (no_truth != args.end())
  {
    recording.frame_truth = false;
    args.erase(no_truth);
  }
  if (!args.empty())
    throw std::invalid_argument("unexpected argument '" + args[0] + "'");
  const std::string why = recording.validate();
  if (!why.empty())
    throw std::invalid_argument(why);

  const Scene scene = loadScene(options);
  if (recording.seconds < 0.0 && !(trajectoryDuration(scene) > 0.0))
    throw std::invalid_argument("scene '" + scene.name + "' has no trajectory: give --seconds");
  const auto t0 = std::chrono::steady_clock::now();
  int frames = 0;
  std::string error;
  if (!writeDriveSequence(scene, recording, out_dir, &error, &frames))
    throw std::runtime_error(error);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const PlanarPose end = reportedOdometry(scene, (frames - 1) / recording.rate_hz);
  std::printf(
      "%s: %d frames at %.1f Hz (%.2f s) to %s/SEQUENCE.csv in %.1f s; last pose in odom %.3f %.3f m "
      "%.1f deg\n",
      scene.name.c_str(), frames, recording.rate_hz, (frames - 1) / recording.rate_hz, out_dir.c_str(), elapsed_s,
      end.x_m, end.y_m, end.yaw_rad * 180.0 / M_PI);
  return 0;
}

const bool registered = registerCommand(
    { "drive", "SCENE.yaml --out DIR [--rate HZ] [--seconds S] [--no-truth] [--ideal] [--seed N]",
      "a drive along the scene's trajectory: SEQUENCE.csv + depth PNGs, calibration, truth (floor_tool fuse)",
      &runDrive });

}  // namespace
}  // namespace sim_tool
}  // namespace floor_features
