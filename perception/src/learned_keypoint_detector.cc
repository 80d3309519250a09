#include "perception/learned_keypoint_detector.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace perception {

namespace fs = std::filesystem;

int KeypointModelCard::keypoint_channels() const {
  int k = 0;
  for (const auto& c : classes) k += static_cast<int>(c.keypoints.size());
  return k;
}
int KeypointModelCard::output_channels() const { return static_cast<int>(classes.size()) + 3 * keypoint_channels(); }

KeypointModelCard LoadKeypointModelCard(const std::string& file) {
  KeypointModelCard card;
  card.file = file;
  std::ifstream in(file);
  if (!in) throw ModelFileError(file, "file", "cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError(file, "file", std::string("not valid JSON: ") + e.what());
  }
  auto field = [&](const nlohmann::json& obj, const char* key, const std::string& path) -> const nlohmann::json& {
    if (!obj.is_object() || !obj.contains(key)) throw ModelFileError(file, path, "required field missing");
    return obj.at(key);
  };
  auto positive_int = [&](const nlohmann::json& v, const std::string& path) {
    if (!v.is_number_integer() || v.get<int>() <= 0) throw ModelFileError(file, path, "expected a positive integer");
    return v.get<int>();
  };
  const auto& format = field(j, "format", "format");
  if (format != "testbed-keypoint-centernet-1") {
    throw ModelFileError(file, "format", "expected \"testbed-keypoint-centernet-1\", got " + format.dump());
  }
  const auto& onnx = field(j, "onnx", "onnx");
  if (!onnx.is_string()) throw ModelFileError(file, "onnx", "expected a file name");
  card.onnx_file = (fs::path(file).parent_path() / onnx.get<std::string>()).lexically_normal().string();
  const auto& input = field(j, "input", "input");
  card.input_width = positive_int(field(input, "width", "input.width"), "input.width");
  card.input_height = positive_int(field(input, "height", "input.height"), "input.height");
  card.stride = positive_int(field(j, "stride", "stride"), "stride");
  if (card.input_width % card.stride || card.input_height % card.stride) {
    throw ModelFileError(file, "stride", "must divide input.width and input.height");
  }
  const auto& classes = field(j, "classes", "classes");
  if (!classes.is_array() || classes.empty()) throw ModelFileError(file, "classes", "expected a non-empty list");
  for (size_t i = 0; i < classes.size(); ++i) {
    const std::string path = "classes[" + std::to_string(i) + "]";
    KeypointModelCard::Class c;
    const auto& name = field(classes[i], "name", path + ".name");
    if (!name.is_string() || name.get<std::string>().empty()) throw ModelFileError(file, path + ".name", "expected a name");
    c.name = name.get<std::string>();
    for (const auto& other : card.classes) {
      if (other.name == c.name) throw ModelFileError(file, path + ".name", "duplicate class '" + c.name + "'");
    }
    const auto& kps = field(classes[i], "keypoints", path + ".keypoints");
    if (!kps.is_array() || kps.empty()) {
      throw ModelFileError(file, path + ".keypoints", "class '" + c.name + "' has no keypoint set");
    }
    for (const auto& k : kps) {
      if (!k.is_string()) throw ModelFileError(file, path + ".keypoints", "expected keypoint names");
      c.keypoints.push_back(k.get<std::string>());
    }
    card.classes.push_back(c);
  }
  return card;
}

struct LearnedKeypointDetector::Net {
  cv::dnn::Net net;
  cv::Mat resized, blob;
};

LearnedKeypointDetector::LearnedKeypointDetector(const std::string& model_card, LearnedKeypointDetectorConfig config)
    : card_(LoadKeypointModelCard(model_card)), config_(config), net_(std::make_unique<Net>()) {
  std::error_code ec;
  if (!fs::is_regular_file(card_.onnx_file, ec)) throw ModelFileError(card_.file, "onnx", "no such file: " + card_.onnx_file);
  try {
    net_->net = cv::dnn::readNetFromONNX(card_.onnx_file);
  } catch (const cv::Exception& e) {
    throw ModelFileError(card_.onnx_file, "onnx", std::string("not a readable ONNX model: ") + e.err);
  }
  if (net_->net.empty()) throw ModelFileError(card_.onnx_file, "onnx", "not a readable ONNX model");
  net_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  // One pass on a blank image: the output must have the shape the card's classes declare.
  cv::Mat out;
  try {
    net_->net.setInput(cv::Mat(std::vector<int>{1, 3, card_.input_height, card_.input_width}, CV_32F, cv::Scalar(0)));
    out = net_->net.forward();
  } catch (const cv::Exception& e) {
    throw ModelFileError(card_.onnx_file, "input", "the network does not take a 1x3x" +
                                                       std::to_string(card_.input_height) + "x" +
                                                       std::to_string(card_.input_width) + " image: " + e.err);
  }
  const std::vector<int> want{1, card_.output_channels(), card_.input_height / card_.stride,
                              card_.input_width / card_.stride};
  const std::vector<int> got(out.size.p, out.size.p + out.dims);
  if (got != want) {
    auto text = [](const std::vector<int>& v) {
      std::string s;
      for (int d : v) s += (s.empty() ? "" : "x") + std::to_string(d);
      return s;
    };
    throw ModelFileError(card_.file, "classes",
                         "the network's output is " + text(got) + ", but the card's " +
                             std::to_string(card_.classes.size()) + " classes and " +
                             std::to_string(card_.keypoint_channels()) + " keypoints at stride " +
                             std::to_string(card_.stride) + " make " + text(want));
  }
}

LearnedKeypointDetector::~LearnedKeypointDetector() = default;

void LearnedKeypointDetector::CheckClasses(const std::vector<KeypointModel>& classes) const {
  for (const auto& m : classes) {
    const KeypointModelCard::Class* found = nullptr;
    for (const auto& c : card_.classes) {
      if (c.name == m.class_name) found = &c;
    }
    if (!found) throw ModelFileError(card_.file, "classes", "has no class '" + m.class_name + "'");
    if (found->keypoints != m.keypoint_names) {
      throw ModelFileError(card_.file, "classes", "class '" + m.class_name + "' has keypoints that are not the scene's " +
                                                      std::to_string(m.keypoint_names.size()) + " (" +
                                                      (m.keypoint_names.empty() ? "" : m.keypoint_names.front()) + ", ...)");
    }
  }
}

namespace {

// A peak: no 8-neighbour is higher.
bool IsLocalMax(const float* heat, int w, int h, int x, int y) {
  const float v = heat[y * w + x];
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if ((dx || dy) && xx >= 0 && yy >= 0 && xx < w && yy < h && heat[yy * w + xx] > v) return false;
    }
  }
  return true;
}

// Sub-cell position of a heatmap peak: the 3x3 weighted centroid around it.
cv::Point2d Refine(const float* heat, int w, int h, int x, int y) {
  double sx = 0, sy = 0, s = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
      const double v = heat[yy * w + xx];
      sx += v * xx, sy += v * yy, s += v;
    }
  }
  return s > 0 ? cv::Point2d(sx / s, sy / s) : cv::Point2d(x, y);
}

}  // namespace

std::vector<KeypointDetection> LearnedKeypointDetector::Detect(const cv::Mat& rgb, StageTimer* timer) {
  if (rgb.type() != CV_8UC3 || rgb.empty()) throw std::invalid_argument("LearnedKeypointDetector: expected an RGB CV_8UC3 image");
  {
    StageTimer::ScopedStage st(timer, "detector_preprocess");
    cv::resize(rgb, net_->resized, cv::Size(card_.input_width, card_.input_height), 0, 0, cv::INTER_AREA);
    net_->blob = cv::dnn::blobFromImage(net_->resized, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
  }
  cv::Mat out;
  {
    StageTimer::ScopedStage st(timer, "detector_inference");
    net_->net.setInput(net_->blob);
    out = net_->net.forward();
  }
  StageTimer::ScopedStage st(timer, "detector_decode");
  const int H = out.size[2], W = out.size[3], plane = H * W;
  const float* data = out.ptr<float>();
  const int C = static_cast<int>(card_.classes.size()), K = card_.keypoint_channels();
  const double sx = static_cast<double>(rgb.cols) / card_.input_width, sy = static_cast<double>(rgb.rows) / card_.input_height;
  // Output cell coordinates (cell centres at integers) -> the camera image's pixel (pixel centres at integers).
  auto to_pixel = [&](double x, double y) {
    return cv::Point2d((x + 0.5) * card_.stride * sx - 0.5, (y + 0.5) * card_.stride * sy - 0.5);
  };

  struct Peak {
    int cls, x, y;
    float score;
  };
  std::vector<Peak> peaks;
  for (int c = 0; c < C; ++c) {
    const float* heat = data + c * plane;
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const float v = heat[y * W + x];
        if (v >= config_.centre_threshold && IsLocalMax(heat, W, H, x, y)) peaks.push_back({c, x, y, v});
      }
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.score > b.score; });
  if (static_cast<int>(peaks.size()) > config_.max_instances) peaks.resize(config_.max_instances);

  // Each keypoint channel's peaks (3x3 local maxima at or above the keypoint threshold), refined to sub-cell.
  struct KeypointPeak {
    cv::Point2d at;
    float score;
  };
  std::vector<std::vector<KeypointPeak>> keypoint_peaks(K);
  for (int ch = 0; ch < K; ++ch) {
    const float* heat = data + (C + ch) * plane;
    for (int y = 0; y < H; ++y) {
      for (int x = 0; x < W; ++x) {
        const float v = heat[y * W + x];
        if (v >= config_.keypoint_threshold && IsLocalMax(heat, W, H, x, y)) {
          keypoint_peaks[ch].push_back({Refine(heat, W, H, x, y), v});
        }
      }
    }
  }

  std::vector<KeypointDetection> detections;
  for (const Peak& p : peaks) {
    int base = 0;
    for (int c = 0; c < p.cls; ++c) base += static_cast<int>(card_.classes[c].keypoints.size());
    const auto& cls = card_.classes[p.cls];
    KeypointDetection det;
    det.class_name = cls.name;
    det.score = p.score;
    // Where the centre puts each keypoint, and how large the instance is: a regressed keypoint snaps to the nearest
    // peak of its heatmap within a radius that grows with the instance (CenterNet snaps within the instance's box).
    std::vector<cv::Point2d> regressed;
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (size_t k = 0; k < cls.keypoints.size(); ++k) {
      const int ch = base + static_cast<int>(k);
      const cv::Point2d r(p.x + data[(C + K + 2 * ch) * plane + p.y * W + p.x],
                          p.y + data[(C + K + 2 * ch + 1) * plane + p.y * W + p.x]);
      regressed.push_back(r);
      x0 = std::min(x0, r.x), y0 = std::min(y0, r.y), x1 = std::max(x1, r.x), y1 = std::max(y1, r.y);
    }
    const double radius = std::max(config_.snap_radius_cells, config_.snap_radius_fraction * std::max(x1 - x0, y1 - y0));
    for (size_t k = 0; k < cls.keypoints.size(); ++k) {
      const int ch = base + static_cast<int>(k);
      const KeypointPeak* best = nullptr;
      double best_d = radius;
      for (const auto& kp : keypoint_peaks[ch]) {
        const double d = std::hypot(kp.at.x - regressed[k].x, kp.at.y - regressed[k].y);
        if (d <= best_d) best_d = d, best = &kp;
      }
      DetectedKeypoint out;
      // Without heatmap support: where the centre puts it, reported as not detected (score 0).
      const cv::Point2d q = to_pixel(best ? best->at.x : regressed[k].x, best ? best->at.y : regressed[k].y);
      out.u = q.x, out.v = q.y, out.score = best ? best->score : 0.0;
      det.keypoints.push_back(out);
    }
    detections.push_back(std::move(det));
  }
  return detections;
}

}  // namespace perception
