// What scene.cpp (the scene file's sections) and scene_objects.cpp (its objects as primitives) share: the checked
// reading of a YAML map, a scene's error, class names, and the object builder. Not installed.
#pragma once

#include "floor_features/sim/simulator.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace floor_features
{
namespace scene_detail
{
/// A bad scene: the message names the object and the field.
struct SceneError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// ---- YAML reading with checked keys ---------------------------------------------------------------------

class Fields
{
public:
  Fields(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where))
  {
    if (!node_.IsMap())
      throw SceneError(where_ + ": must be a map");
  }

  bool has(const char* key)
  {
    used_.insert(key);
    return static_cast<bool>(node_[key]);
  }

  double number(const char* key, double fallback, bool required = false)
  {
    if (!has(key))
    {
      if (required)
        throw SceneError(where_ + ": missing '" + key + "'");
      return fallback;
    }
    double v;
    try
    {
      v = node_[key].as<double>();
    }
    catch (const YAML::Exception&)
    {
      throw SceneError(where_ + ": '" + key + "' must be a number");
    }
    if (!std::isfinite(v))
      throw SceneError(where_ + ": '" + key + "' must be finite");
    return v;
  }

  double positive(const char* key, double fallback, bool required = false)
  {
    const double v = number(key, fallback, required);
    if (!(v > 0.0))
      throw SceneError(where_ + ": '" + key + "' must be positive");
    return v;
  }

  Eigen::VectorXd vector(const char* key, int size, bool required = true, const Eigen::VectorXd& fallback = {})
  {
    if (!has(key))
    {
      if (required)
        throw SceneError(where_ + ": missing '" + key + "'");
      return fallback;
    }
    const YAML::Node v = node_[key];
    if (!v.IsSequence() || static_cast<int>(v.size()) != size)
      throw SceneError(where_ + ": '" + key + "' must be a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd out(size);
    for (int i = 0; i < size; ++i)
    {
      try
      {
        out[i] = v[i].as<double>();
      }
      catch (const YAML::Exception&)
      {
        throw SceneError(where_ + ": '" + key + "' must be a list of numbers");
      }
      if (!std::isfinite(out[i]))
        throw SceneError(where_ + ": '" + key + "' must be finite");
    }
    return out;
  }

  std::string text(const char* key, const std::string& fallback)
  {
    if (!has(key))
      return fallback;
    try
    {
      return node_[key].as<std::string>();
    }
    catch (const YAML::Exception&)
    {
      throw SceneError(where_ + ": '" + key + "' must be text");
    }
  }

  bool flag(const char* key, bool fallback)
  {
    if (!has(key))
      return fallback;
    try
    {
      return node_[key].as<bool>();
    }
    catch (const YAML::Exception&)
    {
      throw SceneError(where_ + ": '" + key + "' must be true or false");
    }
  }

  int integer(const char* key, int fallback, bool required = false)
  {
    const double v = number(key, fallback, required);
    if (v != std::floor(v) || std::abs(v) > 1e6)
      throw SceneError(where_ + ": '" + key + "' must be an integer");
    return static_cast<int>(v);
  }

  /// Rejects keys nobody asked for: a typo must not silently become a default.
  void checkUnused() const
  {
    for (const auto& kv : node_)
    {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key))
        throw SceneError(where_ + ": unknown key '" + key + "'");
    }
  }

  const std::string& where() const { return where_; }

private:
  YAML::Node node_;
  std::string where_;
  std::set<std::string> used_;
};

inline FloorClass classFromName(const std::string& name, const std::string& where)
{
  for (int i = 0; i < kNumFloorClasses; ++i)
    if (name == floorClassName(static_cast<FloorClass>(i)))
      return static_cast<FloorClass>(i);
  throw SceneError(where + ": unknown class '" + name + "' (unknown, floor, ramp, bump, obstacle)");
}

// ---- Objects ----------------------------------------------------------------------------------------------

struct Built
{
  std::vector<Primitive> solids;
  std::vector<Primitive> cuts;
};

/// The primitives of one object of type `type` (box, cable, cylinder, wall, ramp, stairs, hole, drop) from its
/// fields (scene_objects.cpp).
Built buildObject(Fields& f, const std::string& type);
/// Sets how a primitive's top and sides are classified.
void setRules(Primitive& p, ClassRule top, FloorClass top_class, ClassRule side, FloorClass side_class);

}  // namespace scene_detail
}  // namespace floor_features
