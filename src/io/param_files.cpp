// Parameter files: YAML as `rosparam dump` or `dynparam dump` writes it (flat, or nested by namespace), applied
// onto a node's core parameters through the table, with a report of what was applied and ignored.
#include "floor_features/io/param_table.h"

#include "param_table_internal.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <vector>

namespace floor_features
{
namespace
{
using namespace param_detail;

/// A map of the file whose last path component names the node (or the root of a flat file).
struct Section
{
  std::string path;
  YAML::Node map;
};

/// dynparam dump writes its Python Config objects as `!!python/object/new:...Config {dictitems: {...}, state: []}`:
/// the map inside `dictitems` is the parameters.
YAML::Node unwrapped(const YAML::Node& node)
{
  const YAML::Node& map = node;  // const: operator[] must not insert
  if (map.IsMap() && map["dictitems"] && map["dictitems"].IsMap())
    return map["dictitems"];
  return node;
}

/// Finds the maps named for any node below `node`; dynparam's `groups` is not descended into.
void findNodeMaps(const YAML::Node& node, const std::string& path, const std::string& word,
                  std::vector<Section>& wanted, bool& any_node_map)
{
  for (const auto& entry : node)
  {
    const YAML::Node value = unwrapped(entry.second);
    if (!value.IsMap() || !entry.first.IsScalar())
      continue;
    const std::string key = entry.first.Scalar();
    const std::string child = path + "/" + key;
    const std::string key_lower = lower(key);
    if (key_lower.find("calibration") != std::string::npos || key_lower.find("classifier") != std::string::npos ||
        key_lower.find("mapper") != std::string::npos)
    {
      any_node_map = true;
      if (key_lower.find(word) != std::string::npos)
        wanted.push_back({ child, value });
    }
    else if (key != "groups")
    {
      findNodeMaps(value, child, word, wanted, any_node_map);
    }
  }
}

template <class P>
bool applySection(const Section& section, const std::string& source, bool flat, P& params, std::string* error,
                  ParamFileReport& report)
{
  const std::string where = source + (flat ? std::string() : " (" + section.path + ")");
  if (flat)
  {
    // One node's dump, or a hand-written file of both: whose is it?
    bool own = false, other = false;
    std::string other_node;
    for (const auto& entry : section.map)
    {
      const std::string name = entry.first.Scalar();
      const bool in_own = Lookup<P>::findRow(name) || Lookup<P>::isNodeletOnly(name);
      const char* knower = Lookup<P>::otherKnower(name);
      own = own || (in_own && !knower);
      if (knower && !in_own)
      {
        other = true;
        if (other_node.empty())
          other_node = knower;
      }
    }
    if (other && !own)
    {
      report.note = source + " holds " + other_node + " parameters only: none applied";
      return true;
    }
    if (other && own)
      for (const auto& entry : section.map)
        if (const char* owner =
                Lookup<P>::findRow(entry.first.Scalar()) ? Lookup<P>::otherOwner(entry.first.Scalar()) : nullptr)
        {
          const std::string mine = paramNodeName(tableOf<P>().node);
          setError(error, where + ": '" + entry.first.Scalar() + "' is a parameter of both " + mine + " and " + owner +
                              ", and this flat file holds several nodes' parameters; nest them under " + mine +
                              ": and " + owner + ":");
          return false;
        }
  }
  for (const auto& entry : section.map)
  {
    const std::string name = entry.first.Scalar();
    if (!Lookup<P>::findRow(name))
    {
      const std::string nearest = Lookup<P>::nearestName(name, 2);
      if (!nearest.empty() && !Lookup<P>::otherKnower(name) && !Lookup<P>::isNodeletOnly(name))
      {
        setError(error, where + ": unknown parameter '" + name + "' (did you mean " + nearest + "?)");
        return false;
      }
      report.ignored.push_back(name);
      continue;
    }
    std::string why;
    if (!entry.second.IsScalar() || !Lookup<P>::setText(params, name, entry.second.Scalar(), &why))
    {
      setError(error, where + ": " + (why.empty() ? name + " must be a single value" : why));
      return false;
    }
    report.applied.push_back(name);
  }
  return true;
}

template <class P>
bool applyYaml(const std::string& yaml, const std::string& source, P& params, std::string* error,
               ParamFileReport* report_out)
{
  YAML::Node root;
  try
  {
    root = unwrapped(YAML::Load(yaml));
  }
  catch (const YAML::Exception& e)
  {
    setError(error, source + ": not YAML: " + e.what());
    return false;
  }
  ParamFileReport report;
  P result = params;
  if (root.IsNull())
  {
    report.note = source + " is empty";
  }
  else if (!root.IsMap())
  {
    setError(error, source + ": a parameter file is a map of names to values (as rosparam dump writes it)");
    return false;
  }
  else
  {
    std::vector<Section> wanted;
    bool any_node_map = false;
    findNodeMaps(root, "", tableOf<P>().word, wanted, any_node_map);
    if (wanted.size() > 1)
    {
      std::string paths;
      for (const Section& s : wanted)
        paths += (paths.empty() ? "" : ", ") + s.path;
      setError(error, source + ": several " + tableOf<P>().word + " namespaces (" + paths + "): keep one");
      return false;
    }
    if (wanted.size() == 1)
    {
      report.section = wanted[0].path;
      if (!applySection(wanted[0], source, false, result, error, report))
        return false;
    }
    else if (any_node_map)
    {
      report.note = source + " has no namespace named for " + paramNodeName(tableOf<P>().node) + ": none applied";
    }
    else
    {
      report.section = "/";
      if (!applySection({ "/", root }, source, true, result, error, report))
        return false;
    }
  }
  params = result;
  if (report_out)
    *report_out = report;
  return true;
}

template <class P>
bool applyFile(const std::string& path, P& params, std::string* error, ParamFileReport* report)
{
  std::ifstream in(path);
  if (!in)
  {
    setError(error, "cannot read parameter file '" + path + "'");
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return applyYaml(buffer.str(), path, params, error, report);
}

}  // namespace

bool applyParamFile(const std::string& path, CalibrationParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamFile(const std::string& path, ClassifierParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, CalibrationParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, ClassifierParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}

bool applyParamFile(const std::string& path, FloorMapParams& params, std::string* error, ParamFileReport* report)
{
  return applyFile(path, params, error, report);
}
bool applyParamYaml(const std::string& yaml, const std::string& source, FloorMapParams& params, std::string* error,
                    ParamFileReport* report)
{
  return applyYaml(yaml, source, params, error, report);
}

}  // namespace floor_features
