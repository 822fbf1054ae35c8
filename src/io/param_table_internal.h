// What param_rows.cpp (the table of rows), param_lookup.cpp (lookup by name, suggestions) and param_files.cpp
// (YAML parameter files) share: a row, a node's table, and the lookups the files use. Not installed.
#pragma once

#include "floor_features/io/param_table.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <variant>

namespace floor_features
{
namespace param_detail
{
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

using Cal = CalibrationParams;
using Cls = ClassifierParams;
using Map = FloorMapParams;

/// Everything the code needs to know about one node's table.
template <class P>
struct Table
{
  ParamNode node;
  const char* word;  ///< in the node's namespace name
  const Row<P>* rows_begin;
  const Row<P>* rows_end;
  const char* const* nodelet_begin;  ///< the names the nodelet uses itself (no core field)
  const char* const* nodelet_end;
  const Row<P>* begin() const { return rows_begin; }
  const Row<P>* end() const { return rows_end; }
};
/// The table of P's node (param_rows.cpp, for CalibrationParams, ClassifierParams and FloorMapParams).
template <class P>
const Table<P>& tableOf();

inline void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

inline std::string lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

inline ParamType typeOf(const FieldRef& ref)
{
  if (std::holds_alternative<double*>(ref))
    return ParamType::kDouble;
  return std::holds_alternative<bool*>(ref) ? ParamType::kBool : ParamType::kInt;
}

inline double readField(const FieldRef& ref)
{
  return std::visit([](auto* value) { return static_cast<double>(*value); }, ref);
}

/// The lookups by name in P's table that the files use (param_lookup.cpp, for the three nodes' parameters).
template <class P>
struct Lookup
{
  static const Row<P>* findRow(const std::string& name);
  static bool isNodeletOnly(const std::string& name);
  /// The other node whose table has a tunable of that name (nullptr: none).
  static const char* otherOwner(const std::string& name);
  /// The other node that knows the name, as a tunable or as a setting of its nodelet (nullptr: none).
  static const char* otherKnower(const std::string& name);
  /// The node's tunable nearest to `name` within `max_distance` edits; empty when none.
  static std::string nearestName(const std::string& name, std::size_t max_distance);
  /// Sets a tunable from text: a number, true/false, or one of an int row's value names.
  static bool setText(P& params, const std::string& name, const std::string& raw, std::string* error);
};

}  // namespace param_detail
}  // namespace floor_features
