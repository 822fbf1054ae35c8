#include "tool_input.h"

#include "floor_features/io/frame_files.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace floor_features
{
namespace tool
{
namespace
{
void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

bool parseDouble(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

std::string lowerExtension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The value of <tag>...</tag> inside the first <section>...</section> of a small xml file.
bool xmlNumber(const std::string& xml, const std::string& section, const std::string& tag, double& value)
{
  const std::size_t begin = xml.find("<" + section + ">");
  const std::size_t end = xml.find("</" + section + ">", begin == std::string::npos ? 0 : begin);
  if (begin == std::string::npos || end == std::string::npos)
    return false;
  const std::string body = xml.substr(begin, end - begin);
  const std::size_t open = body.find("<" + tag + ">");
  if (open == std::string::npos)
    return false;
  const std::size_t start = open + tag.size() + 2;
  const std::size_t close = body.find("</" + tag + ">", start);
  if (close == std::string::npos)
    return false;
  std::string text = body.substr(start, close - start);
  text.erase(0, text.find_first_not_of(" \t\r\n"));
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  return parseDouble(text, value);
}

}  // namespace

bool ParsedArgs::has(const std::string& name) const
{
  return values.count(name) > 0 || std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::string ParsedArgs::value(const std::string& name, const std::string& fallback) const
{
  const auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

bool ParsedArgs::number(const std::string& name, double& out, std::string* error) const
{
  const auto it = values.find(name);
  if (it == values.end())
    return true;
  double parsed = 0.0;
  if (!parseDouble(it->second, parsed))
  {
    setError(error, name + ": '" + it->second + "' is not a number");
    return false;
  }
  out = parsed;
  return true;
}

bool ParsedArgs::integer(const std::string& name, int& out, std::string* error) const
{
  double parsed = out;
  if (!number(name, parsed, error))
    return false;
  if (parsed != std::floor(parsed) || std::fabs(parsed) > 1e9)
  {
    setError(error, name + ": '" + value(name) + "' is not an integer");
    return false;
  }
  out = static_cast<int>(parsed);
  return true;
}

bool parseArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs, ParsedArgs& parsed,
               std::string* error)
{
  parsed = ParsedArgs();
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      parsed.flags.push_back("--help");
      continue;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0)
    {
      parsed.positional.push_back(arg);  // includes "-" and negative numbers
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end())
    {
      setError(error, "unknown option '" + name + "'");
      return false;
    }
    if (!spec->takes_value)
    {
      if (equals != std::string::npos)
      {
        setError(error, name + " takes no value");
        return false;
      }
      parsed.flags.push_back(name);
      continue;
    }
    if (equals != std::string::npos)
      parsed.values[name] = arg.substr(equals + 1);
    else if (i + 1 < args.size())
      parsed.values[name] = args[++i];
    else
    {
      setError(error, name + " needs a value (" + spec->value_name + ")");
      return false;
    }
    parsed.all_values[name].push_back(parsed.values[name]);
  }
  if (error)
    error->clear();
  return true;
}

std::string optionsHelp(const std::vector<OptionSpec>& specs)
{
  std::ostringstream out;
  for (const OptionSpec& spec : specs)
  {
    std::string head = "  " + spec.name + (spec.takes_value ? " " + spec.value_name : std::string());
    if (head.size() < 30)
      head.resize(30, ' ');
    else
      head += "\n" + std::string(30, ' ');
    out << head << spec.help << "\n";
  }
  out << "  --help                      this text\n";
  return out.str();
}

std::vector<OptionSpec> inputOptionSpecs()
{
  return { { "--intrinsics", true, "FX,FY,CX,CY",
             "depth-image INPUT: pinhole intrinsics [px], or an intrinsics .xml (<depth><focal_length_x>...)" },
           { "--depth-scale", true, "M", "depth-image INPUT: metres per depth unit (default 0.001)" },
           { "--topic", true, "TOPIC",
             "bag INPUT: a depth image (16UC1 mm, 32FC1 m; camera_info from the sibling topic camera_info) or an "
             "organized PointCloud2 topic (default: the bag's one depth image topic)" },
           { "--frame", true, "N",
             "bag INPUT: the frame of the topic, counted from 0 in the bag's order (default 0)" } };
}

bool parseNumberList(const std::string& option, const std::string& text, std::vector<double>& numbers,
                     std::string* error)
{
  numbers.clear();
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    double value = 0.0;
    if (!parseDouble(item, value))
    {
      setError(error, option + ": '" + item + "' is not a number");
      return false;
    }
    numbers.push_back(value);
  }
  return true;
}

bool parseGravity(const std::string& text, Eigen::Vector3d& up_optical, std::string* error)
{
  std::vector<double> numbers;
  if (!parseNumberList("--gravity", text, numbers, error))
    return false;
  if (numbers.size() != 3)
  {
    setError(error,
             "--gravity needs X,Y,Z: 'up' as an accelerometer at rest reads it, optical frame (got '" + text + "')");
    return false;
  }
  up_optical = Eigen::Vector3d(numbers[0], numbers[1], numbers[2]);
  if (!up_optical.allFinite() || !(up_optical.norm() > 0.0))
  {
    setError(error, "--gravity: the vector must be finite and not zero (got '" + text + "')");
    return false;
  }
  return true;
}

bool parseIntrinsics(const std::string& text, CameraIntrinsics& intrinsics, std::string* error)
{
  if (lowerExtension(text) == "xml")
  {
    std::ifstream file(text);
    if (!file)
    {
      setError(error, "--intrinsics: cannot open '" + text + "'");
      return false;
    }
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string xml = buffer.str();
    for (const char* section : { "depth", "rgb" })
    {
      if (xmlNumber(xml, section, "focal_length_x", intrinsics.fx) &&
          xmlNumber(xml, section, "focal_length_y", intrinsics.fy) &&
          xmlNumber(xml, section, "principal_point_x", intrinsics.cx) &&
          xmlNumber(xml, section, "principal_point_y", intrinsics.cy))
        return true;
    }
    setError(error, "--intrinsics: '" + text + "' has no <depth> focal_length_x/_y, principal_point_x/_y");
    return false;
  }
  std::vector<double> numbers;
  if (!parseNumberList("--intrinsics", text, numbers, error))
    return false;
  if (numbers.size() != 4)
  {
    setError(error, "--intrinsics needs fx,fy,cx,cy [px] (got '" + text + "')");
    return false;
  }
  intrinsics.fx = numbers[0];
  intrinsics.fy = numbers[1];
  intrinsics.cx = numbers[2];
  intrinsics.cy = numbers[3];
  if (!(intrinsics.fx > 0.0 && intrinsics.fy > 0.0))
  {
    setError(error, "--intrinsics: focal lengths must be positive");
    return false;
  }
  return true;
}

bool isBagPath(const std::string& path)
{
  return lowerExtension(path) == "bag";
}

namespace
{
BagReader& registeredBagReader()
{
  static BagReader reader = nullptr;
  return reader;
}
}  // namespace

bool registerBagReader(BagReader reader)
{
  registeredBagReader() = reader;
  return true;
}

bool readBagFrames(const std::string& path, const BagQuery& query, const BagFrameUse& use, std::string* error)
{
  if (!registeredBagReader())
  {
    setError(error, "INPUT '" + path +
                        "' is a ROS bag, but this floor_tool was built without ROS (FLOOR_FEATURES_CORE_ONLY): "
                        "bags need the catkin build of the package");
    return false;
  }
  return registeredBagReader()(path, query, use, error);
}

bool bagQueryOf(const ParsedArgs& args, int frame_count, BagQuery& query, std::string* error)
{
  query = BagQuery();
  if (args.has("--intrinsics") || args.has("--depth-scale"))
  {
    setError(error,
             "--intrinsics/--depth-scale are for depth-image files: a bag's camera_info gives the "
             "intrinsics, and REP 118 the depth unit");
    return false;
  }
  query.topic = args.value("--topic");
  if (args.has("--topic") && query.topic.empty())
  {
    setError(error, "--topic needs a topic name");
    return false;
  }
  if (!args.integer("--frame", query.first_frame, error))
    return false;
  if (query.first_frame < 0)
  {
    setError(error, "--frame " + args.value("--frame") + ": frames are counted from 0");
    return false;
  }
  query.frame_count = frame_count;
  return true;
}

bool loadToolInput(const std::string& path, const ParsedArgs& args, ToolInput& input, std::string* error)
{
  input = ToolInput();
  input.path = path;
  const std::string ext = lowerExtension(path);
  std::string why;
  if (ext == "bag")
  {
    BagQuery query;
    if (!bagQueryOf(args, 1, query, error))
      return false;
    bool got = false;
    if (!readBagFrames(
            path, query,
            [&](BagFrame& frame)
            {
              input = std::move(frame.input);
              got = true;
              return false;
            },
            error))
      return false;
    if (!got)  // the reader checks the range; this is its contract, not a user's error
    {
      setError(error, path + ": no frame " + std::to_string(query.first_frame));
      return false;
    }
    return true;
  }
  if (args.has("--topic") || args.has("--frame"))
  {
    setError(error, "--topic/--frame are for .bag inputs, not '" + path + "'");
    return false;
  }
  if (ext == "pcd")
  {
    if (args.has("--intrinsics") || args.has("--depth-scale"))
    {
      setError(error, "--intrinsics/--depth-scale are for depth-image inputs, not a .pcd");
      return false;
    }
    if (!readPcdCloud(path, input.cloud, &why))
    {
      setError(error, why);
      return false;
    }
    return true;
  }
  if (ext == "png" || ext == "tif" || ext == "tiff")
  {
    if (!args.has("--intrinsics"))
    {
      setError(error, "a depth-image INPUT needs --intrinsics fx,fy,cx,cy");
      return false;
    }
    if (!parseIntrinsics(args.value("--intrinsics"), input.intrinsics, &why))
    {
      setError(error, why);
      return false;
    }
    double scale_m = 0.001;
    if (!args.number("--depth-scale", scale_m, &why))
    {
      setError(error, why);
      return false;
    }
    if (!(scale_m > 0.0 && scale_m < 1.0))
    {
      setError(error, "--depth-scale must be in (0, 1) m per unit");
      return false;
    }
    input.depth.depth_scale_m = scale_m;
    if (!readDepthImage(path, input.depth, &why))
    {
      setError(error, why);
      return false;
    }
    input.depth.depth_scale_m = scale_m;
    input.intrinsics.width = input.depth.width;
    input.intrinsics.height = input.depth.height;
    const std::string bad = input.intrinsics.validate();
    if (!bad.empty())
    {
      setError(error, "--intrinsics: " + bad);
      return false;
    }
    input.from_depth_image = true;
    depthToCloud(input.depth.view(), input.intrinsics, input.cloud);
    return true;
  }
  setError(error, "INPUT '" + path + "' must be a .pcd, .png, .tif, .tiff or .bag file");
  return false;
}

}  // namespace tool
}  // namespace floor_features
