#include "perception/laser_localization.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace perception {
namespace {

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw std::invalid_argument("LaserLocalizationConfig." + field + ": expected " + expected);
}

bool NonNegative(double v) { return v >= 0.0 && std::isfinite(v); }
bool Positive(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

common::PlanarPose ComposePlanar(const common::PlanarPose& a, const common::PlanarPose& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, common::WrapAngle(a.yaw + b.yaw)};
}

common::PlanarPose RelativePlanar(const common::PlanarPose& before, const common::PlanarPose& now) {
  const double c = std::cos(before.yaw), s = std::sin(before.yaw);
  const double dx = now.x - before.x, dy = now.y - before.y;
  return {c * dx + s * dy, -s * dx + c * dy, common::AngleDiff(now.yaw, before.yaw)};
}

void LaserLocalizationConfig::Validate() const {
  Require(num_particles >= 10, "num_particles", ">= 10, got " + std::to_string(num_particles));
  Require(NonNegative(alpha1) && NonNegative(alpha2) && NonNegative(alpha3) && NonNegative(alpha4) &&
              NonNegative(alpha5),
          "alpha1..alpha5", ">= 0");
  Require(z_hit >= 0.0 && z_hit <= 1.0, "z_hit", "in [0, 1]");
  Require(z_rand >= 0.0 && z_rand <= 1.0, "z_rand", "in [0, 1]");
  Require(z_hit + z_rand > 0.0, "z_hit", "z_hit + z_rand > 0");
  Require(Positive(sigma_hit_m), "sigma_hit_m", "> 0");
  Require(Positive(max_occ_dist_m), "max_occ_dist_m", "> 0");
  Require(max_beams >= 2, "max_beams", ">= 2, got " + std::to_string(max_beams));
  Require(NonNegative(update_min_d_m), "update_min_d_m", ">= 0");
  Require(NonNegative(update_min_a_rad), "update_min_a_rad", ">= 0");
  Require(resample_interval >= 1, "resample_interval", ">= 1");
  const bool recovery_off = recovery_alpha_slow == 0.0 && recovery_alpha_fast == 0.0;
  Require(recovery_off || (recovery_alpha_slow > 0.0 && recovery_alpha_slow < recovery_alpha_fast &&
                           recovery_alpha_fast <= 1.0),
          "recovery_alpha_slow", "0 < recovery_alpha_slow < recovery_alpha_fast <= 1, or both 0");
  Require(Positive(cluster_cell_m), "cluster_cell_m", "> 0");
  Require(Positive(cluster_cell_rad), "cluster_cell_rad", "> 0");
}

LaserLocalizer::LaserLocalizer(common::OccupancyGrid map, LaserLocalizationConfig config)
    : map_(std::move(map)), config_(config), rng_(static_cast<std::mt19937::result_type>(config.seed)) {
  config_.Validate();
  if (map_.width <= 0 || map_.height <= 0 || !(map_.resolution > 0.0) ||
      map_.cells.size() != static_cast<size_t>(map_.width) * map_.height) {
    throw std::invalid_argument("LaserLocalizer: the map needs width, height > 0, resolution > 0 and width * height "
                                "cells");
  }
  // Likelihood field: distance of every cell to the nearest occupied one (in cells, then metres).
  cv::Mat sources(map_.height, map_.width, CV_8UC1);
  for (int iy = 0; iy < map_.height; ++iy) {
    for (int ix = 0; ix < map_.width; ++ix) {
      const int8_t c = map_.At(ix, iy);
      sources.at<uint8_t>(iy, ix) = c == common::OccupancyGrid::kOccupied ? 0 : 255;
      if (c == common::OccupancyGrid::kFree) free_cells_.push_back(iy * map_.width + ix);
    }
  }
  if (free_cells_.empty()) throw std::invalid_argument("LaserLocalizer: the map has no free cell");
  cv::Mat dist;
  cv::distanceTransform(sources, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance_m_.resize(map_.cells.size());
  for (int iy = 0; iy < map_.height; ++iy) {
    for (int ix = 0; ix < map_.width; ++ix) {
      distance_m_[iy * map_.width + ix] = static_cast<float>(
          std::min(config_.max_occ_dist_m, static_cast<double>(dist.at<float>(iy, ix)) * map_.resolution));
    }
  }
  InitializeGlobal();
}

double LaserLocalizer::DistanceToObstacle(int ix, int iy) const {
  if (!map_.Contains(ix, iy)) return config_.max_occ_dist_m;
  return distance_m_[static_cast<size_t>(iy) * map_.width + ix];
}

common::PlanarPose LaserLocalizer::RandomFreePose() {
  std::uniform_int_distribution<size_t> pick(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int cell = free_cells_[pick(rng_)];
  const int ix = cell % map_.width, iy = cell / map_.width;
  return {map_.origin_x + (ix + unit(rng_)) * map_.resolution, map_.origin_y + (iy + unit(rng_)) * map_.resolution,
          common::WrapAngle(common::kPi * (2.0 * unit(rng_) - 1.0))};
}

void LaserLocalizer::InitializeGaussian(const common::PlanarPose& mean, const Eigen::Vector3d& stddev) {
  if (!(stddev.array() >= 0.0).all() || !stddev.allFinite()) {
    throw std::invalid_argument("LaserLocalizer::InitializeGaussian: stddev must be finite and >= 0");
  }
  std::normal_distribution<double> n(0.0, 1.0);
  particles_.assign(config_.num_particles, Particle{});
  for (Particle& p : particles_) {
    p.pose = {mean.x + stddev.x() * n(rng_), mean.y + stddev.y() * n(rng_),
              common::WrapAngle(mean.yaw + stddev.z() * n(rng_))};
    p.weight = 1.0 / config_.num_particles;
  }
  w_slow_ = w_fast_ = 0.0;
  updated_once_ = false;
  updates_since_resample_ = 0;
}

void LaserLocalizer::InitializeGlobal() {
  particles_.assign(config_.num_particles, Particle{});
  for (Particle& p : particles_) {
    p.pose = RandomFreePose();
    p.weight = 1.0 / config_.num_particles;
  }
  w_slow_ = w_fast_ = 0.0;
  updated_once_ = false;
  updates_since_resample_ = 0;
}

void LaserLocalizer::Predict(const common::PlanarPose& u) {
  const double trans = std::hypot(u.x, u.y), rot = std::abs(common::WrapAngle(u.yaw));
  const double trans_sd = config_.alpha3 * trans + config_.alpha4 * rot;
  const double rot_sd = config_.alpha1 * rot + config_.alpha2 * trans;
  const double strafe_sd = config_.alpha4 * rot + config_.alpha5 * trans;
  const double bearing = std::atan2(u.y, u.x);  // direction of travel in the previous base frame
  std::normal_distribution<double> n(0.0, 1.0);
  for (Particle& p : particles_) {
    const double heading = bearing + p.pose.yaw;
    const double c = std::cos(heading), s = std::sin(heading);
    const double trans_hat = trans + trans_sd * n(rng_);
    const double rot_hat = u.yaw + rot_sd * n(rng_);
    const double strafe_hat = strafe_sd * n(rng_);
    p.pose.x += trans_hat * c + strafe_hat * s;
    p.pose.y += trans_hat * s - strafe_hat * c;
    p.pose.yaw = common::WrapAngle(p.pose.yaw + rot_hat);
  }
  moved_d_ += trans;
  moved_a_ += rot;
}

bool LaserLocalizer::Correct(const std::vector<MountedScan>& scans) {
  // Beam end points in the base frame, once for all particles, and each scan's z_rand term.
  struct Beam {
    double x, y, rand;
  };
  std::vector<Beam> beams;
  for (const MountedScan& m : scans) {
    if (m.scan == nullptr) throw std::invalid_argument("LaserLocalizer::Correct: null scan");
    const LaserScan& s = *m.scan;
    if (s.ranges.empty() || !(s.range_max > 0.0) || !(s.angle_increment > 0.0)) {
      throw std::invalid_argument("LaserLocalizer::Correct: a scan needs beams, range_max > 0 and angle_increment > 0");
    }
    const int n = static_cast<int>(s.ranges.size());
    const int used = std::min(n, config_.max_beams);
    for (int j = 0; j < used; ++j) {
      const int i = used == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(j) * (n - 1) / (used - 1)));
      const double r = s.ranges[i];
      if (!(r < s.range_max) || !(r >= s.range_min)) continue;  // max range, no return, NaN: no information
      const common::PlanarPose end = ComposePlanar(m.X_base_scanner, {r * std::cos(s.Bearing(i)),
                                                                       r * std::sin(s.Bearing(i)), 0.0});
      beams.push_back({end.x, end.y, config_.z_rand / s.range_max});
    }
  }
  if (updated_once_ && moved_d_ < config_.update_min_d_m && moved_a_ < config_.update_min_a_rad) return false;
  updated_once_ = true;
  moved_d_ = moved_a_ = 0.0;

  const double denom = 2.0 * config_.sigma_hit_m * config_.sigma_hit_m;
  double total = 0.0, w_avg = 0.0;
  for (Particle& p : particles_) {
    const double c = std::cos(p.pose.yaw), s = std::sin(p.pose.yaw);
    double likelihood = 1.0;
    for (const Beam& b : beams) {
      const double z = DistanceToObstacle(map_.CellX(p.pose.x + c * b.x - s * b.y),
                                          map_.CellY(p.pose.y + s * b.x + c * b.y));
      const double pz = config_.z_hit * std::exp(-z * z / denom) + b.rand;
      likelihood += pz * pz * pz;
    }
    w_avg += p.weight * likelihood;  // the prior weights sum to 1: the cloud's expected likelihood
    p.weight *= likelihood;
    total += p.weight;
  }
  for (Particle& p : particles_) p.weight /= total;
  if (config_.recovery_alpha_fast > 0.0) {
    w_slow_ = w_slow_ == 0.0 ? w_avg : w_slow_ + config_.recovery_alpha_slow * (w_avg - w_slow_);
    w_fast_ = w_fast_ == 0.0 ? w_avg : w_fast_ + config_.recovery_alpha_fast * (w_avg - w_fast_);
  }
  if (++updates_since_resample_ >= config_.resample_interval) {
    Resample();
    updates_since_resample_ = 0;
  }
  return true;
}

void LaserLocalizer::Resample() {
  // Low-variance (systematic) resampling; each slot is instead a random free pose with probability w_diff.
  const int n = static_cast<int>(particles_.size());
  const double w_diff = w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Particle> next(n);
  const double r = unit(rng_) / n;
  double c = particles_[0].weight;
  int i = 0;
  bool injected = false;
  for (int m = 0; m < n; ++m) {
    const double target = r + static_cast<double>(m) / n;
    while (target > c && i + 1 < n) c += particles_[++i].weight;
    if (w_diff > 0.0 && unit(rng_) < w_diff) {
      next[m].pose = RandomFreePose();
      injected = true;
    } else {
      next[m].pose = particles_[i].pose;
    }
    next[m].weight = 1.0 / n;
  }
  particles_ = std::move(next);
  // As amcl: after an injection the averages start again, or a long bad spell keeps injecting.
  if (injected) w_slow_ = w_fast_ = 0.0;
}

LocalizationEstimate LaserLocalizer::Estimate() const {
  const int n_yaw = std::max(1, static_cast<int>(std::ceil(2.0 * common::kPi / config_.cluster_cell_rad)));
  struct Key {
    int x, y, a;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && a == o.a; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return (static_cast<size_t>(k.x) * 73856093u) ^ (static_cast<size_t>(k.y) * 19349663u) ^
             (static_cast<size_t>(k.a) * 83492791u);
    }
  };
  auto key_of = [&](const common::PlanarPose& p) {
    const int a = static_cast<int>(std::floor((p.yaw + common::kPi) / config_.cluster_cell_rad)) % n_yaw;
    return Key{static_cast<int>(std::floor(p.x / config_.cluster_cell_m)),
               static_cast<int>(std::floor(p.y / config_.cluster_cell_m)), a};
  };
  std::unordered_map<Key, int, KeyHash> bin_of;
  std::vector<Key> bins;
  std::vector<int> particle_bin(particles_.size());
  for (size_t k = 0; k < particles_.size(); ++k) {
    const Key key = key_of(particles_[k].pose);
    auto [it, inserted] = bin_of.emplace(key, static_cast<int>(bins.size()));
    if (inserted) bins.push_back(key);
    particle_bin[k] = it->second;
  }
  // Connected components of occupied bins over their 26 neighbours (yaw wraps).
  std::vector<int> cluster(bins.size(), -1);
  int num_clusters = 0;
  for (size_t b = 0; b < bins.size(); ++b) {
    if (cluster[b] >= 0) continue;
    std::vector<int> stack = {static_cast<int>(b)};
    cluster[b] = num_clusters;
    while (!stack.empty()) {
      const Key k = bins[stack.back()];
      stack.pop_back();
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int da = -1; da <= 1; ++da) {
            const auto it = bin_of.find(Key{k.x + dx, k.y + dy, (k.a + da + n_yaw) % n_yaw});
            if (it != bin_of.end() && cluster[it->second] < 0) {
              cluster[it->second] = num_clusters;
              stack.push_back(it->second);
            }
          }
        }
      }
    }
    ++num_clusters;
  }
  std::vector<double> cluster_weight(num_clusters, 0.0);
  double total = 0.0;
  for (size_t k = 0; k < particles_.size(); ++k) {
    cluster_weight[cluster[particle_bin[k]]] += particles_[k].weight;
    total += particles_[k].weight;
  }
  const int best = static_cast<int>(std::max_element(cluster_weight.begin(), cluster_weight.end()) -
                                    cluster_weight.begin());
  double sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
  for (size_t k = 0; k < particles_.size(); ++k) {
    if (cluster[particle_bin[k]] != best) continue;
    const Particle& p = particles_[k];
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    ss += p.weight * std::sin(p.pose.yaw);
    sc += p.weight * std::cos(p.pose.yaw);
  }
  const double w = cluster_weight[best];
  LocalizationEstimate e;
  e.pose = {sx / w, sy / w, std::atan2(ss, sc)};
  for (size_t k = 0; k < particles_.size(); ++k) {
    if (cluster[particle_bin[k]] != best) continue;
    const Particle& p = particles_[k];
    const Eigen::Vector3d d(p.pose.x - e.pose.x, p.pose.y - e.pose.y, common::AngleDiff(p.pose.yaw, e.pose.yaw));
    e.covariance += p.weight / w * d * d.transpose();
  }
  e.cluster_weight = w / total;
  e.num_clusters = num_clusters;
  return e;
}

}  // namespace perception
