// Lookup in the parameter table by name: setting and reading a tunable by its ROS name, and the messages for a
// name that is not the node's (whose it is, or the tunable a misspelt name was probably meant to be).
#include "floor_features/io/param_table.h"

#include "param_table_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <type_traits>
#include <variant>

namespace floor_features
{
namespace param_detail
{
namespace
{
std::string formatNumber(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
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

template <class P>
std::string unknownNameMessage(const std::string& name)
{
  const char* node = paramNodeName(tableOf<P>().node);
  if (Lookup<P>::isNodeletOnly(name))
    return "'" + name + "' is a setting of the " + node + " nodelet itself, with no effect on files";
  if (const char* owner = Lookup<P>::otherOwner(name))
    return "'" + name + "' is a " + owner + " parameter, not " + node + "'s";
  std::string message = "unknown " + std::string(node) + " parameter '" + name + "'";
  const std::string nearest = Lookup<P>::nearestName(name, std::max<std::size_t>(2, name.size() / 3));
  if (!nearest.empty())
    message += " (did you mean " + nearest + "?)";
  return message;
}

template <class P>
bool setValue(P& params, const std::string& name, double value, std::string* error)
{
  const Row<P>* row = Lookup<P>::findRow(name);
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
bool getValue(const P& params, const std::string& name, double& value)
{
  const Row<P>* row = Lookup<P>::findRow(name);
  if (!row)
    return false;
  P copy = params;  // the accessors take a mutable struct
  value = readField(row->field(copy));
  return true;
}

template <class Q>
struct NodeOf
{
  using Params = Q;
};

/// The first node other than P's (calibration, classifier, mapper) for which has(NodeOf<Q>) holds; nullptr: none.
template <class P, class Has>
const char* firstOtherNode(Has has)
{
  if (!std::is_same<P, Cal>::value && has(NodeOf<Cal>()))
    return paramNodeName(ParamNode::kCalibration);
  if (!std::is_same<P, Cls>::value && has(NodeOf<Cls>()))
    return paramNodeName(ParamNode::kClassifier);
  if (!std::is_same<P, Map>::value && has(NodeOf<Map>()))
    return paramNodeName(ParamNode::kMapper);
  return nullptr;
}
}  // namespace

template <class P>
const Row<P>* Lookup<P>::findRow(const std::string& name)
{
  for (const Row<P>* row = tableOf<P>().begin(); row != tableOf<P>().end(); ++row)
    if (name == row->name)
      return row;
  return nullptr;
}

template <class P>
bool Lookup<P>::isNodeletOnly(const std::string& name)
{
  return std::find(tableOf<P>().nodelet_begin, tableOf<P>().nodelet_end, name) != tableOf<P>().nodelet_end;
}

template <class P>
const char* Lookup<P>::otherOwner(const std::string& name)
{
  return firstOtherNode<P>([&name](auto node)
                           { return Lookup<typename decltype(node)::Params>::findRow(name) != nullptr; });
}

template <class P>
const char* Lookup<P>::otherKnower(const std::string& name)
{
  if (const char* owner = Lookup<P>::otherOwner(name))
    return owner;
  return firstOtherNode<P>([&name](auto node) { return Lookup<typename decltype(node)::Params>::isNodeletOnly(name); });
}

template <class P>
std::string Lookup<P>::nearestName(const std::string& name, std::size_t max_distance)
{
  std::string best;
  std::size_t best_distance = max_distance + 1;
  for (const Row<P>* row = tableOf<P>().begin(); row != tableOf<P>().end(); ++row)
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
bool Lookup<P>::setText(P& params, const std::string& name, const std::string& raw, std::string* error)
{
  const Row<P>* row = Lookup<P>::findRow(name);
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

template struct Lookup<Cal>;
template struct Lookup<Cls>;
template struct Lookup<Map>;

}  // namespace param_detail

using namespace param_detail;

bool isNodeletOnlyParam(ParamNode node, const std::string& name)
{
  switch (node)
  {
    case ParamNode::kCalibration:
      return Lookup<Cal>::isNodeletOnly(name);
    case ParamNode::kClassifier:
      return Lookup<Cls>::isNodeletOnly(name);
    case ParamNode::kMapper:
      return Lookup<Map>::isNodeletOnly(name);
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
  return Lookup<CalibrationParams>::setText(params, name, text, error);
}
bool setParamText(ClassifierParams& params, const std::string& name, const std::string& text, std::string* error)
{
  return Lookup<ClassifierParams>::setText(params, name, text, error);
}
bool getParam(const CalibrationParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}
bool getParam(const ClassifierParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}

bool setParam(FloorMapParams& params, const std::string& name, double value, std::string* error)
{
  return setValue(params, name, value, error);
}
bool setParamText(FloorMapParams& params, const std::string& name, const std::string& text, std::string* error)
{
  return Lookup<FloorMapParams>::setText(params, name, text, error);
}
bool getParam(const FloorMapParams& params, const std::string& name, double& value)
{
  return getValue(params, name, value);
}

}  // namespace floor_features
