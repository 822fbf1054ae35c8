#include "support/sweep.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace floor_features
{
namespace test
{
namespace
{
/// The seed, or -1 when every case runs.
long long sweepSeed()
{
  const char* text = std::getenv("FLOOR_FEATURES_SWEEP_SEED");
  if (!text || !*text)
    return -1;
  char* end = nullptr;
  const long long seed = std::strtoll(text, &end, 10);
  if (*end != '\0' || seed < 0)
  {
    std::fprintf(stderr, "FLOOR_FEATURES_SWEEP_SEED must be a non-negative integer, not '%s'\n", text);
    std::abort();
  }
  return seed;
}

/// FNV-1a of the sweep's name: sweeps of one seed pick unrelated cases.
unsigned long long nameHash(const std::string& name)
{
  unsigned long long hash = 1469598103934665603ull;
  for (unsigned char c : name)
    hash = (hash ^ c) * 1099511628211ull;
  return hash;
}
}  // namespace

bool oneCasePerSweep()
{
  return sweepSeed() >= 0;
}

std::vector<std::size_t> sweepIndices(const std::string& sweep, std::size_t count)
{
  std::vector<std::size_t> indices;
  const long long seed = sweepSeed();
  if (seed < 0 || count <= 1)
  {
    for (std::size_t i = 0; i < count; ++i)
      indices.push_back(i);
    return indices;
  }
  const std::size_t pick = static_cast<std::size_t>((nameHash(sweep) + static_cast<unsigned long long>(seed)) % count);
  std::printf("[ sweep    ] %s: case %zu of %zu (FLOOR_FEATURES_SWEEP_SEED=%lld)\n", sweep.c_str(), pick + 1, count,
              seed);
  std::fflush(stdout);
  indices.push_back(pick);
  return indices;
}
}  // namespace test
}  // namespace floor_features
