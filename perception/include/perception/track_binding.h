// Which track is which robot's object: the furniture robots of ref 000 each carry one piece of furniture, and the
// tracker (perception/constant_velocity_tracker.h) knows only anonymous tracks. The operator tells the system where
// each robot stands at the start (the centre of its start area); a robot takes the nearest free confirmed track of
// its object's class near there, and a lost binding is re-made to the nearest free confirmed track within the
// distance the object can have moved since it was last seen, except to a track that was measured in the same frame
// as the bound one, somewhere else: two measurements at once are two objects, so a look-alike standing nearby (a
// static chair of the same class, issue 11 item 6) is never taken for the robot's lost chair. Deployable logic on
// plain data: no ground truth.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "common/planar_pose.h"
#include "perception/constant_velocity_tracker.h"

namespace perception {

struct TrackBindingConfig {
  double capture_radius_m = 0.6;  // around the start (or the last estimate) within which a track is taken
  double max_speed_mps = 0.5;     // the radius grows at this speed while the binding is lost
  double distinct_m = 0.3;        // a track measured this far from the bound one in the same frame is another object
};

// One robot's object: the class its track must have and where the robot starts.
struct BoundObject {
  std::string class_name;
  common::PlanarPose start;
};

class TrackBinding {
 public:
  TrackBinding(std::vector<BoundObject> objects, TrackBindingConfig config);

  // Updates every binding with this frame's tracks (objects in order, each taking a track no other object holds).
  void Update(const std::vector<Track>& tracks, double stamp);
  // The track bound to object i this frame, or nullptr.
  const Track* TrackOf(size_t i, const std::vector<Track>& tracks) const;
  int track_id(size_t i) const { return state_[i].track_id; }
  void Reset();

 private:
  struct State {
    int track_id = -1;
    bool bound_once = false;
    common::PlanarPose last;
    double last_stamp = 0.0;
    std::set<int> others;  // tracks seen as other objects (measured beside the bound one)
  };
  std::vector<BoundObject> objects_;
  TrackBindingConfig config_;
  std::vector<State> state_;
};

}  // namespace perception
