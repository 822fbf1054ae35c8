// The README's tables of nodelets and parameters stay in step with the code: every nodelet of nodelets.xml,
// every private parameter a nodelet reads and every dynamic_reconfigure parameter (with its default) is in
// the README, and the README lists nothing the code does not have.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace
{
std::string readFile(const std::string& relative)
{
  std::ifstream in(std::string(FLOOR_FEATURES_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using Table = std::map<std::string, std::string>;  // "nodelet/parameter" -> default column

// Rows "| nodelet | `parameter` | default | meaning |" of the README table that follows `heading_text`.
Table readmeTable(const std::string& readme, const std::string& heading_text)
{
  Table table;
  const std::size_t start = readme.find(heading_text);
  if (start == std::string::npos)
    return table;
  std::istringstream lines(readme.substr(start));
  std::string line;
  bool in_table = false;
  const std::regex row(R"(^\| ([a-z0-9_]+) \| `([a-z_]+)` \| ([^|]*) \|)");
  while (std::getline(lines, line))
  {
    std::smatch m;
    if (std::regex_search(line, m, row))
    {
      in_table = true;
      std::string value = m[3].str();
      value.erase(value.find_last_not_of(' ') + 1);
      value.erase(0, value.find_first_not_of(' '));
      if (value.size() >= 2 && value.front() == '`' && value.back() == '`')
        value = value.substr(1, value.size() - 2);
      table[m[1].str() + "/" + m[2].str()] = value;
    }
    else if (in_table && line.rfind("|", 0) != 0)
    {
      break;  // the table ended
    }
  }
  return table;
}

// `gen.add("name", type, level, "description", default, ...)` and `group.add(...)` in a .cfg.
Table cfgDefaults(const std::string& cfg, const std::string& nodelet)
{
  Table table;
  const std::regex add(R"rx(\.add\("([a-z_]+)",\s*[a-z_]+,\s*\d+,\s*"[^"]*",\s*([^,\)]+))rx");
  for (std::sregex_iterator it(cfg.begin(), cfg.end(), add), end; it != end; ++it)
    table[nodelet + "/" + (*it)[1].str()] = (*it)[2].str();
  return table;
}

std::set<std::string> privateParameters(const std::string& source, const std::string& nodelet)
{
  std::set<std::string> names;
  const std::regex param(R"rx(pnh\.param(?:<[^>]*>)?\("([a-z_]+)")rx");
  for (std::sregex_iterator it(source.begin(), source.end(), param), end; it != end; ++it)
    names.insert(nodelet + "/" + (*it)[1].str());
  return names;
}

const char* const kNodelets[] = { "openni2_camera", "floor_calibration", "floor_classifier", "floor_mapper",
                                  "scene_player" };
}  // namespace

TEST(Readme, ListsEveryNodelet)
{
  const std::string readme = readFile("README.md");
  const std::string xml = readFile("nodelets.xml");
  const std::regex name(R"rx(class name="([^"]+)")rx");
  int count = 0;
  for (std::sregex_iterator it(xml.begin(), xml.end(), name), end; it != end; ++it, ++count)
    EXPECT_NE(readme.find("| `" + (*it)[1].str() + "` |"), std::string::npos) << (*it)[1].str();
  EXPECT_EQ(count, 5);
}

TEST(Readme, PrivateParametersMatchTheNodelets)
{
  const std::string readme = readFile("README.md");
  const Table documented = readmeTable(readme, "Private parameters, read at start-up");
  ASSERT_FALSE(documented.empty()) << "no private parameter table in the README";
  std::set<std::string> in_code;
  for (const char* nodelet : kNodelets)
  {
    const std::set<std::string> names =
        privateParameters(readFile(std::string("src/nodelets/") + nodelet + "_nodelet.cpp"), nodelet);
    in_code.insert(names.begin(), names.end());
  }
  // dynamic_reconfigure parameters are in the other table.
  const Table reconfigurable = cfgDefaults(readFile("cfg/Calibration.cfg"), "floor_calibration");
  for (const std::string& name : in_code)
  {
    if (reconfigurable.count(name) == 0)
    {
      EXPECT_EQ(documented.count(name), 1u) << name << " is read by the nodelet but not in the README";
    }
  }
  for (const auto& row : documented)
    EXPECT_EQ(in_code.count(row.first), 1u) << row.first << " is in the README but no nodelet reads it";
}

TEST(Readme, ReconfigureParametersAndDefaultsMatchTheCfg)
{
  const std::string readme = readFile("README.md");
  const Table documented = readmeTable(readme, "Tuned live with dynamic_reconfigure");
  ASSERT_FALSE(documented.empty()) << "no dynamic_reconfigure table in the README";
  Table in_cfg = cfgDefaults(readFile("cfg/Calibration.cfg"), "floor_calibration");
  const Table classifier = cfgDefaults(readFile("cfg/Classifier.cfg"), "floor_classifier");
  in_cfg.insert(classifier.begin(), classifier.end());
  const Table mapper = cfgDefaults(readFile("cfg/Mapper.cfg"), "floor_mapper");
  in_cfg.insert(mapper.begin(), mapper.end());
  ASSERT_GT(in_cfg.size(), 10u);
  for (const auto& param : in_cfg)
  {
    const auto row = documented.find(param.first);
    if (row == documented.end())
    {
      ADD_FAILURE() << param.first << " is reconfigurable but not in the README";
      continue;
    }
    const std::string& cfg_default = param.second;
    if (cfg_default.size() >= 2 && cfg_default.front() == '"')
    {
      EXPECT_EQ(row->second, cfg_default.substr(1, cfg_default.size() - 2)) << param.first;  // a str_t
    }
    else if (cfg_default == "True" || cfg_default == "False")
    {
      EXPECT_EQ(row->second, cfg_default == "True" ? "true" : "false") << param.first;
    }
    else
    {
      EXPECT_NEAR(std::stod(row->second), std::stod(cfg_default), 1e-12)
          << param.first << ": README says " << row->second;
    }
  }
  for (const auto& row : documented)
    EXPECT_EQ(in_cfg.count(row.first), 1u) << row.first << " is in the README but not in cfg/";
}
