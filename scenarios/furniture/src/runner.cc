#include "scenarios/furniture/runner.h"

#include <chrono>
#include <deque>
#include <random>

#include <spdlog/spdlog.h>

#include "control/omni_wheel_kinematics.h"
#include "perception/constant_velocity_tracker.h"
#include "perception/keypoint_pose_estimator.h"
#include "perception/stage_timer.h"
#include "perception/track_binding.h"
#include "scenarios/core/lockstep.h"
#include "scenarios/core/stated_calibration.h"
#include "sim/depth_sensor_model.h"
#include "sim/frame_hash.h"
#include "sim/keypoint_labels.h"
#include "sim/simulated_keypoint_detector.h"
#include "sim/simulated_omni_drive.h"
#include "scenarios/core/stream_seed.h"

namespace scenarios {
namespace {

using detail::StreamSeed;

double Sample(const Range& r, std::mt19937_64& rng) {
  return r.min == r.max ? r.min : std::uniform_real_distribution<double>(r.min, r.max)(rng);
}

common::PlanarPose Sample(const PoseRange& p, std::mt19937_64& rng) {
  return {Sample(p.x, rng), Sample(p.y, rng), common::WrapAngle(Sample(p.yaw, rng))};
}

}  // namespace

struct FurnitureRunner::Impl {
  struct Robot {
    const RobotConfig* config;
    std::unique_ptr<sim::SimulatedOmniDrive> drive;
    std::unique_ptr<control::OmniWheelKinematics> kinematics;
    std::unique_ptr<control::PlanarController> controller;  // closed loop or scripted operator
    int carried_body = -1;
    size_t waypoint = 0;
    common::PlanarPose goal;      // this seed's goal (closed loop)
    bool estimate_valid = false;  // what control has received so far
    common::PlanarPose estimate;
  };

  const FurnitureScenarioConfig config;  // a copy: the caller may change or drop its own after construction
  sim::World world;
  sim::OffscreenRenderer renderer;
  int camera_id = -1;
  std::vector<Robot> robots;
  std::vector<perception::KeypointModel> class_models;
  std::unique_ptr<perception::KeypointPoseEstimator> estimator;
  std::vector<sim::DetectableObject> detectable;
  std::unique_ptr<sim::SimulatedKeypointDetector> detector;       // detector.kind: simulated
  std::unique_ptr<perception::LearnedKeypointDetector> learned;  // detector.kind: learned, on `renderer`'s colour
  std::unique_ptr<sim::OffscreenRenderer> exact;  // learned: single-sampled depth and ids beside the colour image
  std::unique_ptr<perception::TrackBinding> binding;  // which track is which robot's object
  sim::KeypointVisibilityConfig visibility;            // the simulated detector's rule, for the truth trace

  static sim::SceneSpec Spec(const FurnitureScenarioConfig& c) {
    sim::SceneSpec s;
    s.scene_file = c.scene_file;
    for (const auto& o : c.static_objects) {
      s.static_objects.push_back({o.name, ResolveModelFile(c, o.model, "static_objects.model")});
    }
    for (const auto& r : c.robots) {
      sim::RobotSpec rs;
      rs.name = r.name;
      rs.model_file = ResolveModelFile(c, r.model, "robots.model");
      rs.carried_name = r.carried_name;
      if (!r.carried_name.empty()) rs.carried_model_file = ResolveModelFile(c, r.carried_model, "robots.carries.model");
      s.robots.push_back(rs);
    }
    return s;
  }

  // The image size must fit the scene's offscreen buffer; that is the scenario's setting to fix.
  static int CheckedWidth(const FurnitureScenarioConfig& c, const sim::World& w) {
    if (c.camera.width > w.offscreen_width() || c.camera.height > w.offscreen_height()) {
      throw ScenarioError(c.file, "camera.width/height",
                          std::to_string(c.camera.width) + "x" + std::to_string(c.camera.height) +
                              " exceeds the scene's offscreen buffer (<visual><global offwidth/offheight> = " +
                              std::to_string(w.offscreen_width()) + "x" + std::to_string(w.offscreen_height()) +
                              " in " + c.scene_file + ")");
    }
    return c.camera.width;
  }

  Impl(const FurnitureScenarioConfig& c, sim::GlContext& gl)
      : config(c), world(Spec(c)), renderer(gl, world, CheckedWidth(c, world), c.camera.height, sim::RendererOptions{c.camera.multisamples}) {
    camera_id = world.FindCamera(c.camera.name);
    if (camera_id < 0) throw ScenarioError(c.file, "camera.name", "scene has no camera '" + c.camera.name + "'");

    // One benchmark keypoint set per class, read from the first instance of the class in the scene
    // (perception receives it as the class's CAD-derived calibration data, never the live pose).
    auto add_object = [&](const std::string& instance, const std::string& model) {
      const auto sites = world.KeypointSites(instance);
      if (sites.empty()) return;  // clutter without a keypoint set is not detectable
      bool known = false;
      for (const auto& m : class_models) known = known || m.class_name == model;
      if (!known) class_models.push_back(world.KeypointModelOf(instance, model));
      detectable.push_back({instance, model, world.BodyId(instance), sites});
    };
    for (const auto& o : c.static_objects) add_object(o.name, o.model);
    for (const auto& r : c.robots) {
      if (!r.carried_name.empty()) add_object(r.carried_name, r.carried_model);
    }
    estimator = std::make_unique<perception::KeypointPoseEstimator>(class_models, c.estimator);
    visibility = {c.detector.visibility_depth_tolerance_m, c.detector.visibility_window_px};
    if (c.detector_kind == DetectorKind::kSimulated) {
      detector = std::make_unique<sim::SimulatedKeypointDetector>(detectable, class_models, c.detector);
    } else {
      learned = std::make_unique<perception::LearnedKeypointDetector>(c.learned_detector.model_card,
                                                                      c.learned_detector.decoder);
      learned->CheckClasses(class_models);
      exact = std::make_unique<sim::OffscreenRenderer>(gl, world, c.camera.width, c.camera.height, sim::RendererOptions{0});
    }

    for (const auto& rc : config.robots) {  // robots point into our copy
      Robot r;
      r.config = &rc;
      r.drive = std::make_unique<sim::SimulatedOmniDrive>(world, rc.name, rc.motor);
      r.kinematics = std::make_unique<control::OmniWheelKinematics>(r.drive->geometry());
      if (rc.goal) {
        r.controller = control::MakePlanarController(c.control.controller, c.control.params);
      } else {
        // The scripted operator: a person steering along the path with the tablet, who sees the chair.
        r.controller = control::MakePlanarController(
            "proportional_holonomic", {{"kp_xy", 3.0}, {"kp_yaw", 3.0}, {"max_speed_mps", rc.path_speed_mps},
                                       {"max_yaw_rate_radps", rc.path_yaw_rate_radps},
                                       {"position_tolerance_m", 0.08}, {"yaw_tolerance_rad", 0.15}});
      }
      r.carried_body = rc.carried_name.empty() ? world.BodyId(rc.name) : world.BodyId(rc.carried_name);
      robots.push_back(std::move(r));
    }
    // The operator tells the system where each robot starts (the centre of its start area).
    std::vector<perception::BoundObject> bound;
    for (const auto& rc : config.robots) {
      bound.push_back({rc.carried_name.empty() ? rc.model : rc.carried_model, rc.start.Centre()});
    }
    binding = std::make_unique<perception::TrackBinding>(bound, perception::TrackBindingConfig{0.6, c.tracker.max_speed_mps});
  }

  // Poses for this seed; re-drawn while two pieces of furniture start interpenetrating.
  void PlaceObjects(int seed) {
    std::mt19937_64 rng(StreamSeed(seed, 0, 1));
    for (int attempt = 0; attempt < 100; ++attempt) {
      world.Reset();
      for (const auto& o : config.static_objects) world.SetStaticPose(o.name, Sample(o.pose, rng));
      for (auto& r : robots) {
        world.SetRobotPose(r.config->name, Sample(r.config->start, rng));
        if (r.config->goal) r.goal = Sample(*r.config->goal, rng);
      }
      world.Forward();
      if (world.DeepestPenetration() >= -0.005) return;
    }
    throw ScenarioError(config.file, "static_objects/robots pose ranges",
                        "100 draws all made furniture interpenetrate; widen or separate the ranges");
  }

  // The seed's static furniture, top down, for the report: one grey rectangle per instance.
  std::string StaticFurnitureSvg() const {
    std::string svg;
    for (const auto& o : config.static_objects) {
      const Eigen::Vector4d f = world.FootprintOf(o.name);
      const common::PlanarPose p = world.BodyPlanarPose(world.BodyId(o.name));
      const double c = std::cos(p.yaw), s = std::sin(p.yaw);
      svg += "<polygon fill=\"#9aa1ab\" fill-opacity=\"0.35\" stroke=\"#6b7280\" stroke-width=\"0.01\" points=\"";
      const double xs[4] = {f[0], f[2], f[2], f[0]}, ys[4] = {f[1], f[1], f[3], f[3]};
      for (int i = 0; i < 4; ++i) {
        svg += fmt::format("{:.3f},{:.3f} ", p.x + c * xs[i] - s * ys[i], p.y + s * xs[i] + c * ys[i]);
      }
      svg += "\"><title>" + o.name + "</title></polygon>\n";
    }
    return svg;
  }
};

FurnitureRunner::FurnitureRunner(const FurnitureScenarioConfig& config, sim::GlContext& gl) {
  try {
    impl_ = std::make_unique<Impl>(config, gl);
  } catch (const sim::SceneError&) {
    throw;
  } catch (const perception::ModelFileError& e) {
    // The learned detector's files: the error names them, and which scenario field brought them in.
    throw ScenarioError(e.file(), e.field(), e.detail() + " (detector.model of " + config.file + ")");
  } catch (const std::invalid_argument& e) {
    // The perception libraries validate their own configuration; their complaint is about the
    // scenario file's perception settings.
    throw ScenarioError(config.file, "perception", e.what());
  }
}
FurnitureRunner::~FurnitureRunner() = default;
const sim::World& FurnitureRunner::world() const { return impl_->world; }

FurnitureRun FurnitureRunner::RunSeed(int seed, const FurnitureFrameHook& hook) {
  Impl& s = *impl_;
  const FurnitureScenarioConfig& c = s.config;
  const auto wall_start = std::chrono::steady_clock::now();
  FurnitureRun run;
  run.seed = seed;
  s.PlaceObjects(seed);
  run.scene_svg = s.StaticFurnitureSvg();
  perception::ConstantVelocityTracker tracker(c.tracker);
  perception::StageTimer timer;
  s.binding->Reset();
  for (auto& r : s.robots) {
    r.drive->Reset();
    r.controller->Reset();
    r.waypoint = 0;
    r.estimate_valid = false;
  }
  for (const auto& r : s.robots) {
    ObjectTrajectory traj;
    traj.object_name = r.config->carried_name.empty() ? r.config->name : r.config->carried_name;
    traj.class_name = r.config->carried_name.empty() ? r.config->model : r.config->carried_model;
    traj.mobile = true;
    if (r.config->goal) traj.goal = r.goal;
    run.objects.push_back(traj);
  }
  std::vector<VisibilityTrace> visibility(s.robots.size());
  for (size_t i = 0; i < s.robots.size(); ++i) visibility[i].object_name = run.objects[i].object_name;

  const LockstepSchedule schedule(s.world.timestep(), c.duration_s);
  const double dt = schedule.timestep_s();
  const int steps_per_frame = schedule.StepsPer(c.camera.rate_hz);
  const int steps_per_control = schedule.StepsPer(c.control.rate_hz);
  const int total_steps = schedule.total_steps();
  // The camera is fixed: the simulator knows where it truly is (for rendering what it sees and for its depth
  // noise); perception is told the calibration the scenario states: the nominal one with this seed's error.
  const perception::CameraCalibration truth_calibration =
      sim::CameraCalibrationOf(s.world, s.camera_id, c.camera.width, c.camera.height);
  const double focal = truth_calibration.intrinsics.fy;
  const CalibrationError calibration_error = DrawCalibrationError(c.calibration_error, StreamSeed(seed, 0, 7));
  const perception::CameraCalibration calibration{StatedIntrinsics(truth_calibration.intrinsics, calibration_error),
                                                  StatedPose(truth_calibration.X_world_camera, calibration_error)};

  struct Delivery {
    double available_at;
    std::vector<std::pair<bool, common::PlanarPose>> per_robot;
  };
  std::deque<Delivery> in_flight;
  CameraFaultSchedule faults(c.faults, seed, c.duration_s);
  sim::RenderedImages images;
  sim::FrameHash frames_hash;
  int frame = 0;
  run.completed = true;
  for (int step = 0; step <= total_steps; ++step) {
    const double t = s.world.time();
    const bool camera_frame = step % steps_per_frame == 0;
    const CameraFaultSchedule::Frame fault = camera_frame ? faults.Next(frame, t, c.camera.latency_s) : CameraFaultSchedule::Frame{};
    if (camera_frame && fault.dropped) {
      ++frame;  // lost before perception: nothing is rendered, detected or tracked; control keeps its last estimate
    } else if (camera_frame) {
      if (s.learned) {
        // The learned detector reads the camera's colour image; depth and ids come from a single-sampled pass (the
        // depth camera's image, and the ground truth of what could be seen, for scoring).
        {
          perception::StageTimer::ScopedStage st(&timer, "render_rgbd");
          s.renderer.RenderRgbd(s.world.data(), s.camera_id, &images);
        }
        perception::StageTimer::ScopedStage st(&timer, "render_depth_segmentation");
        sim::RenderedImages exact;
        s.exact->RenderDepthSegmentation(s.world.data(), s.camera_id, &exact);
        images.depth = exact.depth;
        images.segmentation = exact.segmentation;
      } else if (hook) {
        // A frame hook may read the colour image (saved frames): render it, then the segmentation.
        {
          perception::StageTimer::ScopedStage st(&timer, "render_rgbd");
          s.renderer.RenderRgbd(s.world.data(), s.camera_id, &images);
        }
        perception::StageTimer::ScopedStage st(&timer, "render_segmentation");
        s.renderer.RenderSegmentation(s.world.data(), s.camera_id, &images);
      } else {
        // Nothing in the loop reads colour (the detector is simulated from depth and segmentation, the estimator
        // lifts depth): one pass gives both, with the same depth and ids as the two passes above.
        perception::StageTimer::ScopedStage st(&timer, "render_depth_segmentation");
        s.renderer.RenderDepthSegmentation(s.world.data(), s.camera_id, &images);
      }
      if (frames_hash.Wants()) {  // what the loop reads, the same with or without a hook
        frames_hash.Add(images.depth);
        frames_hash.Add(images.segmentation);
        if (s.learned) frames_hash.Add(images.rgb);
        frames_hash.EndFrame();
      }
      sim::DetectorGroundTruth truth;
      std::vector<perception::KeypointDetection> detections;
      // What could be seen, by the simulated detector's rule (scoring only), where that detector did not run.
      const auto label_visibility = [&] {
        for (const auto& obj : s.detectable) {
          int visible = 0;
          for (const auto& l : sim::LabelKeypoints(s.world, images, truth_calibration, obj, s.visibility)) visible += l.visible;
          truth.visible_keypoints[obj.instance] = visible;
        }
      };
      if (fault.detector_out) {
        label_visibility();  // an outage: the detector sees nothing this frame
      } else if (s.learned) {
        detections = s.learned->Detect(images.rgb, &timer);
        label_visibility();
      } else {
        perception::StageTimer::ScopedStage st(&timer, "detection_simulated");
        detections = s.detector->Detect(s.world, images, truth_calibration, StreamSeed(seed, frame, 2), &truth);
      }
      perception::RgbdFrame rgbd;
      rgbd.stamp = t;
      rgbd.rgb = images.rgb;
      {
        perception::StageTimer::ScopedStage st(&timer, "depth_noise_simulated");
        rgbd.depth = sim::ApplyDepthNoise(images.depth, c.camera.depth_noise, focal, StreamSeed(seed, frame, 3));
        if (fault.depth_hole_seed) {
          faults.AddHoleFraction(sim::ApplyDepthHoles(&rgbd.depth, c.faults.depth_hole_fraction,
                                                      c.faults.depth_hole_blob_px, fault.depth_hole_seed));
        }
      }
      const auto estimates = s.estimator->Estimate(rgbd, calibration, detections, &timer);
      std::vector<perception::PoseMeasurement> measurements;
      for (const auto& e : estimates) {
        measurements.push_back({e.class_name, e.score, e.pose, static_cast<int>(e.inlier_keypoint_ids.size())});
      }
      std::vector<perception::Track> tracks;
      {
        perception::StageTimer::ScopedStage st(&timer, "tracking");
        tracks = tracker.Update(t, measurements);
        if (spdlog::should_log(spdlog::level::debug)) {
          std::string line;
          for (const auto& m : measurements) {
            line += fmt::format(" {}({:.2f},{:.2f},{:.0f}deg)", m.class_name, m.pose.x, m.pose.y, common::RadToDeg(m.pose.yaw));
          }
          line += " | tracks:";
          for (const auto& k : tracks) {
            line += fmt::format(" #{}{} {}({:.2f},{:.2f}) missed {}", k.id, k.confirmed ? "" : "?", k.class_name, k.pose.x,
                                k.pose.y, k.missed_frames);
          }
          spdlog::debug("t={:.3f} detections {} measurements:{}", t, detections.size(), line);
        }
        s.binding->Update(tracks, t);
      }
      Delivery delivery{fault.delivery_s, {}};
      for (size_t i = 0; i < s.robots.size(); ++i) {
        const auto& r = s.robots[i];
        const perception::Track* bound = s.binding->TrackOf(i, tracks);
        const bool valid = bound != nullptr;
        const common::PlanarPose est = valid ? bound->pose : common::PlanarPose{};
        delivery.per_robot.emplace_back(valid, est);
        auto& traj = run.objects[i];
        traj.t.push_back(t);
        traj.ground_truth.push_back(s.world.BodyPlanarPose(r.carried_body));
        traj.estimate.push_back(est);
        traj.estimate_valid.push_back(valid);
        visibility[i].visible_keypoints.push_back(truth.visible_keypoints.count(traj.object_name)
                                                      ? truth.visible_keypoints.at(traj.object_name)
                                                      : 0);
      }
      in_flight.push_back(std::move(delivery));
      if (hook) hook({t, &images, &detections, &calibration});
      ++frame;
    }
    while (!in_flight.empty() && in_flight.front().available_at <= t + 1e-9) {
      for (size_t i = 0; i < s.robots.size(); ++i) {
        if (in_flight.front().per_robot[i].first) {
          s.robots[i].estimate_valid = true;
          s.robots[i].estimate = in_flight.front().per_robot[i].second;
        }
      }
      in_flight.pop_front();
    }
    if (step % steps_per_control == 0) {
      perception::StageTimer::ScopedStage st(&timer, "control");
      for (auto& r : s.robots) {
        common::BodyTwist twist;
        if (r.config->goal) {
          // Without any estimate yet, the robot waits; with a stale one it acts on what it has,
          // as the real system does while the Kalman filter predicts through an occlusion.
          if (r.estimate_valid) twist = r.controller->Compute(r.estimate, r.goal).twist;
        } else {
          const common::PlanarPose truth = s.world.BodyPlanarPose(r.carried_body);
          const auto& path = r.config->path;
          auto out = r.controller->Compute(truth, path[r.waypoint].pose);
          if (out.goal_reached && r.waypoint + 1 < path.size()) {
            ++r.waypoint;
            r.controller->Reset();
            out = r.controller->Compute(truth, path[r.waypoint].pose);
          }
          twist = out.twist;
        }
        r.drive->CommandWheelSpeeds(r.kinematics->SaturatedWheelSpeeds(twist));
      }
    }
    if (step == total_steps) break;
    {
      perception::StageTimer::ScopedStage st(&timer, "physics");
      for (auto& r : s.robots) r.drive->Apply(s.world, dt);
      if (auto unstable = s.world.Step()) {
        run.completed = false;
        run.failure_reason = *unstable;
        break;
      }
    }
  }
  run.frames_hash = frames_hash.Hex();
  faults.AddMetrics(&run.metrics);
  run.sim_duration_s = s.world.time();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (const auto& [stage, st] : timer.Stats()) {
    run.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
    run.metrics["timing_" + stage + "_ms"] = st.mean_ms;
  }
  ScoreFurnitureRun(c, visibility, &run);
  const Eigen::Vector3d cam = s.world.CameraPosition(s.camera_id);
  double goal_distance = 0.0;
  int with_goal = 0;
  for (const auto& r : s.robots) {
    if (!r.config->goal) continue;
    goal_distance += std::hypot(r.goal.x - cam[0], r.goal.y - cam[1]);
    ++with_goal;
  }
  if (with_goal) {
    // Success by distance band: the reference's one failure was a goal far from the camera (Sec. V-B4).
    const double d = goal_distance / with_goal;
    run.metrics["goal_distance_from_camera_m"] = d;
    const char* band = d < 4.5 ? "near" : (d >= 5.5 ? "far" : nullptr);
    if (band) {
      run.metrics[std::string("success_rate_") + band + "_goals"] = run.metrics["success_rate"];
      run.metrics[std::string("steady_state_translation_") + band + "_m"] = run.metrics["steady_state_translation_m"];
    }
  }
  return run;
}

}  // namespace scenarios
