// floor_features/floor_calibration in one manager with the scene player (see floor_calibration.test).
#include <floor_features/FloorPlane.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double kDegToRad = M_PI / 180.0;
// level_floor.yaml: the camera's optical centre 1.0 m above the floor, optical axis 40 deg below the horizontal.
constexpr double kSceneHeightM = 1.0;
constexpr double kScenePitchRad = 40.0 * kDegToRad;

bool spinUntil(const std::function<bool()>& done, double timeout_s)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && !done() && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    ros::WallDuration(0.02).sleep();
  }
  return done();
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

// One calibration nodelet loaded into /manager under `name` with the given private parameters, and what it
// publishes (~plane, its diagnostics) and logs.
class CalibrationUnderTest
{
public:
  CalibrationUnderTest(ros::NodeHandle& nh, const std::string& name, const std::string& file) : name_(name)
  {
    ros::param::set(name + "/calibration_file", file);
    ros::param::set(name + "/frames", 5);
    ros::param::set(name + "/drift_check_period", 0.5);
    plane_sub_ = nh.subscribe(name + "/plane", 10, &CalibrationUnderTest::onPlane, this);
    diagnostics_sub_ = nh.subscribe("/diagnostics", 50, &CalibrationUnderTest::onDiagnostics, this);
    log_sub_ = nh.subscribe("/rosout", 200, &CalibrationUnderTest::onLog, this);
    // Let the subscriptions connect before the nodelet logs its start-up messages.
    ros::WallDuration(0.5).sleep();
    nodelet::NodeletLoad load;
    load.request.name = name;
    load.request.type = "floor_features/floor_calibration";
    loaded_ = ros::service::call("/manager/load_nodelet", load) && load.response.success;
  }

  ~CalibrationUnderTest()
  {
    nodelet::NodeletUnload unload;
    unload.request.name = name_;
    ros::service::call("/manager/unload_nodelet", unload);
  }

  bool loaded() const { return loaded_; }
  const std::vector<floor_features::FloorPlane::ConstPtr>& planes() const { return planes_; }
  bool waitForPlane(std::size_t count, double timeout_s)
  {
    return spinUntil([&] { return planes_.size() >= count; }, timeout_s);
  }
  // Waits for a fresh status of this nodelet; its level and values by key.
  bool waitForStatus(const std::function<bool(const diagnostic_msgs::DiagnosticStatus&)>& done, double timeout_s)
  {
    status_.reset();
    return spinUntil([&] { return status_ && done(*status_); }, timeout_s);
  }
  const diagnostic_msgs::DiagnosticStatus& status() const { return *status_; }
  std::string describeStatus() const
  {
    if (!status_)
      return "no diagnostics from " + name_;
    std::string text = status_->name + ": " + status_->message;
    for (const auto& kv : status_->values)
      text += "; " + kv.key + " = " + kv.value;
    return text;
  }
  bool logged(const std::string& text) const
  {
    for (const std::string& line : log_)
    {
      if (line.find(text) != std::string::npos)
        return true;
    }
    return false;
  }
  bool callCalibrate(std_srvs::Trigger& trigger) { return ros::service::call(name_ + "/calibrate", trigger); }
  bool setMaxRms(double max_rms_m)
  {
    dynamic_reconfigure::Reconfigure reconfigure;
    dynamic_reconfigure::DoubleParameter value;
    value.name = "max_rms";
    value.value = max_rms_m;
    reconfigure.request.config.doubles.push_back(value);
    return ros::service::call(name_ + "/set_parameters", reconfigure);
  }

private:
  void onPlane(const floor_features::FloorPlane::ConstPtr& plane) { planes_.push_back(plane); }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& array)
  {
    for (const auto& status : array->status)
    {
      // diagnostic_updater names a status "<node name without the leading slash>: <task>".
      if (status.name.find(name_.substr(1) + ": ") == 0)
        status_.reset(new diagnostic_msgs::DiagnosticStatus(status));
    }
  }
  void onLog(const rosgraph_msgs::Log::ConstPtr& log) { log_.push_back(log->msg); }

  std::string name_;
  bool loaded_ = false;
  std::vector<floor_features::FloorPlane::ConstPtr> planes_;
  std::unique_ptr<diagnostic_msgs::DiagnosticStatus> status_;
  std::vector<std::string> log_;
  // Declared last, so destroyed first: no callback runs on members already destroyed.
  ros::Subscriber plane_sub_;
  ros::Subscriber diagnostics_sub_;
  ros::Subscriber log_sub_;
};

std::map<std::string, std::string> valuesOf(const diagnostic_msgs::DiagnosticStatus& status)
{
  std::map<std::string, std::string> values;
  for (const auto& kv : status.values)
    values[kv.key] = kv.value;
  return values;
}

void expectSceneFloor(const floor_features::FloorPlane& plane)
{
  EXPECT_NEAR(plane.height, kSceneHeightM, 0.02);
  EXPECT_NEAR(plane.pitch, kScenePitchRad, 1.0 * kDegToRad);
  EXPECT_NEAR(plane.roll, 0.0, 1.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(plane.plane[3], plane.height);
  EXPECT_EQ(plane.header.frame_id, "camera_depth_optical_frame");
}

// The tf tree as a fresh listener sees it: base_footprint -> camera_link -> camera_depth_optical_frame.
void expectComposedTree()
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(spinUntil(
      [&] { return buffer.canTransform("base_footprint", "camera_depth_optical_frame", ros::Time(0)); }, 10.0))
      << buffer.allFramesAsString();
  std::string parent;
  ASSERT_TRUE(buffer._getParent("camera_link", ros::Time(0), parent));
  EXPECT_EQ(parent, "base_footprint") << "the calibration must publish base_footprint -> camera_link";
  ASSERT_TRUE(buffer._getParent("camera_depth_optical_frame", ros::Time(0), parent));
  EXPECT_EQ(parent, "camera_link") << "the optical frame keeps its one parent";
  const Eigen::Isometry3d base_from_optical =
      tf2::transformToEigen(buffer.lookupTransform("base_footprint", "camera_depth_optical_frame", ros::Time(0)));
  // The optical centre above base_footprint's origin, the optical axis along x and 40 deg down.
  EXPECT_NEAR(base_from_optical.translation().x(), 0.0, 1e-6);
  EXPECT_NEAR(base_from_optical.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(base_from_optical.translation().z(), kSceneHeightM, 0.02);
  const Eigen::Vector3d axis = base_from_optical.linear().col(2);
  EXPECT_NEAR(axis.y(), 0.0, 1e-6);
  EXPECT_NEAR(std::atan2(-axis.z(), axis.x()), kScenePitchRad, 1.0 * kDegToRad);
}
}  // namespace

class FloorCalibration : public testing::Test
{
protected:
  void SetUp() override
  {
    char dir[] = "/tmp/floor_calibration_test.XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    dir_ = dir;
  }
  std::string dir_;
  ros::NodeHandle nh_;
};

TEST_F(FloorCalibration, CalibratesRefusesSavesLoadsAndComposesTheTree)
{
  const std::string file = dir_ + "/calibration.yaml";
  floor_features::FloorPlane::ConstPtr live;
  {
    // 1. No file: it calibrates at start-up, writes the file and publishes the plane and the tf.
    CalibrationUnderTest calibration(nh_, "/calib_a", file);
    ASSERT_TRUE(calibration.loaded());
    ASSERT_TRUE(calibration.waitForPlane(1, 30.0)) << "no ~plane after the start-up calibration";
    EXPECT_EQ(calibration.planes().back()->source, "live");
    expectSceneFloor(*calibration.planes().back());
    EXPECT_NE(readFile(file).find("version: 1"), std::string::npos) << readFile(file);
    expectComposedTree();

    // 2. Diagnostics: age, rms and (after drift_check_period) drift against the live frames.
    ASSERT_TRUE(calibration.waitForStatus(
        [](const diagnostic_msgs::DiagnosticStatus& s) { return valuesOf(s).count("drift angle [deg]") > 0; }, 10.0))
        << calibration.describeStatus();
    std::map<std::string, std::string> values = valuesOf(calibration.status());
    EXPECT_EQ(calibration.status().level, diagnostic_msgs::DiagnosticStatus::OK) << calibration.status().message;
    ASSERT_EQ(values.count("age [s]"), 1u);
    EXPECT_GE(std::stod(values["age [s]"]), 0.0);
    EXPECT_LT(std::stod(values["age [s]"]), 60.0);
    ASSERT_EQ(values.count("rms [mm]"), 1u);
    EXPECT_GT(std::stod(values["rms [mm]"]), 0.0);
    EXPECT_LT(std::stod(values["rms [mm]"]), 15.0);
    EXPECT_LT(std::abs(std::stod(values["drift angle [deg]"])), 0.5);
    EXPECT_LT(std::abs(std::stod(values["drift height [mm]"])), 10.0);
    EXPECT_EQ(values["tf published"], "yes");

    // 3. ~calibrate answers success with the figures.
    std_srvs::Trigger trigger;
    ASSERT_TRUE(calibration.callCalibrate(trigger));
    EXPECT_TRUE(trigger.response.success) << trigger.response.message;
    EXPECT_NE(trigger.response.message.find("pitch"), std::string::npos) << trigger.response.message;
    EXPECT_NE(trigger.response.message.find("height"), std::string::npos) << trigger.response.message;
    EXPECT_NE(trigger.response.message.find("rms"), std::string::npos) << trigger.response.message;
    ASSERT_TRUE(calibration.waitForPlane(2, 5.0));
    live = calibration.planes().back();
    expectSceneFloor(*live);
    const std::string saved_live = readFile(file);

    // 4. A 1 mm rms limit the Kinect's noise cannot meet: refused with the reason, the previous one kept.
    ASSERT_TRUE(calibration.setMaxRms(0.001));
    ASSERT_TRUE(calibration.callCalibrate(trigger));
    EXPECT_FALSE(trigger.response.success);
    EXPECT_NE(trigger.response.message.find("refused"), std::string::npos) << trigger.response.message;
    EXPECT_NE(trigger.response.message.find("rms"), std::string::npos) << trigger.response.message;
    ASSERT_TRUE(calibration.waitForStatus([](const diagnostic_msgs::DiagnosticStatus& s)
                                          { return s.message.find("keeping the previous") != std::string::npos; },
                                          5.0));
    EXPECT_EQ(calibration.status().level, diagnostic_msgs::DiagnosticStatus::WARN);
    EXPECT_EQ(calibration.planes().size(), 2u) << "a refused calibration must not publish a plane";
    EXPECT_EQ(readFile(file), saved_live) << "a refused calibration must not be saved";
    ASSERT_TRUE(calibration.setMaxRms(0.015));
    expectComposedTree();
  }

  {
    // 5. With the file: loaded at start-up, no recalibration, the same tf.
    CalibrationUnderTest calibration(nh_, "/calib_b", file);
    ASSERT_TRUE(calibration.loaded());
    ASSERT_TRUE(calibration.waitForPlane(1, 10.0));
    const floor_features::FloorPlane& loaded = *calibration.planes().back();
    EXPECT_EQ(loaded.source, file);
    EXPECT_NEAR(loaded.pitch, live->pitch, 1e-6);
    EXPECT_NEAR(loaded.height, live->height, 1e-6);
    EXPECT_NEAR(loaded.rms, live->rms, 1e-6);
    EXPECT_TRUE(calibration.logged("calibration loaded from " + file));
    EXPECT_FALSE(calibration.logged("no saved calibration"));
    expectComposedTree();
    spinUntil([] { return false; }, 1.0);
    EXPECT_EQ(calibration.planes().size(), 1u) << "loaded from the file, it must not recalibrate";
  }

  const std::string saved = readFile(file);
  const struct
  {
    const char* name;
    std::string text;
    const char* error;
  } bad_files[] = {
    { "/calib_corrupt", "version: [1\nplane: {{{\n", "cannot use the calibration file" },
    { "/calib_version", std::string(saved).replace(saved.find("version: 1"), 10, "version: 99"), "version 99" },
  };
  for (const auto& bad : bad_files)
  {
    // 6. A corrupt or other-version file: a clear error, then calibration from the frames, saved over it.
    const std::string bad_file = dir_ + "/" + (bad.name + 1) + ".yaml";
    writeFile(bad_file, bad.text);
    CalibrationUnderTest calibration(nh_, bad.name, bad_file);
    ASSERT_TRUE(calibration.loaded());
    ASSERT_TRUE(calibration.waitForPlane(1, 30.0)) << bad.name;
    EXPECT_EQ(calibration.planes().back()->source, "live") << bad.name;
    expectSceneFloor(*calibration.planes().back());
    EXPECT_TRUE(spinUntil([&] { return calibration.logged(bad.error) && calibration.logged(bad_file); }, 5.0))
        << bad.name << ": no error naming the file";
    EXPECT_NE(readFile(bad_file).find("version: 1"), std::string::npos) << readFile(bad_file);
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "floor_calibration_test");
  return RUN_ALL_TESTS();
}
