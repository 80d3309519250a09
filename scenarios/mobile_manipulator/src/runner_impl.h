// Private to the mobile-manipulator runner: its state (the composed world, renderers, the robot's drawings) shared by
// runner.cc (docking, navigation) and fetch_part.cc (the skills of the whole operation).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/occupancy_grid.h"
#include "common/planar_pose.h"
#include "control/occupancy_grid_io.h"
#include "control/swerve_kinematics.h"
#include "perception/aruco_marker_pose.h"
#include "scenarios/core/stream_seed.h"
#include "scenarios/mobile_manipulator/runner.h"
#include "perception/depth_obstacle_points.h"
#include "perception/part_pose_estimator.h"
#include "sim/frame_hash.h"
#include "sim/instance_geometry.h"
#include "sim/specular_depth_model.h"
#include "sim/offscreen_renderer.h"
#include "sim/simulated_laser.h"
#include "sim/simulated_swerve_drive.h"
#include "sim/world.h"

namespace scenarios {
namespace detail_mm {

using common::PlanarPose;
using detail::StreamSeed;

inline PlanarPose PlanarOf(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d x = X.linear().col(0);
  return {X.translation().x(), X.translation().y(), std::atan2(x.y(), x.x())};
}

// `p` expressed in the frame of `frame` (both planar, world).
inline PlanarPose Relative(const PlanarPose& frame, const PlanarPose& p) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  const double dx = p.x - frame.x, dy = p.y - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy, common::AngleDiff(p.yaw, frame.yaw)};
}

// The base's footprint in its frame from the robot's primitives as they stand: those reaching below 0.6 m (the arms
// above are left out). Throws sim::SceneError for a geom without ground-truth geometry. (unmapped_obstacles.cc)
Eigen::AlignedBox2d BaseFootprint(const sim::World& world, const std::string& robot, int base_site);

}  // namespace detail_mm
using namespace detail_mm;

struct MobileManipulatorRunner::Impl {
  // The seed's first rendered frames, whichever camera rendered them (runs.jsonl's frames_hash).
  sim::FrameHash frames;
  void HashFrame(const cv::Mat& image) {
    if (!frames.Wants()) return;
    frames.Add(image);
    frames.EndFrame();
  }
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  std::unique_ptr<sim::SimulatedSwerveDrive> drive;
  std::unique_ptr<perception::ArucoMarkerPoseEstimator> aruco;
  std::unique_ptr<control::SwerveKinematics> kinematics;
  std::string robot;
  int camera = -1, base_site = -1, marker_site = -1, dock_site = -1;
  Eigen::Isometry3d X_world_marker = Eigen::Isometry3d::Identity();
  PlanarPose docked;
  // The docking camera's optical frame in the base frame as the model mounts it (the robot's drawings).
  Eigen::Isometry3d X_base_camera_nominal = Eigen::Isometry3d::Identity();
  std::vector<int> robot_geoms;
  std::vector<int> floor;  // the geoms the wheels may touch

  // Contacts of the robot with anything but the floor: a collision.
  int Collisions() const { return world->ContactsAgainst(robot_geoms, floor); }

  // Task nav_dock.
  common::OccupancyGrid recorded_map, planning_map;
  control::CostMap costmap;
  std::vector<std::unique_ptr<sim::SimulatedLaser>> lasers;
  std::vector<PlanarPose> X_base_laser;  // the lasers' mountings on the base (the robot's drawings)
  std::vector<int> start_cells;          // costmap cells a seed may start on
  // Unmapped obstacles (nav_dock, fetch_part): one instance per model, parked below the floor unless placed; the
  // torso D435 that sees them, its mounting on the base from the drawings.
  struct ObstacleInstance {
    std::string model, instance;
    Eigen::AlignedBox2d footprint;  // in the obstacle's frame
    Eigen::Isometry3d X_world = Eigen::Isometry3d::Identity();  // where it stands now (parked or placed)
  };
  std::vector<ObstacleInstance> obstacle_instances;
  // Mocap poses return to the model's defaults on every reset: put the obstacles back where this seed has them.
  void ApplyObstaclePoses() {
    for (const auto& o : obstacle_instances) world->SetStaticPose(o.instance, o.X_world);
  }
  std::vector<MobileManipulatorSeedResult::PlacedObstacle> placed;  // this seed's
  Eigen::AlignedBox2d robot_footprint;  // base frame, from the model's geoms at rest
  int obstacle_camera = -1;
  std::unique_ptr<sim::OffscreenRenderer> obstacle_renderer;
  perception::CameraIntrinsics obstacle_intrinsics;
  Eigen::Isometry3d X_base_obstacle_camera = Eigen::Isometry3d::Identity();
  perception::DepthObstacleConfig obstacle_detection;  // the config's, with the footprint and floor height filled in

  // Task hand_eye_calibration: the wrist camera's renderer.
  std::unique_ptr<sim::OffscreenRenderer> wrist_renderer;

  // Task fetch_part.
  struct PartInstance {
    std::string instance;
    int body = -1;
    std::vector<int> geoms;
    Eigen::Vector3d com_part = Eigen::Vector3d::Zero();  // centre of mass in the part frame
    std::shared_ptr<sim::InstanceGeometry> geometry;     // exact primitives (the CAD model)
    perception::PartModel model;                          // what the estimate skill matches against
    std::shared_ptr<perception::PreparedPartModel> prepared;  // its features for the configured estimator
  };
  sim::SpecularSurfaceTable specular;  // per geom: the reflective materials of the model
  std::vector<PartInstance> parts;
  Eigen::Isometry3d X_world_table = Eigen::Isometry3d::Identity();
  PlanarPose start_pose;
  Eigen::Isometry3d X_base_armbase = Eigen::Isometry3d::Identity();  // the arm's DH base in the docked base frame
  Eigen::Isometry3d X_world_armbase_docked = Eigen::Isometry3d::Identity();
  Eigen::Vector3d look_at_base = Eigen::Vector3d::Zero();  // the taught part area, docked base frame
  int wrist_camera = -1, tcp_site = -1;
  std::vector<int> finger_joints, finger_actuators, finger_geoms;
  std::unique_ptr<sim::OffscreenRenderer> fetch_renderer;  // when its size differs from the calibration's
  void SetTorso(double lift_m, double rotate_rad);
  // The active part at X_table_part on the table, the others parked out of sight.
  void PlaceParts(int active, const Eigen::Isometry3d& X_table_part);

  PlanarPose TrueBase() const { return PlanarOf(world->SitePose(base_site)); }

  // The base pose that puts the docking camera at `distance` from the marker on the ray at `angle` from the marker's
  // normal, looking at the marker.
  PlanarPose FacingMarker(double angle, double distance) const {
    const Eigen::Vector3d m = X_world_marker.translation();
    Eigen::Vector2d normal = X_world_marker.linear().col(2).head<2>();
    normal.normalize();
    const Eigen::Vector2d ray = Eigen::Rotation2Dd(angle) * normal;
    const Eigen::Vector2d cam = m.head<2>() + distance * ray;
    const Eigen::Vector3d axis = X_base_camera_nominal.linear().col(2);  // optical axis in the base frame
    const double yaw = std::atan2(-ray.y(), -ray.x()) - std::atan2(axis.y(), axis.x());
    const Eigen::Vector2d base = cam - Eigen::Rotation2Dd(yaw) * X_base_camera_nominal.translation().head<2>();
    return {base.x(), base.y(), common::WrapAngle(yaw)};
  }

  // Places the robot at rest at `pose`, wheels straight, and lets it settle on its wheels.
  std::optional<std::string> Place(const PlanarPose& pose) {
    world->Reset();
    ApplyObstaclePoses();
    world->SetFreeBodyPose(robot, pose);
    world->Forward();
    drive->Command(*world, control::SwerveCommand{});
    for (int i = 0; i < 150; ++i) {
      if (auto bad = world->Step()) return "settling on the wheels: " + *bad;
    }
    return std::nullopt;
  }
};

}  // namespace scenarios
