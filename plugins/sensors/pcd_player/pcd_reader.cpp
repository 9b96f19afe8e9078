#include "perspecta/sensors/pcd_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/exceptions.h>
#include <pcl/io/pcd_io.h>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

std::size_t PcdHeader::point_bytes() const {
  std::size_t n = 0;
  for (const auto& f : fields) n += std::size_t(f.size) * std::size_t(f.count);
  return n;
}

bool PcdHeader::has_field(const std::string& name) const {
  return std::any_of(fields.begin(), fields.end(), [&](const PcdField& f) { return f.name == name; });
}

namespace {

[[noreturn]] void bad(const fs::path& file, int line, const std::string& what) {
  throw InvalidInput(file.string() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

bool parse_int(const std::string& s, long long& v) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

bool printable_line(const std::string& s) {
  return std::all_of(s.begin(), s.end(),
                     [](unsigned char c) { return c == '\t' || c == '\r' || (c >= 32 && c < 127); });
}

// Walks an LZF stream (liblzf's format, which PCL writes) without producing the output:
// only lengths and back-reference distances matter for whether it decodes to exactly
// `expected` bytes. "" when it does, else what is wrong. So PCL's decoder, which allocates
// the output first, never sees a stream that fails.
std::string lzf_stream_error(const std::uint8_t* in, std::size_t n, std::size_t expected) {
  std::size_t ip = 0, op = 0;
  while (ip < n) {
    const std::size_t at = ip;
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // a run of ctrl + 1 literal bytes
      const std::size_t len = ctrl + 1;
      if (ip + len > n) return "a literal run at byte " + std::to_string(at) + " runs past the compressed data";
      ip += len;
      op += len;
    } else {  // a back reference of len + 2 bytes, distance ((ctrl & 31) << 8) + next byte + 1
      std::size_t len = ctrl >> 5;
      if (ip >= n) return "a back reference at byte " + std::to_string(at) + " is cut";
      if (len == 7) {
        len += in[ip++];
        if (ip >= n) return "a back reference at byte " + std::to_string(at) + " is cut";
      }
      const std::size_t distance = (std::size_t(ctrl & 31) << 8) + in[ip++] + 1;
      if (distance > op)
        return "a back reference at byte " + std::to_string(at) + " points before the start of the data";
      op += len + 2;
    }
    if (op > expected)
      return "it decodes to more than the " + std::to_string(expected) + " bytes the header implies";
  }
  if (op != expected)
    return "it decodes to " + std::to_string(op) + " of the " + std::to_string(expected) + " bytes the header implies";
  return "";
}

}  // namespace

PcdHeader read_pcd_header(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) bad(file, 0, "no such file");
  const std::uintmax_t file_size = fs::file_size(file, ec);
  if (file_size == 0) bad(file, 0, "empty file (0 bytes), expected a PCD header");
  std::ifstream in(file, std::ios::binary);
  if (!in) bad(file, 0, "cannot open for reading");

  PcdHeader h;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  bool seen_fields = false, seen_width = false, seen_height = false, seen_points = false;
  std::string line;
  int n = 0;
  std::size_t offset = 0;
  while (true) {
    if (!std::getline(in, line)) bad(file, n, "header ends before its DATA line (not a PCD file, or truncated)");
    ++n;
    offset += line.size() + 1;
    if (line.size() > 4096 || !printable_line(line))
      bad(file, n, "the header line is not text (not a PCD file, or a corrupt header)");
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key)) {
      // PCL skips an empty line but ends its header at one of only whitespace ("\r\r"), and then
      // read the cloud without fields (a crash inside pcl::PCDReader::read: the pcd fuzz target).
      if (!line.empty()) bad(file, n, "a header line of only whitespace (PCL would end the header there)");
      continue;
    }
    if (key[0] == '#') continue;
    std::vector<std::string> v;
    for (std::string t; ss >> t;) v.push_back(t);
    auto need_values = [&](std::size_t k) {
      if (v.size() != k)
        bad(file, n, key + " has " + std::to_string(v.size()) + " value(s), expected " + std::to_string(k));
    };
    auto one_int = [&](long long lo) {
      need_values(1);
      long long x = 0;
      if (!parse_int(v[0], x) || x < lo)
        bad(file, n, key + " '" + v[0] + "' is not an integer >= " + std::to_string(lo));
      return x;
    };
    if (key == "VERSION") {
      need_values(1);
      h.version = v[0];
    } else if (key == "FIELDS" || key == "COLUMNS") {
      if (v.empty()) bad(file, n, "FIELDS names no field");
      h.fields.clear();
      for (const auto& name : v) h.fields.push_back({name, 4, 'F', 1});
      seen_fields = true;
    } else if (key == "SIZE") {
      sizes.clear();
      for (const auto& s : v) {
        long long x = 0;
        if (!parse_int(s, x) || (x != 1 && x != 2 && x != 4 && x != 8))
          bad(file, n, "SIZE '" + s + "' is not 1, 2, 4 or 8");
        sizes.push_back(int(x));
      }
    } else if (key == "TYPE") {
      types.clear();
      for (const auto& s : v) {
        if (s.size() != 1 || (s[0] != 'F' && s[0] != 'U' && s[0] != 'I'))
          bad(file, n, "TYPE '" + s + "' is not F, U or I");
        types.push_back(s[0]);
      }
    } else if (key == "COUNT") {
      counts.clear();
      for (const auto& s : v) {
        long long x = 0;
        if (!parse_int(s, x) || x < 1 || x > 1000000) bad(file, n, "COUNT '" + s + "' is not a positive integer");
        counts.push_back(int(x));
      }
    } else if (key == "WIDTH") {
      h.width = int(one_int(0));
      seen_width = true;
    } else if (key == "HEIGHT") {
      h.height = int(one_int(0));
      seen_height = true;
    } else if (key == "POINTS") {
      h.points = std::size_t(one_int(0));
      seen_points = true;
    } else if (key == "VIEWPOINT") {
      need_values(7);
      for (const auto& s : v) {
        try {
          h.viewpoint.push_back(std::stod(s));
        } catch (const std::exception&) {
          bad(file, n, "VIEWPOINT value '" + s + "' is not a number");
        }
      }
    } else if (key == "DATA") {
      need_values(1);
      h.data = v[0];
      if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
        bad(file, n, "DATA '" + h.data + "' is not ascii, binary or binary_compressed");
      break;
    } else {
      bad(file, n, "unknown header keyword '" + key + "' (not a PCD file, or a corrupt header)");
    }
  }
  h.data_offset = offset;
  h.header_lines = n;
  // PCL's header reader (1.13) does not stop at DATA: it reads on while the next lines look like
  // header lines (empty, '#', VERSION, FIELDS / COLUMNS, SIZE, ...), so data that begins like one
  // redefines the header from the data's own bytes, and pcl::PCDReader::read then crashes (a
  // binary cloud whose first point's bytes read "COLUMNS...\n": the pcd fuzz target, session 7).
  for (int k = 1; k <= 64 && std::getline(in, line); ++k) {
    std::istringstream ss(line);
    std::string type;
    ss >> type;
    if (line.empty() || type.rfind('#', 0) == 0 || type.rfind("VERSION", 0) == 0) continue;
    for (const char* key : {"FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
      if (type.rfind(key, 0) == 0)
        bad(file, n + k,
            "the data after the DATA line begins like a header line (" + quoted_text(type, 40) +
                "): PCL would read it as the header (a corrupt file)");
    break;
  }
  in.clear();
  if (!seen_fields) bad(file, 0, "the header has no FIELDS line");
  if (sizes.size() != h.fields.size() || types.size() != h.fields.size())
    bad(file, 0,
        "the header lists " + std::to_string(h.fields.size()) + " FIELDS but " + std::to_string(sizes.size()) +
            " SIZE and " + std::to_string(types.size()) + " TYPE entries");
  if (!counts.empty() && counts.size() != h.fields.size())
    bad(file, 0,
        "the header lists " + std::to_string(h.fields.size()) + " FIELDS but " + std::to_string(counts.size()) +
            " COUNT entries");
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    h.fields[i].size = sizes[i];
    h.fields[i].type = types[i];
    if (!counts.empty()) h.fields[i].count = counts[i];
    if (types[i] == 'F' && sizes[i] != 4 && sizes[i] != 8)
      bad(file, 0, "field '" + h.fields[i].name + "' is a float of " + std::to_string(sizes[i]) + " bytes");
  }
  if (!seen_width || !seen_height) bad(file, 0, "the header has no WIDTH or HEIGHT line");
  if (!seen_points) h.points = std::size_t(h.width) * std::size_t(h.height);
  if (h.points != std::size_t(h.width) * std::size_t(h.height))
    bad(file, 0,
        "POINTS " + std::to_string(h.points) + " is not WIDTH x HEIGHT = " + std::to_string(h.width) + " x " +
            std::to_string(h.height));
  // The data must be there for binary files (PCL would otherwise read past the end).
  const std::size_t remaining = file_size > h.data_offset ? std::size_t(file_size - h.data_offset) : 0;
  if (h.point_bytes() != 0 && h.points > std::numeric_limits<std::size_t>::max() / 16 / h.point_bytes())
    bad(file, 0, "POINTS " + std::to_string(h.points) + " x " + std::to_string(h.point_bytes()) +
                     " bytes per point is beyond any file");
  const std::size_t expected = h.points * h.point_bytes();
  std::size_t values = 0;
  for (const auto& f : h.fields) values += std::size_t(f.count);
  // ascii: every value takes at least one character and one separator.
  if (h.data == "ascii" && h.points > 0 && (remaining + 1) / 2 / values < h.points)
    bad(file, 0,
        "truncated: " + std::to_string(h.points) + " points of " + std::to_string(values) +
            " ascii values need at least " + std::to_string(h.points * values * 2 - 1) + " bytes, the file has " +
            std::to_string(remaining) + " after the header");
  if (h.data == "binary" && remaining < expected)
    bad(file, 0,
        "truncated: binary data needs " + std::to_string(expected) + " bytes after the header, the file has " +
            std::to_string(remaining));
  if (h.data == "binary_compressed") {
    if (remaining < 8)
      bad(file, 0,
          "truncated: binary_compressed data has no size fields (" + std::to_string(remaining) +
              " bytes after the header)");
    in.seekg(std::streamoff(h.data_offset));
    std::uint32_t sizes2[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes2), sizeof(sizes2));
    if (!in) bad(file, 0, "cannot read the compressed size fields");
    if (sizes2[1] != expected)
      bad(file, 0,
          "corrupt: uncompressed size " + std::to_string(sizes2[1]) + " bytes, the header implies " +
              std::to_string(expected));
    // LZF writes at least 3 bytes for every 264 it produces (its longest back reference).
    if (std::size_t(sizes2[1]) > std::size_t(sizes2[0]) * 88 + 8)
      bad(file, 0,
          "corrupt: " + std::to_string(sizes2[0]) + " compressed bytes cannot hold the " + std::to_string(sizes2[1]) +
              " bytes the header implies (LZF expands at most 88 times)");
    if (std::size_t(sizes2[0]) > remaining - 8)
      bad(file, 0,
          "truncated: compressed data of " + std::to_string(sizes2[0]) + " bytes, the file holds " +
              std::to_string(remaining - 8) + " after the header");
    std::vector<std::uint8_t> z(sizes2[0]);
    in.read(reinterpret_cast<char*>(z.data()), std::streamsize(z.size()));
    if (!in) bad(file, 0, "cannot read the compressed data");
    if (const std::string e = lzf_stream_error(z.data(), z.size(), sizes2[1]); !e.empty())
      bad(file, 0, "corrupt binary_compressed data: " + e);
  }
  return h;
}

namespace {

// One value of an ascii PCD line, parsed as its field's TYPE and SIZE.
bool ascii_value_ok(std::string_view tok, const PcdField& f) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  if (f.type == 'F') {
    double v = 0;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e;  // nan and inf are valid PCD floats
  }
  if (f.type == 'U') {
    std::uint64_t v = 0;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e && (f.size == 8 || v < (std::uint64_t(1) << (8 * f.size)));
  }
  std::int64_t v = 0;
  const auto r = std::from_chars(b, e, v);
  const std::int64_t half = f.size == 8 ? 0 : std::int64_t(1) << (8 * f.size - 1);
  return r.ec == std::errc() && r.ptr == e && (f.size == 8 || (v >= -half && v < half));
}

}  // namespace

void check_pcd_ascii_data(const fs::path& file, const PcdHeader& h) {
  std::vector<const PcdField*> per_value;
  for (const auto& f : h.fields)
    for (int c = 0; c < f.count; ++c) per_value.push_back(&f);
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(h.data_offset));
  if (!in) bad(file, 0, "cannot read the ascii data");
  std::string line;
  int n = h.header_lines;
  std::size_t points = 0;
  while (std::getline(in, line)) {
    ++n;
    std::size_t k = 0, i = 0;
    while (true) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i == line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      const std::string_view tok(line.data() + i, j - i);
      if (k < per_value.size() && !ascii_value_ok(tok, *per_value[k]))
        bad(file, n,
            "value " + std::to_string(k + 1) + " " + quoted_text(tok) + " is not a number of field '" +
                per_value[k]->name + "' (TYPE " + per_value[k]->type + ", SIZE " + std::to_string(per_value[k]->size) +
                ")");
      ++k;
      i = j;
    }
    if (k == 0) continue;  // blank line
    if (points == h.points) bad(file, n, "more data lines than the header's " + std::to_string(h.points) + " POINTS");
    if (k != per_value.size())
      bad(file, n,
          std::to_string(k) + " values, the header declares " + std::to_string(per_value.size()) +
              " per point (FIELDS x COUNT)");
    ++points;
  }
  if (points != h.points)
    bad(file, 0,
        "truncated: the ascii data holds " + std::to_string(points) + " points, the header declares " +
            std::to_string(h.points));
}

namespace {

struct FieldRef {
  int offset = -1;
  std::uint8_t datatype = 0;
};

FieldRef find_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return {int(f.offset), f.datatype};
  return {};
}

float read_coordinate(const std::uint8_t* p, const FieldRef& f) {
  if (f.datatype == pcl::PCLPointField::FLOAT64) {
    double d;
    std::memcpy(&d, p + f.offset, sizeof(d));
    return float(d);
  }
  float v;
  std::memcpy(&v, p + f.offset, sizeof(v));
  return v;
}

}  // namespace

PointCloud load_pcd_cloud(const fs::path& file) {
  const PcdHeader h = read_pcd_header(file);
  for (const char* c : {"x", "y", "z"})
    if (!h.has_field(c)) bad(file, 0, std::string("no field '") + c + "' (fields x y z are needed)");
  if (h.data == "ascii") check_pcd_ascii_data(file, h);  // PCL only warns about malformed lines
  pcl::PCLPointCloud2 blob;
  int rc = -1;
  try {
    pcl::PCDReader reader;
    rc = reader.read(file.string(), blob);
  } catch (const pcl::PCLException& e) {
    bad(file, 0, std::string("PCL could not read the data: ") + e.what());
  } catch (const std::exception& e) {
    bad(file, 0, std::string("PCL could not read the data: ") + e.what());
  }
  if (rc != 0) bad(file, 0, "PCL could not read the data (corrupt or truncated " + h.data + " data)");
  if (std::size_t(blob.width) * blob.height != h.points)
    bad(file, 0,
        "PCL read " + std::to_string(std::size_t(blob.width) * blob.height) + " points, the header says " +
            std::to_string(h.points));

  const FieldRef fx = find_field(blob, "x"), fy = find_field(blob, "y"), fz = find_field(blob, "z");
  FieldRef rgb = find_field(blob, "rgba");
  if (rgb.offset < 0) rgb = find_field(blob, "rgb");
  for (const FieldRef* f : {&fx, &fy, &fz})
    if (f->datatype != pcl::PCLPointField::FLOAT32 && f->datatype != pcl::PCLPointField::FLOAT64)
      bad(file, 0, "coordinates x y z must be floats (TYPE F)");

  PointCloud cloud;
  cloud.frame = "K";
  cloud.width = int(blob.width);
  cloud.height = int(blob.height);
  const std::size_t n = std::size_t(blob.width) * blob.height;
  cloud.points.resize(n);
  if (rgb.offset >= 0) cloud.colors.resize(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = blob.data.data() + (i / blob.width) * blob.row_step + (i % blob.width) * blob.point_step;
    const Eigen::Vector3d opt(read_coordinate(p, fx), read_coordinate(p, fy), read_coordinate(p, fz));
    cloud.points[i] = opt.allFinite() ? optical_to_body(opt).cast<float>() : Eigen::Vector3f(nan, nan, nan);
    if (rgb.offset >= 0) {
      // Packed little-endian 0xAARRGGBB: bytes B, G, R, A.
      const std::uint8_t* c = p + rgb.offset;
      cloud.colors[i] = {c[0], c[1], c[2]};
    }
  }
  return cloud;
}

std::vector<fs::path> list_pcd_files(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {path};
  if (!fs::is_directory(path, ec)) throw InvalidInput(path.string() + ": no such file or folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(path, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".pcd" && e.is_regular_file(ec)) files.push_back(e.path());
  }
  if (ec) throw InvalidInput(path.string() + ": cannot list the folder: " + ec.message());
  if (files.empty()) throw InvalidInput(path.string() + ": no .pcd files in this folder");
  std::sort(files.begin(), files.end());
  return files;
}

IntrinsicsFit estimate_intrinsics(const PointCloud& cloud, const std::string& what) {
  if (!cloud.organized() || cloud.width < 2 || std::size_t(cloud.width) * cloud.height != cloud.points.size())
    throw InvalidInput(what + ": the cloud is not organized (width " + std::to_string(cloud.width) +
                       ", height " + std::to_string(cloud.height) + "; pinhole intrinsics need at least 2 columns)");
  // Two passes: means, then centred sums (numerically stable least squares).
  double sa = 0, su = 0, sb = 0, sv = 0;
  std::size_t m = 0;
  auto each = [&](auto&& fn) {
    for (int v = 0; v < cloud.height; ++v)
      for (int u = 0; u < cloud.width; ++u) {
        const Eigen::Vector3f& p = cloud.points[std::size_t(v) * cloud.width + u];
        if (!p.allFinite() || !(p.x() > 0)) continue;
        const Eigen::Vector3d o = body_to_optical(p.cast<double>());
        fn(o.x() / o.z(), double(u), o.y() / o.z(), double(v));
      }
  };
  each([&](double a, double u, double b, double v) {
    sa += a, su += u, sb += b, sv += v;
    ++m;
  });
  if (m < 10) throw InvalidInput(what + ": only " + std::to_string(m) + " valid points (need 10)");
  const double ma = sa / m, mu = su / m, mb = sb / m, mv = sv / m;
  double saa = 0, sau = 0, sbb = 0, sbv = 0;
  each([&](double a, double u, double b, double v) {
    saa += (a - ma) * (a - ma), sau += (a - ma) * (u - mu);
    sbb += (b - mb) * (b - mb), sbv += (b - mb) * (v - mv);
  });
  if (!(saa > 0) || !(sbb > 0))
    throw InvalidInput(what + ": the valid points span no horizontal or vertical angle");
  IntrinsicsFit fit;
  fit.intrinsics.fx = sau / saa;
  fit.intrinsics.cx = mu - fit.intrinsics.fx * ma;
  fit.intrinsics.fy = sbv / sbb;
  fit.intrinsics.cy = mv - fit.intrinsics.fy * mb;
  fit.intrinsics.width = cloud.width;
  fit.intrinsics.height = cloud.height;
  double sq = 0;
  each([&](double a, double u, double b, double v) {
    const double ru = fit.intrinsics.fx * a + fit.intrinsics.cx - u, rv = fit.intrinsics.fy * b + fit.intrinsics.cy - v;
    sq += ru * ru + rv * rv;
  });
  fit.rms_px = std::sqrt(sq / m);
  fit.points = m;
  return fit;
}

RgbdFrame frame_from_organized_cloud(const PointCloud& cloud, const Intrinsics& K) {
  if (!cloud.organized() || std::size_t(cloud.width) * cloud.height != cloud.points.size())
    throw InvalidInput("frame_from_organized_cloud: the cloud is not organized");
  RgbdFrame f;
  f.index = cloud.index;
  f.depth = DepthImage(cloud.width, cloud.height, 0.0f);
  const bool colour = cloud.has_colors();
  if (colour) f.rgb = ColorImage(cloud.width, cloud.height);
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u) {
      const std::size_t i = std::size_t(v) * cloud.width + u;
      const Eigen::Vector3f& p = cloud.points[i];
      if (p.allFinite() && p.x() > 0) f.depth.at(u, v) = p.x();  // body x = optical z
      if (colour)
        for (int c = 0; c < 3; ++c) f.rgb.at(u, v, c) = cloud.colors[i][std::size_t(c)];
    }
  f.intrinsics = K;
  f.intrinsics.width = cloud.width;
  f.intrinsics.height = cloud.height;
  f.T_R_K = cloud.T_R_K;
  return f;
}

RgbdFrame frame_from_projection(const PointCloud& cloud, const Intrinsics& K) {
  if (K.width <= 0 || K.height <= 0 || !(K.fx > 0) || !(K.fy > 0))
    throw InvalidInput("frame_from_projection: intrinsics need positive fx, fy, width and height");
  RgbdFrame f;
  f.index = cloud.index;
  f.depth = DepthImage(K.width, K.height, 0.0f);
  const bool colour = cloud.has_colors();
  if (colour) f.rgb = ColorImage(K.width, K.height);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite() || !(p.x() > 0)) continue;
    const Eigen::Vector3d o = body_to_optical(p.cast<double>());
    const Eigen::Vector2d px = K.project_optical(o);
    const int u = int(std::lround(px.x())), v = int(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= K.width || v >= K.height) continue;
    float& d = f.depth.at(u, v);
    if (d == 0.0f || float(o.z()) < d) {
      d = float(o.z());
      if (colour)
        for (int c = 0; c < 3; ++c) f.rgb.at(u, v, c) = cloud.colors[i][std::size_t(c)];
    }
  }
  f.intrinsics = K;
  f.T_R_K = cloud.T_R_K;
  return f;
}

}  // namespace perspecta::sensors
