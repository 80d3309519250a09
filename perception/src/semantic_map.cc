#include "perception/semantic_map.h"

#include <iterator>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace perception {
namespace {

void Require(bool ok, const char* field, const std::string& expected, double got) {
  if (!ok) {
    throw std::invalid_argument(std::string("SemanticMapConfig.") + field + ": expected " + expected + ", got " +
                                std::to_string(got));
  }
}

}  // namespace

Eigen::Vector3d CameraPointToOdom(const Eigen::Isometry3d& X_odom_base, const Eigen::Isometry3d& X_base_camera,
                                  const Eigen::Vector3d& p_camera) {
  return X_odom_base * (X_base_camera * p_camera);
}

void SemanticMapConfig::Validate() const {
  Require(std::isfinite(cluster_radius_door_m) && cluster_radius_door_m > 0.0, "cluster_radius_door_m",
          "> 0 and finite", cluster_radius_door_m);
  Require(std::isfinite(cluster_radius_handle_m) && cluster_radius_handle_m > 0.0, "cluster_radius_handle_m",
          "> 0 and finite", cluster_radius_handle_m);
  Require(min_observations >= 1, "min_observations", ">= 1", min_observations);
  Require(std::isfinite(forget_after_s) && forget_after_s >= 0.0, "forget_after_s", ">= 0 and finite", forget_after_s);
  Require(std::isfinite(max_depth_m) && max_depth_m >= 0.0, "max_depth_m", ">= 0 and finite", max_depth_m);
}

double SemanticMapConfig::ClusterRadius(const std::string& class_name) const {
  if (class_name == "door") return cluster_radius_door_m;
  if (class_name == "handle") return cluster_radius_handle_m;
  throw std::invalid_argument("SemanticMap: class '" + class_name +
                              "' has no cluster radius (expected \"door\" or \"handle\")");
}

SemanticMap::SemanticMap(SemanticMapConfig config) : config_(config) { config_.Validate(); }

void SemanticMap::Clear() { entries_.clear(); }

void SemanticMap::Add(const SemanticObservation& obs) {
  const double radius = config_.ClusterRadius(obs.class_name);
  if (!obs.p_odom.allFinite() || !std::isfinite(obs.stamp)) {
    throw std::invalid_argument("SemanticMap::Add: observation point and stamp must be finite");
  }
  if (config_.max_depth_m > 0.0 && obs.depth_m > config_.max_depth_m) return;
  if (config_.forget_after_s > 0.0) {
    entries_.erase(
        std::remove_if(entries_.begin(), entries_.end(),
                       [&](const SemanticMapEntry& e) { return obs.stamp - e.last_seen > config_.forget_after_s; }),
        entries_.end());
  }
  // Nearest within the radius, ranked first by holding the track id; ties go to the older entry.
  SemanticMapEntry* best = nullptr;
  bool best_holds_track = false;
  double best_distance = std::numeric_limits<double>::infinity();
  for (SemanticMapEntry& e : entries_) {
    if (e.class_name != obs.class_name) continue;
    const double distance = (e.position - obs.p_odom).norm();
    if (distance > radius) continue;
    const bool holds_track = std::binary_search(e.track_ids.begin(), e.track_ids.end(), obs.track_id);
    if (best == nullptr || (holds_track && !best_holds_track) ||
        (holds_track == best_holds_track && distance < best_distance)) {
      best = &e;
      best_holds_track = holds_track;
      best_distance = distance;
    }
  }
  if (best == nullptr) {
    SemanticMapEntry e;
    e.id = next_id_++;
    e.class_name = obs.class_name;
    e.position = obs.p_odom;
    e.observations = 1;
    e.track_ids = {obs.track_id};
    e.last_seen = obs.stamp;
    AddNormal(&e, obs.normal_odom);
    entries_.push_back(std::move(e));
    return;
  }
  ++best->observations;
  best->position += (obs.p_odom - best->position) / best->observations;  // running mean
  const auto it = std::lower_bound(best->track_ids.begin(), best->track_ids.end(), obs.track_id);
  if (it == best->track_ids.end() || *it != obs.track_id) best->track_ids.insert(it, obs.track_id);
  best->last_seen = std::max(best->last_seen, obs.stamp);
  AddNormal(best, obs.normal_odom);
  MergeInto(best - entries_.data(), radius);
}

void SemanticMap::AddNormal(SemanticMapEntry* e, const Eigen::Vector3d& n) {
  if (!(n.norm() > 0.0) || !n.allFinite()) return;
  // A mean direction: the normalised sum of the unit normals seen so far.
  const Eigen::Vector3d sum = e->normal * e->normals + n.normalized();
  ++e->normals;
  e->normal = sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::Zero();
}

void SemanticMap::MergeInto(std::ptrdiff_t moved, double radius) {
  // Entries started far apart by early, noisy observations (a door first seen from 5 m, its depth off by 30 cm) can
  // converge on one object as their means settle: merge them, or one door would stay two entries for good.
  for (;;) {
    SemanticMapEntry& a = entries_[moved];
    std::ptrdiff_t other = -1;
    double nearest = radius;
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(entries_.size()); ++k) {
      if (k == moved || entries_[k].class_name != a.class_name) continue;
      const double d = (entries_[k].position - a.position).norm();
      if (d <= nearest) {
        nearest = d;
        other = k;
      }
    }
    if (other < 0) return;
    // The older entry (lower id, earlier in the list) survives, so that an id a caller holds stays valid longest.
    const std::ptrdiff_t keep = std::min(moved, other), gone = std::max(moved, other);
    SemanticMapEntry& k = entries_[keep];
    const SemanticMapEntry& g = entries_[gone];
    const int n = k.observations + g.observations;
    k.position = (k.position * k.observations + g.position * g.observations) / n;
    k.observations = n;
    std::vector<int> ids;
    std::set_union(k.track_ids.begin(), k.track_ids.end(), g.track_ids.begin(), g.track_ids.end(),
                   std::back_inserter(ids));
    k.track_ids = std::move(ids);
    k.last_seen = std::max(k.last_seen, g.last_seen);
    if (g.normals > 0) {
      const Eigen::Vector3d sum = k.normal * k.normals + g.normal * g.normals;
      k.normals += g.normals;
      k.normal = sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::Zero();
    }
    entries_.erase(entries_.begin() + gone);
    moved = keep;
  }
}

std::vector<SemanticMapEntry> SemanticMap::Entries(double now) const {
  std::vector<SemanticMapEntry> out;
  for (const SemanticMapEntry& e : entries_) {
    if (e.observations < config_.min_observations) continue;
    if (config_.forget_after_s > 0.0 && now - e.last_seen > config_.forget_after_s) continue;
    out.push_back(e);
  }
  return out;
}

}  // namespace perception
