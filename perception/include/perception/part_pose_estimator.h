// 6D pose of a known part on a table from one depth image of the wrist camera (paper 002, Sec. 2.2 and 3: "the
// point cloud is obtained from the depth image ... filtered to clean noise, background data and the floor ... the
// predicted pose is then refined with ICP"). PCL in place of the paper's PVN3D: table plane by RANSAC, Euclidean
// clustering, FPFH + SampleConsensusPrerejective global registration, point-to-plane ICP, and a score that a
// rotationally symmetric part cannot tell apart by its yaw.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception/types.h"

namespace perception {

// The part's CAD model as the robot's software knows it (not the simulator's geometry).
struct PartModel {
  std::string name;
  std::vector<Eigen::Vector3d> points;   // surface samples in the model frame, m (about 2-3 mm apart)
  std::vector<Eigen::Vector3d> normals;  // outward unit normals, one per point
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // centre of mass in the model frame
  bool symmetric = false;   // rotationally symmetric about model z: scored by ADD-S, yaw reported canonical
  double diameter_m = 0.0;  // largest distance between model points (ModelDiameter)

  // Throws std::invalid_argument naming the field (points non-empty, normals of the same size and unit length,
  // diameter_m > 0).
  void Validate() const;
};

// Largest distance between two of the points (exact, O(n^2): a few thousand points take a few ms).
double ModelDiameter(const std::vector<Eigen::Vector3d>& points);

// Defaults are tuned for a part 5-12 cm across seen from 0.3-0.6 m by a ToF camera of about 450 px focal length
// (the wrist camera: ~1 mm per pixel there) with 1-2 mm depth noise. Validate throws std::invalid_argument
// naming the first bad field.
struct PartPoseConfig {
  // --- Lifting and cropping
  int depth_stride_px = 2;    // >= 1: every n-th pixel in u and v (2 px ~ 2 mm at 0.45 m, under the voxel)
  double min_depth_m = 0.15;  // > 0
  double max_depth_m = 1.0;   // > min_depth_m: the floor beyond the table and far background drop out here
  // Crop box in the frame the result is expressed in (the arm base frame); the default keeps everything.
  Eigen::Vector3d roi_min_m = Eigen::Vector3d::Constant(-1e3);
  Eigen::Vector3d roi_max_m = Eigen::Vector3d::Constant(1e3);  // > roi_min_m per axis
  double voxel_m = 0.003;  // > 0: scene and model are both downsampled to this grid

  // --- Table plane (pcl::SACSegmentation, SACMODEL_PERPENDICULAR_PLANE about up_in_frame)
  double table_distance_m = 0.004;    // > 0: RANSAC inlier distance
  double table_max_angle_rad = 0.2;   // (0, pi/2): tilt allowed between the plane's normal and up_in_frame
  int table_max_iterations = 300;     // >= 1
  int table_min_points = 300;         // >= 3 (voxels): fewer inliers than this is kNoTable
  double above_table_min_m = 0.004;   // >= 0: a point belongs to the part above this height over the plane
  double above_table_max_m = 0.2;     // > above_table_min_m: the gripper's fingers and anything taller drop out

  // --- Clusters (pcl::EuclideanClusterExtraction). Dropouts (the ToF's near-range limit cutting off a tall part's
  // top, specular holes) split a part into fragments: fragments of at least min_cluster_points / 4 are grouped with
  // those that keep the group within the largest extent below, and a group is a candidate for the part.
  double cluster_tolerance_m = 0.006;  // > 0: two voxels
  int min_cluster_points = 60;         // >= 1: of a group
  // A cluster wider than this times the model's diameter (plus two voxels) is not the part.
  double max_cluster_extent_factor = 1.3;  // > 0
  // Nor one narrower than this times the diameter (a speck of noise, a cable end).
  double min_cluster_extent_factor = 0.25;  // in [0, max_cluster_extent_factor)
  // A group the image's border cuts is not a candidate (it may belong to something larger). Candidates are tried
  // in turn, the larger first, until one gives a pose that passes the acceptance test; the best of those tried is
  // reported otherwise.
  int max_candidate_clusters = 3;  // >= 1

  // --- Features (scene normals by pcl::NormalEstimation toward the camera; pcl::FPFHEstimation)
  double normal_radius_m = 0.008;  // > 0
  double fpfh_radius_m = 0.02;     // > normal_radius_m: ~1/4 of a small part's size

  // --- Global registration (pcl::SampleConsensusPrerejective, scene cluster onto the model)
  int global_max_iterations = 5000;           // >= 1
  int global_correspondence_randomness = 5;   // >= 1: pick one of the k most similar model features
  double global_similarity_threshold = 0.85;  // [0, 1): edge-length ratio of the sample polygon
  double global_max_correspondence_m = 0.0075;  // > 0: 2.5 voxels
  double global_inlier_fraction = 0.4;        // (0, 1]: of the visible points
  // Each consensus check looks every source point up in the model: the cluster is thinned to this many (and only
  // they get an FPFH).
  int global_max_points = 500;  // >= 10

  // --- Table prior: the part rests on its base (model z along the table normal, lowest model point on the plane),
  // as the parts on the workstation do. Besides the global hypothesis (and its projection onto this prior), start
  // ICP from this many yaws about the table normal, evenly spaced, at the cluster's centre. 0: global only.
  int table_prior_yaws = 24;  // >= 0
  // Every hypothesis gets screen_icp_iterations ICP steps on the cluster thinned to screen_max_points; this many of
  // the prior's best go on (with the global one).
  int table_prior_refined = 3;    // >= 1
  int screen_icp_iterations = 5;  // >= 0
  int screen_max_points = 120;    // >= 10

  // --- Refinement (point-to-plane ICP on the model's normals, Gauss-Newton)
  double icp_max_correspondence_m = 0.01;       // > 0: first rounds
  double icp_final_correspondence_m = 0.004;    // (0, icp_max_correspondence_m]: last round
  int hypothesis_icp_iterations = 15;           // >= 1: each hypothesis, on the cluster thinned to
  int hypothesis_max_points = 300;              // >= 10 points
  int final_icp_iterations = 10;                // >= 0: the best hypothesis again, at the final distance

  // --- Scoring and acceptance
  double inlier_distance_m = 0.005;  // > 0: a scene point within this of the placed model is an inlier
  // A placed model point in front of the front-most surface measured in the 3 x 3 pixels around its projection by
  // more than this, or under the table by more than this, contradicts the image (free space). Points whose 5 x 5
  // pixels hold an invalid one (dropouts, the near-range limit, specular holes: the surface that did not return may
  // be the nearer one) or span more than free_space_edge_jump_m (a depth edge: where a pose or calibration error of
  // a pixel or two lands a correct point on the background, and flying pixels lie) are not checked.
  double free_space_margin_m = 0.008;     // > 0
  double free_space_edge_jump_m = 0.02;   // > 0: above the ToF noise's spread over 5 x 5 pixels at 0.6 m
  // score = fitness - weight * (violating share of the checked model points + share outside the image)
  double free_space_weight = 1.0;  // >= 0
  double min_fitness = 0.6;        // [0, 1]: below is kPoorFit
  double max_rmse_m = 0.003;       // > 0: above is kPoorFit
  // Of the checked model points; above is kPoorFit. Correct poses on the wrist ToF renders stay at or below 0.04.
  double max_free_space_violation = 0.08;  // [0, 1]
  // The image must be able to check the pose: below this share of the model's points projecting into it (a model
  // fitted to a cluster at the border, mostly beyond it) is kPoorFit.
  double min_in_view_share = 0.8;  // [0, 1]

  void Validate() const;
};

enum class PartPoseStatus {
  kOk,
  kNoTable,             // no plane perpendicular to up with table_min_points inliers
  kNoCluster,           // nothing above the table of the part's size
  kRegistrationFailed,  // no hypothesis (the global registration did not converge and the prior is off)
  kPoorFit,             // a pose, but below the acceptance thresholds: do not act on it
};

const char* ToString(PartPoseStatus status);

struct PartPoseResult {
  PartPoseStatus status = PartPoseStatus::kNoTable;
  std::string message;  // why it is not kOk; empty when it is
  // Pose of the model frame in the frame of X_frame_camera. For a symmetric model the rotation about model z is
  // canonical (model x as close as the axis allows to the frame's x), since the image cannot fix it.
  Eigen::Isometry3d X_frame_part = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_frame_centroid = Eigen::Vector3d::Zero();  // the model's centroid, placed
  Eigen::Vector4d table_plane = Eigen::Vector4d::Zero();  // (n, d): n.p + d = 0 for p on the table, n up
  int cloud_points = 0;    // after lifting, cropping and the voxel grid
  int cluster_points = 0;  // of the chosen cluster, with a normal (what fitness is counted on)
  int inliers = 0;         // cluster points within inlier_distance_m of the placed model
  double fitness = 0.0;    // inliers / cluster_points
  double rmse_m = 0.0;     // of the inliers
  double free_space_violation = 0.0;  // share of the checked model points contradicting the image (see the config)
  double in_view_share = 0.0;  // of the model's points (voxel grid) projecting into the image
  // Of them checked for free space: where dropouts leave a hole (a tall part's top within the ToF's near-range
  // limit, specular holes) little is, and the acceptance rests on fitness and rmse.
  double checked_share = 0.0;
  int candidates = 0;      // clusters that could be the part (tried in turn, at most max_candidate_clusters)
  int hypotheses = 0;      // refined by ICP (on the reported candidate)
  bool global_converged = false;  // SampleConsensusPrerejective found a pose
  bool from_table_prior = false;  // the chosen pose started from a table-prior hypothesis
  // Milliseconds per stage: model (preparing the model, when not given prepared), lift, table, cluster, features
  // (the scene's normals and FPFH), global, icp (screening, the hypotheses' ICP and the final round).
  std::map<std::string, double> stage_ms;

  bool ok() const { return status == PartPoseStatus::kOk; }
};

struct PartPoseScore;  // below

// The model as the estimator uses it: on the voxel grid, with FPFH features. Preparing it is most of
// the model's share of an estimate: prepare once per part and config, estimate many times. Cheap to copy (shared,
// immutable). Throws std::invalid_argument from PartModel::Validate or PartPoseConfig::Validate.
class PreparedPartModel {
 public:
  PreparedPartModel(const PartModel& model, const PartPoseConfig& config);
  const PartModel& model() const;
  double voxel_m() const;        // of the config it was prepared with
  double fpfh_radius_m() const;  // likewise
  int num_points() const;        // on the voxel grid

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  friend PartPoseResult EstimatePartPose(const cv::Mat&, const CameraIntrinsics&, const Eigen::Isometry3d&,
                                         const Eigen::Vector3d&, const PreparedPartModel&, const PartPoseConfig&,
                                         uint64_t);
  friend PartPoseScore ScorePartPose(const cv::Mat&, const CameraIntrinsics&, const Eigen::Isometry3d&,
                                     const Eigen::Vector3d&, const PreparedPartModel&, const PartPoseConfig&,
                                     const Eigen::Isometry3d&);
};

// depth: CV_32FC1 metres along the optical axis, 0 or NaN invalid (the wrist ToF camera, OpenCV optical frame).
// X_frame_camera: the camera's pose in the frame the result is expressed in (the arm base frame, by forward
// kinematics and the estimated hand-eye calibration). up_in_frame: the expected table normal (against gravity)
// in that frame, any length > 0. Deterministic for a given seed. PCL's global registration draws from
// std::rand(): the call seeds it with `seed` and holds a process-wide lock while it runs, so concurrent calls
// stay deterministic (and serialise that stage); other std::rand() users see a reseeded generator.
// Throws std::invalid_argument on a bad config or model, a depth image that is not CV_32FC1 or does not match
// the intrinsics, or a zero up vector.
PartPoseResult EstimatePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                                const PartModel& model, const PartPoseConfig& config, uint64_t seed);

// The same with a prepared model (stage_ms then has no "model" entry). Also throws std::invalid_argument if the
// model was prepared with another voxel_m or fpfh_radius_m than config's.
PartPoseResult EstimatePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                                const PreparedPartModel& model, const PartPoseConfig& config, uint64_t seed);

// The acceptance test of EstimatePartPose applied to a given pose: the same lifting, table and candidate clusters,
// then the fitness, rmse, free-space violation and view shares of X_frame_part against the candidate nearest its
// centroid, and the same thresholds. For checking that the test tells a right pose from a wrong one (turned,
// shifted), and for diagnosing a rejected estimate.
struct PartPoseScore {
  // kOk: the pose passes; kPoorFit: it does not (message says why); kNoTable / kNoCluster: nothing to score against.
  PartPoseStatus status = PartPoseStatus::kNoTable;
  std::string message;
  Eigen::Vector4d table_plane = Eigen::Vector4d::Zero();
  int cluster_points = 0;  // with a normal: the points the estimate is scored on
  int inliers = 0;
  double fitness = 0.0;
  double rmse_m = 0.0;
  double free_space_violation = 0.0;
  double in_view_share = 0.0;
  double checked_share = 0.0;
  std::vector<Eigen::Vector3d> violating_points;  // the model points (voxel grid) the image contradicts, in the frame

  bool accepted() const { return status == PartPoseStatus::kOk; }
};

// Throws std::invalid_argument as EstimatePartPose does.
PartPoseScore ScorePartPose(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                            const Eigen::Isometry3d& X_frame_camera, const Eigen::Vector3d& up_in_frame,
                            const PreparedPartModel& model, const PartPoseConfig& config,
                            const Eigen::Isometry3d& X_frame_part);

}  // namespace perception
