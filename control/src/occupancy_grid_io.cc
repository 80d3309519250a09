#include "control/occupancy_grid_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>

#include <yaml-cpp/yaml.h>

#include "config_checks.h"

namespace control {
namespace {

namespace fs = std::filesystem;

// Shortest text that reads back to the same double.
std::string Exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

template <typename T>
T Get(const YAML::Node& root, const std::string& file, const char* key, const char* expected) {
  const YAML::Node node = root[key];
  if (!node) throw MapFileError(file, key, std::string("missing; expected ") + expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw MapFileError(file, key, std::string("expected ") + expected + ", got '" + YAML::Dump(node) + "'");
  }
}

double GetFinite(const YAML::Node& root, const std::string& file, const char* key) {
  const double v = Get<double>(root, file, key, "a number");
  if (!std::isfinite(v)) throw MapFileError(file, key, "expected a finite number");
  return v;
}

// Reads one whitespace-separated header token of a PGM, skipping '#' comments.
std::string HeaderToken(std::istream& in, const std::string& file) {
  std::string token;
  while (true) {
    const int c = in.get();
    if (c == EOF) throw MapFileError(file, "header", "truncated PGM header");
    if (c == '#') {
      std::string comment;
      std::getline(in, comment);
      if (!token.empty()) return token;
      continue;
    }
    if (std::isspace(c)) {
      if (!token.empty()) return token;
      continue;
    }
    token.push_back(static_cast<char>(c));
  }
}

int HeaderInt(std::istream& in, const std::string& file, const char* what) {
  const std::string t = HeaderToken(in, file);
  int v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || v <= 0)
    throw MapFileError(file, "header", std::string("expected a positive integer ") + what + ", got '" + t + "'");
  return v;
}

void RequireConsistent(const common::OccupancyGrid& g, const char* where) {
  if (g.width < 0 || g.height < 0 ||
      g.cells.size() != static_cast<size_t>(g.width) * static_cast<size_t>(g.height))
    throw std::invalid_argument(std::string(where) + ": grid cells (" + std::to_string(g.cells.size()) +
                                ") do not match width * height (" + std::to_string(g.width) + " x " +
                                std::to_string(g.height) + ")");
}

// Writes `text` to path + ".tmp" and renames it into place.
void WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw MapFileError(path.string(), "file", "cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw MapFileError(path.string(), "file", "write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw MapFileError(path.string(), "file", "cannot rename the temporary file into place");
  }
}

// 1D squared distance transform (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", 2012):
// d[q] = min_p (q - p)^2 + f[p], exact, in O(n).
void DistanceTransform1D(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;  // cells with no source yet cannot be a parabola's apex
    while (k >= 0) {
      const int p = v[k];
      const double s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * (q - p));
      if (s <= z[k]) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : ((f[q] + q * q) - (f[v[k - 1]] + v[k - 1] * v[k - 1])) / (2.0 * (q - v[k - 1]));
    z[k + 1] = kInf;
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    d[q] = (q - v[j]) * (q - v[j]) + f[v[j]];
  }
}

}  // namespace

common::OccupancyGrid ReadOccupancyGrid(const std::string& yaml_path, MapFileMetadata* metadata_out) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw MapFileError(yaml_path, "file", "cannot open");
  } catch (const YAML::Exception& e) {
    throw MapFileError(yaml_path, "yaml", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw MapFileError(yaml_path, "yaml", "expected a mapping of map_server fields");
  static const std::set<std::string> kKnown = {"image",    "resolution",      "origin",      "negate",
                                               "occupied_thresh", "free_thresh", "mode"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!kKnown.count(key))
      throw MapFileError(yaml_path, key,
                         "unknown field (expected image, resolution, origin, negate, occupied_thresh, free_thresh, "
                         "mode)");
  }

  MapFileMetadata m;
  m.image = Get<std::string>(root, yaml_path, "image", "an image file name");
  if (m.image.empty()) throw MapFileError(yaml_path, "image", "must not be empty");
  m.resolution = GetFinite(root, yaml_path, "resolution");
  if (!(m.resolution > 0.0)) throw MapFileError(yaml_path, "resolution", "must be > 0 (m per cell)");
  const std::vector<double> origin = Get<std::vector<double>>(root, yaml_path, "origin", "[x, y, yaw]");
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2]))
    throw MapFileError(yaml_path, "origin", "expected three finite numbers [x, y, yaw]");
  m.origin_x = origin[0];
  m.origin_y = origin[1];
  m.origin_yaw = origin[2];
  if (m.origin_yaw != 0.0)
    throw MapFileError(yaml_path, "origin", "yaw must be 0 (common::OccupancyGrid is axis-aligned), got " +
                                                Exact(m.origin_yaw));
  // map_server reads negate as an int; accept 0/1 and YAML booleans.
  try {
    const YAML::Node n = root["negate"];
    if (!n) throw MapFileError(yaml_path, "negate", "missing; expected 0 or 1");
    const std::string s = n.as<std::string>();
    if (s == "0" || s == "false") {
      m.negate = false;
    } else if (s == "1" || s == "true") {
      m.negate = true;
    } else {
      throw MapFileError(yaml_path, "negate", "expected 0 or 1, got '" + s + "'");
    }
  } catch (const YAML::Exception&) {
    throw MapFileError(yaml_path, "negate", "expected 0 or 1");
  }
  m.occupied_thresh = GetFinite(root, yaml_path, "occupied_thresh");
  m.free_thresh = GetFinite(root, yaml_path, "free_thresh");
  if (!(m.occupied_thresh > 0.0 && m.occupied_thresh <= 1.0))
    throw MapFileError(yaml_path, "occupied_thresh", "must be in (0, 1]");
  if (!(m.free_thresh >= 0.0 && m.free_thresh < m.occupied_thresh))
    throw MapFileError(yaml_path, "free_thresh", "must be in [0, occupied_thresh)");
  if (root["mode"]) {
    m.mode = Get<std::string>(root, yaml_path, "mode", "trinary");
    if (m.mode != "trinary")
      throw MapFileError(yaml_path, "mode", "only 'trinary' is supported, got '" + m.mode + "'");
  }

  // The image: relative to the YAML's folder, as map_server resolves it.
  fs::path image_path(m.image);
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  const std::string image_file = image_path.string();
  std::ifstream in(image_path, std::ios::binary);
  if (!in) throw MapFileError(image_file, "file", "cannot open (named by " + yaml_path + ", field image)");
  const std::string magic = HeaderToken(in, image_file);
  if (magic != "P5")
    throw MapFileError(image_file, "header", "expected a binary PGM (magic P5), got '" + magic + "'");
  const int width = HeaderInt(in, image_file, "width");
  const int height = HeaderInt(in, image_file, "height");
  const int maxval = HeaderInt(in, image_file, "maxval");
  if (maxval > 255) throw MapFileError(image_file, "header", "16-bit PGM (maxval > 255) is not supported");
  // HeaderToken consumed exactly the one whitespace byte after maxval.
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * static_cast<size_t>(height));
  in.read(reinterpret_cast<char*>(pixels.data()), static_cast<std::streamsize>(pixels.size()));
  if (in.gcount() != static_cast<std::streamsize>(pixels.size()))
    throw MapFileError(image_file, "pixels",
                       "truncated: expected " + std::to_string(pixels.size()) + " bytes, got " +
                           std::to_string(in.gcount()));

  common::OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.resolution = m.resolution;
  grid.origin_x = m.origin_x;
  grid.origin_y = m.origin_y;
  grid.cells.resize(pixels.size());
  for (int row = 0; row < height; ++row) {
    const int iy = height - 1 - row;  // PGM row 0 is the top of the map
    for (int ix = 0; ix < width; ++ix) {
      double v = 255.0 * pixels[static_cast<size_t>(row) * width + ix] / maxval;
      if (m.negate) v = 255.0 - v;
      const double occ = (255.0 - v) / 255.0;
      int8_t cell = common::OccupancyGrid::kUnknown;
      if (occ > m.occupied_thresh) {
        cell = common::OccupancyGrid::kOccupied;
      } else if (occ < m.free_thresh) {
        cell = common::OccupancyGrid::kFree;
      }
      grid.At(ix, iy) = cell;
    }
  }
  if (metadata_out != nullptr) *metadata_out = m;
  return grid;
}

void WriteOccupancyGrid(const common::OccupancyGrid& grid, const std::string& yaml_path,
                        const std::string& image_file_name) {
  RequireConsistent(grid, "WriteOccupancyGrid");
  if (!(grid.resolution > 0.0) || !std::isfinite(grid.resolution))
    throw std::invalid_argument("WriteOccupancyGrid: resolution must be positive and finite");
  if (grid.width == 0 || grid.height == 0) throw std::invalid_argument("WriteOccupancyGrid: grid is empty");
  const fs::path yaml(yaml_path);
  const std::string image_name =
      image_file_name.empty() ? yaml.stem().string() + ".pgm" : image_file_name;
  const fs::path image_path = yaml.parent_path() / image_name;

  std::string pgm = "P5\n# written by testbed control::WriteOccupancyGrid\n" + std::to_string(grid.width) + " " +
                    std::to_string(grid.height) + "\n255\n";
  const size_t header = pgm.size();
  pgm.resize(header + grid.cells.size());
  for (int row = 0; row < grid.height; ++row) {
    const int iy = grid.height - 1 - row;
    for (int ix = 0; ix < grid.width; ++ix) {
      const int8_t c = grid.At(ix, iy);
      // map_saver's thresholds: 0 free, >= 100 occupied, everything else (unknown, 1..99) grey.
      const unsigned char v = c == common::OccupancyGrid::kFree ? 254 : c >= common::OccupancyGrid::kOccupied ? 0 : 205;
      pgm[header + static_cast<size_t>(row) * grid.width + ix] = static_cast<char>(v);
    }
  }
  WriteAtomically(image_path, pgm);

  const MapFileMetadata defaults;
  std::ostringstream y;
  y << "image: " << image_name << "\n"
    << "resolution: " << Exact(grid.resolution) << "\n"
    << "origin: [" << Exact(grid.origin_x) << ", " << Exact(grid.origin_y) << ", 0]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << Exact(defaults.occupied_thresh) << "\n"
    << "free_thresh: " << Exact(defaults.free_thresh) << "\n"
    << "mode: trinary\n";
  WriteAtomically(yaml, y.str());
}

void InflationConfig::Validate() const {
  RequirePositive("inscribed_radius_m", inscribed_radius_m);
  RequirePositive("inflation_radius_m", inflation_radius_m);
  RequirePositive("cost_scaling_factor", cost_scaling_factor);
  if (inflation_radius_m < inscribed_radius_m)
    throw ControllerConfigError("inflation_radius_m", "inflation_radius_m (" + std::to_string(inflation_radius_m) +
                                                          ") must be >= inscribed_radius_m (" +
                                                          std::to_string(inscribed_radius_m) + ")");
}

CostMap InflateObstacles(const common::OccupancyGrid& grid, const InflationConfig& config) {
  config.Validate();
  RequireConsistent(grid, "InflateObstacles");
  const int w = grid.width, h = grid.height;
  CostMap map;
  map.width = w;
  map.height = h;
  map.resolution = grid.resolution;
  map.origin_x = grid.origin_x;
  map.origin_y = grid.origin_y;
  const size_t n = grid.cells.size();
  map.cost.assign(n, CostMap::kFree);
  map.obstacle_distance_m.assign(n, std::numeric_limits<float>::infinity());
  if (n == 0) return map;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto is_obstacle = [&](int8_t c) {
    return c == common::OccupancyGrid::kOccupied ||
           (config.unknown_is_obstacle && c == common::OccupancyGrid::kUnknown);
  };
  // Squared distance in cells: columns first, then rows (the transform is separable).
  std::vector<double> sq(n);
  for (size_t i = 0; i < n; ++i) sq[i] = is_obstacle(grid.cells[i]) ? 0.0 : kInf;
  const int longest = std::max(w, h);
  const size_t longest_n = static_cast<size_t>(longest);
  std::vector<double> f(static_cast<size_t>(h)), d(static_cast<size_t>(h)), z(longest_n + 1);
  std::vector<int> v(longest_n);
  for (int ix = 0; ix < w; ++ix) {
    for (int iy = 0; iy < h; ++iy) f[iy] = sq[static_cast<size_t>(iy) * w + ix];
    DistanceTransform1D(f, d, v, z);
    for (int iy = 0; iy < h; ++iy) sq[static_cast<size_t>(iy) * w + ix] = d[iy];
  }
  f.resize(static_cast<size_t>(w));
  d.resize(static_cast<size_t>(w));
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) f[ix] = sq[static_cast<size_t>(iy) * w + ix];
    DistanceTransform1D(f, d, v, z);
    for (int ix = 0; ix < w; ++ix) sq[static_cast<size_t>(iy) * w + ix] = d[ix];
  }

  // Distances are multiples of the resolution rounded in floating point: a cell exactly at a radius (3 x 0.1 =
  // 0.30000000000000004) counts as inside it.
  constexpr double kDistanceSlack = 1e-9;
  for (size_t i = 0; i < n; ++i) {
    const double dist = std::sqrt(sq[i]) * grid.resolution;
    map.obstacle_distance_m[i] = static_cast<float>(dist);
    uint8_t c = CostMap::kFree;
    if (is_obstacle(grid.cells[i])) {
      c = CostMap::kLethal;
    } else if (dist <= config.inscribed_radius_m + kDistanceSlack) {
      c = CostMap::kInscribed;
    } else if (dist <= config.inflation_radius_m + kDistanceSlack) {
      const double decay = std::exp(-config.cost_scaling_factor * (dist - config.inscribed_radius_m));
      c = static_cast<uint8_t>(std::lround(CostMap::kMaxInflated * decay));
    }
    map.cost[i] = c;
  }
  return map;
}

}  // namespace control
