#include "scenarios/dataset_cell/export.h"
#include "scenarios/core/text_format.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ------------------------------------------------------------------------------------------------------------
// Files.


std::string ReadFileOrThrow(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + path + "' for reading: " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("failed reading '" + path + "'");
  return ss.str();
}

// cv::imwrite returns false for some failures and throws cv::Exception for others; callers get one kind.
void WritePng(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  std::string reason;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    reason = std::string(": ") + e.what();
  }
  if (!ok) throw std::runtime_error("cannot write image '" + path + "'" + reason);
}

void MakeDirectories(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir.string() + "': " + ec.message());
}

// "DIR/train/000001/" and "DIR/train/000001" name the same folder; the staging sibling must not land inside it.
fs::path NormalisedDir(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

std::string ImageName(int im_id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d.png", im_id);
  return buf;
}

std::string MaskName(int im_id, int gt_index) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%06d_%06d.png", im_id, gt_index);
  return buf;
}

// bop_toolkit's save_json layout: one image per line in numeric id order, string keys; readers only parse it,
// but a scene diffs and greps far better this way than as one line or one number per line.
std::string DumpById(const std::map<int, json>& by_id) {
  std::string out = "{";
  bool first = true;
  for (const auto& [id, value] : by_id) {
    out += first ? "\n" : ",\n";
    first = false;
    out += "  \"" + std::to_string(id) + "\": " + value.dump();
  }
  out += by_id.empty() ? "}\n" : "\n}\n";
  return out;
}

// ------------------------------------------------------------------------------------------------------------
// Validation. Everything of an image is checked before any of its files is written.

void RequireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument(what + " is not finite");
}

void CheckIntrinsics(const perception::CameraIntrinsics& K, const std::string& where) {
  if (K.width <= 0 || K.height <= 0)
    throw std::invalid_argument(where + ": intrinsics width and height must be positive, got " +
                                std::to_string(K.width) + " x " + std::to_string(K.height));
  for (const auto& [v, name] : {std::pair{K.fx, "fx"}, {K.fy, "fy"}, {K.cx, "cx"}, {K.cy, "cy"}})
    RequireFinite(v, where + ": intrinsics " + name);
  if (K.fx <= 0.0 || K.fy <= 0.0) throw std::invalid_argument(where + ": intrinsics fx and fy must be positive");
}

void CheckDepthScale(double depth_scale, const std::string& where) {
  if (!std::isfinite(depth_scale) || depth_scale <= 0.0)
    throw std::invalid_argument(where + ": depth_scale must be a positive number of mm per unit, got " +
                                std::to_string(depth_scale));
}

// A rotation that is not one would be written as one and silently mean something else to every reader.
void CheckPose(const Eigen::Isometry3d& X, const std::string& what) {
  const Eigen::Matrix4d& m = X.matrix();
  for (int i = 0; i < 16; ++i) RequireFinite(m.data()[i], what);
  const Eigen::Matrix3d R = X.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() <= 0.0)
    throw std::invalid_argument(what + ": rotation is not orthonormal with determinant +1");
}

void CheckImageMat(const cv::Mat& m, int type, const perception::CameraIntrinsics& K, const std::string& what) {
  if (m.type() != type)
    throw std::invalid_argument(what + " has pixel type " + cv::typeToString(m.type()) + ", expected " +
                                cv::typeToString(type));
  if (m.cols != K.width || m.rows != K.height)
    throw std::invalid_argument(what + " is " + std::to_string(m.cols) + " x " + std::to_string(m.rows) +
                                " but the intrinsics say " + std::to_string(K.width) + " x " +
                                std::to_string(K.height));
}

void CheckBbox(const std::array<int, 4>& b, const std::string& what) {
  const bool none = b[0] == -1 && b[1] == -1 && b[2] == -1 && b[3] == -1;
  if (!none && (b[2] < 0 || b[3] < 0))
    throw std::invalid_argument(what + " has a negative width or height (use [-1, -1, -1, -1] for none)");
}

bool IsNoBbox(const std::array<int, 4>& b) { return b[0] == -1 && b[1] == -1 && b[2] == -1 && b[3] == -1; }

// ------------------------------------------------------------------------------------------------------------
// JSON pieces.

json RowMajor(const Eigen::Matrix3d& R) {
  json j = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) j.push_back(R(r, c));
  return j;
}

json Millimetres(const Eigen::Vector3d& p_m) { return json{1000.0 * p_m.x(), 1000.0 * p_m.y(), 1000.0 * p_m.z()}; }

json CameraMatrix(const perception::CameraIntrinsics& K) {
  return json{K.fx, 0.0, K.cx, 0.0, K.fy, K.cy, 0.0, 0.0, 1.0};
}

json BoxToJson(const ObjectLabel& o, const perception::CameraIntrinsics& K) {
  const Eigen::Vector3d centre_camera = o.X_camera_object * o.box3d_centre_object;
  json corners = json::array();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d offset((k & 4) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 1) ? 0.5 : -0.5);
    const Eigen::Vector3d p_camera = o.X_camera_object * (o.box3d_centre_object + offset.cwiseProduct(o.box3d_size));
    if (p_camera.z() <= 0.0) {
      corners.push_back(nullptr);
    } else {
      const Eigen::Vector2d uv = K.Project(p_camera);
      corners.push_back(json{uv.x(), uv.y()});
    }
  }
  return json{{"obj_id", o.obj_id},
              {"center_m2c", Millimetres(centre_camera)},
              {"R_m2c", RowMajor(o.X_camera_object.linear())},
              {"size", Millimetres(o.box3d_size)},
              {"corners_2d", std::move(corners)}};
}

// round(depth_mm / depth_scale) in 16 bits; invalid, non-positive and unrepresentable depths become 0.
cv::Mat EncodeDepth(const cv::Mat& depth_m, double depth_scale) {
  cv::Mat out(depth_m.size(), CV_16UC1);
  const double units_per_m = 1000.0 / depth_scale;
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    std::uint16_t* o = out.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double units = std::round(static_cast<double>(in[c]) * units_per_m);
      o[c] = (std::isfinite(units) && units > 0.0 && units <= 65535.0) ? static_cast<std::uint16_t>(units) : 0;
    }
  }
  return out;
}

// Extreme nonzero pixels of a non-empty mask; width = right - left + 1, the pixel count across (COCO's
// convention; bop_toolkit's calc_2d_bbox gives right - left, one less).
cv::Rect PixelBounds(const cv::Mat& mask) {
  std::vector<cv::Point> points;
  cv::findNonZero(mask, points);
  return cv::boundingRect(points);
}

cv::Mat Binary255(const cv::Mat& mask) {
  cv::Mat out;
  cv::compare(mask, 0, out, cv::CMP_NE);  // 0 / 255
  return out;
}

json ParseJsonFile(const std::string& path) {
  const std::string text = ReadFileOrThrow(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error("malformed JSON in '" + path + "': " + e.what());
  }
}

std::map<int, json> ReadById(const std::string& path) {
  const json j = ParseJsonFile(path);
  if (!j.is_object()) throw std::runtime_error("'" + path + "': expected an object keyed by image id");
  std::map<int, json> out;
  for (const auto& [key, value] : j.items()) {
    int id = 0;
    const auto r = std::from_chars(key.data(), key.data() + key.size(), id);
    if (r.ec != std::errc() || r.ptr != key.data() + key.size() || id < 0)
      throw std::runtime_error("'" + path + "': key '" + key + "' is not an image id");
    out[id] = value;
  }
  return out;
}

// std::to_chars is locale independent: a label file must not change with the LC_NUMERIC of whoever writes it.
std::string Fixed(double v, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

// A YAML double-quoted scalar: any name or path is safe, whatever ':' '#' or quotes it holds.
std::string YamlQuoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// ------------------------------------------------------------------------------------------------------------
// COCO segmentation.

// True when some background pixel of a 0 / 255 mask is cut off from the image's outside (8-connected: the
// background between two diagonal pixels is open), i.e. when outer boundaries alone cannot describe the mask.
bool HasHoles(const cv::Mat& binary) {
  cv::Mat background;
  cv::copyMakeBorder(binary, background, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::bitwise_not(background, background);
  cv::Mat labels;
  // Label 0 is the object; the border ring and all background reaching it are label 1.
  return cv::connectedComponents(background, labels, 8, CV_32S) > 2;
}

// The outer boundary of the 4-connected component `label` whose first pixel in row-major order is `first`,
// walked along pixel edges with the component on the right (clockwise on screen); vertices are pixel corners
// (x = column, y = row), one where the walk turns. Where two of its pixels touch only at a corner the walk
// turns right, staying with the pixel it goes round, so every edge between the component and background
// reaching the outside is walked once.
std::vector<cv::Point> OuterBoundary(const cv::Mat& labels, int label, cv::Point first) {
  auto in = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < labels.rows && c < labels.cols && labels.at<int>(r, c) == label;
  };
  // Is there a boundary edge from corner p in direction d, with the component on its right?
  auto edge = [&](cv::Point p, cv::Point d) {
    if (d.x == 1) return in(p.y, p.x) && !in(p.y - 1, p.x);            // east: pixel below it inside
    if (d.y == 1) return in(p.y, p.x - 1) && !in(p.y, p.x);            // south: pixel left of it inside
    if (d.x == -1) return in(p.y - 1, p.x - 1) && !in(p.y, p.x - 1);   // west: pixel above it inside
    return in(p.y - 1, p.x) && !in(p.y - 1, p.x - 1);                  // north: pixel right of it inside
  };
  const cv::Point start = first, east(1, 0);
  std::vector<cv::Point> polygon{start};
  cv::Point p = start, d = east;
  // Each pixel edge is walked at most once: a bound on the walk.
  const long limit = 2L * (labels.rows + 1) * (labels.cols + 1);
  for (long step = 0;; ++step) {
    if (step > limit) throw std::logic_error("COCO outer boundary walk did not close");
    p += d;
    const cv::Point right(-d.y, d.x), left(d.y, -d.x);
    cv::Point next;
    if (edge(p, right)) {
      next = right;
    } else if (edge(p, d)) {
      next = d;
    } else if (edge(p, left)) {
      next = left;
    } else {
      throw std::logic_error("COCO outer boundary walk found no way on");
    }
    if (p == start && next == east) break;
    if (next != d) polygon.push_back(p);
    d = next;
  }
  return polygon;
}

// Column-major runs starting with a (possibly empty) run of zeros, as pycocotools' rleEncode.
json UncompressedRle(const cv::Mat& binary) {
  json counts = json::array();
  bool value = false;
  long run = 0;
  for (int c = 0; c < binary.cols; ++c) {
    for (int r = 0; r < binary.rows; ++r) {
      const bool on = binary.at<std::uint8_t>(r, c) != 0;
      if (on != value) {
        counts.push_back(run);
        run = 0;
        value = on;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return json{{"counts", std::move(counts)}, {"size", {binary.rows, binary.cols}}};
}

json CocoSegmentation(const cv::Mat& binary) {
  if (HasHoles(binary)) return UncompressedRle(binary);
  cv::Mat labels;
  const int n = cv::connectedComponents(binary, labels, 4, CV_32S);
  std::vector<cv::Point> first(static_cast<std::size_t>(n), cv::Point(-1, -1));
  for (int r = 0; r < labels.rows; ++r)
    for (int c = 0; c < labels.cols; ++c) {
      const int l = labels.at<int>(r, c);
      if (l > 0 && first[l].x < 0) first[l] = cv::Point(c, r);
    }
  json polygons = json::array();
  for (int l = 1; l < n; ++l) {
    json polygon = json::array();
    for (const cv::Point& p : OuterBoundary(labels, l, first[l])) {
      polygon.push_back(double(p.x));
      polygon.push_back(double(p.y));
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace

// ------------------------------------------------------------------------------------------------------------
// BOP.

std::array<int, 4> BopBboxFromMask(const cv::Mat& mask) {
  if (mask.empty() || cv::countNonZero(mask) == 0) return {-1, -1, -1, -1};
  const cv::Rect r = PixelBounds(mask);
  // bop_toolkit (misc.calc_2d_bbox) and BlenderProc write w = right - left, h = bottom - top for the
  // extreme pixels; BOP files must read the same whoever wrote them. COCO boxes keep w = right - left + 1.
  return {r.x, r.y, r.width - 1, r.height - 1};
}

BopSceneWriter::BopSceneWriter(BopSceneWriterOptions options) : options_(std::move(options)) {
  if (options_.scene_dir.empty()) throw std::invalid_argument("BopSceneWriterOptions.scene_dir is empty");
  CheckDepthScale(options_.depth_scale, "BopSceneWriterOptions");
  const fs::path scene = NormalisedDir(options_.scene_dir);
  options_.scene_dir = scene.string();
  std::error_code ec;
  if (fs::exists(scene, ec) && !(fs::is_directory(scene, ec) && fs::is_empty(scene, ec)))
    throw std::runtime_error("BOP scene folder '" + options_.scene_dir +
                             "' already exists and is not an empty folder; remove it or choose another");
  staging_dir_ = options_.scene_dir + ".tmp";
  fs::remove_all(staging_dir_, ec);  // left by a crashed run: never a finished scene
  if (ec) throw std::runtime_error("cannot remove stale staging folder '" + staging_dir_ + "': " + ec.message());
  try {
    MakeDirectories(staging_dir_);
    if (options_.write_rgb) MakeDirectories(fs::path(staging_dir_) / "rgb");
    if (options_.write_depth) MakeDirectories(fs::path(staging_dir_) / "depth");
    if (options_.write_masks) {
      MakeDirectories(fs::path(staging_dir_) / "mask");
      MakeDirectories(fs::path(staging_dir_) / "mask_visib");
    }
  } catch (...) {
    fs::remove_all(staging_dir_, ec);
    throw;
  }
}

BopSceneWriter::~BopSceneWriter() {
  if (finished_) return;
  std::error_code ec;
  fs::remove_all(staging_dir_, ec);  // nothing to do about a failure in a destructor
}

void BopSceneWriter::Add(const DatasetImage& image) {
  if (finished_) throw std::logic_error("BopSceneWriter::Add after Finish for '" + options_.scene_dir + "'");
  const std::string where = "image " + std::to_string(image.im_id) + " of '" + options_.scene_dir + "'";
  if (image.im_id < 0) throw std::invalid_argument(where + ": im_id must be >= 0");
  if (camera_.count(image.im_id)) throw std::invalid_argument(where + ": duplicate im_id");
  const perception::CameraIntrinsics& K = image.intrinsics;
  CheckIntrinsics(K, where);
  CheckPose(image.X_camera_world, where + ": X_camera_world");
  if (options_.write_rgb) {
    if (image.rgb.empty()) throw std::invalid_argument(where + ": rgb is empty but write_rgb is set");
    CheckImageMat(image.rgb, CV_8UC3, K, where + ": rgb");
  }
  if (options_.write_depth) {
    if (image.depth.empty()) throw std::invalid_argument(where + ": depth is empty but write_depth is set");
    CheckImageMat(image.depth, CV_32FC1, K, where + ": depth");
  }
  for (std::size_t i = 0; i < image.objects.size(); ++i) {
    const ObjectLabel& o = image.objects[i];
    const std::string what = where + ": objects[" + std::to_string(i) + "]";
    if (o.obj_id < 1) throw std::invalid_argument(what + ".obj_id must be >= 1 (BOP ids are 1-based)");
    CheckPose(o.X_camera_object, what + ".X_camera_object");
    CheckBbox(o.bbox_obj, what + ".bbox_obj");
    CheckBbox(o.bbox_visib, what + ".bbox_visib");
    if (o.px_count_all < 0 || o.px_count_valid < 0 || o.px_count_visib < 0)
      throw std::invalid_argument(what + ": pixel counts must be >= 0");
    if (o.px_count_visib > o.px_count_all || o.px_count_valid > o.px_count_all)
      throw std::invalid_argument(what + ": px_count_visib and px_count_valid cannot exceed px_count_all");
    if (!(o.visib_fract >= 0.0 && o.visib_fract <= 1.0))
      throw std::invalid_argument(what + ".visib_fract must be in [0, 1]");
    if (!o.mask.empty()) CheckImageMat(o.mask, CV_8UC1, K, what + ".mask");
    if (!o.mask_visib.empty()) CheckImageMat(o.mask_visib, CV_8UC1, K, what + ".mask_visib");
    for (int k = 0; k < 3; ++k) {
      RequireFinite(o.box3d_centre_object[k], what + ".box3d_centre_object");
      RequireFinite(o.box3d_size[k], what + ".box3d_size");
    }
    if ((o.box3d_size.array() < 0.0).any()) throw std::invalid_argument(what + ".box3d_size must be >= 0");
  }

  const fs::path dir(staging_dir_);
  if (options_.write_rgb) {
    cv::Mat bgr;
    cv::cvtColor(image.rgb, bgr, cv::COLOR_RGB2BGR);
    WritePng((dir / "rgb" / ImageName(image.im_id)).string(), bgr);
  }
  if (options_.write_depth)
    WritePng((dir / "depth" / ImageName(image.im_id)).string(), EncodeDepth(image.depth, options_.depth_scale));

  json gts = json::array(), infos = json::array(), boxes = json::array();
  for (std::size_t i = 0; i < image.objects.size(); ++i) {
    const ObjectLabel& o = image.objects[i];
    if (options_.write_masks) {
      const int gt_index = static_cast<int>(i);
      if (!o.mask.empty()) WritePng((dir / "mask" / MaskName(image.im_id, gt_index)).string(), Binary255(o.mask));
      if (!o.mask_visib.empty())
        WritePng((dir / "mask_visib" / MaskName(image.im_id, gt_index)).string(), Binary255(o.mask_visib));
    }
    gts.push_back({{"cam_R_m2c", RowMajor(o.X_camera_object.linear())},
                   {"cam_t_m2c", Millimetres(o.X_camera_object.translation())},
                   {"obj_id", o.obj_id}});
    const std::array<int, 4> bbox_obj = IsNoBbox(o.bbox_obj) ? BopBboxFromMask(o.mask) : o.bbox_obj;
    const std::array<int, 4> bbox_visib = IsNoBbox(o.bbox_visib) ? BopBboxFromMask(o.mask_visib) : o.bbox_visib;
    infos.push_back({{"bbox_obj", bbox_obj},
                     {"bbox_visib", bbox_visib},
                     {"px_count_all", o.px_count_all},
                     {"px_count_valid", o.px_count_valid},
                     {"px_count_visib", o.px_count_visib},
                     {"visib_fract", o.visib_fract}});
    boxes.push_back(BoxToJson(o, K));
  }
  camera_[image.im_id] = json{{"cam_K", CameraMatrix(K)},
                              {"cam_R_w2c", RowMajor(image.X_camera_world.linear())},
                              {"cam_t_w2c", Millimetres(image.X_camera_world.translation())},
                              {"depth_scale", options_.depth_scale}};
  gt_[image.im_id] = std::move(gts);
  gt_info_[image.im_id] = std::move(infos);
  gt_3d_boxes_[image.im_id] = std::move(boxes);
}

void BopSceneWriter::Finish() {
  if (finished_) throw std::logic_error("BopSceneWriter::Finish called twice for '" + options_.scene_dir + "'");
  const fs::path dir(staging_dir_);
  WriteFileAtomically((dir / "scene_camera.json").string(), DumpById(camera_));
  WriteFileAtomically((dir / "scene_gt.json").string(), DumpById(gt_));
  WriteFileAtomically((dir / "scene_gt_info.json").string(), DumpById(gt_info_));
  WriteFileAtomically((dir / "scene_gt_3d_boxes.json").string(), DumpById(gt_3d_boxes_));
  // POSIX rename replaces an empty folder, and fails on a non-empty one that appeared meanwhile.
  std::error_code ec;
  fs::rename(staging_dir_, options_.scene_dir, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + staging_dir_ + "' to '" + options_.scene_dir + "': " + ec.message());
  finished_ = true;
}

void WriteBopCameraJson(const std::string& path, const perception::CameraIntrinsics& K, double depth_scale) {
  CheckIntrinsics(K, "'" + path + "'");
  CheckDepthScale(depth_scale, "'" + path + "'");
  const json j{{"cx", K.cx}, {"cy", K.cy}, {"depth_scale", depth_scale}, {"fx", K.fx},
               {"fy", K.fy}, {"height", K.height}, {"width", K.width}};
  WriteFileAtomically(path, j.dump(2) + "\n");
}

void WriteBopModelsInfo(const std::string& path, const std::vector<BopModelInfo>& models) {
  std::map<int, json> by_id;
  for (const BopModelInfo& m : models) {
    const std::string what = "'" + path + "': model " + std::to_string(m.obj_id);
    if (m.obj_id < 1) throw std::invalid_argument(what + ": obj_id must be >= 1 (BOP ids are 1-based)");
    if (by_id.count(m.obj_id)) throw std::invalid_argument(what + ": duplicate obj_id");
    for (int k = 0; k < 3; ++k) {
      RequireFinite(m.min_m[k], what + " min_m");
      RequireFinite(m.size_m[k], what + " size_m");
    }
    RequireFinite(m.diameter_m, what + " diameter_m");
    if ((m.size_m.array() < 0.0).any() || m.diameter_m < 0.0)
      throw std::invalid_argument(what + ": size_m and diameter_m must be >= 0");
    by_id[m.obj_id] = json{{"diameter", 1000.0 * m.diameter_m}, {"min_x", 1000.0 * m.min_m.x()},
                           {"min_y", 1000.0 * m.min_m.y()},     {"min_z", 1000.0 * m.min_m.z()},
                           {"size_x", 1000.0 * m.size_m.x()},   {"size_y", 1000.0 * m.size_m.y()},
                           {"size_z", 1000.0 * m.size_m.z()}};
  }
  WriteFileAtomically(path, DumpById(by_id));
}

BopModelMesh BoxModelMesh(const Eigen::Vector3d& size_m) {
  for (int k = 0; k < 3; ++k) {
    RequireFinite(size_m[k], "BoxModelMesh size");
    if (size_m[k] < 0.0) throw std::invalid_argument("BoxModelMesh: size must be >= 0");
  }
  BopModelMesh mesh;
  // Corner i has x, y, z on the + side where bit 0, 1, 2 is set; two triangles per face, wound outwards.
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    mesh.vertices.push_back(0.5 * sign.cwiseProduct(size_m));
    mesh.normals.push_back(sign / std::sqrt(3.0));
  }
  static constexpr int kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};  // -x +x -y +y -z +z
  for (const auto& f : kFaces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

BopModelInfo BopModelInfoOfMesh(int obj_id, const BopModelMesh& mesh) {
  if (mesh.vertices.empty())
    throw std::invalid_argument("model " + std::to_string(obj_id) + ": the mesh has no vertices");
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  double diameter_sq = 0.0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    for (std::size_t j = i + 1; j < mesh.vertices.size(); ++j)
      diameter_sq = std::max(diameter_sq, (p - mesh.vertices[j]).squaredNorm());
  }
  return {obj_id, lo, hi - lo, std::sqrt(diameter_sq)};
}

namespace {

void CheckMesh(const BopModelMesh& mesh, const std::string& what) {
  if (mesh.vertices.empty()) throw std::invalid_argument(what + ": the mesh has no vertices");
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size())
    throw std::invalid_argument(what + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                                std::to_string(mesh.vertices.size()) + " vertices (give one each, or none)");
  for (const auto* points : {&mesh.vertices, &mesh.normals})
    for (const Eigen::Vector3d& p : *points)
      for (int k = 0; k < 3; ++k) RequireFinite(p[k], what + ": a vertex or normal");
  for (const Eigen::Vector3d& p : mesh.vertices)
    if (1000.0 * p.cwiseAbs().maxCoeff() > std::numeric_limits<float>::max())
      throw std::invalid_argument(what + ": a vertex is too far out for a float in mm");
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int v : mesh.triangles[t])
      if (v < 0 || v >= n)
        throw std::invalid_argument(what + ": triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(v) + ", outside [0, " + std::to_string(n) + ")");
}

// The shortest decimal text that reads back as the same float; locale independent.
std::string ShortestFloat(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v) + 0.0f);  // + 0: no "-0"
  return std::string(buf, r.ptr);
}

std::string ModelPlyName(int obj_id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "obj_%06d.ply", obj_id);
  return buf;
}

}  // namespace

void WriteBopModelPly(const std::string& path, const BopModelMesh& mesh) {
  CheckMesh(mesh, "'" + path + "'");
  const bool normals = !mesh.normals.empty();
  std::string out = "ply\nformat ascii 1.0\ncomment object model in millimetres (BOP)\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) out += (k ? " " : "") + ShortestFloat(1000.0 * mesh.vertices[i][k]);
    for (int k = 0; normals && k < 3; ++k) out += " " + ShortestFloat(mesh.normals[i][k]);
    out += "\n";
  }
  for (const auto& t : mesh.triangles)
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  WriteFileAtomically(path, out);
}

void WriteBopModels(const std::string& dataset_root, const std::vector<BopModel>& models) {
  const fs::path dir = fs::path(dataset_root) / "models";
  std::vector<BopModelInfo> infos;
  std::set<int> ids;
  for (const BopModel& m : models) {
    const std::string what = "'" + (dir / ModelPlyName(m.obj_id)).string() + "'";
    if (m.obj_id < 1) throw std::invalid_argument(what + ": obj_id must be >= 1 (BOP ids are 1-based)");
    if (!ids.insert(m.obj_id).second) throw std::invalid_argument(what + ": duplicate obj_id");
    CheckMesh(m.mesh, what);
    infos.push_back(BopModelInfoOfMesh(m.obj_id, m.mesh));
  }
  MakeDirectories(dir);
  for (const BopModel& m : models) WriteBopModelPly((dir / ModelPlyName(m.obj_id)).string(), m.mesh);
  WriteBopModelsInfo((dir / "models_info.json").string(), infos);
}

BopScene ReadBopScene(const std::string& scene_dir) {
  const fs::path dir(scene_dir);
  BopScene scene;
  scene.camera = ReadById((dir / "scene_camera.json").string());
  scene.gt = ReadById((dir / "scene_gt.json").string());
  scene.gt_info = ReadById((dir / "scene_gt_info.json").string());
  const fs::path boxes = dir / "scene_gt_3d_boxes.json";
  std::error_code ec;
  if (fs::exists(boxes, ec)) scene.gt_3d_boxes = ReadById(boxes.string());
  return scene;
}

cv::Mat ReadBopDepth(const std::string& png_path, double depth_scale) {
  CheckDepthScale(depth_scale, "'" + png_path + "'");
  cv::Mat raw;
  try {
    raw = cv::imread(png_path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot read depth image '" + png_path + "': " + e.what());
  }
  if (raw.empty()) throw std::runtime_error("cannot read depth image '" + png_path + "'");
  if (raw.type() != CV_16UC1)
    throw std::runtime_error("depth image '" + png_path + "' has pixel type " + cv::typeToString(raw.type()) +
                             ", expected 16-bit single channel");
  cv::Mat metres;
  raw.convertTo(metres, CV_32FC1, depth_scale / 1000.0);
  return metres;
}

// ------------------------------------------------------------------------------------------------------------
// COCO.

void CocoWriter::AddCategory(int id, const std::string& name, const std::string& supercategory) {
  if (std::find(category_ids_.begin(), category_ids_.end(), id) != category_ids_.end())
    throw std::invalid_argument("COCO category id " + std::to_string(id) + " added twice");
  category_ids_.push_back(id);
  categories_.push_back({{"id", id}, {"name", name}, {"supercategory", supercategory}});
}

int CocoWriter::AddImage(const std::string& file_name, int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("COCO image '" + file_name + "': width and height must be positive");
  const int id = static_cast<int>(images_.size()) + 1;
  images_.push_back({id, file_name, width, height});
  return id;
}

void CocoWriter::AddAnnotation(int image_id, int category_id, const cv::Mat& mask,
                               std::optional<std::array<double, 4>> bbox) {
  const std::string where = "COCO annotation on image " + std::to_string(image_id);
  if (image_id < 1 || image_id > static_cast<int>(images_.size()))
    throw std::invalid_argument(where + ": no such image");
  if (std::find(category_ids_.begin(), category_ids_.end(), category_id) == category_ids_.end())
    throw std::invalid_argument(where + ": unknown category " + std::to_string(category_id));
  const Image& image = images_[static_cast<std::size_t>(image_id - 1)];
  if (mask.type() != CV_8UC1 || mask.cols != image.width || mask.rows != image.height)
    throw std::invalid_argument(where + ": mask must be CV_8UC1 of " + std::to_string(image.width) + " x " +
                                std::to_string(image.height));
  const cv::Mat binary = Binary255(mask);
  const int area = cv::countNonZero(binary);
  if (area == 0) throw std::invalid_argument(where + ": mask is empty (skip objects that are not visible)");

  std::array<double, 4> box{};
  if (bbox) {
    for (double v : *bbox) RequireFinite(v, where + ": bbox");
    if ((*bbox)[2] < 0.0 || (*bbox)[3] < 0.0) throw std::invalid_argument(where + ": bbox has a negative size");
    box = *bbox;
  } else {
    const cv::Rect b = PixelBounds(binary);
    box = {double(b.x), double(b.y), double(b.width), double(b.height)};
  }

  annotations_.push_back({{"id", static_cast<int>(annotations_.size()) + 1},
                          {"image_id", image_id},
                          {"category_id", category_id},
                          {"bbox", box},
                          {"area", double(area)},
                          {"iscrowd", 0},
                          {"segmentation", CocoSegmentation(binary)}});
}

void CocoWriter::Write(const std::string& path) const {
  json images = json::array();
  for (const Image& im : images_)
    images.push_back({{"id", im.id}, {"file_name", im.file_name}, {"width", im.width}, {"height", im.height}});
  // No date: the same dataset gives the same file.
  const json j{{"info", {{"description", "assistive robot testbed synthetic dataset"}, {"version", "1.0"}}},
               {"licenses", json::array()},
               {"images", std::move(images)},
               {"annotations", annotations_},
               {"categories", categories_}};
  WriteFileAtomically(path, j.dump() + "\n");
}

// ------------------------------------------------------------------------------------------------------------
// YOLO.

void WriteYoloLabels(const std::string& path, int image_width, int image_height,
                     const std::vector<YoloBox>& boxes) {
  if (image_width <= 0 || image_height <= 0)
    throw std::invalid_argument("'" + path + "': image width and height must be positive");
  const double W = image_width, H = image_height;
  std::string out;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const YoloBox& b = boxes[i];
    const std::string what = "'" + path + "': box " + std::to_string(i);
    if (b.class_index < 0) throw std::invalid_argument(what + ": class_index must be >= 0");
    for (double v : {b.x, b.y, b.w, b.h}) RequireFinite(v, what);
    if (b.w < 0.0 || b.h < 0.0) throw std::invalid_argument(what + ": negative width or height");
    const double x0 = std::max(0.0, b.x), x1 = std::min(W, b.x + b.w);
    const double y0 = std::max(0.0, b.y), y1 = std::min(H, b.y + b.h);
    if (x1 <= x0 || y1 <= y0) continue;
    out += std::to_string(b.class_index) + " " + Fixed((x0 + x1) / (2.0 * W), 6) + " " +
           Fixed((y0 + y1) / (2.0 * H), 6) + " " + Fixed((x1 - x0) / W, 6) + " " + Fixed((y1 - y0) / H, 6) + "\n";
  }
  WriteFileAtomically(path, out);
}

std::vector<YoloBox> ReadYoloLabels(const std::string& path, int image_width, int image_height) {
  if (image_width <= 0 || image_height <= 0)
    throw std::invalid_argument("'" + path + "': image width and height must be positive");
  const std::string text = ReadFileOrThrow(path);
  std::vector<YoloBox> boxes;
  std::istringstream lines(text);
  int line_no = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_no;
    std::vector<std::string> tokens;
    std::istringstream words(line);
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    const std::string where = "'" + path + "' line " + std::to_string(line_no);
    if (tokens.size() != 5)
      throw std::runtime_error(where + ": expected `class cx cy w h`, got " + std::to_string(tokens.size()) +
                               " fields");
    YoloBox b;
    {
      const std::string& t = tokens[0];
      const auto r = std::from_chars(t.data(), t.data() + t.size(), b.class_index);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || b.class_index < 0)
        throw std::runtime_error(where + ": class index '" + t + "' is not a non-negative integer");
    }
    double v[4];
    for (int k = 0; k < 4; ++k) {
      const std::string& t = tokens[static_cast<std::size_t>(k) + 1];
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v[k]);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v[k]))
        throw std::runtime_error(where + ": '" + t + "' is not a number");
    }
    b.w = v[2] * image_width;
    b.h = v[3] * image_height;
    b.x = v[0] * image_width - 0.5 * b.w;
    b.y = v[1] * image_height - 0.5 * b.h;
    boxes.push_back(b);
  }
  return boxes;
}

void WriteYoloDataYaml(const std::string& path, const std::string& dataset_root, const std::string& train_list,
                       const std::string& val_list, const std::vector<std::string>& class_names) {
  if (train_list.empty() || val_list.empty())
    throw std::invalid_argument("'" + path + "': train_list and val_list must not be empty");
  if (!dataset_root.empty() && !fs::path(dataset_root).is_absolute())
    throw std::invalid_argument("'" + path + "': dataset_root '" + dataset_root +
                                "' is relative, which Ultralytics reads under its datasets_dir setting, not beside "
                                "the data.yaml; give an absolute path, or none to root the dataset at the data.yaml");
  if (class_names.empty()) throw std::invalid_argument("'" + path + "': no class names");
  std::string out = "# YOLO dataset (Ultralytics data.yaml); class indices are the label files' first column.\n";
  if (dataset_root.empty()) {
    out += "# No `path`: the dataset root is this file's folder, and train / val are relative to it.\n";
  } else {
    out += "path: " + YamlQuoted(dataset_root) + "\n";
  }
  out += "train: " + YamlQuoted(train_list) + "\n";
  out += "val: " + YamlQuoted(val_list) + "\n";
  out += "nc: " + std::to_string(class_names.size()) + "\n";
  out += "names:\n";
  for (std::size_t i = 0; i < class_names.size(); ++i) {
    if (class_names[i].empty())
      throw std::invalid_argument("'" + path + "': class " + std::to_string(i) + " has no name");
    out += "  " + std::to_string(i) + ": " + YamlQuoted(class_names[i]) + "\n";
  }
  WriteFileAtomically(path, out);
}

}  // namespace scenarios
