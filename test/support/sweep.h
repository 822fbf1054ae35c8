// Sweeps: a test that runs the same check over many cases (scenes, mounts, drives, sensors) takes its cases through
// sweepCases. Normally it gets them all. With FLOOR_FEATURES_SWEEP_SEED set (the sanitizer run of `make test` sets
// it, printing the seed) it gets one, chosen by the seed and the sweep's name, so that the slow sanitized run still
// reaches every sweep's code while each run checks another case. The test's log names the case, and setting the same
// seed repeats the run.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace floor_features
{
namespace test
{
/// The indices, into a sweep of `count` cases, to run: 0 .. count-1, or the one the seed picks. Prints which.
std::vector<std::size_t> sweepIndices(const std::string& sweep, std::size_t count);

/// True when FLOOR_FEATURES_SWEEP_SEED asks for one case a sweep.
bool oneCasePerSweep();

/// The cases of `all` to run (see sweepIndices).
template <class Case>
std::vector<Case> sweepCases(const std::string& sweep, const std::vector<Case>& all)
{
  std::vector<Case> chosen;
  for (std::size_t i : sweepIndices(sweep, all.size()))
    chosen.push_back(all[i]);
  return chosen;
}
}  // namespace test
}  // namespace floor_features
