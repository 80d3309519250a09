// Short-lived 3D semantic map of tracked doors and handles: each tracked detection is placed in the
// odometry frame and clustered incrementally per class, one entry per physical object. Follows the
// reference paper (001), Sec. 4-5 (odometry + tracked objects -> 3D semantic map, 3D clustering; Fig. 5).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace perception {

// p_odom = X_odom_base * X_base_camera * p_camera: a point in the optical camera frame expressed in the
// odometry frame, given the base pose from odometry and the camera's mounting (extrinsics).
Eigen::Vector3d CameraPointToOdom(const Eigen::Isometry3d& X_odom_base, const Eigen::Isometry3d& X_base_camera,
                                  const Eigen::Vector3d& p_camera);

struct SemanticObservation {
  std::string class_name;  // "door" or "handle"
  int track_id = 0;        // SortTrack::id of the detection
  Eigen::Vector3d p_odom = Eigen::Vector3d::Zero();
  double stamp = 0.0;  // s
  double depth_m = 0.0;  // the measured depth it was placed from; 0 = not given (max_depth_m does not apply)
  // Unit normal of the object's plane in the odometry frame (FitBoxPlane, rotated), toward the observer; zero = none.
  Eigen::Vector3d normal_odom = Eigen::Vector3d::Zero();
};

struct SemanticMapConfig {
  // An observation joins an entry of its class whose mean lies within this distance. Doors are large and
  // their box-centre estimate moves with the viewpoint; handles are small and sit a door-width apart.
  double cluster_radius_door_m = 0.6;
  double cluster_radius_handle_m = 0.2;
  int min_observations = 3;   // entries with fewer observations (one-off false detections) are not reported
  double forget_after_s = 0;  // 0 = keep: the map is short-lived when > 0 (entries unseen this long are dropped)
  // Observations placed from a depth beyond this are not mapped (0 = no limit): a stereo camera's depth error grows
  // with the square of the distance (a D435 is off by about 1 m at 10 m), so far placements would start entries
  // of their own, a metre from the object.
  double max_depth_m = 0.0;

  // Throws std::invalid_argument naming the first bad field: radii > 0 and finite, min_observations >= 1,
  // forget_after_s >= 0 and finite.
  void Validate() const;
  // The cluster radius of a class. Throws std::invalid_argument for a class other than "door" or "handle",
  // so a misspelt class name is reported rather than clustered with a guessed radius.
  double ClusterRadius(const std::string& class_name) const;
};

struct SemanticMapEntry {
  int id = 0;  // from 1, never reused
  std::string class_name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mean of its observations (odometry frame)
  int observations = 0;
  std::vector<int> track_ids;  // the track ids that contributed, increasing
  double last_seen = 0.0;      // latest observation stamp, s
  // Mean of the observations' plane normals (unit; zero when none was given) and how many contributed.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int normals = 0;
};

class SemanticMap {
 public:
  // Throws std::invalid_argument from SemanticMapConfig::Validate.
  explicit SemanticMap(SemanticMapConfig config = {});

  // Observations with depth_m > max_depth_m (when both are > 0) are ignored. Incremental clustering: the observation
  // joins the nearest same-class entry within its class radius,
  // preferring among those the entries that already hold its track id, else starts a new entry. With
  // forget_after_s > 0, entries unseen for longer than that at obs.stamp are dropped first, so a stale
  // entry neither absorbs new observations nor grows the map. When the updated entry's mean comes within the
  // class radius of another entry of its class, the two merge (weighted by observations, track ids united) into
  // the older one (lower id): entries begun apart by early noisy observations end up as one. Throws std::invalid_argument on an unknown
  // class or a non-finite point or stamp.
  void Add(const SemanticObservation& obs);

  // Entries with >= min_observations, not forgotten at `now` (now - last_seen <= forget_after_s when
  // forget_after_s > 0), in increasing id order.
  std::vector<SemanticMapEntry> Entries(double now) const;

  void Clear();  // drops every entry; ids keep counting up

 private:
  void MergeInto(std::ptrdiff_t moved, double radius);
  static void AddNormal(SemanticMapEntry* e, const Eigen::Vector3d& n);

  SemanticMapConfig config_;
  std::vector<SemanticMapEntry> entries_;
  int next_id_ = 1;
};

}  // namespace perception
