// The libraries as built keep the pipeline's direction: what each one links (its ELF NEEDED entries) and what it
// defines. The robot's nodelets carry no simulator; the per-frame libraries no file formats; the classifier does not
// reach the calibration.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string libraryPath(const std::string& name)
{
  return std::string(FLOOR_FEATURES_LIBRARY_DIR) + "/lib" + name + ".so";
}

/// The lines a command prints on stdout; fails the test when it cannot run or exits non-zero.
std::vector<std::string> outputLines(const std::string& command)
{
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  EXPECT_TRUE(pipe) << command;
  if (!pipe)
    return {};
  std::string text;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0)
    text.append(buffer.data(), n);
  const int status = pclose(pipe.release());
  EXPECT_EQ(status, 0) << command;
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    lines.push_back(line);
  return lines;
}

/// The shared libraries a library names as NEEDED, by file name.
std::set<std::string> needed(const std::string& name)
{
  std::set<std::string> libraries;
  for (const std::string& line : outputLines("readelf -d '" + libraryPath(name) + "'"))
  {
    const auto open = line.find("(NEEDED)");
    const auto begin = line.find('[');
    const auto end = line.find(']');
    if (open != std::string::npos && begin != std::string::npos && end > begin)
      libraries.insert(line.substr(begin + 1, end - begin - 1));
  }
  return libraries;
}

/// The symbols a library defines (code and data), demangled.
std::set<std::string> definedSymbols(const std::string& name)
{
  std::set<std::string> symbols;
  for (const std::string& line : outputLines("nm -DC --defined-only '" + libraryPath(name) + "'"))
  {
    // "<address> <type> <name>"; only text (T/t) and data (D/d/B/b/R/r) count: weak (W/V) template instances are
    // shared by every library that uses the template.
    if (line.size() < 20)
      continue;
    const auto type_at = line.find(' ');
    if (type_at == std::string::npos || type_at + 2 >= line.size())
      continue;
    const char type = line[type_at + 1];
    if (std::string("TtDdBbRr").find(type) != std::string::npos)
      symbols.insert(line.substr(type_at + 3));
  }
  return symbols;
}

bool linksAny(const std::set<std::string>& libraries, const std::string& fragment)
{
  for (const std::string& library : libraries)
    if (library.find(fragment) != std::string::npos)
      return true;
  return false;
}

TEST(Libraries, RobotNodeletsLinkAndDefineNoSimulator)
{
  const std::set<std::string> links = needed("floor_features_nodelets");
  ASSERT_FALSE(links.empty());
  EXPECT_FALSE(linksAny(links, "floor_features_sim")) << "the robot's nodelets link the simulator";
  EXPECT_TRUE(linksAny(links, "floor_features_classifier"));

  const std::set<std::string> simulator = definedSymbols("floor_features_sim");
  ASSERT_GT(simulator.size(), 20u);
  int shared = 0;
  for (const std::string& symbol : definedSymbols("floor_features_nodelets"))
    if (simulator.count(symbol) > 0)
    {
      ADD_FAILURE() << "the robot's nodelets define the simulator's " << symbol;
      if (++shared > 5)
        break;
    }
}

TEST(Libraries, ScenePlayerHasALibraryOfItsOwn)
{
  EXPECT_TRUE(linksAny(needed("floor_features_sim_nodelets"), "floor_features_sim.so"));
}

TEST(Libraries, PerFrameLibrariesLinkNoFileFormats)
{
  for (const char* name : { "floor_features_common", "floor_features_imu", "floor_features_calibration",
                            "floor_features_classifier", "floor_features_mapper" })
  {
    const std::set<std::string> links = needed(name);
    ASSERT_FALSE(links.empty()) << name;
    for (const char* format : { "yaml-cpp", "libpng", "libtiff", "pcl_io", "floor_features_io" })
      EXPECT_FALSE(linksAny(links, format)) << name << " links " << format;
  }
}

TEST(Libraries, PartsLinkOnlyWhatTheyStandOn)
{
  // classifier and calibration are siblings on common: neither reaches the other.
  EXPECT_TRUE(linksAny(needed("floor_features_classifier"), "floor_features_common"));
  EXPECT_FALSE(linksAny(needed("floor_features_classifier"), "floor_features_calibration"));
  EXPECT_FALSE(linksAny(needed("floor_features_calibration"), "floor_features_classifier"));
  for (const char* name : { "floor_features_common", "floor_features_imu", "floor_features_calibration",
                            "floor_features_classifier", "floor_features_mapper", "floor_features_io" })
  {
    const std::set<std::string> links = needed(name);
    EXPECT_FALSE(linksAny(links, "floor_features_sim")) << name;
    EXPECT_FALSE(linksAny(links, "floor_features_ros")) << name;
    EXPECT_FALSE(linksAny(links, "libroscpp")) << name;
  }
}

}  // namespace
