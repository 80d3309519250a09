#include "scenarios/wheelchair/runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/differential_drive_kinematics.h"
#include "control/door_approach_controller.h"
#include "control/door_target_selector.h"
#include "perception/box_placement.h"
#include "scenarios/core/lockstep.h"
#include "scenarios/core/stated_calibration.h"
#include "perception/box_depth.h"
#include "perception/semantic_map.h"
#include "perception/sort_tracker.h"
#include "perception/stage_timer.h"
#include "scenarios/reporting/format.h"
#include "sim/depth_sensor_model.h"
#include "sim/frame_hash.h"
#include "sim/scene_top_view.h"
#include "sim/simulated_box_detector.h"
#include "sim/simulated_differential_drive.h"
#include "sim/simulated_tracking_odometry.h"
#include "sim/world.h"
#include "scenarios/core/stream_seed.h"

namespace scenarios {
namespace fs = std::filesystem;
using common::PlanarPose;

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

using detail::StreamSeed;

PlanarPose PlanarOf(const Eigen::Isometry3d& X) {
  return {X.translation().x(), X.translation().y(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))};
}

Eigen::Isometry3d IsometryOf(const PlanarPose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  return X;
}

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

// The semantic map's entries as control/ takes them.
std::vector<control::MapLandmark> Landmarks(const std::vector<perception::SemanticMapEntry>& entries) {
  std::vector<control::MapLandmark> out;
  for (const auto& e : entries) out.push_back({e.id, e.class_name, e.position, e.normal, e.normals});
  return out;
}

// The scene seen from above (sim::TopViewBoxes), classed for the report's top-down map.
nlohmann::json SceneRects(const sim::World& world, int robot_body, const sim::ObjectTable& objects) {
  nlohmann::json out = nlohmann::json::array();
  for (const sim::TopViewBox& b : sim::TopViewBoxes(world, robot_body)) {
    std::string cls = "other";
    if (const auto it = objects.by_geom.find(b.geom); it != objects.by_geom.end()) {
      cls = it->second.class_name;
    } else if (b.name.find("wall") != std::string::npos) {
      cls = "wall";
    }
    out.push_back({{"name", b.name}, {"class", cls}, {"cx", b.cx}, {"cy", b.cy}, {"sx", b.sx}, {"sy", b.sy},
                   {"yaw_deg", b.yaw_rad * kRadToDeg}});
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
  std::unique_ptr<sim::SimulatedDifferentialDrive> drive;
  int camera = -1, camera_site = -1, base_site = -1, robot_body = -1;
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
  auto& I = *impl_;
  sim::World& world = *I.world;
  I.robot_body = world.BodyId("wheelchair");
  world.FreeJointOf("wheelchair");
  auto need = [&](int id, const std::string& name, const std::string& field) {
    if (id < 0) throw ScenarioError(c.file, field, "no '" + name + "' in the composed scene");
    return id;
  };
  I.camera = need(world.FindCamera("wheelchair/" + c.camera), "wheelchair/" + c.camera, "robot.camera");
  I.camera_site = need(world.FindSite("wheelchair/" + c.camera_site), "wheelchair/" + c.camera_site, "robot.camera_site");
  I.base_site = need(world.FindSite("wheelchair/" + c.base_site), "wheelchair/" + c.base_site, "robot.base_site");
  try {
    I.drive = std::make_unique<sim::SimulatedDifferentialDrive>(world, "wheelchair");
  } catch (const sim::SceneError& e) {
    throw ScenarioError(c.file, "robot.model", e.what());
  }
  world.Forward();
  if (c.start_at_position) {
    I.start_nominal = {c.start_x, c.start_y, c.start_yaw};
  } else {
    const Eigen::Vector3d p = world.SitePosition(need(world.FindSite(c.start_site), c.start_site, "start.site"));
    I.start_nominal = {p.x(), p.y(), c.start_yaw};
  }

  try {
    I.objects = sim::ObjectTable::FromGeomNamePrefixes(world, c.objects);
    I.detector = std::make_unique<sim::SimulatedBoxDetector>(I.objects, c.detector);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(c.file, "objects", e.what());
  }
  for (const auto& [id, name] : I.objects.instance_names) {
    I.centre_site_of_instance[id] = need(world.FindSite(name + "_centre"), name + "_centre", "objects (site " + name + "_centre)");
    if (name == c.approach.target) I.target_instance = id;
  }
  if (c.mode == WheelchairScenarioConfig::Mode::kApproach && I.target_instance < 0) {
    throw ScenarioError(c.file, "approach.target", "no detectable door named '" + c.approach.target + "' in the scene");
  }
  if (c.width > world.offscreen_width() || c.height > world.offscreen_height()) {
    throw ScenarioError(c.file, "camera.width/height",
                        std::to_string(c.width) + " x " + std::to_string(c.height) + " exceeds the scene's offscreen buffer " +
                            std::to_string(world.offscreen_width()) + " x " + std::to_string(world.offscreen_height()) +
                            " (<visual><global offwidth/offheight> in " + c.scene_file + ")");
  }
  I.renderer = std::make_unique<sim::OffscreenRenderer>(gl, world.model(), c.width, c.height,
                                                           sim::RendererOptions{c.multisamples});
}

WheelchairRunner::~WheelchairRunner() = default;

WheelchairSeedResult WheelchairRunner::RunSeed(int seed, const WheelchairFrameHook& hook) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto& c = config_;
  auto& I = *impl_;
  sim::World& world = *I.world;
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

  auto true_base = [&] { return PlanarOf(world.SitePose(I.base_site)); };
  // Mounting calibration of the camera on the chair (X_base_camera, optical frame) as the scenario states it: the
  // robot's drawings (the model's mounting) with the stated calibration error of this seed.
  const CalibrationError calibration_error = DrawCalibrationError(c.calibration_error, StreamSeed(seed, 0, 7));
  const Eigen::Isometry3d X_base_camera =
      StatedPose(world.SitePose(I.base_site).inverse() * world.SitePose(I.camera_site), calibration_error);

  sim::TrackingOdometryConfig odo_cfg = c.odometry;
  odo_cfg.seed = StreamSeed(seed, 0, 2);
  sim::SimulatedTrackingOdometry t265(odo_cfg);
  sim::WheelEncoderOdometry encoders(c.encoders);
  control::DifferentialDriveGeometry geometry;
  control::DifferentialDriveOdometry wheel_odom(geometry);
  const PlanarPose true_start = true_base();
  t265.Reset(true_start);
  encoders.Reset(I.drive->LeftAngle(world), I.drive->RightAngle(world));

  sim::SimulatedBoxDetectorConfig det_cfg = c.detector;
  det_cfg.seed = StreamSeed(seed, 0, 3);
  sim::SimulatedBoxDetector detector(I.objects, det_cfg);
  perception::SortTracker sort(c.sort);
  perception::SemanticMap map(c.map);
  perception::BoxDepthConfig median_cfg = c.box_depth, centre_cfg = c.box_depth;
  perception::BoxPlacementConfig placement_cfg;
  placement_cfg.plane.min_depth_m = c.box_depth.min_depth_m;
  placement_cfg.plane.max_depth_m = c.box_depth.max_depth_m;
  median_cfg.method = perception::BoxDepthMethod::kMedian;
  centre_cfg.method = perception::BoxDepthMethod::kCentrePixel;

  ScriptedOperator op(c);
  control::DifferentialDriveRateLimiter limiter(geometry);
  control::DoorApproachController approach(c.approach.controller, geometry);
  const bool approach_mode = c.mode == WheelchairScenarioConfig::Mode::kApproach;
  control::DoorTargetConfig target_cfg;
  target_cfg.follow_radius_m = c.map.cluster_radius_door_m;
  control::DoorTargetSelector target(target_cfg);
  bool arrived = false;
  double arrived_at = NAN;
  control::HandleReport handle;
  bool handle_reported = false;

  const LockstepSchedule schedule(world.timestep(), c.duration_s);
  const double dt = schedule.timestep_s();
  const int steps_per_frame = schedule.StepsPer(c.camera_rate_hz);
  const int steps_per_control = schedule.StepsPer(c.control_rate_hz);
  const int total_steps = schedule.total_steps();
  PlanarPose odom_now = t265.Update(true_start);
  double distance = 0.0;
  PlanarPose last_truth = true_start;
  sim::RenderedImages img;
  sim::FrameHash frames_hash;
  std::vector<perception::BoxDetection> detections;
  std::vector<perception::SortTrack> tracks;
  int frame = 0;
  std::map<int, int> placed_count;  // object id -> placements of its correct detections handed to the map
  const double t0 = world.time();
  auto now = [&] { return world.time() - t0; };
  std::string end_reason = "duration";
  CameraFaultSchedule faults(c.faults, seed, c.duration_s);
  // Map observations in flight: a frame's placements reach the map when its (jittered) processing ends.
  std::deque<std::pair<double, perception::SemanticObservation>> to_map;
  const auto flush_to_map = [&] {
    while (!to_map.empty() && to_map.front().first <= now() + 1e-9) {
      map.Add(to_map.front().second);
      to_map.pop_front();
    }
  };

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

      const CameraFaultSchedule::Frame fault = camera_tick ? faults.Next(frame, now(), 0.0) : CameraFaultSchedule::Frame{};
      if (camera_tick && fault.dropped) {
        ++frame;  // lost before perception: nothing rendered, detected, tracked or mapped; control goes on
      } else if (camera_tick) {
        if (hook) {
          // A frame hook may read the colour image (saved frames): render it, then the segmentation.
          {
            perception::StageTimer::ScopedStage st(&timer, "render_rgbd");
            I.renderer->RenderRgbd(world, I.camera, &img);
          }
          perception::StageTimer::ScopedStage st(&timer, "render_segmentation");
          I.renderer->RenderSegmentation(world, I.camera, &img);
        } else {
          // Nothing in the loop reads colour (the box detector is simulated from segmentation and depth): one pass
          // gives both, with the same depth and ids as the two passes above.
          perception::StageTimer::ScopedStage st(&timer, "render_depth_segmentation");
          I.renderer->RenderDepthSegmentation(world, I.camera, &img);
        }
        if (frames_hash.Wants()) {  // what the loop reads, the same with or without a hook
          frames_hash.Add(img.depth);
          frames_hash.Add(img.segmentation);
          frames_hash.EndFrame();
        }
        // The camera's true calibration, for simulating what it sees and for scoring; perception gets the stated one.
        const perception::CameraCalibration cal = sim::CameraCalibrationOf(world, I.camera, c.width, c.height);
        const perception::CameraIntrinsics stated_intrinsics = StatedIntrinsics(cal.intrinsics, calibration_error);
        sim::BoxDetectorGroundTruth gt;
        {
          perception::StageTimer::ScopedStage st(&timer, "detector_simulated");
          detections = detector.Detect(img.segmentation, img.depth, world, cal, static_cast<uint64_t>(frame), &gt);
          if (fault.detector_out) detections.clear();  // an outage: the detector sees nothing (gt is still scored)
        }
        cv::Mat depth;
        {
          perception::StageTimer::ScopedStage st(&timer, "depth_noise_simulated");
          depth = sim::ApplyDepthNoise(img.depth, c.depth_noise, cal.intrinsics.fx, StreamSeed(seed, frame, 4));
          if (fault.depth_hole_seed) {
            faults.AddHoleFraction(sim::ApplyDepthHoles(&depth, c.faults.depth_hole_fraction, c.faults.depth_hole_blob_px,
                                                        fault.depth_hole_seed));
          }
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
          for (const auto& placed : perception::PlaceTrackedBoxes(depth, detections, median, tracks, stated_intrinsics,
                                                                  IsometryOf(odom_now), X_base_camera, now(),
                                                                  placement_cfg)) {
            to_map.emplace_back(fault.delivery_s, placed.observation);
            placed_this_frame.insert(placed.detection_index);
          }
          flush_to_map();  // without latency jitter, all of them now, as the frame is processed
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
          tb.distance_m = (X_camera_world * world.SitePosition(site)).z();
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


        // Approach: pick the door (once), keep following it in the map.
        if (approach_mode) target.Update(Landmarks(map.Entries(now())), odom_now);
      }
      if (!to_map.empty()) flush_to_map();  // jittered frames: placements that arrive between camera frames

      if (control_tick) {
        perception::StageTimer::ScopedStage st(&timer, "control");
        const auto reading = encoders.Read(I.drive->LeftAngle(world), I.drive->RightAngle(world), steps_per_control * dt);
        wheel_odom.Integrate(reading.speeds, steps_per_control * dt);
        control::WheelSpeeds cmd;
        if (approach_mode) {
          const auto landmarks = Landmarks(map.Entries(now()));
          const auto v = approach.Update(odom_now, target.Door(landmarks, now()), now());
          cmd = control::DifferentialDriveInverse(geometry, v.v_mps, v.omega_radps);
          if (approach.state() == control::DoorApproachController::State::kArrived && !arrived) {
            arrived = true;
            arrived_at = now();
          }
          if (arrived && !handle_reported && now() - arrived_at >= c.approach.handle_search_s) {
            std::vector<std::pair<std::string, Eigen::Vector3d>> list;
            Eigen::Vector2d door_c = Eigen::Vector2d::Zero();
            for (const auto& e : landmarks) {
              list.push_back({e.class_name, e.position_odom});
              if (e.id == target.target_id()) door_c = e.position_odom.head<2>();
            }
            handle = control::SelectHandle(list, door_c, c.approach.handle_max_distance_m);
            handle_reported = true;
            end_reason = "handle reported";
          }
        } else {
          const auto [v, w] = op.Command(truth, now());
          limiter.Step(v, w, steps_per_control * dt);
          cmd = control::DifferentialDriveInverse(geometry, limiter.v_mps(), limiter.omega_radps());
          if (op.done() && std::abs(limiter.v_mps()) < 1e-3 && std::abs(limiter.omega_radps()) < 1e-3) {
            end_reason = "path done";
          }
        }
        I.drive->Command(world, cmd);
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
  res.record.frames_hash = frames_hash.Hex();
  auto& mt = res.record.metrics;
  faults.AddMetrics(&mt);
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
    o.position = world.SitePosition(site);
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
  rj["scene"] = SceneRects(world, I.robot_body, I.objects);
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
    const Eigen::Isometry3d X_door = world.SitePose(site);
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
      if (o.name == c.approach.target && o.mapped && o.entry_id == target.target_id()) right_door = true;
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

  for (const auto& [k, v] : PoolWheelchairMetrics({&res})) {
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

// CLEAR MOT and IDF1 per seed (identities must not chain across seeds), pooled as py-motmetrics' OVERALL.
MotStats PoolWheelchairMot(const std::vector<const WheelchairSeedResult*>& seeds, const std::string& class_filter) {
  std::vector<MotStats> per_seed;
  for (const auto* s : seeds) per_seed.push_back(ScoreMot(s->mot_frames, 0.5, class_filter));
  return PoolMotStats(per_seed);
}

std::map<std::string, double> PoolWheelchairMetrics(const std::vector<const WheelchairSeedResult*>& seeds) {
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
    const MotStats sum = PoolWheelchairMot(seeds, cls);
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

  return out;
}

}  // namespace scenarios
