#include "scenarios/wheelchair_runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/differential_drive_kinematics.h"
#include "control/door_approach_controller.h"
#include "perception/box_depth.h"
#include "perception/semantic_map.h"
#include "perception/sort_tracker.h"
#include "perception/stage_timer.h"
#include "scenarios/dataset_runner.h"
#include "scenarios/report_format.h"
#include "scenarios/report_writer.h"
#include "scenarios/wheelchair_report.h"
#include "sim/depth_sensor_model.h"
#include "sim/simulated_box_detector.h"
#include "sim/simulated_tracking_odometry.h"
#include "sim/world.h"
#include "stream_seed.h"

namespace scenarios {
namespace fs = std::filesystem;
using common::PlanarPose;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

using detail::StreamSeed;

Eigen::Isometry3d SitePose(const mjData* d, int site) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d->site_xmat[9 * site + 3 * r + c];
    X.translation()[r] = d->site_xpos[3 * site + r];
  }
  return X;
}

PlanarPose PlanarOf(const Eigen::Isometry3d& X) {
  return {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
}

Eigen::Isometry3d IsometryOf(const PlanarPose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  return X;
}

// Rate-limited (v, omega) toward a target, within the chair's limits (the joystick's acceleration limiting).
struct RateLimiter {
  control::DifferentialDriveGeometry g;
  double v = 0.0, w = 0.0;
  void Step(double v_target, double w_target, double dt) {
    v_target = std::clamp(v_target, -g.max_linear_mps, g.max_linear_mps);
    w_target = std::clamp(w_target, -g.max_angular_radps, g.max_angular_radps);
    v += std::clamp(v_target - v, -g.max_linear_accel_mps2 * dt, g.max_linear_accel_mps2 * dt);
    w += std::clamp(w_target - w, -g.max_angular_accel_radps2 * dt, g.max_angular_accel_radps2 * dt);
  }
};

// The scripted operator: a person with the joystick who sees where the chair really is (as the furniture scenarios'
// operator), drives to each point (turning on the spot first when it points far off), turns to headings, waits.
class ScriptedOperator {
 public:
  explicit ScriptedOperator(const WheelchairScenarioConfig& c) : c_(c) {}
  bool done() const { return step_ >= c_.path.size(); }
  size_t step() const { return step_; }
  // Target (v, omega) for the true pose now.
  std::pair<double, double> Command(const PlanarPose& p, double t) {
    while (!done()) {
      const DriveStep& s = c_.path[step_];
      if (s.kind == DriveStep::Kind::kWait) {
        if (step_started_ < 0) step_started_ = t;
        if (t - step_started_ >= s.wait_s) {
          Next();
          continue;
        }
        return {0.0, 0.0};
      }
      if (s.kind == DriveStep::Kind::kTurnTo) {
        const double err = common::AngleDiff(s.yaw, p.yaw);
        if (std::abs(err) < 0.03) {
          Next();
          continue;
        }
        return {0.0, std::clamp(2.0 * err, -c_.drive_turn_rate_radps, c_.drive_turn_rate_radps)};
      }
      const double dx = s.x - p.x, dy = s.y - p.y, dist = std::hypot(dx, dy);
      if (dist < 0.08) {
        Next();
        continue;
      }
      const double err = common::AngleDiff(std::atan2(dy, dx), p.yaw);
      // Turn on the spot first when the point lies far off the heading; a real driver would not sweep a wide arc.
      if (turning_ || std::abs(err) > 0.6) {
        turning_ = std::abs(err) > 0.08;
        return {0.0, std::clamp(2.0 * err, -c_.drive_turn_rate_radps, c_.drive_turn_rate_radps)};
      }
      const double v = std::min(c_.drive_speed_mps, 0.6 * dist + 0.05) * std::max(0.0, std::cos(err));
      return {v, std::clamp(2.0 * err, -c_.drive_turn_rate_radps, c_.drive_turn_rate_radps)};
    }
    return {0.0, 0.0};
  }

 private:
  void Next() {
    ++step_;
    step_started_ = -1;
    turning_ = false;
  }
  const WheelchairScenarioConfig& c_;
  size_t step_ = 0;
  double step_started_ = -1;
  bool turning_ = false;
};

// A rectangle of the scene seen from above, for the report's top-down map.
nlohmann::json SceneRects(const mjModel* m, const mjData* d, int robot_body, const sim::ObjectTable& objects) {
  nlohmann::json out = nlohmann::json::array();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    int b = m->geom_bodyid[g];
    int top = b;
    while (top > 0 && m->body_parentid[top] != 0) top = m->body_parentid[top];
    if (top == robot_body) continue;
    const double* size = m->geom_size + 3 * g;
    const double* xm = d->geom_xmat + 9 * g;
    const double* xp = d->geom_xpos + 3 * g;
    // Horizontal extent of the box: project its axes on the floor; skip thin floor-like slabs (rugs, floor tiles).
    const double z_half = std::abs(xm[6]) * size[0] + std::abs(xm[7]) * size[1] + std::abs(xm[8]) * size[2];
    if (xp[2] + z_half < 0.05) continue;
    // The box axis nearest vertical is the one whose z component is largest; the other two span the rectangle.
    int up = 0;
    for (int k = 1; k < 3; ++k) {
      if (std::abs(xm[6 + k]) > std::abs(xm[6 + up])) up = k;
    }
    const int a0 = up == 0 ? 1 : 0, a1 = up == 2 ? 1 : 2;
    const double yaw = std::atan2(xm[3 + a0], xm[a0]);
    std::string cls = "other";
    if (const auto it = objects.by_geom.find(g); it != objects.by_geom.end()) {
      cls = it->second.class_name;
    } else if (const char* n = mj_id2name(m, mjOBJ_GEOM, g); n && std::string(n).find("wall") != std::string::npos) {
      cls = "wall";
    }
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    out.push_back({{"name", name ? name : ""}, {"class", cls}, {"cx", xp[0]}, {"cy", xp[1]}, {"sx", 2 * size[a0]},
                   {"sy", 2 * size[a1]}, {"yaw_deg", yaw * kRadToDeg}});
  }
  return out;
}

nlohmann::json PathJson(const std::vector<double>& t, const std::vector<PlanarPose>& p, size_t max_points = 600) {
  nlohmann::json out = nlohmann::json::array();
  const size_t step = std::max<size_t>(1, p.size() / max_points);
  for (size_t i = 0; i < p.size(); i += step) out.push_back({t[i], p[i].x, p[i].y, p[i].yaw});
  if (!p.empty() && (p.size() - 1) % step != 0) out.push_back({t.back(), p.back().x, p.back().y, p.back().yaw});
  return out;
}

}  // namespace

struct WheelchairRunner::Impl {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::OffscreenRenderer> renderer;
  std::unique_ptr<sim::SimulatedBoxDetector> detector;
  sim::ObjectTable objects;
  int camera = -1, camera_site = -1, base_site = -1, robot_body = -1;
  int wheel_qpos[2] = {-1, -1};
  int drive_actuator[2] = {-1, -1};
  PlanarPose start_nominal;
  std::map<int, int> centre_site_of_instance;  // instance id -> site <instance>_centre
  int target_instance = -1;                    // approach mode
};

WheelchairRunner::WheelchairRunner(const WheelchairScenarioConfig& config, sim::GlContext& gl)
    : impl_(std::make_unique<Impl>()), config_(config) {
  const auto& c = config_;
  sim::SceneSpec spec;
  spec.scene_file = c.scene_file;
  sim::ArticulatedSpec chair;
  chair.name = "wheelchair";
  chair.model_file = (fs::path(c.models_dir) / "robots" / (c.robot_model + ".xml")).string();
  spec.articulated.push_back(chair);
  impl_->world = std::make_unique<sim::World>(spec);
  const mjModel* m = impl_->world->model();
  auto& I = *impl_;
  I.robot_body = I.world->BodyId("wheelchair");
  I.world->FreeJointOf("wheelchair");
  auto need = [&](mjtObj type, const std::string& name, const std::string& field) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0) throw ScenarioError(c.file, field, "no '" + name + "' in the composed scene");
    return id;
  };
  I.camera = need(mjOBJ_CAMERA, "wheelchair/" + c.camera, "robot.camera");
  I.camera_site = need(mjOBJ_SITE, "wheelchair/" + c.camera_site, "robot.camera_site");
  I.base_site = need(mjOBJ_SITE, "wheelchair/" + c.base_site, "robot.base_site");
  const char* side[2] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const int j = need(mjOBJ_JOINT, std::string("wheelchair/wheel_") + side[k], "robot.model");
    I.wheel_qpos[k] = m->jnt_qposadr[j];
    I.drive_actuator[k] = need(mjOBJ_ACTUATOR, std::string("wheelchair/drive_") + side[k], "robot.model");
  }
  I.world->Forward();
  if (c.start_at_position) {
    I.start_nominal = {c.start_x, c.start_y, c.start_yaw};
  } else {
    const int start = need(mjOBJ_SITE, c.start_site, "start.site");
    I.start_nominal = {I.world->data()->site_xpos[3 * start], I.world->data()->site_xpos[3 * start + 1], c.start_yaw};
  }

  try {
    I.objects = sim::ObjectTable::FromGeomNamePrefixes(m, c.objects);
    I.detector = std::make_unique<sim::SimulatedBoxDetector>(I.objects, c.detector);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(c.file, "objects", e.what());
  }
  for (const auto& [id, name] : I.objects.instance_names) {
    I.centre_site_of_instance[id] = need(mjOBJ_SITE, name + "_centre", "objects (site " + name + "_centre)");
    if (name == c.approach.target) I.target_instance = id;
  }
  if (c.mode == WheelchairScenarioConfig::Mode::kApproach && I.target_instance < 0) {
    throw ScenarioError(c.file, "approach.target", "no detectable door named '" + c.approach.target + "' in the scene");
  }
  if (c.width > m->vis.global.offwidth || c.height > m->vis.global.offheight) {
    throw ScenarioError(c.file, "camera.width/height",
                        std::to_string(c.width) + " x " + std::to_string(c.height) + " exceeds the scene's offscreen buffer " +
                            std::to_string(m->vis.global.offwidth) + " x " + std::to_string(m->vis.global.offheight) +
                            " (<visual><global offwidth/offheight> in " + c.scene_file + ")");
  }
  I.renderer = std::make_unique<sim::OffscreenRenderer>(gl, m, c.width, c.height);
}

WheelchairRunner::~WheelchairRunner() = default;

WheelchairSeedResult WheelchairRunner::RunSeed(int seed, const WheelchairFrameHook& hook) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
  const mjModel* m = world.model();
  mjData* d = world.data();
  WheelchairSeedResult res;
  res.record.seed = seed;
  res.report = {{"seed", seed}, {"completed", false}, {"failure_reason", ""}};
  perception::StageTimer timer;

  // Start pose of this seed.
  std::mt19937_64 rng(StreamSeed(seed, 0, 1));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  PlanarPose start = I.start_nominal;
  {
    const double r = c.start_jitter_m * std::sqrt(u01(rng)), a = 2 * M_PI * u01(rng);
    start.x += r * std::cos(a);
    start.y += r * std::sin(a);
    start.yaw = common::WrapAngle(start.yaw + c.start_jitter_yaw * (2 * u01(rng) - 1));
  }
  world.Reset();
  world.SetFreeBodyPose("wheelchair", start);
  world.Forward();
  // Let the chair settle on its wheels before anything is measured.
  for (int i = 0; i < 250; ++i) {
    if (auto bad = world.Step()) {
      res.record.failure_reason = "settling on the wheels: " + *bad;
      res.report["failure_reason"] = res.record.failure_reason;
      return res;
    }
  }

  auto true_base = [&] { return PlanarOf(SitePose(d, I.base_site)); };
  // Mounting calibration of the camera on the chair (X_base_camera, optical frame): what a robot's URDF holds.
  const Eigen::Isometry3d X_base_camera = SitePose(d, I.base_site).inverse() * SitePose(d, I.camera_site);

  sim::TrackingOdometryConfig odo_cfg = c.odometry;
  odo_cfg.seed = StreamSeed(seed, 0, 2);
  sim::SimulatedTrackingOdometry t265(odo_cfg);
  sim::WheelEncoderOdometry encoders(c.encoders);
  control::DifferentialDriveGeometry geometry;
  control::DifferentialDriveOdometry wheel_odom(geometry);
  const PlanarPose true_start = true_base();
  t265.Reset(true_start);
  encoders.Reset(d->qpos[I.wheel_qpos[0]], d->qpos[I.wheel_qpos[1]]);

  sim::SimulatedBoxDetectorConfig det_cfg = c.detector;
  det_cfg.seed = StreamSeed(seed, 0, 3);
  sim::SimulatedBoxDetector detector(I.objects, det_cfg);
  perception::SortTracker sort(c.sort);
  perception::SemanticMap map(c.map);
  perception::BoxDepthConfig median_cfg = c.box_depth, centre_cfg = c.box_depth;
  perception::BoxPlaneConfig plane_cfg;
  plane_cfg.min_depth_m = c.box_depth.min_depth_m;
  plane_cfg.max_depth_m = c.box_depth.max_depth_m;
  median_cfg.method = perception::BoxDepthMethod::kMedian;
  centre_cfg.method = perception::BoxDepthMethod::kCentrePixel;

  ScriptedOperator op(c);
  RateLimiter limiter{geometry};
  control::DoorApproachController approach(c.approach.controller, geometry);
  const bool approach_mode = c.mode == WheelchairScenarioConfig::Mode::kApproach;
  int target_entry = -1;                 // semantic map entry the chair drives to
  Eigen::Vector3d first_seen_from;       // observer position when that entry was chosen
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();  // its last known mean
  bool arrived = false;
  double arrived_at = NAN;
  control::HandleReport handle;
  bool handle_reported = false;

  const double dt = world.timestep();
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(1.0 / (c.camera_rate_hz * dt))));
  const int steps_per_control = std::max(1, static_cast<int>(std::lround(1.0 / (c.control_rate_hz * dt))));
  const int total_steps = static_cast<int>(std::ceil(c.duration_s / dt));
  PlanarPose odom_now = t265.Update(true_start);
  double distance = 0.0;
  PlanarPose last_truth = true_start;
  sim::RenderedImages img;
  std::vector<perception::BoxDetection> detections;
  std::vector<perception::SortTrack> tracks;
  int frame = 0;
  std::map<int, int> placed_count;  // object id -> placements of its correct detections handed to the map
  const double t0 = world.time();
  auto now = [&] { return world.time() - t0; };
  std::string end_reason = "duration";

  try {
    for (int step = 0; step <= total_steps; ++step) {
      const bool camera_tick = step % steps_per_frame == 0;
      const bool control_tick = step % steps_per_control == 0;
      const PlanarPose truth = true_base();
      distance += std::hypot(truth.x - last_truth.x, truth.y - last_truth.y);
      last_truth = truth;
      if (camera_tick || control_tick) {
        // The tracking camera reports far faster than either loop (T265: 200 Hz): both get a current pose.
        perception::StageTimer::ScopedStage st(&timer, "odometry_simulated");
        odom_now = t265.Update(truth);
      }

      if (camera_tick) {
        {
          perception::StageTimer::ScopedStage st(&timer, "render_rgbd");
          I.renderer->RenderRgbd(d, I.camera, &img);
        }
        {
          perception::StageTimer::ScopedStage st(&timer, "render_segmentation");
          I.renderer->RenderSegmentation(d, I.camera, &img);
        }
        const perception::CameraCalibration cal = sim::CameraCalibrationOf(m, d, I.camera, c.width, c.height);
        sim::BoxDetectorGroundTruth gt;
        {
          perception::StageTimer::ScopedStage st(&timer, "detector_simulated");
          detections = detector.Detect(img.segmentation, img.depth, m, d, cal, static_cast<uint64_t>(frame), &gt);
        }
        cv::Mat depth;
        {
          perception::StageTimer::ScopedStage st(&timer, "depth_noise_simulated");
          depth = sim::ApplyDepthNoise(img.depth, c.depth_noise, cal.intrinsics.fx, StreamSeed(seed, frame, 4));
        }
        std::vector<perception::BoxDepth> median(detections.size()), centre(detections.size());
        {
          perception::StageTimer::ScopedStage st(&timer, "box_depth");
          for (size_t i = 0; i < detections.size(); ++i) median[i] = perception::MeasureBoxDepth(depth, detections[i], median_cfg);
        }
        for (size_t i = 0; i < detections.size(); ++i) centre[i] = perception::MeasureBoxDepth(depth, detections[i], centre_cfg);
        {
          perception::StageTimer::ScopedStage st(&timer, "sort");
          tracks = sort.Update(detections);
        }
        std::set<int> placed_this_frame;  // detections handed to the map this frame
        {
          perception::StageTimer::ScopedStage st(&timer, "semantic_map");
          const Eigen::Isometry3d X_odom_base = IsometryOf(odom_now);
          for (const auto& tr : tracks) {
            if (tr.detection_index < 0 || !median[tr.detection_index].ok) continue;
            const auto& det = detections[tr.detection_index];
            if (perception::BoxCutBySideBorder(det, c.width)) continue;  // its centre is not the object's
            const Eigen::Vector3d p_cam =
                perception::BoxCentreInCamera(det, median[tr.detection_index].depth_m, cal.intrinsics);
            perception::SemanticObservation obs{tr.class_name, tr.id,
                                                perception::CameraPointToOdom(X_odom_base, X_base_camera, p_cam), now(),
                                                median[tr.detection_index].depth_m};
            if (tr.class_name == "door") {
              // The door's plane, for stopping square to it (the map's position alone does not say which way it faces).
              const perception::BoxPlane plane = perception::FitBoxPlane(depth, det, cal.intrinsics, plane_cfg);
              if (plane.ok) obs.normal_odom = X_odom_base.linear() * X_base_camera.linear() * plane.normal_camera;
            }
            map.Add(obs);
            placed_this_frame.insert(tr.detection_index);
          }
        }

        // Ground truth of the frame, for scoring.
        DetectionFrame df;
        MotFrame mf;
        const Eigen::Isometry3d X_camera_world = cal.X_world_camera.inverse();
        for (const auto& cand : gt.candidates) {
          TruthBox tb;
          tb.object_id = cand.instance_id;
          tb.class_name = cand.class_name;
          tb.box = cand.visible_box;
          const int site = I.centre_site_of_instance.at(cand.instance_id);
          tb.distance_m = (X_camera_world * Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                                                            d->site_xpos[3 * site + 2])).z();
          df.truth.push_back(tb);
        }
        df.detections = detections;
        mf.truth = df.truth;
        for (const auto& tr : tracks) mf.hypotheses.push_back({tr.id, tr.class_name, tr.box});
        for (const auto& match : MatchDetections(df)) {
          if (placed_this_frame.count(match.detection)) ++placed_count[df.truth[match.truth].object_id];
          WheelchairDepthSample s;
          s.class_name = df.truth[match.truth].class_name;
          s.true_m = df.truth[match.truth].distance_m;
          s.median_m = median[match.detection].ok ? median[match.detection].depth_m : NAN;
          s.centre_m = centre[match.detection].ok ? centre[match.detection].depth_m : NAN;
          s.seed = seed;
          s.t = now();
          if (s.true_m > 0) res.depth_samples.push_back(s);
        }
        res.detection_frames.push_back(std::move(df));
        res.mot_frames.push_back(std::move(mf));
        if (hook) hook({now(), &img, &detections, &tracks});
        ++frame;

        // Approach: pick the door (once), keep its map estimate current.
        if (approach_mode) {
          const auto entries = map.Entries(now());
          const auto held = std::find_if(entries.begin(), entries.end(),
                                         [&](const perception::SemanticMapEntry& e) { return e.id == target_entry; });
          if (held != entries.end()) {
            target_position = held->position;
          } else if (target_entry >= 0) {
            // The held entry merged into an older one (or was forgotten): follow the entry now at its place, keeping
            // the approach direction it was first seen from.
            target_entry = -1;
            double nearest = c.map.cluster_radius_door_m;
            for (const auto& e : entries) {
              if (e.class_name != "door" || (e.position - target_position).norm() > nearest) continue;
              nearest = (e.position - target_position).norm();
              target_entry = e.id;
            }
          }
          if (target_entry < 0) {
            // The door the user points the chair at: the mapped door nearest the chair's heading.
            double best = 0.6;
            for (const auto& e : entries) {
              if (e.class_name != "door") continue;
              const double bearing = std::abs(common::AngleDiff(
                  std::atan2(e.position.y() - odom_now.y, e.position.x() - odom_now.x), odom_now.yaw));
              if (bearing < best) {
                best = bearing;
                target_entry = e.id;
                target_position = e.position;
                first_seen_from = Eigen::Vector3d(odom_now.x, odom_now.y, 0.0);
              }
            }
          }
        }
      }

      if (control_tick) {
        perception::StageTimer::ScopedStage st(&timer, "control");
        const auto reading = encoders.Read(d->qpos[I.wheel_qpos[0]], d->qpos[I.wheel_qpos[1]],
                                           steps_per_control * dt);
        wheel_odom.Integrate(reading.speeds, steps_per_control * dt);
        control::WheelSpeeds cmd;
        if (approach_mode) {
          control::DoorEstimate door;
          for (const auto& e : map.Entries(now())) {
            if (e.id != target_entry) continue;
            door = control::DoorFromMapEntry(e.position, first_seen_from);
            // Prefer the door plane fitted to the depth: the direction it was first seen from is off by the angle of
            // the chair's offset from the door's axis, and that error would remain at the stop pose.
            const Eigen::Vector2d n = e.normal.head<2>();
            if (e.normals >= 3 && n.norm() > 0.5) {
              door.normal_odom = n.normalized();
              if (door.normal_odom.dot(first_seen_from.head<2>() - e.position.head<2>()) < 0) door.normal_odom *= -1.0;
            }
            door.stamp = now();
          }
          const auto v = approach.Update(odom_now, door, now());
          cmd = control::DifferentialDriveInverse(geometry, v.v_mps, v.omega_radps);
          if (approach.state() == control::DoorApproachController::State::kArrived && !arrived) {
            arrived = true;
            arrived_at = now();
          }
          if (arrived && !handle_reported && now() - arrived_at >= c.approach.handle_search_s) {
            std::vector<std::pair<std::string, Eigen::Vector3d>> list;
            for (const auto& e : map.Entries(now())) list.push_back({e.class_name, e.position});
            Eigen::Vector2d door_c = Eigen::Vector2d::Zero();
            for (const auto& e : map.Entries(now())) {
              if (e.id == target_entry) door_c = e.position.head<2>();
            }
            handle = control::SelectHandle(list, door_c, c.approach.handle_max_distance_m);
            handle_reported = true;
            end_reason = "handle reported";
          }
        } else {
          const auto [v, w] = op.Command(truth, now());
          limiter.Step(v, w, steps_per_control * dt);
          cmd = control::DifferentialDriveInverse(geometry, limiter.v, limiter.w);
          if (op.done() && std::abs(limiter.v) < 1e-3 && std::abs(limiter.w) < 1e-3) end_reason = "path done";
        }
        d->ctrl[I.drive_actuator[0]] = cmd.left_radps;
        d->ctrl[I.drive_actuator[1]] = cmd.right_radps;
        res.t.push_back(now());
        res.truth.push_back(truth);
        res.t265.push_back(OdomToWorld(true_start, odom_now));
        res.wheel.push_back(OdomToWorld(true_start, wheel_odom.pose()));
      }
      if (end_reason != "duration") break;
      if (approach_mode && now() > c.approach.timeout_s + c.approach.handle_search_s) {
        end_reason = "approach timeout";
        break;
      }
      perception::StageTimer::ScopedStage st(&timer, "physics");
      if (auto bad = world.Step()) throw std::runtime_error(*bad);
    }
    res.record.completed = true;
  } catch (const std::exception& e) {
    res.record.completed = false;
    res.record.failure_reason = e.what();
  }

  // ---- Scoring of this seed.
  res.record.sim_duration_s = now();
  auto& mt = res.record.metrics;
  const double t_end = now();
  const PlanarPose true_end = true_base();
  const DriftStats t265_drift = OdometryDrift(true_start, true_end, odom_now, distance);
  const DriftStats wheel_drift = OdometryDrift(true_start, true_end, wheel_odom.pose(), distance);

  // The semantic map against the truth, in the world frame (odometry mapped with the true start).
  // An object should be in the map when the map was handed at least min_observations placements from correct
  // detections of it (confirmed tracks, within the depth limit, not cut sideways): what the map had to work with.
  // Objects the detector or SORT never delivered count in the detection and MOT figures instead.
  std::vector<MapTruthObject> truth_objects;
  for (const auto& [id, name] : I.objects.instance_names) {
    const int site = I.centre_site_of_instance.at(id);
    MapTruthObject o;
    o.name = name;
    for (const auto& [g, label] : I.objects.by_geom) {
      if (label.instance_id == id) o.class_name = label.class_name;
    }
    o.position = Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
    o.expected = placed_count[id] >= c.map.min_observations;
    truth_objects.push_back(o);
  }
  std::vector<MapEntryEstimate> estimates;
  const Eigen::Isometry3d X_world_odom = IsometryOf(true_start);
  for (const auto& e : map.Entries(t_end)) {
    estimates.push_back({e.id, e.class_name, X_world_odom * e.position, e.observations});
  }
  res.map = ScoreSemanticMap(truth_objects, estimates, {{"door", c.map_gate_door_m}, {"handle", c.map_gate_handle_m}});
  res.map_phantoms_by_class = {{"door", 0}, {"handle", 0}};
  for (int id : res.map.phantom_entry_ids) {
    for (const auto& e : estimates) {
      if (e.id == id) ++res.map_phantoms_by_class[e.class_name];
    }
  }

  nlohmann::json& rj = res.report;
  rj["seed"] = seed;
  rj["scene"] = SceneRects(m, d, I.robot_body, I.objects);
  rj["truth_path"] = PathJson(res.t, res.truth);
  rj["odom_path"] = PathJson(res.t, res.t265);
  rj["wheel_odom_path"] = PathJson(res.t, res.wheel);
  rj["map_truth"] = nlohmann::json::array();
  for (const auto& o : truth_objects) {
    rj["map_truth"].push_back({{"name", o.name}, {"class", o.class_name}, {"x", o.position.x()}, {"y", o.position.y()},
                               {"z", o.position.z()}, {"expected", o.expected}});
  }
  rj["map_entries"] = nlohmann::json::array();
  for (const auto& e : estimates) {
    nlohmann::json j = {{"id", e.id}, {"class", e.class_name}, {"x", e.position.x()}, {"y", e.position.y()},
                        {"z", e.position.z()}, {"observations", e.observations}, {"matched", nullptr}, {"error_m", nullptr}};
    for (const auto& o : res.map.objects) {
      if (o.mapped && o.entry_id == e.id) {
        j["matched"] = o.name;
        j["error_m"] = report_format::NumberOrNull(o.error_m);
      }
    }
    rj["map_entries"].push_back(j);
  }

  if (approach_mode) {
    // The true stop pose in front of the target door: its centre site, along the door's normal toward the start side.
    const int site = I.centre_site_of_instance.at(I.target_instance);
    const Eigen::Isometry3d X_door = SitePose(d, site);
    Eigen::Vector2d n = X_door.linear().col(0).head<2>().normalized();
    const Eigen::Vector2d centre = X_door.translation().head<2>();
    if (n.dot(Eigen::Vector2d(true_start.x, true_start.y) - centre) < 0) n = -n;
    const Eigen::Vector2d stop_xy = centre + c.approach.controller.stop_distance_m * n;
    const double stop_yaw = std::atan2(-n.y(), -n.x());
    const double pos_err = std::hypot(true_end.x - stop_xy.x(), true_end.y - stop_xy.y());
    const double yaw_err = std::abs(common::AngleDiff(stop_yaw, true_end.yaw));
    // The chair drove to the right door when the entry it held maps onto the target (in the world frame).
    bool right_door = false;
    for (const auto& o : res.map.objects) {
      if (o.name == c.approach.target && o.mapped && o.entry_id == target_entry) right_door = true;
    }
    const bool success = arrived && right_door && pos_err <= c.approach.controller.position_tolerance_m &&
                         yaw_err <= c.approach.controller.heading_tolerance_rad;
    // The handle reported after arrival against the target door's true handle (the nearest handle to the door).
    double handle_err = NAN;
    if (handle.found) {
      double best = INFINITY;
      Eigen::Vector3d handle_truth = Eigen::Vector3d::Constant(NAN);
      for (const auto& o : truth_objects) {
        if (o.class_name != "handle") continue;
        const double dd = (o.position.head<2>() - centre).norm();
        if (dd < best) {
          best = dd;
          handle_truth = o.position;
        }
      }
      handle_err = (X_world_odom * handle.position_odom - handle_truth).norm();
    }
    mt["approach_success_rate"] = success ? 1.0 : 0.0;
    mt["approach_position_error_mean_m"] = mt["approach_position_error_max_m"] = pos_err;
    mt["approach_heading_error_mean_deg"] = mt["approach_heading_error_max_deg"] = yaw_err * kRadToDeg;
    mt["approach_time_mean_s"] = arrived ? arrived_at : NAN;
    mt["handle_found_rate"] = handle.found ? 1.0 : 0.0;
    mt["handle_error_mean_m"] = mt["handle_error_max_m"] = handle_err;
    rj["approach"] = {{"target", c.approach.target},
                      {"success", success},
                      {"right_door", right_door},
                      {"stop_pose", {stop_xy.x(), stop_xy.y(), stop_yaw}},
                      {"final_pose", {true_end.x, true_end.y, true_end.yaw}},
                      {"position_error_m", pos_err},
                      {"heading_error_deg", yaw_err * kRadToDeg},
                      {"time_to_arrive_s", report_format::NumberOrNull(arrived ? arrived_at : NAN)},
                      {"handle_found", handle.found},
                      {"handle_error_m", report_format::NumberOrNull(handle_err)},
                      {"state", approach.StateName()}};
  }

  for (const auto& [k, v] : PoolWheelchairMetrics(c, {&res})) {
    if (!mt.count(k)) mt[k] = v;
  }
  mt["t265_drift_pct_max"] = t265_drift.position_error_pct;
  mt["t265_drift_m_max"] = t265_drift.position_error_m;
  mt["t265_yaw_drift_deg_max"] = std::abs(t265_drift.yaw_error_deg);
  mt["wheel_drift_pct_max"] = wheel_drift.position_error_pct;
  mt["wheel_drift_m_max"] = wheel_drift.position_error_m;
  mt["wheel_yaw_drift_deg_max"] = std::abs(wheel_drift.yaw_error_deg);
  mt["distance_m_mean"] = distance;
  mt["frames"] = frame;
  mt["completed_rate"] = res.record.completed ? 1.0 : 0.0;
  res.record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  mt["real_time_factor"] = res.record.sim_duration_s / std::max(1e-9, res.record.wall_s);
  for (const auto& [stage, s] : timer.Stats()) {
    res.record.timings.push_back({stage, s.count, s.mean_ms, s.p95_ms, s.max_ms});
  }
  rj["completed"] = res.record.completed;
  rj["failure_reason"] = res.record.failure_reason;
  rj["end_reason"] = end_reason;
  rj["wall_s"] = res.record.wall_s;
  rj["sim_duration_s"] = res.record.sim_duration_s;
  rj["metrics"] = report_format::MetricsToJson(mt);
  return res;
}

namespace {

// CLEAR MOT and IDF1 per seed (identities must not chain across seeds), pooled as py-motmetrics' OVERALL.
MotStats PooledMot(const std::vector<const WheelchairSeedResult*>& seeds, const std::string& class_filter) {
  std::vector<MotStats> per_seed;
  for (const auto* s : seeds) per_seed.push_back(ScoreMot(s->mot_frames, 0.5, class_filter));
  return PoolMotStats(per_seed);
}

}  // namespace

std::map<std::string, double> PoolWheelchairMetrics(const WheelchairScenarioConfig& config,
                                                    const std::vector<const WheelchairSeedResult*>& seeds) {
  (void)config;
  std::map<std::string, double> out;
  std::vector<DetectionFrame> frames;
  std::vector<MotFrame> mot;
  std::vector<DepthSample> median_all, centre_all;
  std::map<std::string, std::vector<DepthSample>> median_cls, centre_cls;
  for (const auto* s : seeds) {
    frames.insert(frames.end(), s->detection_frames.begin(), s->detection_frames.end());
    for (const auto& d : s->depth_samples) {
      if (std::isfinite(d.median_m)) {
        median_all.push_back({d.class_name, d.true_m, d.median_m});
        median_cls[d.class_name].push_back(median_all.back());
      }
      if (std::isfinite(d.centre_m)) {
        centre_all.push_back({d.class_name, d.true_m, d.centre_m});
        centre_cls[d.class_name].push_back(centre_all.back());
      }
    }
  }
  for (const auto& [cls, st] : ScoreDetections(frames)) {
    out[cls + "_precision"] = st.precision;
    out[cls + "_recall"] = st.recall;
    out[cls + "_iou_mean"] = st.iou_mean;
    out[cls + "_iou_median"] = st.iou_median;
    out[cls + "_iou_std"] = st.iou_std;
    out[cls + "_share_iou_above_half"] = st.share_best_iou_above_half;
    out[cls + "_detections"] = st.detections;
  }
  auto put_depth = [&](const std::string& prefix, const DepthErrorStats& s, bool full) {
    out[prefix + "depth_median_cm"] = s.median_cm;
    out[prefix + "depth_mean_cm"] = s.mean_cm;
    if (full) {
      out[prefix + "depth_std_cm"] = s.std_cm;
      out[prefix + "depth_median_pct"] = s.median_pct;
      out[prefix + "depth_mean_pct"] = s.mean_pct;
      out[prefix + "depth_std_pct"] = s.std_pct;
    }
  };
  const DepthErrorStats all = SummariseDepthErrors(median_all);
  put_depth("", all, true);
  out["depth_samples"] = all.n;
  out["depth_mean_distance_m"] = all.mean_true_m;
  const DepthErrorStats centre = SummariseDepthErrors(centre_all);
  out["centre_depth_median_cm"] = centre.median_cm;
  out["centre_depth_mean_cm"] = centre.mean_cm;
  out["centre_depth_median_pct"] = centre.median_pct;
  out["centre_depth_mean_pct"] = centre.mean_pct;
  for (const char* cls : {"door", "handle"}) {
    put_depth(std::string(cls) + "_", SummariseDepthErrors(median_cls[cls]), true);
    const DepthErrorStats cc = SummariseDepthErrors(centre_cls[cls]);
    out[std::string(cls) + "_centre_depth_median_cm"] = cc.median_cm;
    out[std::string(cls) + "_centre_depth_mean_cm"] = cc.mean_cm;
  }

  for (const std::string cls : {"", "door", "handle"}) {
    const MotStats sum = PooledMot(seeds, cls);
    const std::string p = cls.empty() ? "" : cls + "_";
    out[p + "mota"] = sum.mota;
    out[p + "id_switches"] = sum.id_switches;
    out[p + "fragmentations"] = sum.fragmentations;
    out[p + "idf1"] = sum.idf1;
    if (cls.empty()) out["motp_iou"] = sum.motp_iou;
    if (cls.empty()) out["motp_iou_distance"] = sum.motp_iou_distance;
  }

  int expected = 0, missed = 0, phantoms = 0;
  std::map<std::string, int> phantoms_by_class = {{"door", 0}, {"handle", 0}};
  std::map<std::string, std::vector<double>> map_err, map_herr;
  for (const auto* s : seeds) {
    expected += s->map.expected;
    missed += s->map.missed;
    phantoms += s->map.phantoms;
    for (const auto& [cls, n] : s->map_phantoms_by_class) phantoms_by_class[cls] += n;
    for (const auto& o : s->map.objects) {
      if (o.mapped) {
        map_err[o.class_name].push_back(o.error_m);
        map_herr[o.class_name].push_back(o.horizontal_error_m);
      }
    }
  }
  out["map_expected"] = expected;
  out["map_missed"] = missed;
  out["map_phantoms"] = phantoms;
  for (const auto& [cls, n] : phantoms_by_class) out[cls + "_map_phantoms"] = n;
  for (const char* cls : {"door", "handle"}) {
    for (const auto& [suffix, errors] : {std::pair<std::string, std::vector<double>*>{"map_error", &map_err[cls]},
                                         {"map_horizontal_error", &map_herr[cls]}}) {
      double mean = NAN, mx = NAN;
      if (!errors->empty()) {
        mean = 0;
        mx = 0;
        for (double e : *errors) {
          mean += e / errors->size();
          mx = std::max(mx, e);
        }
      }
      out[std::string(cls) + "_" + suffix + "_mean_m"] = mean;
      out[std::string(cls) + "_" + suffix + "_max_m"] = mx;
    }
  }

  // Per-seed scalars: rates and means average, maxima take the maximum.
  if (seeds.size() > 1 || (seeds.size() == 1 && !seeds[0]->record.metrics.empty())) {
    std::map<std::string, std::vector<double>> per;
    for (const auto* s : seeds) {
      for (const auto& [k, v] : s->record.metrics) per[k].push_back(v);
    }
    for (const char* k : {"approach_success_rate", "approach_position_error_mean_m", "approach_position_error_max_m",
                          "approach_heading_error_mean_deg", "approach_heading_error_max_deg", "approach_time_mean_s",
                          "handle_found_rate", "handle_error_mean_m", "handle_error_max_m", "t265_drift_pct_max",
                          "t265_drift_m_max", "t265_yaw_drift_deg_max", "wheel_drift_pct_max", "wheel_drift_m_max",
                          "wheel_yaw_drift_deg_max", "distance_m_mean", "frames", "real_time_factor", "completed_rate"}) {
      const auto it = per.find(k);
      if (it == per.end() || it->second.empty()) continue;
      const std::string key = k;
      const bool is_max = key.find("_max") != std::string::npos;
      const bool is_sum = key == "frames";
      double acc = is_max ? -INFINITY : 0.0;
      int n = 0;
      for (double v : it->second) {
        if (!std::isfinite(v)) continue;
        acc = is_max ? std::max(acc, v) : acc + v;
        ++n;
      }
      // A rate counts the seeds without a value (an approach that never arrived) as failures, not as missing.
      const bool is_rate = key.find("_rate") != std::string::npos;
      if (is_rate) {
        out[k] = acc / it->second.size();
      } else {
        out[k] = n == 0 ? NAN : (is_max || is_sum ? acc : acc / n);
      }
    }
  }
  return out;
}

namespace {

nlohmann::json StatsJson(const DepthErrorStats& s) {
  using report_format::NumberOrNull;
  return {{"n", s.n}, {"median_cm", NumberOrNull(s.median_cm)}, {"mean_cm", NumberOrNull(s.mean_cm)},
          {"std_cm", NumberOrNull(s.std_cm)}, {"median_pct", NumberOrNull(s.median_pct)},
          {"mean_pct", NumberOrNull(s.mean_pct)}, {"std_pct", NumberOrNull(s.std_pct)},
          {"mean_true_m", NumberOrNull(s.mean_true_m)}, {"signed_mean_cm", NumberOrNull(s.signed_mean_cm)}};
}

// Saves every k-th frame with the detections (thin) and the confirmed tracks (thick, with ids) drawn.
WheelchairFrameHook FrameWriter(const fs::path& dir, int every) {
  return [dir, every, n = 0](const WheelchairFrameView& f) mutable {
    if (n++ % every != 0) return;
    cv::Mat bgr;
    cv::cvtColor(f.images->rgb, bgr, cv::COLOR_RGB2BGR);
    for (const auto& d : *f.detections) {
      const cv::Scalar col = d.class_name == "door" ? cv::Scalar(255, 160, 0) : cv::Scalar(0, 200, 255);
      cv::rectangle(bgr, cv::Rect2d(d.x, d.y, d.width, d.height), col, 1);
    }
    for (const auto& t : *f.tracks) {
      const cv::Scalar col = t.class_name == "door" ? cv::Scalar(255, 80, 0) : cv::Scalar(0, 120, 255);
      cv::rectangle(bgr, cv::Rect2d(t.box.x, t.box.y, t.box.width, t.box.height), col, 2);
      cv::putText(bgr, t.class_name + " " + std::to_string(t.id), cv::Point2d(t.box.x + 2, t.box.y + 14),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv::LINE_AA);
    }
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06.2f.png", f.t);
    cv::imwrite((dir / name).string(), bgr);
  };
}

struct ReferenceFigure {
  const char* quantity;
  double reference;
  const char* metric;
  const char* unit;
};

// Ref 001, Table 1 (detection), Table 2 (depth on 960 detections at 3.75 m mean distance).
constexpr ReferenceFigure kReference[] = {
    {"door precision", 0.90, "door_precision", ""},
    {"door recall", 0.80, "door_recall", ""},
    {"door IoU mean", 0.89, "door_iou_mean", ""},
    {"door IoU median", 0.89, "door_iou_median", ""},
    {"door IoU std", 0.05, "door_iou_std", ""},
    {"door IoUs above 0.5", 0.89, "door_share_iou_above_half", ""},
    {"handle precision", 0.85, "handle_precision", ""},
    {"handle recall", 0.29, "handle_recall", ""},
    {"depth error median", 15.6, "depth_median_cm", "cm"},
    {"depth error mean", 18.1, "depth_mean_cm", "cm"},
    {"depth error std", 13.5, "depth_std_cm", "cm"},
    {"depth error median", 3.2, "depth_median_pct", "%"},
    {"depth error mean", 3.8, "depth_mean_pct", "%"},
    {"depth error std", 2.6, "depth_std_pct", "%"},
    {"mean distance of the depth samples", 3.75, "depth_mean_distance_m", "m"},
};

}  // namespace

ScenarioSummary RunWheelchairScenario(const WheelchairScenarioConfig& c, WheelchairRunner& runner, int seeds,
                                      const std::string& out_dir, int save_frames_every) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out(out_dir), partial = out_dir + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "trajectories");
  std::vector<WheelchairSeedResult> results;
  std::vector<RunRecord> runs;
  for (int i = 0; i < seeds; ++i) {
    const int seed = i + 1;
    WheelchairFrameHook hook;
    if (i == 0 && save_frames_every > 0) {
      fs::create_directories(partial / "frames");
      hook = FrameWriter(partial / "frames", save_frames_every);
    }
    WheelchairSeedResult r;
    try {
      r = runner.RunSeed(seed, hook);
    } catch (const std::exception& e) {
      r = WheelchairSeedResult{};
      r.record.seed = seed;
      r.record.failure_reason = e.what();
      r.report = {{"seed", seed}, {"completed", false}, {"failure_reason", e.what()}};
    }
    AppendRunJsonl((partial / "runs.jsonl").string(), r.record);
    const std::string base = (partial / "trajectories" / ("seed" + std::to_string(seed))).string();
    WriteTumTrajectory(base + "_truth.tum", r.t, r.truth);
    WriteTumTrajectory(base + "_t265.tum", r.t, r.t265);
    WriteTumTrajectory(base + "_wheel_odometry.tum", r.t, r.wheel);
    auto metric = [&](const char* k) { return r.record.metrics.count(k) ? r.record.metrics.at(k) : NAN; };
    spdlog::info("[{}] seed {}/{} {}  door P {:.2f} R {:.2f}  handle P {:.2f} R {:.2f}  depth median {:.1f} cm  "
                 "map missed {} phantom {}{}  t265 drift {:.2f} %  {:.1f} s",
                 c.name, seed, seeds, r.record.completed ? "done" : "FAILED: " + r.record.failure_reason,
                 metric("door_precision"), metric("door_recall"), metric("handle_precision"), metric("handle_recall"),
                 metric("depth_median_cm"), metric("map_missed"), metric("map_phantoms"),
                 r.record.metrics.count("approach_success_rate")
                     ? fmt::format("  approach {} ({:.3f} m, {:.1f} deg)",
                                   metric("approach_success_rate") > 0 ? "arrived" : "FAILED",
                                   metric("approach_position_error_max_m"), metric("approach_heading_error_max_deg"))
                     : std::string(),
                 metric("t265_drift_pct_max"), r.record.wall_s);
    runs.push_back(r.record);
    results.push_back(std::move(r));
  }

  std::vector<const WheelchairSeedResult*> ptrs;
  for (const auto& r : results) ptrs.push_back(&r);
  ScenarioSummary summary;
  summary.scenario_name = c.name;
  summary.scenario_file = c.file;
  for (const auto& r : runs) summary.seeds.push_back(r.seed);
  summary.metrics = PoolWheelchairMetrics(c, ptrs);
  summary.criteria = EvaluateCriteria(c.criteria, summary.metrics);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.passed = std::all_of(runs.begin(), runs.end(), [](const RunRecord& r) { return r.completed; }) &&
                   std::all_of(summary.criteria.begin(), summary.criteria.end(), [](const Criterion& k) { return k.passed; });

  // wheelchair.json: everything the report page shows.
  using report_format::NumberOrNull;
  nlohmann::json j;
  j["scenario"] = c.name;
  j["scenario_file"] = c.file;
  j["description"] = c.description;
  j["passed"] = summary.passed;
  j["wall_s"] = summary.wall_s;
  j["mode"] = c.mode == WheelchairScenarioConfig::Mode::kApproach ? "approach" : "scripted";
  j["criteria"] = nlohmann::json::array();
  for (const auto& k : summary.criteria) {
    j["criteria"].push_back({{"name", k.name}, {"metric", k.metric}, {"op", k.op}, {"threshold", k.threshold},
                             {"value", NumberOrNull(k.value)}, {"passed", k.passed}, {"reference", k.reference}});
  }
  j["metrics"] = report_format::MetricsToJson(summary.metrics);
  j["reference_table"] = nlohmann::json::array();
  for (const auto& r : kReference) {
    const auto it = summary.metrics.find(r.metric);
    j["reference_table"].push_back({{"quantity", r.quantity}, {"reference", r.reference}, {"metric", r.metric},
                                    {"measured", NumberOrNull(it == summary.metrics.end() ? NAN : it->second)},
                                    {"unit", r.unit}});
  }
  std::vector<DetectionFrame> frames;
  for (const auto& r : results) frames.insert(frames.end(), r.detection_frames.begin(), r.detection_frames.end());
  j["detection"] = nlohmann::json::object();
  for (const auto& [cls, st] : ScoreDetections(frames)) {
    j["detection"][cls] = {{"detections", st.detections}, {"truths", st.truths}, {"tp", st.tp}, {"fp", st.fp},
                           {"fn", st.fn}, {"precision", NumberOrNull(st.precision)}, {"recall", NumberOrNull(st.recall)},
                           {"iou_mean", NumberOrNull(st.iou_mean)}, {"iou_median", NumberOrNull(st.iou_median)},
                           {"iou_std", NumberOrNull(st.iou_std)},
                           {"share_best_iou_above_half", NumberOrNull(st.share_best_iou_above_half)},
                           {"matched_ious", st.matched_ious}};
  }
  // Depth: both methods on the same detections.
  std::map<std::string, std::map<std::string, std::vector<DepthSample>>> by;  // method -> class ("all") -> samples
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& r : results) {
    for (const auto& s : r.depth_samples) {
      for (const auto& [method, v] : {std::pair<std::string, double>{"median", s.median_m}, {"centre_pixel", s.centre_m}}) {
        if (!std::isfinite(v)) continue;
        by[method]["all"].push_back({s.class_name, s.true_m, v});
        by[method][s.class_name].push_back({s.class_name, s.true_m, v});
      }
      samples.push_back({{"class", s.class_name}, {"true_m", s.true_m}, {"median_m", NumberOrNull(s.median_m)},
                         {"centre_m", NumberOrNull(s.centre_m)}, {"seed", s.seed}, {"t", s.t}});
    }
  }
  nlohmann::json depth;
  depth["bands"] = nlohmann::json::array();
  for (const auto& [method, classes] : by) {
    for (const auto& [cls, v] : classes) {
      depth["methods"][method][cls] = StatsJson(SummariseDepthErrors(v));
      for (const auto& [band, st] : DepthErrorsByBand(v, c.depth_bands_m)) {
        nlohmann::json b = StatsJson(st);
        b["band"] = band;
        b["class"] = cls;
        b["method"] = method;
        depth["bands"].push_back(b);
      }
    }
    nlohmann::json line = nlohmann::json::array();
    for (const auto& [x, y] : SlidingRelativeError(classes.count("all") ? classes.at("all") : std::vector<DepthSample>{}, 5)) {
      line.push_back({x, y});
    }
    depth["sliding"][method] = line;
  }
  // Cap the samples the page plots (the JSON keeps the statistics of all).
  if (samples.size() > 6000) {
    nlohmann::json kept = nlohmann::json::array();
    const size_t step = samples.size() / 6000 + 1;
    for (size_t i = 0; i < samples.size(); i += step) kept.push_back(samples[i]);
    samples = kept;
  }
  depth["samples"] = samples;
  j["depth"] = depth;
  for (const std::string cls : {"all", "door", "handle"}) {
    const MotStats sum = PooledMot(ptrs, cls == "all" ? "" : cls);
    j["mot"][cls] = {{"frames", sum.frames}, {"truths", sum.truths}, {"matches", sum.matches},
                     {"false_positives", sum.false_positives}, {"misses", sum.misses}, {"id_switches", sum.id_switches},
                     {"fragmentations", sum.fragmentations}, {"mota", NumberOrNull(sum.mota)},
                     {"motp_iou", NumberOrNull(sum.motp_iou)},
                     {"truth_objects", sum.truth_objects}, {"track_ids", sum.track_ids},
                     {"mostly_tracked", sum.mostly_tracked}, {"mostly_lost", sum.mostly_lost},
                     {"partially_tracked", sum.partially_tracked}, {"predictions", sum.predictions},
                     {"motp_iou_distance", NumberOrNull(sum.motp_iou_distance)}, {"idtp", sum.idtp},
                     {"idfp", sum.idfp}, {"idfn", sum.idfn}, {"idp", NumberOrNull(sum.idp)},
                     {"idr", NumberOrNull(sum.idr)}, {"idf1", NumberOrNull(sum.idf1)}};
  }
  j["seeds"] = nlohmann::json::array();
  for (const auto& r : results) j["seeds"].push_back(r.report);

  report_format::WriteFileAtomically((partial / "wheelchair.json").string(), j.dump(1));
  WriteWheelchairReportHtml((partial / "report.html").string(), j);
  WriteSummaryJson((partial / "summary.json").string(), summary);
  WriteJUnit((partial / "junit.xml").string(), summary, runs);
  fs::remove_all(out);
  fs::rename(partial, out);
  return summary;
}

}  // namespace scenarios
