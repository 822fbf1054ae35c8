// What is wrong with a set of parameters, for people: a validate() adds one reason per failed check and returns
// them joined by "; ", with no separator left to trim at the end.
#pragma once

#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

namespace floor_features
{
/// Finite and within lo..hi (NaN is not).
inline bool isWithin(double value, double lo, double hi)
{
  return std::isfinite(value) && value >= lo && value <= hi;
}

class Reasons
{
public:
  /// Adds `reason` unless `ok` (write the condition as what must hold, so NaN fails it).
  void check(bool ok, const char* reason)
  {
    if (!ok)
      add() << reason;
  }
  /// "`name` must be positive (`value`)" unless it is (finite and > 0).
  void positive(double value, const char* name)
  {
    if (!(std::isfinite(value) && value > 0.0))
      add() << name << " must be positive (" << value << ")";
  }
  /// "`name` must not be negative" unless it is finite and >= 0.
  void notNegative(double value, const char* name)
  {
    if (!(std::isfinite(value) && value >= 0.0))
      add() << name << " must not be negative";
  }
  /// "`name` must be within lo..hi `unit` (`value`)" unless it is (finite, lo <= value <= hi).
  void within(double value, double lo, double hi, const char* name, const char* unit = "")
  {
    if (!isWithin(value, lo, hi))
      add() << name << " must be within " << lo << ".." << hi << (*unit ? " " : "") << unit << " (" << value << ")";
  }
  /// Adds the reasons of another validate() (a part's: already joined), if any.
  void include(const std::string& reasons)
  {
    if (!reasons.empty())
      add() << reasons;
  }
  /// Starts a new reason, to stream into (for a reason that carries the values).
  std::ostream& add()
  {
    if (any_)
      text_ << "; ";
    any_ = true;
    return text_;
  }
  /// True while nothing is wrong.
  bool empty() const { return !any_; }
  /// Empty when nothing is wrong.
  std::string str() const { return text_.str(); }

private:
  std::ostringstream text_;
  bool any_ = false;
};

}  // namespace floor_features
