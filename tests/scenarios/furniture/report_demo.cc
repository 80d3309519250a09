// Writes a report.html from synthetic runs (a chair driven around a rounded rectangle, tracked with noise and a
// 3 s lost-track gap, plus a static table), so that the page can be looked at without running a scenario.
// Usage: report_demo OUT.html [SEEDS]   (SEEDS defaults to 3; more shows how the page scales)
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "scenarios/furniture/report_page.h"

namespace {

using common::PlanarPose;
using scenarios::ObjectTrajectory;
using scenarios::FurnitureRun;

// Pose at arc length s along a rounded rectangle, driven counter-clockwise, heading along the path.
PlanarPose RoundedRectangle(double s) {
  const double w = 4.0, h = 2.5, r = 0.6, x0 = -0.5, y0 = -0.25;
  const double lx = w - 2 * r, ly = h - 2 * r, arc = 0.5 * common::kPi * r;
  const double perimeter = 2 * lx + 2 * ly + 4 * arc;
  s = std::fmod(s, perimeter);
  // Straight edges and corners alternate; each corner turns by pi/2 about its centre.
  const double edge[4] = {lx, ly, lx, ly};
  const double start_x[4] = {x0 + r, x0 + w, x0 + w - r, x0};
  const double start_y[4] = {y0, y0 + r, y0 + h, y0 + h - r};
  for (int k = 0; k < 4; ++k) {
    const double heading = k * 0.5 * common::kPi;
    if (s <= edge[k])
      return {start_x[k] + s * std::cos(heading), start_y[k] + s * std::sin(heading), common::WrapAngle(heading)};
    s -= edge[k];
    if (s <= arc) {
      const double ex = start_x[k] + edge[k] * std::cos(heading), ey = start_y[k] + edge[k] * std::sin(heading);
      const double cx = ex - r * std::sin(heading), cy = ey + r * std::cos(heading);
      const double a = s / r;
      return {cx + r * std::sin(heading + a), cy - r * std::cos(heading + a), common::WrapAngle(heading + a)};
    }
    s -= arc;
  }
  return {start_x[0], start_y[0], 0.0};
}

struct Tracked {
  ObjectTrajectory trajectory;
  double error_sum_m = 0.0, yaw_error_sum_deg = 0.0, lost_s = 0.0;
  int valid = 0;
};

Tracked Track(const std::string& name, const std::string& class_name, bool mobile, int seed, double duration_s,
              double lost_from_s, double lost_for_s, std::mt19937& rng) {
  std::normal_distribution<double> pos_noise(0.0, 0.018), yaw_noise(0.0, common::DegToRad(1.2));
  Tracked out;
  ObjectTrajectory& o = out.trajectory;
  o.object_name = name;
  o.class_name = class_name;
  o.mobile = mobile;
  const double dt = 1.0 / 30.0;
  for (int i = 0; i * dt <= duration_s; ++i) {
    const double t = i * dt;
    const PlanarPose gt = mobile ? RoundedRectangle(0.28 * t) : PlanarPose{4.3, 2.9, 0.35};
    // A slow bias, as a tracker lagging on turns would show, on top of white noise.
    const double bias = 0.02 * std::sin(0.4 * t + seed);
    const PlanarPose est{gt.x + bias + pos_noise(rng), gt.y - 0.5 * bias + pos_noise(rng),
                         common::WrapAngle(gt.yaw + 0.5 * bias + yaw_noise(rng))};
    const bool valid = !(t >= lost_from_s && t < lost_from_s + lost_for_s);
    o.t.push_back(t);
    o.ground_truth.push_back(gt);
    o.estimate.push_back(est);
    o.estimate_valid.push_back(valid);
    if (valid) {
      out.error_sum_m += std::hypot(est.x - gt.x, est.y - gt.y);
      out.yaw_error_sum_deg += std::abs(common::RadToDeg(common::AngleDiff(est.yaw, gt.yaw)));
      ++out.valid;
    } else {
      out.lost_s += dt;
    }
  }
  if (mobile) o.goal = RoundedRectangle(0.28 * 40.0 + 0.06);  // the controller stops a little short
  return out;
}

FurnitureRun MakeRun(int seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  FurnitureRun r;
  r.seed = seed;
  r.completed = seed % 5 != 2;
  r.sim_duration_s = r.completed ? 40.0 : 27.3;
  r.failure_reason = r.completed ? ""
                                 : "physics instability at t=27.3 s: contact penetration 0.12 m > 0.05 m between "
                                   "chair_left and wall_north";
  r.wall_s = 31.0 + 2.5 * (seed % 4);

  const Tracked chair = Track("chair_left", "chair", true, seed, r.sim_duration_s, 12.0 + 3.0 * (seed % 6), 3.0, rng);
  const Tracked table = Track("table_dining", "table", false, seed, r.sim_duration_s, 30.0, 0.8, rng);
  const int valid = chair.valid + table.valid;
  r.metrics["mean_ate_xy_m"] = (chair.error_sum_m + table.error_sum_m) / valid;
  r.metrics["mean_yaw_err_deg"] = (chair.yaw_error_sum_deg + table.yaw_error_sum_deg) / valid;
  r.metrics["track_lost_s"] = chair.lost_s + table.lost_s;
  const PlanarPose& end = chair.trajectory.ground_truth.back();
  r.metrics["goal_err_m"] = std::hypot(end.x - chair.trajectory.goal->x, end.y - chair.trajectory.goal->y);
  r.objects = {chair.trajectory, table.trajectory};

  std::uniform_real_distribution<double> jitter(0.9, 1.1);
  const struct {
    const char* stage;
    double mean_ms;
  } stages[] = {{"render", 6.5},    {"segmentation", 11.0}, {"detection", 7.2}, {"lifting", 1.1},
                {"registration", 2.4}, {"tracking", 0.15},    {"control", 0.08}, {"physics", 0.9}};
  for (const auto& s : stages) {
    const double mean = s.mean_ms * jitter(rng);
    r.timings.push_back({s.stage, static_cast<int>(r.sim_duration_s * 30), mean, 1.6 * mean * jitter(rng),
                         3.0 * mean * jitter(rng)});
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc == 3 ? std::atoi(argv[2]) : 3;
  if ((argc != 2 && argc != 3) || seeds < 1) {
    std::fprintf(stderr, "usage: %s OUT.html [SEEDS]\n", argv[0]);
    return 2;
  }
  std::vector<FurnitureRun> runs;
  scenarios::ScenarioSummary summary;
  for (int seed = 0; seed < seeds; ++seed) {
    runs.push_back(MakeRun(seed));
    summary.seeds.push_back(seed);
  }

  summary.scenario_name = "furniture/chair_loop_demo";
  summary.scenario_file = "scenarios/furniture/chair_loop_demo.yaml";
  for (const FurnitureRun& r : runs)
    for (const auto& [name, value] : r.metrics) summary.metrics[name] += value / static_cast<double>(runs.size());
  summary.metrics["completion_rate"] =
      static_cast<double>(std::count_if(runs.begin(), runs.end(), [](const FurnitureRun& r) { return r.completed; })) /
      static_cast<double>(runs.size());
  summary.metrics["p95_latency_ms"] = std::nan("");  // not measured in this demo: shows as n/a
  const auto criterion = [&](const char* name, const char* metric, const char* op, double threshold,
                             const char* reference) {
    const double v = summary.metrics.at(metric);
    const bool ok = std::string(op) == "<=" ? v <= threshold : v >= threshold;
    summary.criteria.push_back({name, metric, op, threshold, reference, v, ok});
  };
  criterion("mean_ate_xy", "mean_ate_xy_m", "<=", 0.042, "reference Sec. V-B3: mean ATE x 0.042 m");
  criterion("mean_yaw_err", "mean_yaw_err_deg", "<=", 5.0, "reference Sec. V-B3: yaw error below 5 deg");
  criterion("completion", "completion_rate", ">=", 1.0, "every seed must finish");
  criterion("track_continuity", "track_lost_s", "<=", 2.0, "lost track at most 2 s per run");
  criterion("latency", "p95_latency_ms", "<=", 50.0, "real-time budget at 20 Hz");
  summary.passed = false;
  for (const FurnitureRun& r : runs) summary.wall_s += r.wall_s;

  // A room outline and a sofa, in world metres, to exercise the background hook.
  const std::string scene =
      "<rect x=\"-1.2\" y=\"-0.9\" width=\"6.6\" height=\"4.5\" fill=\"#f1efe8\" stroke=\"#b9b2a0\" "
      "stroke-width=\"3\" vector-effect=\"non-scaling-stroke\"/>"
      "<rect x=\"0.4\" y=\"0.6\" width=\"2.0\" height=\"0.9\" fill=\"#e4e0d4\" stroke=\"#b9b2a0\" "
      "vector-effect=\"non-scaling-stroke\"/>";
  try {
    scenarios::WriteFurnitureReportHtml(argv[1], summary, runs, scene);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report_demo: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
