#include "perception/aruco_marker_pose.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "opencv_pose.h"

namespace perception {

struct ArucoMarkerPoseEstimator::Dictionary {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

namespace {

const std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME> kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
};

bool FindDictionary(const std::string& name, cv::aruco::PREDEFINED_DICTIONARY_NAME* id) {
  for (const auto& [n, d] : kDictionaries) {
    if (name == n) {
      *id = d;
      return true;
    }
  }
  return false;
}

cv::Mat Grey(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("ArucoMarkerPoseEstimator: empty image");
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, grey, cv::COLOR_RGBA2GRAY);
  } else {
    throw std::invalid_argument("ArucoMarkerPoseEstimator: image must be CV_8UC1, CV_8UC3 or CV_8UC4, got type " +
                                std::to_string(image.type()));
  }
  return grey;
}

double Perimeter(const DetectedMarker& m) {
  double p = 0.0;
  for (int k = 0; k < 4; ++k) p += (m.corners_px[(k + 1) % 4] - m.corners_px[k]).norm();
  return p;
}

double Sample(const cv::Mat& grey, const Eigen::Vector2d& p) {
  cv::Mat patch;
  cv::getRectSubPix(grey, cv::Size(1, 1), cv::Point2f(static_cast<float>(p.x()), static_cast<float>(p.y())), patch,
                    CV_32F);
  return patch.at<float>(0, 0);
}

// Refines the four corners as the intersections of lines fitted to the marker's outer edges. Each edge point is
// where the grey profile across the edge crosses the mean of its two sides, which a symmetric blur leaves in
// place; cornerSubPix on these L-shaped corners sits ~0.15 px inside the marker instead (the rounded tip pulls
// it in), which at 1 m is ~2 mm of depth for a 0.15 m marker. With distortion the edge points are undistorted
// first, so the lines are straight. Keeps the input corners when an edge is too short or too faint.
void RefineCornersOnEdges(const cv::Mat& grey, const CameraIntrinsics& K, const std::vector<double>& distortion,
                          std::array<Eigen::Vector2d, 4>* corners) {
  const cv::Matx33d M = internal::CameraMatrix(K);
  std::array<Eigen::Vector3d, 4> lines;  // a x + b y + c = 0 in undistorted pixels, (a, b) unit
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = (*corners)[k], b = (*corners)[(k + 1) % 4];
    const double length = (b - a).norm();
    if (length < 8.0) return;
    const Eigen::Vector2d d = (b - a) / length, n(-d.y(), d.x());
    const double half = std::clamp(0.05 * length, 1.5, 3.0);
    std::vector<cv::Point2d> points;
    const int samples = std::min(60, static_cast<int>(0.7 * length));
    for (int j = 0; j < samples; ++j) {
      const Eigen::Vector2d p = a + (0.15 + 0.7 * (j + 0.5) / samples) * length * d;
      if (p.x() < half + 1 || p.y() < half + 1 || p.x() > grey.cols - half - 2 || p.y() > grey.rows - half - 2) continue;
      const double lo = Sample(grey, p - half * n), hi = Sample(grey, p + half * n);
      if (std::abs(hi - lo) < 20.0) continue;
      const double level = 0.5 * (lo + hi);
      // Walk across in 0.25 px steps to the first crossing of the level, then interpolate linearly.
      double prev = lo, s_prev = -half;
      for (double s = -half + 0.25; s <= half + 1e-9; s += 0.25) {
        const double v = Sample(grey, p + s * n);
        if ((prev - level) * (v - level) <= 0.0 && prev != v) {
          const Eigen::Vector2d q = p + (s_prev + (level - prev) / (v - prev) * (s - s_prev)) * n;
          points.emplace_back(q.x(), q.y());
          break;
        }
        prev = v;
        s_prev = s;
      }
    }
    if (points.size() < 5) return;
    points = internal::UndistortPixels(points, K, distortion);
    cv::Vec4d line;  // (vx, vy, x0, y0)
    cv::fitLine(points, line, cv::DIST_HUBER, 0, 0.01, 0.01);
    lines[k] = Eigen::Vector3d(-line[1], line[0], line[1] * line[2] - line[0] * line[3]);
  }
  std::array<Eigen::Vector2d, 4> refined;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d x = lines[(k + 3) % 4].cross(lines[k]);  // corner k joins edges k-1 and k
    if (std::abs(x.z()) < 1e-9) return;
    const Eigen::Vector2d ideal = x.head<2>() / x.z();
    if (distortion.empty()) {
      refined[k] = ideal;
    } else {
      const std::vector<cv::Point3d> ray = {{(ideal.x() - K.cx) / K.fx, (ideal.y() - K.cy) / K.fy, 1.0}};
      std::vector<cv::Point2d> px;
      cv::projectPoints(ray, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), M, distortion, px);
      refined[k] = {px[0].x, px[0].y};
    }
    if ((refined[k] - (*corners)[k]).norm() > 1.5) return;  // a wrong fit, not a refinement
  }
  *corners = refined;
}

MarkerPoseEstimate Failure(MarkerPoseEstimate e, MarkerPoseStatus status, std::string message) {
  e.status = status;
  e.message = std::move(message);
  return e;
}

}  // namespace

const char* ToString(MarkerPoseStatus status) {
  switch (status) {
    case MarkerPoseStatus::kFound: return "found";
    case MarkerPoseStatus::kNotFound: return "not_found";
    case MarkerPoseStatus::kWrongId: return "wrong_id";
    case MarkerPoseStatus::kPoseFailed: return "pose_failed";
  }
  return "unknown";
}

void ArucoMarkerConfig::Validate() const {
  cv::aruco::PREDEFINED_DICTIONARY_NAME id = cv::aruco::DICT_4X4_50;
  if (!FindDictionary(dictionary, &id)) {
    throw std::invalid_argument("ArucoMarkerConfig.dictionary: unknown dictionary '" + dictionary +
                                "' (expected an OpenCV predefined name such as DICT_4X4_50)");
  }
  if (!(marker_side_m > 0.0) || !std::isfinite(marker_side_m)) {
    throw std::invalid_argument("ArucoMarkerConfig.marker_side_m: expected > 0, got " + std::to_string(marker_side_m));
  }
  const size_t n = distortion.size();
  if (!(n == 0 || n == 4 || n == 5 || n == 8)) {
    throw std::invalid_argument("ArucoMarkerConfig.distortion: expected 0, 4, 5 or 8 coefficients, got " +
                                std::to_string(n));
  }
  for (double d : distortion) {
    if (!std::isfinite(d)) throw std::invalid_argument("ArucoMarkerConfig.distortion: coefficients must be finite");
  }
  if (subpix_window_px < 1) {
    throw std::invalid_argument("ArucoMarkerConfig.subpix_window_px: expected >= 1, got " +
                                std::to_string(subpix_window_px));
  }
}

ArucoMarkerPoseEstimator::ArucoMarkerPoseEstimator(ArucoMarkerConfig config) : config_(std::move(config)) {
  config_.Validate();
  cv::aruco::PREDEFINED_DICTIONARY_NAME id = cv::aruco::DICT_4X4_50;
  FindDictionary(config_.dictionary, &id);
  auto d = std::make_shared<Dictionary>();
  d->dictionary = cv::aruco::getPredefinedDictionary(id);
  d->parameters = cv::aruco::DetectorParameters::create();
  d->parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  d->parameters->cornerRefinementWinSize = config_.subpix_window_px;
  // OpenCV's default stops cornerSubPix once a step is below 0.1 px, which leaves the corners up to ~0.2 px
  // inside the marker (measured on the synthetic views of the tests: ~2 mm of depth at 1 m); iterate to 0.001 px.
  d->parameters->cornerRefinementMinAccuracy = 0.001;
  d->parameters->cornerRefinementMaxIterations = 100;
  dictionary_ = std::move(d);
}

std::vector<DetectedMarker> ArucoMarkerPoseEstimator::Detect(const cv::Mat& image) const {
  const cv::Mat grey = Grey(image);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionary_->dictionary, corners, ids, dictionary_->parameters);
  std::vector<DetectedMarker> markers(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    markers[i].id = ids[i];
    for (int k = 0; k < 4; ++k) markers[i].corners_px[k] = {corners[i][k].x, corners[i][k].y};
  }
  return markers;
}

MarkerPoseEstimate ArucoMarkerPoseEstimator::Estimate(const cv::Mat& image, const CameraIntrinsics& intrinsics,
                                                      int marker_id) const {
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0)) {
    throw std::invalid_argument("ArucoMarkerPoseEstimator::Estimate: intrinsics need fx, fy > 0");
  }
  MarkerPoseEstimate e;
  e.id = marker_id;
  const std::vector<DetectedMarker> markers = Detect(image);
  const DetectedMarker* best = nullptr;
  for (const DetectedMarker& m : markers) {
    e.detected_ids.push_back(m.id);
    if (m.id == marker_id && (best == nullptr || Perimeter(m) > Perimeter(*best))) best = &m;
  }
  if (markers.empty()) return Failure(e, MarkerPoseStatus::kNotFound, "no " + config_.dictionary + " marker in the image");
  if (best == nullptr) {
    std::string seen;
    for (int id : e.detected_ids) seen += (seen.empty() ? "" : ", ") + std::to_string(id);
    return Failure(e, MarkerPoseStatus::kWrongId, "marker " + std::to_string(marker_id) + " not seen (seen: " + seen + ")");
  }
  e.corners_px = best->corners_px;
  if (config_.refine_edges) RefineCornersOnEdges(Grey(image), intrinsics, config_.distortion, &e.corners_px);

  // Object points in the order IPPE_SQUARE requires, which is also the detector's corner order.
  const double h = 0.5 * config_.marker_side_m;
  const std::vector<cv::Point3d> object = {{-h, h, 0.0}, {h, h, 0.0}, {h, -h, 0.0}, {-h, -h, 0.0}};
  std::vector<cv::Point2d> image_points;
  for (const Eigen::Vector2d& c : e.corners_px) image_points.emplace_back(c.x(), c.y());
  const cv::Matx33d M = internal::CameraMatrix(intrinsics);
  cv::Vec3d rvec, tvec;
  bool ok = false;
  try {
    ok = cv::solvePnP(object, image_points, M, config_.distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
    if (ok && config_.refine_iterative) cv::solvePnPRefineLM(object, image_points, M, config_.distortion, rvec, tvec);
  } catch (const cv::Exception& ex) {
    return Failure(e, MarkerPoseStatus::kPoseFailed, std::string("solvePnP failed: ") + ex.what());
  }
  if (!ok) return Failure(e, MarkerPoseStatus::kPoseFailed, "solvePnP (IPPE_SQUARE) found no pose");
  if (!(tvec[2] > 0.0)) return Failure(e, MarkerPoseStatus::kPoseFailed, "the pose puts the marker behind the camera");
  e.X_camera_marker = internal::IsometryFromRvecTvec(rvec, tvec);

  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, M, config_.distortion, projected);
  double sum_sq = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double du = projected[k].x - image_points[k].x, dv = projected[k].y - image_points[k].y;
    sum_sq += du * du + dv * dv;
  }
  e.reprojection_rms_px = std::sqrt(sum_sq / 4.0);
  e.status = MarkerPoseStatus::kFound;
  return e;
}

}  // namespace perception
