#include "floor_features/io/param_table.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <variant>

namespace floor_features
{
namespace
{
// ---------------------------------------------------------------------------------------------
// The table: one row a tunable, ROS name -> core field, with the cfg's range. The row's type is the field's.
using FieldRef = std::variant<double*, int*, bool*, std::size_t*>;

template <class P>
struct Row
{
  const char* name;  // as in cfg/*.cfg
  double min, max;   // as in cfg/*.cfg
  FieldRef (*field)(P&);
  /// An int row's value names (cfg enum constants) in value order, null-terminated; text may name them.
  const char* const* names = nullptr;
};

template <class T>
struct MemberOf;
template <class C, class F>
struct MemberOf<F C::*>
{
  using Class = C;
};
/// The row's accessor for a direct member, field<&CalibrationParams::max_rms_m>, or for a member of a member,
/// field<&ClassifierParams::thesis, &ThesisParams::bump_gradient_m>.
template <auto M, auto... Nested>
FieldRef field(typename MemberOf<decltype(M)>::Class& params)
{
  if constexpr (sizeof...(Nested) == 0)
    return &(params.*M);
  else
    return field<Nested...>(params.*M);
}

using Cal = CalibrationParams;
using Cls = ClassifierParams;
using Map = FloorMapParams;

// cfg/Calibration.cfg
const Row<Cal> kCalibrationRows[] = {
  { "smooth_constant", 2, 400, field<&Cal::smooth_constant> },
  { "angle_bins", 10, 1000, field<&Cal::angle_bins> },
  { "height_bin", 0.001, 0.1, field<&Cal::height_bin_m> },
  { "min_floor_points", 100, 1000000, field<&Cal::min_floor_points> },
  { "min_inlier_fraction", 0.01, 1.0, field<&Cal::min_inlier_fraction> },
  { "max_rms", 0.001, 0.2, field<&Cal::max_rms_m> },
  { "min_height", 0.0, 5.0, field<&Cal::min_height_m> },
  { "max_height", 0.0, 5.0, field<&Cal::max_height_m> },
  { "min_pitch", -0.785, 1.57, field<&Cal::min_pitch_rad> },
  { "max_pitch", 0.0, 1.57, field<&Cal::max_pitch_rad> },
  { "max_abs_roll", 0.0, 1.57, field<&Cal::max_abs_roll_rad> },
  { "max_below_fraction", 0.0, 1.0, field<&Cal::max_below_fraction> },
  { "max_noise_a", 0.001, 0.2, field<&Cal::max_noise_a_m> },
  { "max_noise_b", 0.0005, 0.2, field<&Cal::max_noise_b_per_m> },
  { "platform_margin", 0.0, 5.0, field<&Cal::platform_margin_m> },
  { "max_normal_disagreement", 0.005, 0.5, field<&Cal::max_normal_disagreement_rad> },
  { "max_height_change", 0.01, 2.0, field<&Cal::max_height_change_m> },
  { "max_gravity_disagreement", 0.001, 0.5, field<&Cal::max_gravity_disagreement_rad> },
};
// ... and those the nodelet uses itself (no core field).
const char* const kCalibrationNodeletOnly[] = { "frames", "drift_warn_angle", "drift_warn_height" };

// cfg/Classifier.cfg
const char* const kSensorProfiles[] = { "kinect_v1", "realsense_d4xx", "tof", "measured", "custom", nullptr };
const Row<Cls> kClassifierRows[] = {
  { "resolution", 0.005, 0.2, [](Cls& p) -> FieldRef { return &p.grid.resolution_m; } },
  { "length_x", 0.5, 10.0, [](Cls& p) -> FieldRef { return &p.grid.length_x_m; } },
  { "length_y", 0.5, 10.0, [](Cls& p) -> FieldRef { return &p.grid.length_y_m; } },
  { "center_x", -10.0, 10.0, [](Cls& p) -> FieldRef { return &p.grid.center_m.x(); } },
  { "center_y", -10.0, 10.0, [](Cls& p) -> FieldRef { return &p.grid.center_m.y(); } },
  { "bump_gradient", 0.001, 0.2, field<&Cls::thesis, &ThesisParams::bump_gradient_m> },
  { "obstacle_gradient", 0.002, 0.5, field<&Cls::thesis, &ThesisParams::obstacle_gradient_m> },
  { "smoothing_window", 0.04, 3.0, field<&Cls::thesis, &ThesisParams::smoothing_window_m> },
  { "ramp_slope_min", 0.005, 0.5, field<&Cls::ramps, &RampParams::ramp_slope_min_rad> },
  { "ramp_slope_max", 0.01, 1.0, field<&Cls::ramps, &RampParams::ramp_slope_max_rad> },
  { "max_cross_slope", 0.005, 1.0, field<&Cls::ramps, &RampParams::max_cross_slope_rad> },
  { "drop_depth", 0.005, 1.0, field<&Cls::regions, &RegionParams::drop_depth_m> },
  { "min_bump_cells", 1, 100, field<&Cls::thesis, &ThesisParams::min_bump_cells> },
  { "min_range", 0.0, 5.0, field<&Cls::height_map, &HeightMapParams::min_range_m> },
  { "max_range", 0.5, 10.0, field<&Cls::height_map, &HeightMapParams::max_range_m> },
  { "max_height", 0.1, 5.0, field<&Cls::height_map, &HeightMapParams::max_height_m> },
  { "bump_max_height", 0.005, 0.3, field<&Cls::regions, &RegionParams::bump_max_height_m> },
  { "bump_min_height", 0.001, 0.05, field<&Cls::bumps, &BumpTestParams::bump_min_height_m> },
  { "sensor_profile", 0, 4, field<&Cls::noise, &NoiseParams::sensor_profile>, kSensorProfiles },
  { "depth_noise_a_m", 0.0, 0.05, field<&Cls::noise, &NoiseParams::depth_noise_a_m> },
  { "depth_noise_per_m", 0.0, 0.02, field<&Cls::noise, &NoiseParams::depth_noise_per_m> },
  { "depth_step_per_m", 0.0, 0.02, field<&Cls::noise, &NoiseParams::depth_step_per_m> },
  { "depth_noise_patch_px", 1.0, 16.0, field<&Cls::noise, &NoiseParams::depth_noise_patch_px> },
  { "texture_hole_max", 0.0, 3.0, field<&Cls::noise, &NoiseParams::texture_hole_max_m> },
  { "unjudgeable_sigmas", 0.0, 30.0, field<&Cls::noise, &NoiseParams::unjudgeable_sigmas> },
  { "bump_noise_sigmas", 1.0, 30.0, field<&Cls::bumps, &BumpTestParams::bump_noise_sigmas> },
  { "residual_noise_sigmas", 1.0, 30.0, field<&Cls::bumps, &BumpTestParams::residual_noise_sigmas> },
  { "spread_noise_sigmas", 1.0, 30.0, field<&Cls::bumps, &BumpTestParams::spread_noise_sigmas> },
  { "pixel_bump_sigmas", 0.0, 30.0, field<&Cls::bumps, &BumpTestParams::pixel_bump_sigmas> },
  { "pixel_bump_min_height", 0.001, 0.05, field<&Cls::bumps, &BumpTestParams::pixel_bump_min_height_m> },
  { "pixel_bump_false_rate", 1e-12, 0.1, field<&Cls::bumps, &BumpTestParams::pixel_bump_false_rate> },
  { "pixel_bump_min_fraction", 0.0, 1.0, field<&Cls::bumps, &BumpTestParams::pixel_bump_min_fraction> },
  { "min_bump_area", 0.0, 0.1, field<&Cls::thesis, &ThesisParams::min_bump_area_m2> },
  { "ramp_min_width", 0.0, 2.0, field<&Cls::ramps, &RampParams::ramp_min_width_m> },
  { "level_tolerance", 0.001, 0.05, field<&Cls::regions, &RegionParams::level_tolerance_m> },
  { "robot_half_width", 0.05, 2.0, field<&Cls::regions, &RegionParams::robot_half_width_m> },
  { "drop_edge_margin", 0.0, 0.2, field<&Cls::drops, &DropParams::drop_edge_margin_m> },
  { "smoothing_cuts_at_bumps", 0, 1, field<&Cls::thesis, &ThesisParams::smoothing_cuts_at_bumps> },
};
const char* const kClassifierNodeletOnly[] = { "stale_timeout" };

// cfg/Mapper.cfg (the map's resolution is the classifier's: the mapper takes it from the grids it receives)
const Row<Map> kMapperRows[] = {
  { "map_length", 1.0, 50.0, field<&Map::length_m> },
  { "min_evidence", 0.0, 20.0, field<&Map::min_evidence> },
  { "evidence_decay", 0.0, 1.0, field<&Map::evidence_decay> },
  { "hazard_enter_evidence", 0.05, 20.0, field<&Map::hazard_enter_evidence> },
  { "clear_evidence", 0.05, 100.0, field<&Map::clear_evidence> },
  { "full_confidence_points", 1, 1000, field<&Map::full_confidence_points> },
  { "full_confidence_sigma", 0.0005, 0.2, field<&Map::full_confidence_sigma_m> },
  { "filled_cell_weight", 0.0, 1.0, field<&Map::filled_cell_weight> },
  { "default_height_sigma", 0.0005, 0.2, field<&Map::default_height_sigma_m> },
  { "occlusion_shadow", 0.0, 10.0, field<&Map::occlusion_shadow_m> },
  { "max_height_jump_sigmas", 1.0, 100.0, field<&Map::max_height_jump_sigmas> },
  { "memory_time", 0.1, 3600.0, field<&Map::memory_s> },
  { "hazard_memory_time", 0.1, 86400.0, field<&Map::hazard_memory_s> },
  { "hazard_keep_radius", 0.0, 50.0, field<&Map::hazard_keep_radius_m> },
  { "max_speed", 0.1, 20.0, field<&Map::max_speed_m_s> },
  { "max_yaw_rate", 0.1, 20.0, field<&Map::max_yaw_rate_rad_s> },
  { "jump_tolerance", 0.0, 5.0, field<&Map::jump_tolerance_m> },
  { "jump_tolerance_angle", 0.0, 3.14, field<&Map::jump_tolerance_rad> },
  { "max_time_backwards", 0.0, 60.0, field<&Map::max_time_backwards_s> },
  { "footprint_front", -5.0, 5.0, field<&Map::footprint_front_m> },
  { "footprint_rear", -5.0, 5.0, field<&Map::footprint_rear_m> },
  { "footprint_width", 0.0, 5.0, field<&Map::footprint_width_m> },
};
const char* const kMapperNodeletOnly[] = { "odom_frame", "publish_rate" };

/// Everything the code below needs to know about one node's table.
template <class P>
struct Table;
template <>
struct Table<Cal>
{
  static constexpr ParamNode kNode = ParamNode::kCalibration;
  static constexpr const char* kWord = "calibration";  // in the node's namespace name
  static const Row<Cal>* begin() { return std::begin(kCalibrationRows); }
  static const Row<Cal>* end() { return std::end(kCalibrationRows); }
  static const char* const* nodeletBegin() { return std::begin(kCalibrationNodeletOnly); }
  static const char* const* nodeletEnd() { return std::end(kCalibrationNodeletOnly); }
};
template <>
struct Table<Cls>
{
  static constexpr ParamNode kNode = ParamNode::kClassifier;
  static constexpr const char* kWord = "classifier";
  static const Row<Cls>* begin() { return std::begin(kClassifierRows); }
  static const Row<Cls>* end() { return std::end(kClassifierRows); }
  static const char* const* nodeletBegin() { return std::begin(kClassifierNodeletOnly); }
  static const char* const* nodeletEnd() { return std::end(kClassifierNodeletOnly); }
};
template <>
struct Table<Map>
{
  static constexpr ParamNode kNode = ParamNode::kMapper;
  static constexpr const char* kWord = "mapper";
  static const Row<Map>* begin() { return std::begin(kMapperRows); }
  static const Row<Map>* end() { return std::end(kMapperRows); }
  static const char* const* nodeletBegin() { return std::begin(kMapperNodeletOnly); }
  static const char* const* nodeletEnd() { return std::end(kMapperNodeletOnly); }
};

// ---------------------------------------------------------------------------------------------
void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

std::string lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string formatNumber(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

ParamType typeOf(const FieldRef& ref)
{
  if (std::holds_alternative<double*>(ref))
    return ParamType::kDouble;
  return std::holds_alternative<bool*>(ref) ? ParamType::kBool : ParamType::kInt;
}

double readField(const FieldRef& ref)
{
  return std::visit([](auto* value) { return static_cast<double>(*value); }, ref);
}

template <class P>
const Row<P>* findRow(const std::string& name)
{
  for (const Row<P>* row = Table<P>::begin(); row != Table<P>::end(); ++row)
    if (name == row->name)
      return row;
  return nullptr;
}

template <class P>
bool isNodeletOnly(const std::string& name)
{
  return std::find(Table<P>::nodeletBegin(), Table<P>::nodeletEnd(), name) != Table<P>::nodeletEnd();
}

/// The other node whose table has a tunable of that name (nullptr: none).
template <class P>
const char* otherOwner(const std::string& name)
{
  if (!std::is_same<P, Cal>::value && findRow<Cal>(name))
    return paramNodeName(ParamNode::kCalibration);
  if (!std::is_same<P, Cls>::value && findRow<Cls>(name))
    return paramNodeName(ParamNode::kClassifier);
  if (!std::is_same<P, Map>::value && findRow<Map>(name))
    return paramNodeName(ParamNode::kMapper);
  return nullptr;
}

/// The other node that knows the name, as a tunable or as a setting of its nodelet (nullptr: none).
template <class P>
const char* otherKnower(const std::string& name)
{
  if (const char* owner = otherOwner<P>(name))
    return owner;
  if (!std::is_same<P, Cal>::value && isNodeletOnly<Cal>(name))
    return paramNodeName(ParamNode::kCalibration);
  if (!std::is_same<P, Cls>::value && isNodeletOnly<Cls>(name))
    return paramNodeName(ParamNode::kClassifier);
  if (!std::is_same<P, Map>::value && isNodeletOnly<Map>(name))
    return paramNodeName(ParamNode::kMapper);
  return nullptr;
}

std::size_t editDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      current[j] = std::min({ previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1]) });
    previous.swap(current);
  }
  return previous[b.size()];
}

/// The node's tunable nearest to `name` within `max_distance` edits; empty when none.
template <class P>
std::string nearestName(const std::string& name, std::size_t max_distance)
{
  std::string best;
  std::size_t best_distance = max_distance + 1;
  for (const Row<P>* row = Table<P>::begin(); row != Table<P>::end(); ++row)
  {
    const std::size_t d = editDistance(name, row->name);
    if (d < best_distance)
    {
      best_distance = d;
      best = row->name;
    }
  }
  return best;
}

template <class P>
std::string unknownNameMessage(const std::string& name)
{
  const char* node = paramNodeName(Table<P>::kNode);
  if (isNodeletOnly<P>(name))
    return "'" + name + "' is a setting of the " + node + " nodelet itself, with no effect on files";
  if (const char* owner = otherOwner<P>(name))
    return "'" + name + "' is a " + owner + " parameter, not " + node + "'s";
  std::string message = "unknown " + std::string(node) + " parameter '" + name + "'";
  const std::string nearest = nearestName<P>(name, std::max<std::size_t>(2, name.size() / 3));
  if (!nearest.empty())
    message += " (did you mean " + nearest + "?)";
  return message;
}

template <class P>
bool setValue(P& params, const std::string& name, double value, std::string* error)
{
  const Row<P>* row = findRow<P>(name);
  if (!row)
  {
    setError(error, unknownNameMessage<P>(name));
    return false;
  }
  const FieldRef ref = row->field(params);
  const ParamType type = typeOf(ref);
  if (!std::isfinite(value) || (type != ParamType::kDouble && value != std::floor(value)))
  {
    setError(error, name + " must be " +
                        (type == ParamType::kDouble ? "a finite number"
                         : type == ParamType::kInt  ? "an integer"
                                                    : "true or false") +
                        ", not " + formatNumber(value));
    return false;
  }
  if (value < row->min || value > row->max)
  {
    setError(error, name + " = " + formatNumber(value) + " is outside its range " + formatNumber(row->min) + " .. " +
                        formatNumber(row->max));
    return false;
  }
  std::visit([value](auto* field) { *field = static_cast<std::remove_pointer_t<decltype(field)>>(value); }, ref);
  return true;
}

template <class P>
bool setText(P& params, const std::string& name, const std::string& raw, std::string* error)
{
  const Row<P>* row = findRow<P>(name);
  if (!row)
  {
    setError(error, unknownNameMessage<P>(name));
    return false;
  }
  std::string text = raw;
  text.erase(0, text.find_first_not_of(" \t"));
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  P scratch;
  if (typeOf(row->field(scratch)) == ParamType::kBool)
  {
    const std::string word = lower(text);
    if (word == "true" || word == "1")
      return setValue(params, name, 1.0, error);
    if (word == "false" || word == "0")
      return setValue(params, name, 0.0, error);
    setError(error, name + " must be true or false, not '" + raw + "'");
    return false;
  }
  if (row->names)
  {
    const std::string word = lower(text);
    for (int k = 0; row->names[k]; ++k)
      if (word == row->names[k])
        return setValue(params, name, k, error);
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
  {
    std::string names;
    for (int k = 0; row->names && row->names[k]; ++k)
      names += (k ? ", " : "") + std::string(row->names[k]);
    setError(error, name + " must be a number" + (names.empty() ? std::string() : " or one of " + names) + ", not '" +
                        raw + "'");
    return false;
  }
  return setValue(params, name, value, error);
}

template <class P>
bool getValue(const P& params, const std::string& name, double& value)
{
  const Row<P>* row = findRow<P>(name);
  if (!row)
    return false;
  P copy = params;  // the accessors take a mutable struct
  value = readField(row->field(copy));
  return true;
}

template <class P>
std::vector<ParamChange> changes(const P& params)
{
  std::vector<ParamChange> out;
  P current = params;
  P defaults;
  for (const Row<P>* row = Table<P>::begin(); row != Table<P>::end(); ++row)
  {
    const double value = readField(row->field(current));
    const double default_value = readField(row->field(defaults));
    if (value != default_value)
      out.push_back({ row->name, typeOf(row->field(current)), value, default_value });
  }
  return out;
}

template <class P>
std::vector<ParamInfo> infos()
{
  std::vector<ParamInfo> out;
  P scratch;
  for (const Row<P>* row = Table<P>::begin(); row != Table<P>::end(); ++row)
    out.push_back({ row->name, typeOf(row->field(scratch)), row->min, row->max, true });
  for (const char* const* name = Table<P>::nodeletBegin(); name != Table<P>::nodeletEnd(); ++name)
  {
    ParamInfo info;
    info.name = *name;
    info.core = false;
    out.push_back(info);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Parameter files.

/// A map of the file whose last path component names the node (or the root of a flat file).
struct Section
{
  std::string path;
  YAML::Node map;
};

/// dynparam dump writes its Python Config objects as `!!python/object/new:...Config {dictitems: {...}, state: []}`:
/// the map inside `dictitems` is the parameters.
YAML::Node unwrapped(const YAML::Node& node)
{
  const YAML::Node& map = node;  // const: operator[] must not insert
  if (map.IsMap() && map["dictitems"] && map["dictitems"].IsMap())
    return map["dictitems"];
  return node;
}

/// Finds the maps named for any node below `node`; dynparam's `groups` is not descended into.
void findNodeMaps(const YAML::Node& node, const std::string& path, const std::string& word,
                  std::vector<Section>& wanted, bool& any_node_map)
{
  for (const auto& entry : node)
  {
    const YAML::Node value = unwrapped(entry.second);
    if (!value.IsMap() || !entry.first.IsScalar())
      continue;
    const std::string key = entry.first.Scalar();
    const std::string child = path + "/" + key;
    const std::string key_lower = lower(key);
    if (key_lower.find("calibration") != std::string::npos || key_lower.find("classifier") != std::string::npos ||
        key_lower.find("mapper") != std::string::npos)
    {
      any_node_map = true;
      if (key_lower.find(word) != std::string::npos)
        wanted.push_back({ child, value });
    }
    else if (key != "groups")
    {
      findNodeMaps(value, child, word, wanted, any_node_map);
    }
  }
}

template <class P>
bool applySection(const Section& section, const std::string& source, bool flat, P& params, std::string* error,
                  ParamFileReport& report)
{
  const std::string where = source + (flat ? std::string() : " (" + section.path + ")");
  if (flat)
  {
    // One node's dump, or a hand-written file of both: whose is it?
    bool own = false, other = false;
    std::string other_node;
    for (const auto& entry : section.map)
    {
      const std::string name = entry.first.Scalar();
      const bool in_own = findRow<P>(name) || isNodeletOnly<P>(name);
      const char* knower = otherKnower<P>(name);
      own = own || (in_own && !knower);
      if (knower && !in_own)
      {
        other = true;
        if (other_node.empty())
          other_node = knower;
      }
    }
    if (other && !own)
    {
      report.note = source + " holds " + other_node + " parameters only: none applied";
      return true;
    }
    if (other && own)
      for (const auto& entry : section.map)
        if (const char* owner = findRow<P>(entry.first.Scalar()) ? otherOwner<P>(entry.first.Scalar()) : nullptr)
        {
          const std::string mine = paramNodeName(Table<P>::kNode);
          setError(error, where + ": '" + entry.first.Scalar() + "' is a parameter of both " + mine + " and " + owner +
                              ", and this flat file holds several nodes' parameters; nest them under " + mine +
                              ": and " + owner + ":");
          return false;
        }
  }
  for (const auto& entry : section.map)
  {
    const std::string name = entry.first.Scalar();
    if (!findRow<P>(name))
    {
      const std::string nearest = nearestName<P>(name, 2);
      if (!nearest.empty() && !otherKnower<P>(name) && !isNodeletOnly<P>(name))
      {
        setError(error, where + ": unknown parameter '" + name + "' (did you mean " + nearest + "?)");
        return false;
      }
      report.ignored.push_back(name);
      continue;
    }
    std::string why;
    if (!entry.second.IsScalar() || !setText(params, name, entry.second.Scalar(), &why))
    {
      setError(error, where + ": " + (why.empty() ? name + " must be a single value" : why));
      return false;
    }
    report.applied.push_back(name);
  }
  return true;
}

template <class P>
bool applyYaml(const std::string& yaml, const std::string& source, P& params, std::string* error,
               ParamFileReport* report_out)
{
  YAML::Node root;
  try
  {
    root = unwrapped(YAML::Load(yaml));
  }
  catch (const YAML::Exception& e)
  {
    setError(error, source + ": not YAML: " + e.what());
    return false;
  }
  ParamFileReport report;
  P result = params;
  if (root.IsNull())
  {
    report.note = source + " is empty";
  }
  else if (!root.IsMap())
  {
    setError(error, source + ": a parameter file is a map of names to values (as rosparam dump writes it)");
    return false;
  }
  else
  {
    std::vector<Section> wanted;
    bool any_node_map = false;
    findNodeMaps(root, "", Table<P>::kWord, wanted, any_node_map);
    if (wanted.size() > 1)
    {
      std::string paths;
      for (const Section& s : wanted)
        paths += (paths.empty() ? "" : ", ") + s.path;
      setError(error, source + ": several " + Table<P>::kWord + " namespaces (" + paths + "): keep one");
      return false;
    }
    if (wanted.size() == 1)
    {
      report.section = wanted[0].path;
      if (!applySection(wanted[0], source, false, result, error, report))
        return false;
    }
    else if (any_node_map)
    {
      report.note = source + " has no namespace named for " + paramNodeName(Table<P>::kNode) + ": none applied";
    }
    else
    {
      report.section = "/";
      if (!applySection({ "/", root }, source, true, result, error, report))
        return false;
    }
  }
  params = result;
  if (report_out)
    *report_out = report;
  return true;
}

template <class P>
bool applyFile(const std::string& path, P& params, std::string* error, ParamFileReport* report)
{
  std::ifstream in(path);
  if (!in)
  {
    setError(error, "cannot read parameter file '" + path + "'");
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return applyYaml(buffer.str(), path, params, error, report);
}

}  // namespace

const char* paramNodeName(ParamNode node)
{
  switch (node)
  {
    case ParamNode::kCalibration:
      return "floor_calibration";
    case ParamNode::kClassifier:
      return "floor_classifier";
    case ParamNode::kMapper:
      return "floor_mapper";
  }
  return "";
}

std::vector<ParamInfo> paramInfos(ParamNode node)
{
  switch (node)
  {
    case ParamNode::kCalibration:
      return infos<Cal>();
    case ParamNode::kClassifier:
      return infos<Cls>();
    case ParamNode::kMapper:
      return infos<Map>();
  }
  return {};
}

bool isNodeletOnlyParam(ParamNode node, const std::string& name)
{
  switch (node)
  {
    case ParamNode::kCalibration:
      return isNodeletOnly<Cal>(name);
    case ParamNode::kClassifier:
      return isNodeletOnly<Cls>(name);
    case ParamNode::kMapper:
      return isNodeletOnly<Map>(name);
  }
  return false;
}

bool setParam(CalibrationParams& params, const std::string& name, double value, std::string* error)
{
  return setValue(params, name, value, error);
}
bool setParam(ClassifierParams& params, const std::string& name, double value, std::string* error)
{
  return setValue(params, name, value, error);
}
bool setParamText(CalibrationParams& params, const std::string& name, const std::string& text, std::string* error)
{
  return setText(params, name, text, error);
}
bool setParamText(ClassifierParams& params, const std::string& name, const std::string& text, std::string* error)
{
  return setText(params, name, text, error);
}
bool getParam(const CalibrationParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}
bool getParam(const ClassifierParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}
std::vector<ParamChange> changedParams(const CalibrationParams& params)
{
  return changes(params);
}
std::vector<ParamChange> changedParams(const ClassifierParams& params)
{
  return changes(params);
}

bool setParam(FloorMapParams& params, const std::string& name, double value, std::string* error)
{
  return setValue(params, name, value, error);
}
bool setParamText(FloorMapParams& params, const std::string& name, const std::string& text, std::string* error)
{
  return setText(params, name, text, error);
}
bool getParam(const FloorMapParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}
std::vector<ParamChange> changedParams(const FloorMapParams& params)
{
  return changes(params);
}

std::string formatParamValue(ParamType type, double value)
{
  if (type == ParamType::kBool)
    return value != 0.0 ? "true" : "false";
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string describeChanges(const std::vector<ParamChange>& changes)
{
  std::string out;
  for (const ParamChange& c : changes)
    out += (out.empty() ? "" : ", ") + c.name + "=" + formatParamValue(c.type, c.value) + " (default " +
           formatParamValue(c.type, c.default_value) + ")";
  return out;
}

bool applyParamFile(const std::string& path, CalibrationParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamFile(const std::string& path, ClassifierParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, CalibrationParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, ClassifierParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}

bool applyParamFile(const std::string& path, FloorMapParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, FloorMapParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}

}  // namespace floor_features
