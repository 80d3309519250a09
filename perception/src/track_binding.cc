#include "perception/track_binding.h"

#include <cmath>

namespace perception {
namespace {

const Track* ConfirmedTrack(const std::vector<Track>& tracks, int id) {
  for (const auto& t : tracks) {
    if (t.id == id && t.confirmed) return &t;
  }
  return nullptr;
}

}  // namespace

TrackBinding::TrackBinding(std::vector<BoundObject> objects, TrackBindingConfig config)
    : objects_(std::move(objects)), config_(config), state_(objects_.size()) {}

void TrackBinding::Reset() { state_.assign(objects_.size(), State{}); }

void TrackBinding::Update(const std::vector<Track>& tracks, double stamp) {
  for (size_t i = 0; i < objects_.size(); ++i) {
    State& s = state_[i];
    if (s.track_id >= 0 && !ConfirmedTrack(tracks, s.track_id)) s.track_id = -1;
    if (s.track_id < 0) {
      const common::PlanarPose ref = s.bound_once ? s.last : objects_[i].start;
      const double radius =
          s.bound_once ? config_.capture_radius_m + config_.max_speed_mps * (stamp - s.last_stamp) : config_.capture_radius_m;
      double best = radius;
      for (const auto& t : tracks) {
        if (!t.confirmed || t.class_name != objects_[i].class_name) continue;
        bool taken = false;
        for (size_t k = 0; k < state_.size(); ++k) taken = taken || (k != i && state_[k].track_id == t.id);
        taken = taken || s.others.count(t.id) > 0;
        const double d = std::hypot(t.pose.x - ref.x, t.pose.y - ref.y);
        if (!taken && d < best) {
          best = d;
          s.track_id = t.id;
        }
      }
    }
    if (const Track* t = ConfirmedTrack(tracks, s.track_id)) {
      s.last = t->pose;
      s.last_stamp = stamp;
      s.bound_once = true;
      if (t->missed_frames == 0) {
        for (const auto& o : tracks) {
          if (o.id != t->id && o.missed_frames == 0 &&
              std::hypot(o.pose.x - t->pose.x, o.pose.y - t->pose.y) > config_.distinct_m) {
            s.others.insert(o.id);
          }
        }
      }
    }
  }
}

const Track* TrackBinding::TrackOf(size_t i, const std::vector<Track>& tracks) const {
  for (const auto& t : tracks) {
    if (t.id == state_[i].track_id) return &t;
  }
  return nullptr;
}

}  // namespace perception
