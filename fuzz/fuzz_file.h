// The readers under test take a path: each input goes to a private file first (one per process, so
// parallel fuzzing jobs do not share it), in memory-backed /dev/shm when there is one.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace floor_features
{
namespace fuzz
{
inline std::string writeFuzzFile(const std::uint8_t* data, std::size_t size, const char* suffix)
{
  static const std::string directory = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = directory + "/floor_features_fuzz_" + std::to_string(getpid()) + suffix;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
    __builtin_trap();  // the harness itself is broken: say so loudly instead of fuzzing nothing
  if (size > 0 && std::fwrite(data, 1, size, file) != size)
    __builtin_trap();
  std::fclose(file);
  return path;
}

}  // namespace fuzz
}  // namespace floor_features
