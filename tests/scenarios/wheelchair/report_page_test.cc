// Tests of the wheelchair report page: a synthetic wheelchair.json (the wheelchair runner's schema) is written
// as HTML and read back by text search, the way label_accuracy_report_test checks label_accuracy.html. One test
// also writes a fuller demo page (TempDir()/wheelchair_report_demo.html, /tmp on Linux) to look at in a browser.
#include "scenarios/wheelchair/report_page.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace scenarios {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "wheelchair_report_test_" + name;
  std::remove(path.c_str());
  std::remove((path + ".tmp").c_str());
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool Exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Deterministic numbers in [0, 1), the same on every platform.
struct Lcg {
  std::uint64_t state;
  double Next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
  double Symmetric() { return 2.0 * Next() - 1.0; }
};

constexpr const char* kRawReason = "T265 <b>lost</b> tracking & stopped";
constexpr const char* kEscapedReason = "T265 &lt;b&gt;lost&lt;/b&gt; tracking &amp; stopped";

// A completed seed: a short corridor with one door and its handle, a straight path, a two-entry map.
json SmallSeed(int seed) {
  json s = {{"seed", seed}, {"completed", true}, {"failure_reason", ""}, {"wall_s", 3.2}, {"sim_duration_s", 40.0}};
  s["metrics"] = {{"door_precision", 0.9}, {"door_recall", nullptr}, {"map_missed", 0}, {"map_phantoms", 1}};
  s["scene"] = json::array({
      {{"name", "wall_n"}, {"class", "wall"}, {"cx", 2.0}, {"cy", 1.0}, {"sx", 6.0}, {"sy", 0.1}, {"yaw_deg", 0}},
      {{"name", "door_1"}, {"class", "door"}, {"cx", 2.0}, {"cy", 0.93}, {"sx", 0.9}, {"sy", 0.04}, {"yaw_deg", 0}},
      {{"name", "handle_1"}, {"class", "handle"}, {"cx", 2.35}, {"cy", 0.9}, {"sx", 0.12}, {"sy", 0.03},
       {"yaw_deg", 0}},
  });
  json path = json::array();
  for (int i = 0; i <= 20; ++i) path.push_back({0.5 * i, 0.2 * i, 0.0, 0.0});
  s["truth_path"] = path;
  s["map_truth"] = json::array({
      {{"name", "door_1"}, {"class", "door"}, {"x", 2.0}, {"y", 0.93}, {"z", 1.0}, {"expected", true}},
      {{"name", "handle_1"}, {"class", "handle"}, {"x", 2.35}, {"y", 0.9}, {"z", 1.0}, {"expected", true}},
  });
  s["map_entries"] = json::array({
      {{"id", 1}, {"class", "door"}, {"x", 2.05}, {"y", 0.9}, {"z", 1.0}, {"observations", 30}, {"matched", "door_1"},
       {"error_m", 0.06}},
      {{"id", 2}, {"class", "door"}, {"x", 3.5}, {"y", 0.95}, {"z", 1.0}, {"observations", 3}, {"matched", nullptr},
       {"error_m", nullptr}},
  });
  return s;
}

json MakeReport() {
  json j = {{"scenario", "wheelchair/door_arc"},
            {"scenario_file", "scenarios/wheelchair/door_arc.yaml"},
            {"description", "Drive past two doors."},
            {"passed", false},
            {"wall_s", 12.3},
            {"mode", "scripted"}};
  j["criteria"] = json::array({{{"name", "door precision"}, {"metric", "door_precision"}, {"op", ">="},
                                {"threshold", 0.8}, {"value", 0.9}, {"passed", true}, {"reference", "ref 001"}}});
  j["metrics"] = {{"door_precision", 0.9}, {"door_recall", nullptr}};
  j["reference_table"] = json::array({{{"quantity", "door precision (paper)"}, {"reference", 0.90},
                                       {"measured", 0.91}, {"unit", ""}}});
  j["detection"] = {{"door", {{"detections", 10}, {"truths", 11}, {"tp", 9}, {"fp", 1}, {"fn", 2},
                              {"precision", 0.9}, {"recall", 0.818}, {"iou_mean", 0.8}, {"iou_median", 0.82},
                              {"iou_std", 0.05}, {"share_best_iou_above_half", 0.82},
                              {"matched_ious", {0.7, 0.75, 0.8, 0.82, 0.85, 0.9, 0.78, 0.81, 0.79}}}}};
  j["depth"] = {{"samples", json::array({{{"class", "door"}, {"true_m", 3.1}, {"median_m", 3.05}, {"centre_m", 3.2},
                                          {"seed", 1}},
                                         {{"class", "handle"}, {"true_m", 2.0}, {"median_m", 2.02},
                                          {"centre_m", nullptr}, {"seed", 1}}})},
                {"sliding", {{"median", {{2.0, 1.0}, {3.1, 1.6}}}, {"centre_pixel", {{3.1, 3.2}}}}}};
  j["mot"] = {{"all", {{"frames", 100}, {"mota", 0.8}, {"motp_iou", 0.75}}}};
  json failed = {{"seed", 2}, {"completed", false}, {"failure_reason", kRawReason}, {"wall_s", 1.0}};
  j["seeds"] = json::array({SmallSeed(1), failed});
  return j;
}

TEST(wheelchair_report, WritesTheSections) {
  const std::string path = TempPath("page.html");
  WriteWheelchairReportHtml(path, MakeReport());
  ASSERT_TRUE(Exists(path));
  EXPECT_FALSE(Exists(path + ".tmp"));
  const std::string html = ReadFile(path);
  EXPECT_TRUE(Contains(html, "<!DOCTYPE html>"));
  EXPECT_TRUE(Contains(html, "wheelchair/door_arc"));
  EXPECT_TRUE(Contains(html, "scenarios/wheelchair/door_arc.yaml"));
  EXPECT_TRUE(Contains(html, ">FAIL</span>"));
  EXPECT_TRUE(Contains(html, kEscapedReason));
  EXPECT_FALSE(Contains(html, "<b>lost"));
  EXPECT_FALSE(Contains(html, "& stopped"));
  // One map per completed seed (the failed one has nothing to draw), one error-versus-distance plot, one IoU
  // histogram for the one class.
  EXPECT_EQ(Count(html, "<svg class=\"plot topdown\""), 1u);
  EXPECT_EQ(Count(html, "<svg class=\"plot scatter depth-error\""), 1u);
  EXPECT_EQ(Count(html, "<svg class=\"plot hist iou-hist\""), 1u);
  EXPECT_EQ(Count(html, "<svg"), 3u);
  EXPECT_TRUE(Contains(html, "<code>door_recall</code> n/a"));  // the seed's null metric
  EXPECT_TRUE(Contains(html, "door precision (paper)"));
  EXPECT_TRUE(Contains(html, "Beside the reference"));
  EXPECT_TRUE(Contains(html, "Tracking (CLEAR MOT)"));
  EXPECT_TRUE(Contains(html, "Per-seed summary"));
  EXPECT_TRUE(Contains(html, "class=\"phantom\""));
  EXPECT_TRUE(Contains(html, "class=\"truth-path\""));
  // The sections in the order of the page.
  const std::size_t criteria = html.find("id=\"criteria\""), reference = html.find("id=\"reference\""),
                    detection = html.find("id=\"detection\""), depth = html.find("id=\"depth\""),
                    mot = html.find("id=\"tracking\""), seed = html.find("id=\"seed-0\""),
                    summary = html.find("id=\"summary\"");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(criteria, reference);
  EXPECT_LT(reference, detection);
  EXPECT_LT(detection, depth);
  EXPECT_LT(depth, mot);
  EXPECT_LT(mot, seed);
  EXPECT_LT(seed, summary);
  // No scripts, no external references.
  EXPECT_FALSE(Contains(html, "<script"));
  EXPECT_FALSE(Contains(html, "http://"));
  EXPECT_FALSE(Contains(html, "https://"));
  // Deterministic.
  WriteWheelchairReportHtml(path, MakeReport());
  EXPECT_EQ(ReadFile(path), html);
}

TEST(wheelchair_report, OnlyTheRequiredFieldsGiveAPage) {
  const std::string path = TempPath("minimal.html");
  WriteWheelchairReportHtml(path, json{{"scenario", "wheelchair/empty"}, {"seeds", json::array({{{"seed", 7}}})}});
  const std::string html = ReadFile(path);
  EXPECT_TRUE(Contains(html, "wheelchair/empty"));
  EXPECT_TRUE(Contains(html, "Seed 7"));
  EXPECT_FALSE(Contains(html, "<svg"));
  EXPECT_FALSE(Contains(html, "id=\"detection\""));
  EXPECT_FALSE(Contains(html, "id=\"depth\""));
}

TEST(wheelchair_report, MissingRequiredFieldsAreNamed) {
  const std::string path = TempPath("missing.html");
  const auto expect_named = [&](const json& j, const std::string& field) {
    try {
      WriteWheelchairReportHtml(path, j);
      ADD_FAILURE() << "expected std::invalid_argument naming " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(Contains(e.what(), "'" + field + "'")) << e.what();
    }
    EXPECT_FALSE(Exists(path)) << "nothing may be left behind";
    EXPECT_FALSE(Exists(path + ".tmp"));
  };
  json j = MakeReport();
  j.erase("scenario");
  expect_named(j, "scenario");
  j = MakeReport();
  j["scenario"] = 3;
  expect_named(j, "scenario");
  j = MakeReport();
  j["seeds"] = json::object();
  expect_named(j, "seeds");
  j = MakeReport();
  j.erase("seeds");
  expect_named(j, "seeds");
  j = MakeReport();
  j["seeds"][1].erase("seed");
  expect_named(j, "seeds[1].seed");
  j = MakeReport();
  j["seeds"][0]["seed"] = "one";
  expect_named(j, "seeds[0].seed");
  EXPECT_THROW(WriteWheelchairReportHtml(path, json::array()), std::invalid_argument);
}

TEST(wheelchair_report, UnwritablePathIsNamedAndLeavesNothing) {
  const std::string missing_dir = "/nonexistent-wheelchair-report-dir/sub/wheelchair.html";
  try {
    WriteWheelchairReportHtml(missing_dir, MakeReport());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), missing_dir)) << e.what();
  }
  EXPECT_FALSE(Exists(missing_dir + ".tmp"));

  // A directory in the way: the temporary file is written, the rename fails, and the temporary file goes.
  const std::string dir = TempPath("dir_in_the_way");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755) == 0 || Exists(dir), true);
  try {
    WriteWheelchairReportHtml(dir, MakeReport());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), dir)) << e.what();
  }
  EXPECT_FALSE(Exists(dir + ".tmp"));
  ::rmdir(dir.c_str());
}

// Ref 001 Fig. 11's relative error, sliding average over `window` samples sorted by true distance.
json Sliding(std::vector<std::pair<double, double>> pts, std::size_t window) {
  std::sort(pts.begin(), pts.end());
  json out = json::array();
  for (std::size_t i = 0; i + window <= pts.size(); i += 1) {
    double x = 0.0, y = 0.0;
    for (std::size_t k = i; k < i + window; ++k) x += pts[k].first, y += pts[k].second;
    if (i % 10 == 0) out.push_back({x / window, y / window});
  }
  return out;
}

json DepthSamples(std::size_t n, json* sliding) {
  Lcg rng{42};
  json samples = json::array();
  std::vector<std::pair<double, double>> med, ctr;
  for (std::size_t i = 0; i < n; ++i) {
    const bool handle = i % 3 == 2;
    const double t = 1.0 + 5.0 * rng.Next();
    const double m = t * (1.0 + (0.004 + 0.004 * t) * rng.Symmetric() * 2.0) + (handle ? 0.01 : 0.0);
    double c = t * (1.0 + (0.01 + 0.006 * t) * rng.Symmetric() * 2.0);
    if (handle && rng.Next() < 0.05) c = t + 1.5 + rng.Next();  // the centre pixel hits the door behind
    json s = {{"class", handle ? "handle" : "door"}, {"true_m", t}, {"median_m", m}, {"seed", 1 + i % 3}};
    s["centre_m"] = (handle && i % 7 == 0) ? json(nullptr) : json(c);
    samples.push_back(s);
    med.emplace_back(t, 100.0 * std::abs(m - t) / t);
    if (!s["centre_m"].is_null()) ctr.emplace_back(t, 100.0 * std::abs(c - t) / t);
  }
  *sliding = {{"median", Sliding(med, 50)}, {"centre_pixel", Sliding(ctr, 50)}};
  return samples;
}

TEST(wheelchair_report, DepthScatterIsCapped) {
  json j = MakeReport();
  json sliding;
  j["depth"]["samples"] = DepthSamples(4000, &sliding);
  j["depth"]["sliding"] = sliding;
  const std::string path = TempPath("dense.html");
  WriteWheelchairReportHtml(path, j);
  const std::string html = ReadFile(path);
  std::size_t markers = 0;
  for (std::size_t at = html.find("class=\"samples\" d=\""); at != std::string::npos;
       at = html.find("class=\"samples\" d=\"", at + 1)) {
    const std::size_t start = at + 19, end = html.find('"', start);
    markers += Count(html.substr(start, end - start), "M");
  }
  EXPECT_GT(markers, 2000u);
  EXPECT_LE(markers, 3000u);
  EXPECT_TRUE(Contains(html, "points drawn (one sample in every 3)"));
  EXPECT_LT(html.size(), 1024u * 1024u);
}

TEST(wheelchair_report, MapsForTheFirstTwelveSeedsOnly) {
  json j = MakeReport();
  j["seeds"] = json::array();
  for (int i = 0; i < 14; ++i) j["seeds"].push_back(SmallSeed(100 + i));
  const std::string path = TempPath("many.html");
  WriteWheelchairReportHtml(path, j);
  const std::string html = ReadFile(path);
  EXPECT_EQ(Count(html, "<svg class=\"plot topdown\""), 12u);
  EXPECT_TRUE(Contains(html, "first 12 of 14 seeds only"));
  EXPECT_TRUE(Contains(html, "Seed 113"));
}

// ------------------------------------------------------------------------------------------------------------
// The demo page: two rooms off a corridor, an arc through a door, drifting odometry, an approach.

json Rect(const std::string& name, const std::string& cls, double cx, double cy, double sx, double sy,
          double yaw_deg) {
  return {{"name", name}, {"class", cls}, {"cx", cx}, {"cy", cy}, {"sx", sx}, {"sy", sy}, {"yaw_deg", yaw_deg}};
}

json DemoSeed(int seed, bool approach) {
  Lcg rng{static_cast<std::uint64_t>(seed) * 7919u};
  json s = {{"seed", seed}, {"completed", true}, {"failure_reason", ""}, {"wall_s", 3.0 + seed * 0.1},
            {"sim_duration_s", 40.0}};
  s["metrics"] = {{"door_precision", 0.92 - 0.01 * seed}, {"door_recall", 0.88}, {"handle_precision", 0.81},
                  {"handle_recall", nullptr}, {"map_missed", seed % 2}, {"map_phantoms", 1},
                  {"t265_drift_pct", 1.1 + 0.2 * seed}, {"wheel_drift_pct", 3.4}};
  json scene = json::array();
  // Corridor along x from 0 to 10 m, 2 m wide; rooms to the north.
  scene.push_back(Rect("wall_s", "wall", 5.0, -1.0, 10.0, 0.12, 0));
  scene.push_back(Rect("wall_n_a", "wall", 1.5, 1.0, 3.0, 0.12, 0));
  scene.push_back(Rect("wall_n_b", "wall", 5.5, 1.0, 5.0, 0.12, 0));
  scene.push_back(Rect("wall_n_c", "wall", 9.6, 1.0, 0.8, 0.12, 0));
  scene.push_back(Rect("wall_room", "wall", 5.0, 5.0, 10.0, 0.12, 0));
  scene.push_back(Rect("wall_mid", "wall", 5.0, 3.0, 4.0, 0.12, 90));
  scene.push_back(Rect("door_1", "door", 3.45, 1.0, 0.9, 0.05, 0));
  scene.push_back(Rect("door_2", "door", 8.6, 1.0, 0.9, 0.05, 0));
  scene.push_back(Rect("door_3", "door", 8.4, 1.65, 0.9, 0.05, 225));  // open, swung into the room
  scene.push_back(Rect("handle_1", "handle", 3.8, 0.95, 0.12, 0.03, 0));
  scene.push_back(Rect("handle_2", "handle", 8.95, 0.95, 0.12, 0.03, 0));
  scene.push_back(Rect("cabinet", "other", 1.2, 4.3, 1.0, 0.5, 10));
  s["scene"] = scene;
  // Path: along the corridor, then an arc up through door_2's neighbour gap into the room.
  json truth = json::array(), odom = json::array(), wheel = json::array();
  double ex = 0.0, ey = 0.0, wx = 0.0, wy = 0.0;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.1 * i;
    double x, y, yaw;
    if (i <= 280) {
      x = 0.5 + 7.0 * i / 280.0;
      y = 0.0;
      yaw = 0.0;
    } else {
      const double a = (i - 280) / 120.0 * (kPi / 2.0);
      x = 7.5 + 1.5 * std::sin(a);
      y = 1.5 - 1.5 * std::cos(a);
      yaw = a;
      x = std::min(x, 9.0);
      y += (i - 280) / 120.0 * 1.2;
    }
    ex += 0.0009 * (1 + seed % 3) + 0.0004 * rng.Symmetric();
    ey += 0.0006 + 0.0003 * rng.Symmetric();
    wx -= 0.0015;
    wy += 0.0022 + 0.0005 * rng.Symmetric();
    truth.push_back({t, x, y, yaw});
    odom.push_back({t, x + ex, y + ey, yaw + 0.002 * i / n});
    wheel.push_back({t, x + wx, y + wy, yaw - 0.01 * i / n});
  }
  s["truth_path"] = truth;
  s["odom_path"] = odom;
  s["wheel_odom_path"] = wheel;
  s["map_truth"] = json::array({
      {{"name", "door_1"}, {"class", "door"}, {"x", 3.45}, {"y", 1.0}, {"z", 1.0}, {"expected", true}},
      {{"name", "handle_1"}, {"class", "handle"}, {"x", 3.8}, {"y", 0.95}, {"z", 1.0}, {"expected", true}},
      {{"name", "door_2"}, {"class", "door"}, {"x", 8.6}, {"y", 1.0}, {"z", 1.0}, {"expected", true}},
      {{"name", "handle_2"}, {"class", "handle"}, {"x", 8.95}, {"y", 0.95}, {"z", 1.0}, {"expected", true}},
      {{"name", "door_3"}, {"class", "door"}, {"x", 8.4}, {"y", 1.65}, {"z", 1.0}, {"expected", false}},
  });
  s["map_entries"] = json::array({
      {{"id", 1}, {"class", "door"}, {"x", 3.52}, {"y", 0.93}, {"z", 1.0}, {"observations", 41}, {"matched", "door_1"},
       {"error_m", 0.1}},
      {{"id", 2}, {"class", "handle"}, {"x", 3.86}, {"y", 0.86}, {"z", 1.0}, {"observations", 18},
       {"matched", "handle_1"}, {"error_m", 0.11}},
      {{"id", 3}, {"class", "door"}, {"x", 8.5}, {"y", 1.08}, {"z", 1.0}, {"observations", 33}, {"matched", "door_2"},
       {"error_m", 0.13}},
      {{"id", 4}, {"class", "door"}, {"x", 5.9}, {"y", -0.9}, {"z", 1.0}, {"observations", 4}, {"matched", nullptr},
       {"error_m", nullptr}},
      {{"id", 5}, {"class", "handle"}, {"x", 6.4}, {"y", 1.1}, {"z", 1.0}, {"observations", 2}, {"matched", nullptr},
       {"error_m", nullptr}},
  });
  if (approach) {
    s["approach"] = {{"target", "door_2"}, {"success", seed != 3}, {"stop_pose", {8.6, 0.1, kPi / 2}},
                     {"final_pose", {8.63, 0.14, kPi / 2 + 0.05}}, {"position_error_m", 0.04},
                     {"heading_error_deg", 2.9}, {"time_to_arrive_s", 14.2}, {"handle_found", true},
                     {"handle_error_m", 0.05}, {"state", "arrived"}};
    s["metrics"]["approach_success"] = seed != 3 ? 1 : 0;
    s["metrics"]["approach_position_error_m"] = 0.04;
  }
  return s;
}

json DemoReport() {
  json j = {{"scenario", "wheelchair/door_arc"},
            {"scenario_file", "scenarios/wheelchair/door_arc.yaml"},
            {"description", "The chair drives down a corridor past two doors and arcs into the room; YOLO-style "
                            "detections of doors and handles, median depth over the box, SORT tracking and a "
                            "semantic map, scored against the simulator (ref 001)."},
            {"passed", false},
            {"wall_s", 12.3},
            {"mode", "approach"}};
  j["criteria"] = json::array({
      {{"name", "door precision"}, {"metric", "door_precision"}, {"op", ">="}, {"threshold", 0.8}, {"value", 0.9},
       {"passed", true}, {"reference", "ref 001 Table 3: 0.90"}},
      {{"name", "door recall"}, {"metric", "door_recall"}, {"op", ">="}, {"threshold", 0.9}, {"value", 0.86},
       {"passed", false}, {"reference", "ref 001 Table 3: 0.94"}},
      {{"name", "median depth error"}, {"metric", "depth_median_pct"}, {"op", "<="}, {"threshold", 3.0},
       {"value", nullptr}, {"passed", nullptr}, {"reference", "ref 001 Fig. 11"}},
  });
  j["metrics"] = {{"door_precision", 0.9},        {"door_recall", 0.86},    {"handle_precision", 0.8},
                  {"handle_recall", 0.71},        {"depth_median_pct", nullptr}, {"mota_all", 0.74},
                  {"map_missed", 1},              {"map_phantoms", 2},      {"t265_drift_pct", 1.4},
                  {"wheel_drift_pct", 3.6},       {"approach_success_rate", 0.67}};
  j["reference_table"] = json::array({
      {{"quantity", "door precision"}, {"reference", 0.90}, {"measured", 0.91}, {"unit", ""}},
      {{"quantity", "door recall"}, {"reference", 0.94}, {"measured", 0.86}, {"unit", ""}},
      {{"quantity", "handle precision"}, {"reference", 0.83}, {"measured", 0.80}, {"unit", ""}},
      {{"quantity", "median depth error, doors"}, {"reference", 1.5}, {"measured", nullptr}, {"unit", "%"}},
  });
  Lcg rng{5};
  json door_ious = json::array(), handle_ious = json::array();
  for (int i = 0; i < 300; ++i) door_ious.push_back(std::min(0.99, 0.55 + 0.4 * std::sqrt(rng.Next())));
  for (int i = 0; i < 120; ++i) handle_ious.push_back(std::min(0.97, 0.5 + 0.45 * rng.Next()));
  j["detection"] = {
      {"door", {{"detections", 330}, {"truths", 349}, {"tp", 300}, {"fp", 30}, {"fn", 49}, {"precision", 0.909},
                {"recall", 0.86}, {"iou_mean", 0.82}, {"iou_median", 0.84}, {"iou_std", 0.09},
                {"share_best_iou_above_half", 0.88}, {"matched_ious", door_ious}}},
      {"handle", {{"detections", 150}, {"truths", 169}, {"tp", 120}, {"fp", 30}, {"fn", 49}, {"precision", 0.8},
                  {"recall", 0.71}, {"iou_mean", 0.72}, {"iou_median", nullptr}, {"iou_std", 0.13},
                  {"share_best_iou_above_half", 0.74}, {"matched_ious", handle_ious}}}};
  const auto stats = [](double n, double med_cm, double pct, double bias) {
    return json{{"n", n},          {"median_cm", med_cm}, {"mean_cm", med_cm * 1.2}, {"std_cm", med_cm * 0.8},
                {"median_pct", pct}, {"mean_pct", pct * 1.2}, {"std_pct", pct * 0.7}, {"mean_true_m", 3.4},
                {"signed_mean_cm", bias}};
  };
  json sliding;
  j["depth"] = {
      {"methods",
       {{"median", {{"all", stats(4000, 4.1, 1.2, -0.8)}, {"door", stats(2667, 3.9, 1.1, -1.0)},
                    {"handle", stats(1333, 4.6, 1.4, 0.3)}}},
        {"centre_pixel", {{"all", stats(3810, 9.0, 2.6, 4.0)}, {"door", stats(2667, 7.5, 2.2, 0.2)},
                          {"handle", stats(1143, 14.0, 4.1, 18.0)}}}}},
      {"bands", json::array({})},
      {"samples", DepthSamples(4000, &sliding)},
      {"sliding", sliding}};
  for (const char* band : {"1-2 m", "2-3 m", "3-4 m", "4-5 m", "5-6 m"})
    for (const char* method : {"median", "centre_pixel"}) {
      json b = stats(400, 2.0, 1.0, 0.1);
      b["band"] = band;
      b["class"] = "all";
      b["method"] = method;
      j["depth"]["bands"].push_back(b);
    }
  j["mot"] = {{"all", {{"frames", 400}, {"truths", 1800}, {"matches", 1500}, {"false_positives", 80},
                       {"misses", 300}, {"id_switches", 12}, {"fragmentations", 20}, {"mota", 0.78},
                       {"motp_iou", 0.8}, {"truth_objects", 5}, {"track_ids", 9}, {"mostly_tracked", 4},
                       {"mostly_lost", 0}}},
              {"door", {{"frames", 400}, {"mota", 0.82}, {"motp_iou", nullptr}}},
              {"handle", {{"frames", 400}, {"mota", 0.61}, {"motp_iou", 0.7}}}};
  j["seeds"] = json::array({DemoSeed(1, true), DemoSeed(2, true), DemoSeed(3, true),
                            {{"seed", 4}, {"completed", false}, {"failure_reason", kRawReason}, {"wall_s", 0.4}}});
  return j;
}

TEST(wheelchair_report, WritesTheDemoPage) {
  const std::string path = ::testing::TempDir() + "wheelchair_report_demo.html";
  WriteWheelchairReportHtml(path, DemoReport());
  const std::string html = ReadFile(path);
  EXPECT_EQ(Count(html, "<svg class=\"plot topdown\""), 3u);
  EXPECT_EQ(Count(html, "<svg class=\"plot hist iou-hist\""), 2u);
  EXPECT_EQ(Count(html, "class=\"stop-pose\""), 3u);
  EXPECT_TRUE(Contains(html, kEscapedReason));
  EXPECT_FALSE(Contains(html, kRawReason));
}

}  // namespace
}  // namespace scenarios
