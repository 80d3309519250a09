#include "perception/hand_eye_calibration.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/rotation.h>
#include <ceres/solver.h>

#include <Eigen/SVD>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>

#include "opencv_pose.h"

namespace perception {
namespace {

constexpr double kGoldenAngleRad = 2.39996322972865332;
// Two sampled square colours closer than this (grey levels) tell nothing about the board's orientation.
constexpr double kMinColourContrast = 20.0;

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument(field + ": expected " + expected);
}

bool IsFinite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

void ValidateDistortion(const std::vector<double>& d, const std::string& field) {
  Require(d.empty() || d.size() == 4 || d.size() == 5 || d.size() == 8, field, "0, 4, 5 or 8 coefficients");
  for (double c : d) Require(std::isfinite(c), field, "finite coefficients");
}

cv::Mat Grey(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("DetectChessboard: empty image");
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  } else if (image.type() == CV_8UC4) {
    cv::cvtColor(image, grey, cv::COLOR_RGBA2GRAY);
  } else {
    throw std::invalid_argument("DetectChessboard: image must be CV_8UC1, CV_8UC3 or CV_8UC4, got type " +
                                std::to_string(image.type()));
  }
  return grey;
}

// Mean grey level of the square around grid position (gx, gy) (in squares, inner corner (0, 0) at the origin),
// sampled through the grid-to-image homography; negative when part of it falls off the image.
double SquareGrey(const cv::Mat& grey, const cv::Matx33d& H, double gx, double gy) {
  double sum = 0.0;
  int n = 0;
  for (double dy = -0.3; dy <= 0.3001; dy += 0.15) {
    for (double dx = -0.3; dx <= 0.3001; dx += 0.15) {
      const cv::Vec3d p = H * cv::Vec3d(gx + dx, gy + dy, 1.0);
      if (!(p[2] > 0.0)) return -1.0;
      const double u = p[0] / p[2], v = p[1] / p[2];
      if (!(u >= 0.0 && v >= 0.0 && u <= grey.cols - 1.0 && v <= grey.rows - 1.0)) return -1.0;
      cv::Mat patch;
      cv::getRectSubPix(grey, cv::Size(1, 1), cv::Point2f(static_cast<float>(u), static_cast<float>(v)), patch, CV_32F);
      sum += patch.at<float>(0, 0);
      ++n;
    }
  }
  return sum / n;
}

Eigen::Matrix3d MeanRotation(const std::vector<Eigen::Matrix3d>& Rs) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const auto& R : Rs) M += R;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// A pose as Ceres parameter blocks: Eigen quaternion (x, y, z, w) and translation.
struct PoseParameters {
  double q[4];
  double t[3];
  explicit PoseParameters(const Eigen::Isometry3d& X) {
    const Eigen::Quaterniond qq(X.linear());
    q[0] = qq.x(), q[1] = qq.y(), q[2] = qq.z(), q[3] = qq.w();
    for (int k = 0; k < 3; ++k) t[k] = X.translation()(k);
  }
  Eigen::Isometry3d ToIsometry() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    return X;
  }
};

// One corner of one view: p_camera = (X_base_flange_i * X_flange_camera)^-1 * X_base_pattern * p_pattern.
struct CornerReprojection {
  Eigen::Isometry3d X_flange_base;  // measured, inverted once
  Eigen::Vector3d p_pattern;
  Eigen::Vector2d observed_px;      // undistorted
  CameraIntrinsics K;

  template <typename T>
  bool operator()(const T* q_fc, const T* t_fc, const T* q_bp, const T* t_bp, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> R_fc(q_fc), R_bp(q_bp);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tr_fc(t_fc), tr_bp(t_bp);
    const Eigen::Matrix<T, 3, 1> p_base = R_bp * p_pattern.cast<T>() + tr_bp;
    const Eigen::Matrix<T, 3, 1> p_flange =
        X_flange_base.linear().cast<T>() * p_base + X_flange_base.translation().cast<T>();
    const Eigen::Matrix<T, 3, 1> p_camera = R_fc.conjugate() * (p_flange - tr_fc);
    residual[0] = T(K.fx) * p_camera.x() / p_camera.z() + T(K.cx) - T(observed_px.x());
    residual[1] = T(K.fy) * p_camera.y() / p_camera.z() + T(K.cy) - T(observed_px.y());
    return true;
  }
};

// Eq. 5 for one view: (X_base_flange_i * X_flange_camera * X_camera_pattern_i)^-1 * X_base_pattern, scaled.
struct PoseChainResidual {
  Eigen::Isometry3d X_base_flange;
  Eigen::Isometry3d X_camera_pattern;
  double translation_scale_m;
  double rotation_scale_rad;

  template <typename T>
  bool operator()(const T* q_fc, const T* t_fc, const T* q_bp, const T* t_bp, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> R_fc(q_fc), R_bp(q_bp);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> tr_fc(t_fc), tr_bp(t_bp);
    const Eigen::Quaternion<T> R_bf(X_base_flange.linear().cast<T>());
    const Eigen::Quaternion<T> R_cp(X_camera_pattern.linear().cast<T>());
    const Eigen::Quaternion<T> R_pred = R_bf * R_fc * R_cp;
    const Eigen::Matrix<T, 3, 1> t_pred =
        R_bf * (R_fc * X_camera_pattern.translation().cast<T>() + tr_fc) + X_base_flange.translation().cast<T>();
    const Eigen::Quaternion<T> R_err = R_pred.conjugate() * R_bp;
    const Eigen::Matrix<T, 3, 1> t_err = R_pred.conjugate() * (tr_bp - t_pred);
    const T q_wxyz[4] = {R_err.w(), R_err.x(), R_err.y(), R_err.z()};
    T rotvec[3];
    ceres::QuaternionToAngleAxis(q_wxyz, rotvec);
    for (int k = 0; k < 3; ++k) {
      residual[k] = rotvec[k] / T(rotation_scale_rad);
      residual[3 + k] = t_err[k] / T(translation_scale_m);
    }
    return true;
  }
};

HandEyeCalibrationResult Failure(HandEyeCalibrationResult r, HandEyeStatus status, const std::string& message) {
  r.status = status;
  r.message = message;
  return r;
}

}  // namespace

const char* ToString(HandEyeStatus status) {
  switch (status) {
    case HandEyeStatus::kOk: return "ok";
    case HandEyeStatus::kTooFewViews: return "too_few_views";
    case HandEyeStatus::kNoConvergence: return "no_convergence";
    case HandEyeStatus::kBadInitialisation: return "bad_initialisation";
  }
  return "unknown";
}

void ChessboardConfig::Validate() const {
  Require(inner_corners_x >= 2, "ChessboardConfig.inner_corners_x", ">= 2, got " + std::to_string(inner_corners_x));
  Require(inner_corners_y >= 2, "ChessboardConfig.inner_corners_y", ">= 2, got " + std::to_string(inner_corners_y));
  Require(square_m > 0.0 && std::isfinite(square_m), "ChessboardConfig.square_m", "> 0, got " + std::to_string(square_m));
}

void HandEyeViewpointConfig::Validate() const {
  Require(num_views >= 3, "HandEyeViewpointConfig.num_views", ">= 3, got " + std::to_string(num_views));
  Require(distance_m > 0.0 && std::isfinite(distance_m), "HandEyeViewpointConfig.distance_m", "> 0");
  Require(max_tilt_rad >= 0.0 && max_tilt_rad <= 1.4, "HandEyeViewpointConfig.max_tilt_rad", "in [0, 1.4]");
  Require(max_roll_rad >= 0.0 && max_roll_rad <= M_PI, "HandEyeViewpointConfig.max_roll_rad", "in [0, pi]");
  Require(jitter_m >= 0.0 && std::isfinite(jitter_m), "HandEyeViewpointConfig.jitter_m", ">= 0");
  Require(jitter_rad >= 0.0 && std::isfinite(jitter_rad), "HandEyeViewpointConfig.jitter_rad", ">= 0");
}

void HandEyeConfig::Validate() const {
  board.Validate();
  ValidateDistortion(distortion, "HandEyeConfig.distortion");
  Require(huber_px >= 0.0 && std::isfinite(huber_px), "HandEyeConfig.huber_px", ">= 0");
  Require(translation_scale_m > 0.0, "HandEyeConfig.translation_scale_m", "> 0");
  Require(rotation_scale_rad > 0.0, "HandEyeConfig.rotation_scale_rad", "> 0");
  Require(max_iterations >= 1, "HandEyeConfig.max_iterations", ">= 1");
  Require(min_views >= 2, "HandEyeConfig.min_views", ">= 2");
}

Eigen::Isometry3d ApproximatePatternPose(const Eigen::Isometry3d& X_base_flange,
                                         const Eigen::Isometry3d& X_flange_camera_guess,
                                         const Eigen::Isometry3d& X_camera_pattern) {
  return X_base_flange * X_flange_camera_guess * X_camera_pattern;
}

std::vector<Eigen::Isometry3d> GenerateHandEyeViewpoints(const Eigen::Isometry3d& X_base_pattern_guess,
                                                         const Eigen::Isometry3d& X_flange_camera_guess,
                                                         const ChessboardConfig& board,
                                                         const HandEyeViewpointConfig& config) {
  board.Validate();
  config.Validate();
  std::mt19937 rng(static_cast<std::mt19937::result_type>(config.seed));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d centre = board.Centre();
  const Eigen::Isometry3d X_camera_flange_guess = X_flange_camera_guess.inverse();
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < config.num_views; ++i) {
    // Equal-area spiral: tilt grows as sqrt of the index, so the cap is covered evenly.
    const double tilt = config.max_tilt_rad * std::sqrt(static_cast<double>(i) / (config.num_views - 1));
    const double azimuth = i * kGoldenAngleRad;
    const Eigen::Vector3d eye =
        centre + config.distance_m * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                                     std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
    const Eigen::Vector3d z = (centre - eye).normalized();
    const Eigen::Vector3d x = (Eigen::Vector3d::UnitX() - z.x() * z).normalized();
    Eigen::Isometry3d X_pattern_camera = Eigen::Isometry3d::Identity();
    X_pattern_camera.linear() << x, z.cross(x), z;
    X_pattern_camera.translation() = eye;
    X_pattern_camera.rotate(Eigen::AngleAxisd(config.max_roll_rad * unit(rng), Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double angle = config.jitter_rad * unit(rng);
    const Eigen::Vector3d shift(config.jitter_m * unit(rng), config.jitter_m * unit(rng), config.jitter_m * unit(rng));
    X_pattern_camera.rotate(Eigen::AngleAxisd(angle, axis));
    X_pattern_camera.pretranslate(shift);
    poses.push_back(X_base_pattern_guess * X_pattern_camera * X_camera_flange_guess);
  }
  return poses;
}

ChessboardDetection DetectChessboard(const cv::Mat& image, const ChessboardConfig& board) {
  board.Validate();
  const cv::Mat grey = Grey(image);
  ChessboardDetection d;
  const cv::Size size(board.inner_corners_x, board.inner_corners_y);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(grey, size, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return d;
  }
  // The refinement window must stay inside the squares next to each corner.
  double spacing = 1e9;
  for (int j = 0; j < size.height; ++j) {
    for (int i = 0; i + 1 < size.width; ++i) {
      const cv::Point2f a = corners[j * size.width + i], b = corners[j * size.width + i + 1];
      spacing = std::min(spacing, std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y)));
    }
  }
  const int half_window = std::max(2, std::min(5, static_cast<int>(0.4 * spacing)));
  cv::cornerSubPix(grey, corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.001));

  if ((size.width + size.height) % 2 == 1) {
    std::vector<cv::Point2f> grid;
    for (int j = 0; j < size.height; ++j) {
      for (int i = 0; i < size.width; ++i) grid.emplace_back(static_cast<float>(i), static_cast<float>(j));
    }
    const cv::Mat Hm = cv::findHomography(grid, corners, 0);
    if (!Hm.empty()) {
      const cv::Matx33d H(Hm);
      // The squares diagonally outside the first and the last corner: one black, one white on this board.
      const double first = SquareGrey(grey, H, -0.5, -0.5);
      const double last = SquareGrey(grey, H, size.width - 0.5, size.height - 0.5);
      if (first >= 0.0 && last >= 0.0 && std::abs(first - last) > kMinColourContrast) {
        d.order_from_colour = true;
        if (first > last) std::reverse(corners.begin(), corners.end());  // turn the grid by 180 deg
      }
    }
  }
  d.found = true;
  for (const cv::Point2f& c : corners) d.corners_px.emplace_back(c.x, c.y);
  return d;
}

HandEyeCalibrationResult CalibrateHandEye(const std::vector<HandEyeView>& views, const CameraIntrinsics& intrinsics,
                                          const HandEyeConfig& config, const Eigen::Isometry3d& X_flange_camera_guess,
                                          const Eigen::Isometry3d& X_base_pattern_guess) {
  config.Validate();
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0)) {
    throw std::invalid_argument("CalibrateHandEye: intrinsics need fx, fy > 0");
  }
  const int n_corners = config.board.num_corners();
  std::vector<cv::Point3d> object;
  for (int k = 0; k < n_corners; ++k) {
    const Eigen::Vector3d p = config.board.Corner(k);
    object.emplace_back(p.x(), p.y(), p.z());
  }
  const cv::Matx33d M = internal::CameraMatrix(intrinsics);

  HandEyeCalibrationResult r;
  // Per view: undistorted corners and its own PnP pose of the pattern (Eq. 4's camera_H_calpattern).
  std::vector<std::vector<cv::Point2d>> pixels;
  std::vector<Eigen::Isometry3d> X_camera_pattern;
  for (size_t i = 0; i < views.size(); ++i) {
    const HandEyeView& v = views[i];
    if (v.corners_px.empty()) continue;
    if (static_cast<int>(v.corners_px.size()) != n_corners) {
      throw std::invalid_argument("CalibrateHandEye: view " + std::to_string(i) + " has " +
                                  std::to_string(v.corners_px.size()) + " corners, the board " +
                                  std::to_string(n_corners));
    }
    if (!IsFinite(v.X_base_flange)) {
      throw std::invalid_argument("CalibrateHandEye: view " + std::to_string(i) + ": X_base_flange is not finite");
    }
    std::vector<cv::Point2d> px;
    for (const Eigen::Vector2d& c : v.corners_px) px.emplace_back(c.x(), c.y());
    px = internal::UndistortPixels(px, intrinsics, config.distortion);
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(object, px, M, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE)) continue;
    cv::solvePnPRefineLM(object, px, M, cv::noArray(), rvec, tvec);
    if (!(tvec[2] > 0.0)) continue;
    pixels.push_back(std::move(px));
    X_camera_pattern.push_back(internal::IsometryFromRvecTvec(rvec, tvec));
    r.used_views.push_back(static_cast<int>(i));
  }
  r.num_views_used = static_cast<int>(r.used_views.size());
  if (r.num_views_used < config.min_views) {
    return Failure(r, HandEyeStatus::kTooFewViews,
                   "needs >= " + std::to_string(config.min_views) + " views with the pattern, got " +
                       std::to_string(r.num_views_used));
  }
  const int n = r.num_views_used;

  Eigen::Isometry3d X_fc = X_flange_camera_guess, X_bp = X_base_pattern_guess;
  if (config.initialisation == HandEyeInitialisation::kClosedForm) {
    std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
    for (int k = 0; k < n; ++k) {
      const Eigen::Isometry3d& X_bf = views[r.used_views[k]].X_base_flange;
      cv::Mat R(3, 3, CV_64F), t(3, 1, CV_64F), Rc(3, 3, CV_64F), tc(3, 1, CV_64F);
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          R.at<double>(a, b) = X_bf.linear()(a, b);
          Rc.at<double>(a, b) = X_camera_pattern[k].linear()(a, b);
        }
        t.at<double>(a) = X_bf.translation()(a);
        tc.at<double>(a) = X_camera_pattern[k].translation()(a);
      }
      R_gripper2base.push_back(R), t_gripper2base.push_back(t), R_target2cam.push_back(Rc), t_target2cam.push_back(tc);
    }
    cv::Mat R_cam2gripper, t_cam2gripper;
    try {
      cv::calibrateHandEye(R_gripper2base, t_gripper2base, R_target2cam, t_target2cam, R_cam2gripper, t_cam2gripper,
                           cv::CALIB_HAND_EYE_PARK);
    } catch (const cv::Exception& ex) {
      return Failure(r, HandEyeStatus::kBadInitialisation, std::string("cv::calibrateHandEye failed: ") + ex.what());
    }
    X_fc.setIdentity();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) X_fc.linear()(a, b) = R_cam2gripper.at<double>(a, b);
      X_fc.translation()(a) = t_cam2gripper.at<double>(a);
    }
    // The pattern pose each view implies through the closed-form mount (Eq. 2), averaged.
    std::vector<Eigen::Matrix3d> Rs;
    Eigen::Vector3d t_sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
      const Eigen::Isometry3d X = ApproximatePatternPose(views[r.used_views[k]].X_base_flange, X_fc, X_camera_pattern[k]);
      Rs.push_back(X.linear());
      t_sum += X.translation();
    }
    X_bp.setIdentity();
    X_bp.linear() = MeanRotation(Rs);
    X_bp.translation() = t_sum / n;
    if (!IsFinite(X_fc) || !IsFinite(X_bp)) {
      return Failure(r, HandEyeStatus::kBadInitialisation, "cv::calibrateHandEye returned a non-finite pose");
    }
  }
  if (!IsFinite(X_fc) || !IsFinite(X_bp)) {
    throw std::invalid_argument("CalibrateHandEye: the initial guesses must be finite");
  }
  // Every corner must start in front of its camera, or the projection has no meaning.
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d X_cp = (views[r.used_views[k]].X_base_flange * X_fc).inverse() * X_bp;
    for (const cv::Point3d& p : object) {
      if (!((X_cp * Eigen::Vector3d(p.x, p.y, p.z)).z() > 0.0)) {
        return Failure(r, HandEyeStatus::kBadInitialisation,
                       "the initial poses put the pattern behind the camera of view " +
                           std::to_string(r.used_views[k]));
      }
    }
  }

  PoseParameters fc(X_fc), bp(X_bp);
  ceres::Problem problem;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d& X_bf = views[r.used_views[k]].X_base_flange;
    if (config.cost == HandEyeCost::kReprojection) {
      const Eigen::Isometry3d X_fb = X_bf.inverse();
      for (int c = 0; c < n_corners; ++c) {
        auto* cost = new ceres::AutoDiffCostFunction<CornerReprojection, 2, 4, 3, 4, 3>(new CornerReprojection{
            X_fb, config.board.Corner(c), Eigen::Vector2d(pixels[k][c].x, pixels[k][c].y), intrinsics});
        ceres::LossFunction* loss = config.huber_px > 0.0 ? new ceres::HuberLoss(config.huber_px) : nullptr;
        problem.AddResidualBlock(cost, loss, fc.q, fc.t, bp.q, bp.t);
      }
    } else {
      auto* cost = new ceres::AutoDiffCostFunction<PoseChainResidual, 6, 4, 3, 4, 3>(new PoseChainResidual{
          X_bf, X_camera_pattern[k], config.translation_scale_m, config.rotation_scale_rad});
      problem.AddResidualBlock(cost, nullptr, fc.q, fc.t, bp.q, bp.t);
    }
  }
  problem.SetManifold(fc.q, new ceres::EigenQuaternionManifold);
  problem.SetManifold(bp.q, new ceres::EigenQuaternionManifold);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = config.max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  r.iterations = static_cast<int>(summary.iterations.size());
  r.message = summary.BriefReport();
  r.X_flange_camera = fc.ToIsometry();
  r.X_base_pattern = bp.ToIsometry();

  // Figures at the solution, whichever cost was minimised.
  double sum_sq = 0.0, sum_t = 0.0, sum_r = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d& X_bf = views[r.used_views[k]].X_base_flange;
    const Eigen::Isometry3d X_camera_pattern_chain = (X_bf * r.X_flange_camera).inverse() * r.X_base_pattern;
    for (int c = 0; c < n_corners; ++c) {
      const Eigen::Vector2d e = intrinsics.Project(X_camera_pattern_chain * config.board.Corner(c)) -
                                Eigen::Vector2d(pixels[k][c].x, pixels[k][c].y);
      sum_sq += e.squaredNorm();
    }
    const Eigen::Isometry3d X_base_pattern_k = X_bf * r.X_flange_camera * X_camera_pattern[k];
    sum_t += (X_base_pattern_k.translation() - r.X_base_pattern.translation()).norm();
    sum_r += Eigen::AngleAxisd(r.X_base_pattern.linear().transpose() * X_base_pattern_k.linear()).angle();
  }
  r.rms_reprojection_px = std::sqrt(sum_sq / (n * n_corners));
  r.mean_pattern_translation_error_m = sum_t / n;
  r.mean_pattern_rotation_error_rad = sum_r / n;
  r.status = summary.termination_type == ceres::CONVERGENCE ? HandEyeStatus::kOk : HandEyeStatus::kNoConvergence;
  return r;
}

}  // namespace perception
