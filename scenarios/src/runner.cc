#include "scenarios/runner.h"

#include <chrono>
#include <deque>
#include <random>

#include <spdlog/spdlog.h>

#include "control/omni_wheel_kinematics.h"
#include "perception/constant_velocity_tracker.h"
#include "perception/keypoint_pose_estimator.h"
#include "perception/stage_timer.h"
#include "sim/depth_sensor_model.h"
#include "sim/simulated_keypoint_detector.h"
#include "sim/simulated_omni_drive.h"
#include "stream_seed.h"

namespace scenarios {
namespace {

using detail::StreamSeed;

double Sample(const Range& r, std::mt19937_64& rng) {
  return r.min == r.max ? r.min : std::uniform_real_distribution<double>(r.min, r.max)(rng);
}

common::PlanarPose Sample(const PoseRange& p, std::mt19937_64& rng) {
  return {Sample(p.x, rng), Sample(p.y, rng), common::WrapAngle(Sample(p.yaw, rng))};
}

// Which track is which robot's chair. The operator tells the system where each robot stands at the
// start (the centre of its start area); afterwards a lost binding is re-made to the nearest free
// confirmed track near the last estimate. This is deployable logic that needs no ground truth.
struct TrackBinding {
  int track_id = -1;
  common::PlanarPose last;
  double last_stamp = 0.0;
};

}  // namespace

struct ScenarioRunner::Impl {
  struct Robot {
    const RobotConfig* config;
    std::unique_ptr<sim::SimulatedOmniDrive> drive;
    std::unique_ptr<control::OmniWheelKinematics> kinematics;
    std::unique_ptr<control::PlanarController> controller;  // closed loop or scripted operator
    int carried_body = -1;
    std::string class_name;  // of the carried furniture: the class its track must have
    TrackBinding binding;
    size_t waypoint = 0;
    common::PlanarPose goal;      // this seed's goal (closed loop)
    bool estimate_valid = false;  // what control has received so far
    common::PlanarPose estimate;
  };

  const ScenarioConfig config;  // a copy: the caller may change or drop its own after construction
  sim::World world;
  sim::OffscreenRenderer renderer;
  int camera_id = -1;
  std::vector<Robot> robots;
  std::vector<perception::KeypointModel> class_models;
  std::unique_ptr<perception::KeypointPoseEstimator> estimator;
  std::unique_ptr<sim::SimulatedKeypointDetector> detector;

  static sim::SceneSpec Spec(const ScenarioConfig& c) {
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
  static int CheckedWidth(const ScenarioConfig& c, const sim::World& w) {
    const mjModel* m = w.model();
    if (c.camera.width > m->vis.global.offwidth || c.camera.height > m->vis.global.offheight) {
      throw ScenarioError(c.file, "camera.width/height",
                          std::to_string(c.camera.width) + "x" + std::to_string(c.camera.height) +
                              " exceeds the scene's offscreen buffer (<visual><global offwidth/offheight> = " +
                              std::to_string(m->vis.global.offwidth) + "x" + std::to_string(m->vis.global.offheight) +
                              " in " + c.scene_file + ")");
    }
    return c.camera.width;
  }

  Impl(const ScenarioConfig& c, sim::GlContext& gl)
      : config(c), world(Spec(c)), renderer(gl, world.model(), CheckedWidth(c, world), c.camera.height) {
    camera_id = mj_name2id(world.model(), mjOBJ_CAMERA, c.camera.name.c_str());
    if (camera_id < 0) throw ScenarioError(c.file, "camera.name", "scene has no camera '" + c.camera.name + "'");

    // One benchmark keypoint set per class, read from the first instance of the class in the scene
    // (perception receives it as the class's CAD-derived calibration data, never the live pose).
    std::vector<sim::DetectableObject> detectable;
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
    detector = std::make_unique<sim::SimulatedKeypointDetector>(detectable, class_models, c.detector);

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
      r.class_name = rc.carried_name.empty() ? rc.model : rc.carried_model;
      robots.push_back(std::move(r));
    }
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
      bool overlap = false;
      const mjData* d = world.data();
      for (int i = 0; i < d->ncon && !overlap; ++i) {
        overlap = d->contact[i].dist < -0.005;
      }
      if (!overlap) return;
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

  void Bind(Robot& r, const std::vector<perception::Track>& tracks, double stamp, const std::vector<Robot>& all) {
    auto alive = [&](int id) {
      for (const auto& t : tracks) {
        if (t.id == id && t.confirmed) return &t;
      }
      return static_cast<const perception::Track*>(nullptr);
    };
    if (r.binding.track_id >= 0 && !alive(r.binding.track_id)) r.binding.track_id = -1;
    if (r.binding.track_id < 0) {
      const bool never = r.binding.last_stamp == 0.0 && !r.estimate_valid;
      const common::PlanarPose ref = never ? r.config->start.Centre() : r.binding.last;
      const double radius = never ? 0.6 : 0.6 + config.tracker.max_speed_mps * (stamp - r.binding.last_stamp);
      double best = radius;
      for (const auto& t : tracks) {
        if (!t.confirmed || t.class_name != r.class_name) continue;
        bool taken = false;
        for (const auto& o : all) taken = taken || (&o != &r && o.binding.track_id == t.id);
        const double d = std::hypot(t.pose.x - ref.x, t.pose.y - ref.y);
        if (!taken && d < best) {
          best = d;
          r.binding.track_id = t.id;
        }
      }
    }
    if (const auto* t = alive(r.binding.track_id)) {
      r.binding.last = t->pose;
      r.binding.last_stamp = stamp;
    }
  }
};

ScenarioRunner::ScenarioRunner(const ScenarioConfig& config, sim::GlContext& gl) {
  try {
    impl_ = std::make_unique<Impl>(config, gl);
  } catch (const sim::SceneError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    // The perception libraries validate their own configuration; their complaint is about the
    // scenario file's perception settings.
    throw ScenarioError(config.file, "perception", e.what());
  }
}
ScenarioRunner::~ScenarioRunner() = default;
const sim::World& ScenarioRunner::world() const { return impl_->world; }

RunRecord ScenarioRunner::RunSeed(int seed, const FrameHook& hook) {
  Impl& s = *impl_;
  const ScenarioConfig& c = s.config;
  const auto wall_start = std::chrono::steady_clock::now();
  RunRecord run;
  run.seed = seed;
  s.PlaceObjects(seed);
  run.scene_svg = s.StaticFurnitureSvg();
  perception::ConstantVelocityTracker tracker(c.tracker);
  perception::StageTimer timer;
  for (auto& r : s.robots) {
    r.drive->Reset();
    r.controller->Reset();
    r.binding = {};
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

  const double dt = s.world.timestep();
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(1.0 / (c.camera.rate_hz * dt))));
  const int steps_per_control = std::max(1, static_cast<int>(std::lround(1.0 / (c.control.rate_hz * dt))));
  const int total_steps = static_cast<int>(std::lround(c.duration_s / dt));
  const double focal = 0.5 * c.camera.height / std::tan(0.5 * s.world.model()->cam_fovy[s.camera_id] * M_PI / 180.0);
  // The camera is fixed: its calibration is read once, as a real setup would calibrate it once.
  const perception::CameraCalibration calibration =
      sim::CameraCalibrationOf(s.world.model(), s.world.data(), s.camera_id, c.camera.width, c.camera.height);

  struct Delivery {
    double available_at;
    std::vector<std::pair<bool, common::PlanarPose>> per_robot;
  };
  std::deque<Delivery> in_flight;
  sim::RenderedImages images;
  int frame = 0;
  run.completed = true;
  for (int step = 0; step <= total_steps; ++step) {
    const double t = s.world.time();
    if (step % steps_per_frame == 0) {
      {
        perception::StageTimer::ScopedStage st(&timer, "render_rgbd");
        s.renderer.RenderRgbd(s.world.data(), s.camera_id, &images);
      }
      {
        perception::StageTimer::ScopedStage st(&timer, "render_segmentation");
        s.renderer.RenderSegmentation(s.world.data(), s.camera_id, &images);
      }
      sim::DetectorGroundTruth truth;
      std::vector<perception::KeypointDetection> detections;
      {
        perception::StageTimer::ScopedStage st(&timer, "detection_simulated");
        detections = s.detector->Detect(s.world, images, calibration, StreamSeed(seed, frame, 2), &truth);
      }
      perception::RgbdFrame rgbd;
      rgbd.stamp = t;
      rgbd.rgb = images.rgb;
      {
        perception::StageTimer::ScopedStage st(&timer, "depth_noise_simulated");
        rgbd.depth = sim::ApplyDepthNoise(images.depth, c.camera.depth_noise, focal, StreamSeed(seed, frame, 3));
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
        for (auto& r : s.robots) s.Bind(r, tracks, t, s.robots);
      }
      Delivery delivery{t + c.camera.latency_s, {}};
      for (size_t i = 0; i < s.robots.size(); ++i) {
        const auto& r = s.robots[i];
        bool valid = false;
        common::PlanarPose est;
        for (const auto& tr : tracks) {
          if (tr.id == r.binding.track_id) {
            valid = true;
            est = tr.pose;
          }
        }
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
  run.sim_duration_s = s.world.time();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (const auto& [stage, st] : timer.Stats()) {
    run.timings.push_back({stage, st.count, st.mean_ms, st.p95_ms, st.max_ms});
    run.metrics["timing_" + stage + "_ms"] = st.mean_ms;
  }
  ScoreRun(c, visibility, &run);
  const mjtNum* cam = s.world.data()->cam_xpos + 3 * s.camera_id;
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
