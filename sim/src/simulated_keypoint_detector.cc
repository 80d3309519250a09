#include "sim/simulated_keypoint_detector.h"

#include <algorithm>
#include <random>

namespace sim {

SimulatedKeypointDetector::SimulatedKeypointDetector(std::vector<DetectableObject> objects,
                                                     std::vector<perception::KeypointModel> classes,
                                                     SimulatedKeypointDetectorConfig config)
    : objects_(std::move(objects)), classes_(std::move(classes)), config_(config) {}

std::vector<perception::KeypointDetection> SimulatedKeypointDetector::Detect(
    const World& world, const RenderedImages& img, const perception::CameraCalibration& cal, uint64_t seed,
    DetectorGroundTruth* truth) const {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const auto& K = cal.intrinsics;
  const KeypointVisibilityConfig visibility{config_.visibility_depth_tolerance_m, config_.visibility_window_px};
  std::vector<perception::KeypointDetection> out;

  for (const auto& obj : objects_) {
    perception::KeypointDetection det;
    det.class_name = obj.class_name;
    det.keypoints.resize(obj.keypoint_sites.size());
    int visible = 0;
    double depth_sum = 0.0;
    const std::vector<KeypointLabel> labels = LabelKeypoints(world, img, cal, obj, visibility);
    std::vector<bool> is_visible(labels.size(), false);
    std::vector<Eigen::Vector2d> uv(labels.size());
    for (size_t k = 0; k < labels.size(); ++k) {
      uv[k] = labels[k].uv;
      if (!labels[k].visible) continue;
      is_visible[k] = true;
      ++visible;
      depth_sum += labels[k].depth_m;
    }
    if (truth) truth->visible_keypoints[obj.instance] = visible;
    if (visible < config_.min_visible_keypoints) continue;
    if (uni(rng) < config_.instance_miss_rate) continue;

    const double range = depth_sum / visible;
    const double beyond = std::max(0.0, range - config_.far_range_start_m);
    const double miss = std::min(1.0, config_.keypoint_miss_rate + config_.keypoint_miss_rate_per_m * beyond);
    const double sigma = config_.pixel_noise_px + config_.far_pixel_noise_per_m * beyond;
    double score_sum = 0.0;
    int reported = 0;
    for (size_t k = 0; k < det.keypoints.size(); ++k) {
      if (!is_visible[k] || uni(rng) < miss) continue;
      auto& kp = det.keypoints[k];
      kp.u = uv[k].x() + sigma * gauss(rng);
      kp.v = uv[k].y() + sigma * gauss(rng);
      kp.score = 0.5 + 0.5 * uni(rng);
      score_sum += kp.score;
      ++reported;
    }
    if (reported < config_.min_visible_keypoints) continue;
    det.score = std::min(1.0, score_sum / reported * std::min(1.0, reported / 6.0));

    if (classes_.size() > 1 && uni(rng) < config_.class_confusion_rate) {
      // A confused decoder emits the other class's skeleton: keypoints keep their ids where that
      // class has them, the rest are lost.
      std::vector<const perception::KeypointModel*> others;
      for (const auto& c : classes_) {
        if (c.class_name != det.class_name) others.push_back(&c);
      }
      const auto* other = others[std::uniform_int_distribution<size_t>(0, others.size() - 1)(rng)];
      det.class_name = other->class_name;
      det.keypoints.resize(other->points_object.size());
    }
    out.push_back(std::move(det));
  }

  // False instances: a plausible-looking skeleton of a random class somewhere in the image.
  std::poisson_distribution<int> n_false(config_.false_instances_per_frame);
  const int spurious = classes_.empty() ? 0 : n_false(rng);
  for (int i = 0; i < spurious; ++i) {
    const auto& c = classes_[std::uniform_int_distribution<size_t>(0, classes_.size() - 1)(rng)];
    perception::KeypointDetection det;
    det.class_name = c.class_name;
    det.score = 0.3 + 0.4 * uni(rng);
    const double cu = uni(rng) * K.width, cv_ = uni(rng) * K.height;
    for (size_t k = 0; k < c.points_object.size(); ++k) {
      perception::DetectedKeypoint kp;
      if (uni(rng) < 0.7) {
        kp.u = std::clamp(cu + 40.0 * gauss(rng), 0.0, K.width - 1.0);
        kp.v = std::clamp(cv_ + 40.0 * gauss(rng), 0.0, K.height - 1.0);
        kp.score = 0.3 + 0.5 * uni(rng);
      }
      det.keypoints.push_back(kp);
    }
    out.push_back(std::move(det));
  }
  std::shuffle(out.begin(), out.end(), rng);  // a real detector reports no particular order
  return out;
}

}  // namespace sim
