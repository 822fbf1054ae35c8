// The simulator's counter-based random numbers, shared by the renderer and the odometry model: every value is a
// pure function of its inputs (seed, frame, pixel, time), never of the order of the calls.
#pragma once

#include <cmath>
#include <cstdint>

namespace floor_features
{
namespace sim_random
{
/// splitmix64: a counter-based generator, so each pixel's noise depends only on (seed, frame, pixel) and not
/// on the order in which pixels are rendered.
inline std::uint64_t mix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1) from 53 random bits.
inline double uniform(std::uint64_t bits)
{
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// Standard normal from two uniforms (Box-Muller).
inline double gaussian(std::uint64_t a, std::uint64_t b)
{
  return std::sqrt(-2.0 * std::log(uniform(a))) * std::cos(2.0 * M_PI * uniform(b));
}

}  // namespace sim_random
}  // namespace floor_features
