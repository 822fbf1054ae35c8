#include "support/golden_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace floor_features
{
namespace test
{
namespace
{
const std::string kTable = FLOOR_FEATURES_TEST_DATA_DIR "/golden/classification.txt";

/// FNV-1a over bytes.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 1469598103934665603ull)
{
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

void writeGoldenTable(const GoldenTable& table)
{
  std::filesystem::create_directories(std::filesystem::path(kTable).parent_path());
  std::ofstream out(kTable);
  out << "# classification_scenes_test (library scenes) and classification_golden_test (sensor scenes, real frames):\n"
      << "# frame, rows x cols, class hash, hazard + unknown_reason hash, class counts (unknown floor ramp bump\n"
      << "# obstacle). Regenerate: FLOOR_FEATURES_REGENERATE_GOLDEN=1 on both tests.\n";
  for (const auto& entry : table)
    out << entry.first << " " << entry.second << "\n";
}
}  // namespace

std::string goldenFingerprint(const ClassifiedGrid& g)
{
  const std::uint64_t classes = fnv1a(g.classes.data(), static_cast<std::size_t>(g.classes.size()));
  std::uint64_t codes = 1469598103934665603ull;
  for (const char* name : { "hazard", "unknown_reason" })
  {
    const Eigen::MatrixXf& layer = g.layer(name);
    for (int i = 0; i < layer.size(); ++i)
    {
      const float v = layer.data()[i];
      const auto code = static_cast<std::int32_t>(std::isfinite(v) ? v : -1.0f);
      codes = fnv1a(&code, sizeof code, codes);
    }
  }
  char text[160];
  std::snprintf(text, sizeof text, "%dx%d %016llx %016llx", g.geometry.rows(), g.geometry.cols(),
                static_cast<unsigned long long>(classes), static_cast<unsigned long long>(codes));
  std::string line = text;
  for (int count : g.class_counts)
    line += " " + std::to_string(count);
  return line;
}

std::string goldenResolutionTag(double resolution_m)
{
  char tag[16];
  std::snprintf(tag, sizeof tag, "%.0fcm", resolution_m * 100.0);
  return tag;
}

std::string goldenSceneKey(const std::string& scene, int frame, double resolution_m)
{
  return "scene/" + scene + "/" + std::to_string(frame) + "/" + goldenResolutionTag(resolution_m);
}

GoldenTable readGoldenTable()
{
  GoldenTable table;
  std::ifstream in(kTable);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    const std::size_t space = line.find(' ');
    if (space != std::string::npos)
      table[line.substr(0, space)] = line.substr(space + 1);
  }
  return table;
}

bool regeneratingGolden()
{
  const char* regenerate = std::getenv("FLOOR_FEATURES_REGENERATE_GOLDEN");
  return regenerate && std::string(regenerate) == "1";
}

void checkGolden(const GoldenTable& now, bool (*stale)(const std::string& key))
{
  GoldenTable stored = readGoldenTable();
  if (regeneratingGolden())
  {
    for (auto it = stored.begin(); it != stored.end();)
      it = stale && stale(it->first) ? stored.erase(it) : std::next(it);
    for (const auto& entry : now)
      stored[entry.first] = entry.second;
    writeGoldenTable(stored);
    std::printf("wrote %zu frames into %s (%zu in all)\n", now.size(), kTable.c_str(), stored.size());
    return;
  }
  ASSERT_FALSE(stored.empty()) << "no table at " << kTable << " (FLOOR_FEATURES_REGENERATE_GOLDEN=1 writes it)";
  int differing = 0;
  for (const auto& entry : now)
  {
    const auto it = stored.find(entry.first);
    if (it == stored.end())
    {
      ADD_FAILURE() << entry.first << ": not in the golden table";
      continue;
    }
    if (it->second != entry.second)
    {
      ++differing;
      ADD_FAILURE() << entry.first << ":\n  stored " << it->second << "\n  now    " << entry.second;
    }
  }
  std::printf("[ figures  ] golden table: %zu frames compared, %d differ\n", now.size(), differing);
}
}  // namespace test
}  // namespace floor_features
