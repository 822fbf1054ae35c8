// What is wrong with a set of parameters, for people: a validate() adds one reason per failed check and returns
// them joined by "; ", with no separator left to trim at the end.
#pragma once

#include <ostream>
#include <sstream>
#include <string>

namespace floor_features
{
class Reasons
{
public:
  /// Adds `reason` unless `ok` (write the condition as what must hold, so NaN fails it).
  void check(bool ok, const char* reason)
  {
    if (!ok)
      add() << reason;
  }
  /// Starts a new reason, to stream into (for a reason that carries the values).
  std::ostream& add()
  {
    if (text_.tellp() > 0)
      text_ << "; ";
    return text_;
  }
  /// Empty when nothing is wrong.
  std::string str() const { return text_.str(); }

private:
  std::ostringstream text_;
};

}  // namespace floor_features
