// PCD files through PCL's reader and writer. PCL stays in this file: the public header is PCL-free.
// Every file is pre-checked (header sizes against the file length) before PCL sees it, because PCL
// allocates what the header claims and trusts the body's length; fuzzed files must not crash or exhaust memory.
#include "floor_features/io/frame_files.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

namespace floor_features
{
namespace
{
// Far beyond any depth camera (a 4K frame is 8.3 Mpoints); larger headers are refused unread.
constexpr std::uint64_t kMaxPcdPoints = 50u * 1000u * 1000u;
constexpr std::uint64_t kMaxPcdBodyBytes = 1024ull * 1024ull * 1024ull;  // 1 GiB
constexpr std::size_t kMaxPcdHeaderBytes = 64u * 1024u;

void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

struct PcdHeaderSketch
{
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t points = 0;
  std::uint64_t point_bytes = 0;  ///< sum of SIZE*COUNT
  std::string data_type;          ///< ascii / binary / binary_compressed
  std::uint64_t data_offset = 0;  ///< first byte after the DATA line
};

bool parseUnsigned(const std::string& token, std::uint64_t& value)
{
  if (token.empty() || token.size() > 12 || token.find_first_not_of("0123456789") != std::string::npos)
    return false;
  value = std::stoull(token);
  return true;
}

// PCL's header reader (1.13) matches a line's first word by prefix ("SIZEX" is SIZE), lets later lines
// override earlier ones, goes on reading header lines after DATA for as long as they match, and stops at the
// first line that matches none. Our look reads keys as PCL does and refuses what would make PCL's header
// differ from it: repeated or reordered layout lines, header lines after DATA.
enum class PcdKey
{
  kComment,
  kVersion,
  kFields,
  kSize,
  kType,
  kCount,
  kWidth,
  kHeight,
  kViewpoint,
  kPoints,
  kData,
  kOther
};

PcdKey pcdKey(const std::string& word)
{
  // In PCL's order of tests.
  static const std::pair<const char*, PcdKey> kPrefixes[] = {
    { "#", PcdKey::kComment },           { "VERSION", PcdKey::kVersion }, { "FIELDS", PcdKey::kFields },
    { "COLUMNS", PcdKey::kFields },      { "SIZE", PcdKey::kSize },       { "TYPE", PcdKey::kType },
    { "COUNT", PcdKey::kCount },         { "WIDTH", PcdKey::kWidth },     { "HEIGHT", PcdKey::kHeight },
    { "VIEWPOINT", PcdKey::kViewpoint }, { "POINTS", PcdKey::kPoints },   { "DATA", PcdKey::kData },
  };
  for (const auto& prefix : kPrefixes)
    if (word.rfind(prefix.first, 0) == 0)
      return prefix.second;
  return PcdKey::kOther;
}

// PCL reads the line after DATA as more header when its first word starts like a header key (skipping empty
// lines first); no sane file has one, and a lying one could override the sizes checked here.
bool noHeaderAfterData(std::ifstream& file, std::string& why)
{
  int c = file.get();
  while (c == '\n')
    c = file.get();
  while (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f')
    c = file.get();
  std::string word;
  while (c != EOF && word.size() < 16 && !std::isspace(c))
  {
    word.push_back(static_cast<char>(c));
    c = file.get();
  }
  file.clear();
  if (!word.empty() && pcdKey(word) != PcdKey::kOther)
  {
    why = "PCD header line '" + word + "' after DATA";
    return false;
  }
  return true;
}

// Our own small look at the header, only to bound what PCL will allocate and read.
bool sketchPcdHeader(std::ifstream& file, PcdHeaderSketch& sketch, std::string& why)
{
  std::string line;
  std::vector<std::uint64_t> sizes;
  std::vector<std::uint64_t> counts;
  std::size_t fields = 0;
  std::size_t types = 0;
  std::size_t consumed = 0;
  int last_rank = 0;
  while (std::getline(file, line))
  {
    consumed += line.size() + 1;
    if (consumed > kMaxPcdHeaderBytes)
    {
      why = "PCD header longer than 64 KiB";
      return false;
    }
    std::istringstream tokens(line);
    std::string key;
    if (!(tokens >> key))
      continue;
    const PcdKey kind = pcdKey(key);
    // PCL allocates the body at POINTS with the point size of the lines read so far, and a later SIZE or
    // COUNT changes what it writes per point: the layout lines come once each, in order, before POINTS.
    const int rank = kind == PcdKey::kFields   ? 1
                     : kind == PcdKey::kSize   ? 2
                     : kind == PcdKey::kType   ? 3
                     : kind == PcdKey::kCount  ? 4
                     : kind == PcdKey::kPoints ? 5
                                               : 0;
    if (rank > 0)
    {
      if (rank <= last_rank)
      {
        why = "PCD header: " + key.substr(0, 16) + " repeated or out of order (FIELDS, SIZE, TYPE, COUNT, POINTS)";
        return false;
      }
      last_rank = rank;
    }
    std::string value;
    switch (kind)
    {
      case PcdKey::kComment:
      case PcdKey::kVersion:
      case PcdKey::kViewpoint:
        break;
      case PcdKey::kWidth:
      case PcdKey::kHeight:
      case PcdKey::kPoints:
      {
        tokens >> value;
        std::uint64_t n = 0;
        if (!parseUnsigned(value, n))
        {
          why = "PCD header: bad " + key + " '" + value + "'";
          return false;
        }
        (kind == PcdKey::kWidth ? sketch.width : kind == PcdKey::kHeight ? sketch.height : sketch.points) = n;
        break;
      }
      case PcdKey::kFields:
      case PcdKey::kType:
      {
        std::size_t& n = kind == PcdKey::kFields ? fields : types;
        while (tokens >> value)
        {
          if (kind == PcdKey::kType && value != "F" && value != "U" && value != "I")
          {
            why = "PCD header: bad TYPE '" + value + "'";
            return false;
          }
          ++n;
        }
        break;
      }
      case PcdKey::kSize:
      case PcdKey::kCount:
      {
        std::vector<std::uint64_t>& list = kind == PcdKey::kSize ? sizes : counts;
        while (tokens >> value)
        {
          std::uint64_t n = 0;
          if (!parseUnsigned(value, n) || n > 1024)
          {
            why = "PCD header: bad " + key + " '" + value + "'";
            return false;
          }
          list.push_back(n);
        }
        break;
      }
      case PcdKey::kData:
        tokens >> sketch.data_type;
        if (sketch.data_type.empty())
        {
          why = "PCD header: DATA without a type";
          return false;
        }
        sketch.data_offset = consumed;
        if (!noHeaderAfterData(file, why))
          return false;
        break;
      case PcdKey::kOther:
        why = "PCD header: unknown line '" + key.substr(0, 32) + "' before DATA";
        return false;
    }
    if (kind == PcdKey::kData)
      break;
  }
  if (sketch.data_type.empty())
  {
    why = "not a PCD file (no DATA line)";
    return false;
  }
  if (fields == 0 || sizes.empty() || types == 0)
  {
    why = "PCD header: FIELDS, SIZE and TYPE lines needed";
    return false;
  }
  if (counts.empty())
    counts.assign(sizes.size(), 1);
  if (sizes.size() != fields || types != fields || counts.size() != fields)
  {
    why = "PCD header: FIELDS, SIZE, TYPE and COUNT disagree";
    return false;
  }
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    if (sizes[i] != 1 && sizes[i] != 2 && sizes[i] != 4 && sizes[i] != 8)
    {
      why = "PCD header: bad SIZE " + std::to_string(sizes[i]);
      return false;
    }
    if (counts[i] == 0)
    {
      why = "PCD header: COUNT 0";
      return false;
    }
    sketch.point_bytes += sizes[i] * counts[i];
  }
  if (sketch.width == 0 || sketch.height == 0 || sketch.width > kMaxPcdPoints || sketch.height > kMaxPcdPoints ||
      sketch.width * sketch.height > kMaxPcdPoints)
  {
    why = "PCD header: implausible size " + std::to_string(sketch.width) + "x" + std::to_string(sketch.height);
    return false;
  }
  if (sketch.points != 0 && sketch.points != sketch.width * sketch.height)
  {
    why = "PCD header: POINTS " + std::to_string(sketch.points) + " != WIDTH*HEIGHT";
    return false;
  }
  if (sketch.point_bytes == 0 || sketch.point_bytes * sketch.width * sketch.height > kMaxPcdBodyBytes)
  {
    why = "PCD header: implausible point size " + std::to_string(sketch.point_bytes) + " B";
    return false;
  }
  return true;
}

// Binary bodies must be in the file before PCL maps them.
bool checkPcdBody(std::ifstream& file, const PcdHeaderSketch& sketch, std::uint64_t file_bytes, std::string& why)
{
  const std::uint64_t body = sketch.point_bytes * sketch.width * sketch.height;
  if (sketch.data_type == "ascii")
  {
    // Every point takes at least one character and a separator.
    if (sketch.data_offset + 2 * sketch.width * sketch.height > file_bytes + 1)
    {
      why = "PCD ascii body too short for " + std::to_string(sketch.width * sketch.height) + " points";
      return false;
    }
    return true;
  }
  if (sketch.data_type == "binary")
  {
    if (sketch.data_offset + body > file_bytes)
    {
      why = "PCD binary body truncated: " + std::to_string(file_bytes - std::min(file_bytes, sketch.data_offset)) +
            " of " + std::to_string(body) + " B";
      return false;
    }
    return true;
  }
  if (sketch.data_type == "binary_compressed")
  {
    if (sketch.data_offset + 8 > file_bytes)
    {
      why = "PCD binary_compressed body truncated (no size words)";
      return false;
    }
    std::uint32_t sizes[2] = { 0, 0 };
    file.clear();
    file.seekg(static_cast<std::streamoff>(sketch.data_offset));
    file.read(reinterpret_cast<char*>(sizes), sizeof(sizes));
    if (!file)
    {
      why = "PCD binary_compressed body unreadable";
      return false;
    }
    if (sizes[0] == 0 || sketch.data_offset + 8 + sizes[0] > file_bytes)
    {
      why = "PCD binary_compressed body truncated: " + std::to_string(sizes[0]) + " B claimed";
      return false;
    }
    if (sizes[1] != body)
    {
      why = "PCD binary_compressed: uncompressed size " + std::to_string(sizes[1]) + " B != header's " +
            std::to_string(body) + " B";
      return false;
    }
    return true;
  }
  why = "PCD: unknown DATA type '" + sketch.data_type + "'";
  return false;
}

int findFloatField(const pcl::PCLPointCloud2& cloud, const char* name)
{
  for (const pcl::PCLPointField& field : cloud.fields)
    if (field.name == name && field.datatype == pcl::PCLPointField::FLOAT32 && field.count >= 1 &&
        static_cast<std::uint64_t>(field.offset) + 4u <= cloud.point_step)
      return static_cast<int>(field.offset);
  return -1;
}

}  // namespace

bool readPcdCloud(const std::string& path, OrganizedCloud& cloud, std::string* error)
{
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file)
  {
    setError(error, "cannot open '" + path + "'");
    return false;
  }
  const std::uint64_t file_bytes = static_cast<std::uint64_t>(file.tellg());
  file.seekg(0);
  PcdHeaderSketch sketch;
  std::string why;
  if (!sketchPcdHeader(file, sketch, why) || !checkPcdBody(file, sketch, file_bytes, why))
  {
    setError(error, "'" + path + "': " + why);
    return false;
  }
  file.close();

  pcl::PCLPointCloud2 blob;
  try
  {
    pcl::PCDReader reader;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    // PCL's own reading of the header must agree with ours before it touches the body.
    int data_type = -1;
    unsigned int data_idx = 0;
    if (reader.readHeader(path, blob, origin, orientation, version, data_type, data_idx) < 0)
    {
      setError(error, "'" + path + "': PCL could not read the PCD header");
      return false;
    }
    const char* type_names[3] = { "ascii", "binary", "binary_compressed" };
    if (blob.width != sketch.width || blob.height != sketch.height || blob.point_step != sketch.point_bytes ||
        data_type < 0 || data_type > 2 || sketch.data_type != type_names[data_type] ||
        (data_type != 0 && data_idx != sketch.data_offset))
    {
      setError(error, "'" + path + "': inconsistent PCD header");
      return false;
    }
    blob = pcl::PCLPointCloud2();
    if (reader.read(path, blob, origin, orientation, version) < 0)
    {
      setError(error, "'" + path + "': PCL could not read the PCD file");
      return false;
    }
  }
  catch (const std::exception& e)  // pcl::IOException, std::bad_alloc, boost parse errors
  {
    setError(error, "'" + path + "': " + e.what());
    return false;
  }

  const std::uint64_t n = static_cast<std::uint64_t>(blob.width) * blob.height;
  if (n == 0 || blob.point_step == 0 || blob.data.size() < n * blob.point_step)
  {
    setError(error, "'" + path + "': PCD body shorter than its header");
    return false;
  }
  const int ox = findFloatField(blob, "x");
  const int oy = findFloatField(blob, "y");
  const int oz = findFloatField(blob, "z");
  if (ox < 0 || oy < 0 || oz < 0)
  {
    setError(error, "'" + path + "': PCD needs float x, y and z fields");
    return false;
  }

  cloud.width = static_cast<int>(blob.width);
  cloud.height = static_cast<int>(blob.height);
  cloud.points.resize(static_cast<std::size_t>(n));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint64_t i = 0; i < n; ++i)
  {
    const std::uint8_t* p = blob.data.data() + i * blob.point_step;
    float xyz[3];
    std::memcpy(&xyz[0], p + ox, 4);
    std::memcpy(&xyz[1], p + oy, 4);
    std::memcpy(&xyz[2], p + oz, 4);
    // No return is NaN here; some recorders write (0,0,0) instead, which a camera cannot measure (its own centre).
    const bool valid = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]) &&
                       !(xyz[0] == 0.0f && xyz[1] == 0.0f && xyz[2] == 0.0f);
    cloud.points[i] = valid ? Eigen::Vector3f(xyz[0], xyz[1], xyz[2]) : Eigen::Vector3f(nan, nan, nan);
  }
  if (error)
    error->clear();
  return true;
}

bool writePcdCloud(const std::string& path, const OrganizedCloud& cloud, std::string* error)
{
  const std::size_t n =
      static_cast<std::size_t>(std::max(cloud.width, 0)) * static_cast<std::size_t>(std::max(cloud.height, 0));
  if (n == 0 || cloud.points.size() != n)
  {
    setError(error, "cloud size " + std::to_string(cloud.width) + "x" + std::to_string(cloud.height) +
                        " does not match its " + std::to_string(cloud.points.size()) + " points");
    return false;
  }
  pcl::PCLPointCloud2 blob;
  blob.width = static_cast<std::uint32_t>(cloud.width);
  blob.height = static_cast<std::uint32_t>(cloud.height);
  const char* names[3] = { "x", "y", "z" };
  for (int i = 0; i < 3; ++i)
  {
    pcl::PCLPointField field;
    field.name = names[i];
    field.offset = static_cast<std::uint32_t>(4 * i);
    field.datatype = pcl::PCLPointField::FLOAT32;
    field.count = 1;
    blob.fields.push_back(field);
  }
  blob.point_step = 12;
  blob.row_step = blob.point_step * blob.width;
  blob.is_bigendian = false;
  blob.is_dense = true;
  blob.data.resize(n * 12u);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::memcpy(blob.data.data() + i * 12u, cloud.points[i].data(), 12u);
    if (!cloud.points[i].allFinite())
      blob.is_dense = false;
  }
  try
  {
    pcl::PCDWriter writer;
    if (writer.writeBinary(path, blob, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity()) != 0)
    {
      setError(error, "cannot write '" + path + "'");
      return false;
    }
  }
  catch (const std::exception& e)
  {
    setError(error, "cannot write '" + path + "': " + e.what());
    return false;
  }
  if (error)
    error->clear();
  return true;
}

}  // namespace floor_features
