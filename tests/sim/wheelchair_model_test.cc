// The smart wheelchair of ref 001 (models/robots/wheelchair.xml) driving physically in its two scenes
// (scenes/wheelchair_lab.xml, scenes/home_corridor.xml): it compiles into them without warnings, rests on its four
// wheels, drives straight and at 1 m/s under equal wheel-speed commands, turns on the spot about its rear axle under
// opposite ones, and its D435 colour camera looks forward and sees the doors and handles the scenes name for the
// simulated detector. The chair is spliced into the scene text here (its body, assets and actuators), the way a
// composer would add it; PNGs from its camera and the scenes' overview cameras are written to /tmp for inspection.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/offscreen_renderer.h"
#include "sim/world.h"
#include "model_test_support.h"
#include "sim_test_support.h"

namespace {

using sim_test::Between;
using sim_test::Gl;
using sim_test::ReadText;
using sim_test::SourcePath;
using sim_test::WritePng;

constexpr double kWheelRadius = 0.17;  // m, the tyre geoms' radius
constexpr double kTrackWidth = 0.56;   // m, between the drive wheels' mid-planes

// The scene with the wheelchair's body (placed at (x, y) on the floor, turned by yaw_deg), its materials and its
// actuators spliced in.
std::string SceneWithChair(const std::string& scene_file, double x, double y, double yaw_deg) {
  const std::string chair = ReadText(SourcePath("models/robots/wheelchair.xml"));
  std::string body = Between(chair, "<worldbody>", "</worldbody>");
  const std::string tag = "<body name=\"wheelchair\" pos=\"0 0 0\">";
  const size_t at = body.find(tag);
  if (at == std::string::npos) throw std::runtime_error("wheelchair.xml: no top-level <body name=\"wheelchair\">");
  std::ostringstream placed;
  placed << "<body name=\"wheelchair\" pos=\"" << x << " " << y << " 0\" euler=\"0 0 " << yaw_deg << "\">";
  body.replace(at, tag.size(), placed.str());
  std::string xml = ReadText(scene_file);
  xml.insert(xml.find("</asset>"), Between(chair, "<asset>", "</asset>"));
  xml.insert(xml.rfind("</worldbody>"), body);
  xml.insert(xml.rfind("</mujoco>"), "<actuator>" + Between(chair, "<actuator>", "</actuator>") + "</actuator>\n");
  return xml;
}

std::string Lab() { return SourcePath("scenes/wheelchair_lab.xml"); }
std::string Corridor() { return SourcePath("scenes/home_corridor.xml"); }

bool StartsWith(const char* s, const std::string& prefix) { return s && std::string(s).rfind(prefix, 0) == 0; }

// A compiled scene with the chair and handles to its parts.
class ChairSim {
 public:
  ChairSim(const std::string& scene_file, double x, double y, double yaw_deg)
      : model_(sim::CompileMjcf(SceneWithChair(scene_file, x, y, yaw_deg), scene_file + " + wheelchair")),
        data_(mj_makeData(model_.get())) {
    chair_ = Id(mjOBJ_BODY, "wheelchair");
    base_ = Id(mjOBJ_SITE, "base");
    left_ = Id(mjOBJ_ACTUATOR, "drive_left");
    right_ = Id(mjOBJ_ACTUATOR, "drive_right");
    mj_forward(model_.get(), data_.get());
  }
  const mjModel* m() const { return model_.get(); }
  mjData* d() { return data_.get(); }
  int Id(mjtObj type, const char* name) const {
    const int id = mj_name2id(model_.get(), type, name);
    EXPECT_GE(id, 0) << "no object named " << name;
    return id;
  }
  bool IsChairGeom(int geom) const {
    for (int b = model_->geom_bodyid[geom]; b > 0; b = model_->body_parentid[b]) {
      if (b == chair_) return true;
    }
    return false;
  }
  int chair() const { return chair_; }

  // Holds the wheel-speed commands (rad/s) for `seconds`; returns the largest |pitch| (rad) seen.
  double Drive(double left_radps, double right_radps, double seconds) {
    double max_pitch = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / model_->opt.timestep));
    for (int i = 0; i < steps; ++i) {
      data_->ctrl[left_] = left_radps;
      data_->ctrl[right_] = right_radps;
      mj_step(model_.get(), data_.get());
      max_pitch = std::max(max_pitch, std::abs(Pitch()));
    }
    return max_pitch;
  }
  std::array<double, 3> BasePosition() const {
    const double* p = data_->site_xpos + 3 * base_;
    return {p[0], p[1], p[2]};
  }
  // Rotation of the base site: R[3 * row + col], columns = site axes in the world.
  const double* BaseR() const { return data_->site_xmat + 9 * base_; }
  double Yaw() const { return std::atan2(BaseR()[3], BaseR()[0]); }
  double Pitch() const { return std::asin(-BaseR()[6]); }
  double Roll() const { return std::atan2(BaseR()[7], BaseR()[8]); }

 private:
  sim::ModelPtr model_;
  sim::DataPtr data_;
  int chair_ = -1, base_ = -1, left_ = -1, right_ = -1;
};

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// ---------------------------------------------------------------------------------------------------------------
// Model and scene contents.

TEST(WheelchairModel, CompilesAloneAndIntoBothScenesWithoutWarnings) {
  EXPECT_NO_THROW(sim::CompileMjcf(ReadText(SourcePath("models/robots/wheelchair.xml")), "wheelchair.xml"));
  EXPECT_NO_THROW(sim::CompileMjcf(ReadText(Lab()), "wheelchair_lab.xml"));
  EXPECT_NO_THROW(sim::CompileMjcf(ReadText(Corridor()), "home_corridor.xml"));
  EXPECT_NO_THROW(ChairSim(Lab(), -1.0, 0.0, 0.0));
  EXPECT_NO_THROW(ChairSim(Corridor(), -5.0, 0.0, 0.0));
}

TEST(WheelchairModel, HasTheNamedJointsActuatorsSitesAndCamera) {
  ChairSim s(Lab(), -1.0, 0.0, 0.0);
  const mjModel* m = s.m();
  const int root = s.Id(mjOBJ_JOINT, "root");
  ASSERT_GE(root, 0);
  EXPECT_EQ(m->jnt_type[root], mjJNT_FREE);
  for (const char* j : {"wheel_left", "wheel_right", "caster_left_swivel", "caster_right_swivel", "caster_left_roll",
                        "caster_right_roll"}) {
    const int id = s.Id(mjOBJ_JOINT, j);
    ASSERT_GE(id, 0);
    EXPECT_EQ(m->jnt_type[id], mjJNT_HINGE) << j;
  }
  for (const char* a : {"drive_left", "drive_right"}) {
    const int id = s.Id(mjOBJ_ACTUATOR, a);
    ASSERT_GE(id, 0);
    EXPECT_EQ(m->actuator_trntype[id], mjTRN_JOINT);
    // Velocity servo: bias = -kv * qvel, and the commanded top speed (1 m/s at the rim) is inside the ctrl range.
    EXPECT_GT(m->actuator_gainprm[id * mjNGAIN], 0.0);
    EXPECT_EQ(m->actuator_biasprm[id * mjNBIAS + 2], -m->actuator_gainprm[id * mjNGAIN]);
    EXPECT_GT(m->actuator_ctrlrange[2 * id + 1], 1.0 / kWheelRadius);
  }
  EXPECT_EQ(m->actuator_trnid[2 * s.Id(mjOBJ_ACTUATOR, "drive_left")], s.Id(mjOBJ_JOINT, "wheel_left"));
  EXPECT_EQ(m->actuator_trnid[2 * s.Id(mjOBJ_ACTUATOR, "drive_right")], s.Id(mjOBJ_JOINT, "wheel_right"));
  for (const char* site : {"base", "d435", "t265"}) EXPECT_GE(s.Id(mjOBJ_SITE, site), 0);
  EXPECT_GE(s.Id(mjOBJ_CAMERA, "d435_color"), 0);
  // Drive wheels: radius and track that control/differential_drive_kinematics.h assumes.
  const int tl = s.Id(mjOBJ_GEOM, "tyre_left"), tr = s.Id(mjOBJ_GEOM, "tyre_right");
  EXPECT_DOUBLE_EQ(m->geom_size[3 * tl], kWheelRadius);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * tr], kWheelRadius);
  const double* pl = s.d()->geom_xpos + 3 * tl;
  const double* pr = s.d()->geom_xpos + 3 * tr;
  EXPECT_NEAR(std::hypot(pl[0] - pr[0], pl[1] - pr[1]), kTrackWidth, 1e-9);
  // About 100 kg with the occupant.
  EXPECT_GT(m->body_subtreemass[s.chair()], 90.0);
  EXPECT_LT(m->body_subtreemass[s.chair()], 115.0);
}

// Every door and handle is findable by its name prefix, and the sites sit where the scene header says.
void ExpectDoorsAndHandles(const mjModel* m, mjData* d, int doors) {
  for (int k = 1; k <= doors; ++k) {
    const std::string door = "door_" + std::to_string(k), handle = "handle_" + std::to_string(k);
    int door_geoms = 0, handle_geoms = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      door_geoms += StartsWith(name, door + "_");
      handle_geoms += StartsWith(name, handle + "_");
    }
    EXPECT_GE(door_geoms, 3) << door;
    EXPECT_GE(handle_geoms, 2) << handle;
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, door.c_str()), 0) << door;
    EXPECT_GE(mj_name2id(m, mjOBJ_BODY, handle.c_str()), 0) << handle;
    const int dc = mj_name2id(m, mjOBJ_SITE, (door + "_centre").c_str());
    const int hc = mj_name2id(m, mjOBJ_SITE, (handle + "_centre").c_str());
    ASSERT_GE(dc, 0) << door;
    ASSERT_GE(hc, 0) << handle;
    EXPECT_NEAR(d->site_xpos[3 * dc + 2], 1.03, 0.03) << door;  // leaf centre: 1.05 (lab) / 1.015 (corridor)
    EXPECT_NEAR(d->site_xpos[3 * hc + 2], 1.0, 0.001) << handle;
    // The handle's grip is in front of the leaf's face (along the site's outward normal, its x axis) and within
    // the leaf's half-width of its centre.
    const double* n = d->site_xmat + 9 * dc;
    double along = 0, across = 0;
    for (int i = 0; i < 3; ++i) {
      const double diff = d->site_xpos[3 * hc + i] - d->site_xpos[3 * dc + i];
      along += diff * n[3 * i];
      across += diff * n[3 * i + 1];
    }
    EXPECT_GT(along, 0.03) << handle;
    EXPECT_LT(along, 0.08) << handle;
    EXPECT_LT(std::abs(across), 0.45) << handle;
    EXPECT_GT(std::abs(across), 0.25) << handle;  // near the free edge
  }
  // Nothing else is called door_* / handle_*.
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (!StartsWith(name, "door_") && !StartsWith(name, "handle_")) continue;
    const std::string rest = std::string(name).substr(std::string(name).find('_') + 1);
    const int k = std::atoi(rest.c_str());
    EXPECT_TRUE(k >= 1 && k <= doors) << name;
  }
}

TEST(WheelchairLab, FourDoorsOnAnArcFacingTheStart) {
  const sim::ModelPtr m = sim::CompileMjcf(ReadText(Lab()), "wheelchair_lab.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  ExpectDoorsAndHandles(m.get(), d.get(), 4);
  const int start = mj_name2id(m.get(), mjOBJ_SITE, "wheelchair_start");
  ASSERT_GE(start, 0);
  const double cx = d->site_xpos[3 * start], cy = d->site_xpos[3 * start + 1];
  std::set<std::string> leaf_colours;
  for (int k = 1; k <= 4; ++k) {
    const std::string name = "door_" + std::to_string(k);
    const int s = mj_name2id(m.get(), mjOBJ_SITE, (name + "_centre").c_str());
    const double dx = cx - d->site_xpos[3 * s], dy = cy - d->site_xpos[3 * s + 1];
    const double r = std::hypot(dx, dy);
    EXPECT_NEAR(r, 3.0, 0.05) << name;
    const double* R = d->site_xmat + 9 * s;
    EXPECT_GT((R[0] * dx + R[3] * dy) / r, 0.999) << name << " does not face the start";
    // In the middle of the lab: at least 1.5 m from every wall (x = +-5, y = +-4).
    EXPECT_LT(std::abs(d->site_xpos[3 * s]), 3.5) << name;
    EXPECT_LT(std::abs(d->site_xpos[3 * s + 1]), 2.5) << name;
    const int leaf = mj_name2id(m.get(), mjOBJ_GEOM, (name + "_leaf").c_str());
    ASSERT_GE(leaf, 0);
    leaf_colours.insert(mj_id2name(m.get(), mjOBJ_MATERIAL, m->geom_matid[leaf]));
  }
  EXPECT_EQ(leaf_colours.size(), 4u);
}

TEST(HomeCorridor, FiveDoorsOneOpen) {
  const sim::ModelPtr m = sim::CompileMjcf(ReadText(Corridor()), "home_corridor.xml");
  sim::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  ExpectDoorsAndHandles(m.get(), d.get(), 5);
  // The leaf of door_3 stands open (its normal turned away from the doorway's); the others are shut in their openings.
  for (int k = 1; k <= 5; ++k) {
    const std::string n = std::to_string(k);
    const int leaf = mj_name2id(m.get(), mjOBJ_SITE, ("door_" + n + "_centre").c_str());
    const int way = mj_name2id(m.get(), mjOBJ_SITE, ("doorway_" + n + "_centre").c_str());
    ASSERT_GE(way, 0);
    const double* a = d->site_xmat + 9 * leaf;
    const double* b = d->site_xmat + 9 * way;
    const double cos_angle = a[0] * b[0] + a[3] * b[3] + a[6] * b[6];
    if (k == 3) {
      EXPECT_LT(cos_angle, 0.5) << "door_3 should be open";
    } else {
      EXPECT_GT(cos_angle, 0.9999) << "door_" << n << " should be closed";
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Driving.

TEST(WheelchairModel, RestsLevelOnItsFourWheels) {
  ChairSim s(Lab(), -3.0, 0.0, 0.0);
  s.Drive(0, 0, 0.5);
  const auto p_half = s.BasePosition();
  s.Drive(0, 0, 0.5);
  const auto p_end = s.BasePosition();
  EXPECT_LT(std::abs(p_end[2] - p_half[2]), 1e-4);
  EXPECT_LT(std::abs(p_end[2]), 0.003);  // base on the floor, within the soft contacts' give
  EXPECT_LT(std::abs(s.Pitch()), 0.5 * M_PI / 180);
  EXPECT_LT(std::abs(s.Roll()), 0.5 * M_PI / 180);
  EXPECT_LT(std::hypot(p_end[0] + 3.0, p_end[1]), 1e-3);  // does not creep
  std::set<std::string> touching;
  const mjModel* m = s.m();
  for (int c = 0; c < s.d()->ncon; ++c) {
    const mjContact& con = s.d()->contact[c];
    EXPECT_GT(con.dist, -0.003) << "penetration";
    for (int g : {con.geom1, con.geom2}) {
      if (s.IsChairGeom(g)) touching.insert(mj_id2name(m, mjOBJ_GEOM, g));
    }
  }
  EXPECT_EQ(touching, (std::set<std::string>{"caster_left_tyre", "caster_right_tyre", "tyre_left", "tyre_right"}));
}

TEST(WheelchairModel, EqualWheelSpeedsDriveStraight) {
  ChairSim s(Lab(), -3.5, 0.0, 0.0);
  s.Drive(0, 0, 0.5);
  const double omega = 0.5 / kWheelRadius;  // 0.5 m/s
  s.Drive(omega, omega, 2.0);
  const auto p2 = s.BasePosition();
  s.Drive(omega, omega, 1.0);
  const auto p3 = s.BasePosition();
  EXPECT_LT(std::abs(p3[1]), 0.05) << "lateral drift";
  EXPECT_LT(std::abs(s.Yaw()), 1.0 * M_PI / 180);
  EXPECT_NEAR(p3[0] - p2[0], kWheelRadius * omega, 0.1 * kWheelRadius * omega) << "speed over the last second";
  EXPECT_GT(p3[0], -3.5 + 1.2);
}

TEST(WheelchairModel, OppositeWheelSpeedsTurnOnTheSpotAboutTheRearAxle) {
  ChairSim s(Lab(), -3.0, 0.0, 0.0);
  s.Drive(0, 0, 0.5);
  const auto p0 = s.BasePosition();
  // Left back, right forward: counter-clockwise at R (wr - wl) / track = 1.21 rad/s if nothing slipped.
  const double kinematic_rate = kWheelRadius * 4.0 / kTrackWidth;
  double turned = 0.0, last = s.Yaw(), max_offset = 0.0;
  for (int i = 0; i < 20; ++i) {
    s.Drive(-2.0, 2.0, 0.1);
    turned += Wrap(s.Yaw() - last);
    last = s.Yaw();
    const auto p = s.BasePosition();
    max_offset = std::max(max_offset, std::hypot(p[0] - p0[0], p[1] - p0[1]));
  }
  // The casters swing round and scrub, so the chair turns a little slower than the wheel kinematics say; the base
  // (rear axle centre) stays within a few centimetres of where it was.
  EXPECT_GT(turned, 0.75 * kinematic_rate * 2.0);
  EXPECT_LT(turned, 1.02 * kinematic_rate * 2.0);
  EXPECT_LT(max_offset, 0.08);
  EXPECT_LT(std::abs(s.Pitch()), 1.0 * M_PI / 180);
}

TEST(WheelchairModel, ReachesOneMetrePerSecond) {
  ChairSim s(Lab(), -4.3, 0.0, 0.0);
  s.Drive(0, 0, 0.5);
  // A step to the top speed: the wheels spin up against the 40 N m limit and the chair pitches back onto its
  // anti-tip rollers (an unramped command; the controllers limit acceleration to 0.8 m/s^2).
  const double max_pitch = s.Drive(1.0 / kWheelRadius, 1.0 / kWheelRadius, 2.5);
  const auto a = s.BasePosition();
  s.Drive(1.0 / kWheelRadius, 1.0 / kWheelRadius, 0.5);
  const auto b = s.BasePosition();
  EXPECT_NEAR(std::hypot(b[0] - a[0], b[1] - a[1]) / 0.5, 1.0, 0.05);
  EXPECT_LT(max_pitch, 15.0 * M_PI / 180) << "caught by the anti-tip rollers";
  EXPECT_LT(std::abs(s.Pitch()), 0.5 * M_PI / 180) << "back on four wheels";
}

TEST(WheelchairModel, CameraLooksForwardTiltedDown) {
  ChairSim s(Lab(), -1.0, 0.0, 0.0);
  s.Drive(0, 0, 0.5);
  const mjModel* m = s.m();
  const int cam = s.Id(mjOBJ_CAMERA, "d435_color");
  const double* R = s.d()->cam_xmat + 9 * cam;
  const double axis[3] = {-R[2], -R[5], -R[8]};  // MuJoCo cameras look along their -z
  EXPECT_GT(axis[0], 0.98);
  EXPECT_NEAR(std::asin(-axis[2]), 10.0 * M_PI / 180, 0.5 * M_PI / 180);  // 10 deg down
  EXPECT_NEAR(s.d()->cam_xpos[3 * cam + 2], 1.10, 0.005);
  EXPECT_NEAR(m->cam_fovy[cam], 42.6, 1e-9);
  // Image right is the chair's right (-y).
  EXPECT_LT(R[3], -0.99);
  // The `d435` site is the optical centre in the OpenCV convention: z along the axis, y down in the image.
  const int site = s.Id(mjOBJ_SITE, "d435");
  const double* S = s.d()->site_xmat + 9 * site;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.d()->site_xpos[3 * site + i], s.d()->cam_xpos[3 * cam + i], 1e-9);
    EXPECT_NEAR(S[3 * i + 2], axis[i], 1e-6);
    EXPECT_NEAR(S[3 * i], R[3 * i], 1e-6);
    EXPECT_NEAR(S[3 * i + 1], -R[3 * i + 1], 1e-6);
  }
  // The T265 looks level along +x.
  const int t265 = s.Id(mjOBJ_SITE, "t265");
  EXPECT_GT(s.d()->site_xmat[9 * t265 + 2], 0.9999);
}

// ---------------------------------------------------------------------------------------------------------------
// Rendering.

// Names of the geoms seen in a segmentation image, with their pixel counts.
std::map<std::string, int> VisibleGeoms(const mjModel* m, const cv::Mat& seg) {
  std::map<std::string, int> seen;
  for (int r = 0; r < seg.rows; ++r) {
    for (int c = 0; c < seg.cols; ++c) {
      const int g = seg.at<int>(r, c);
      if (g < 0) continue;
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      seen[name ? name : "#" + std::to_string(g)]++;
    }
  }
  return seen;
}

int PixelsWithPrefix(const std::map<std::string, int>& seen, const std::string& prefix) {
  int n = 0;
  for (const auto& [name, count] : seen) {
    if (name.rfind(prefix, 0) == 0) n += count;
  }
  return n;
}

struct Views {
  sim::RenderedImages chair, overview;
};

Views RenderScene(ChairSim& s, const std::string& stem) {
  s.Drive(0, 0, 0.5);
  sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
  Views v;
  renderer.RenderRgbd(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &v.chair);
  renderer.RenderSegmentation(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &v.chair);
  renderer.RenderRgbd(s.d(), s.Id(mjOBJ_CAMERA, "overview"), &v.overview);
  WritePng("/tmp/" + stem + "_d435.png", v.chair.rgb);
  WritePng("/tmp/" + stem + "_overview.png", v.overview.rgb);
  return v;
}

TEST(WheelchairRender, LabStartViewShowsTheMiddleDoorsAndHandlesButNotTheChair) {
  ChairSim s(Lab(), -1.0, 0.0, 0.0);
  const Views v = RenderScene(s, "wheelchair_lab");
  const auto seen = VisibleGeoms(s.m(), v.chair.segmentation);
  for (const char* prefix : {"door_2_leaf", "door_3_leaf", "handle_2_", "handle_3_"}) {
    EXPECT_GT(PixelsWithPrefix(seen, prefix), 20) << prefix;
  }
  for (const auto& [name, count] : seen) {
    const int g = mj_name2id(s.m(), mjOBJ_GEOM, name.c_str());
    EXPECT_FALSE(g >= 0 && s.IsChairGeom(g)) << "the chair sees its own " << name;
  }
  // Depth along the optical axis to the far wall (x = 5) from the camera at x = -0.42, 10 deg down: the floor
  // is hit first, at 1.10 / tan(10 deg) = 6.2 m, beyond the wall, so the image centre sees the wall at 5.5 m.
  EXPECT_NEAR(v.chair.depth.at<float>(240, 320), 5.42 / std::cos(10.0 * M_PI / 180), 0.05);
}

// From the start (-1, 0), turned to face door k on the arc: door k and its handle fill a good part of the image.
TEST(WheelchairRender, LabChairTurnedToEachDoorSeesItAndItsHandle) {
  const double angles_deg[] = {45, 15, -15, -45};
  for (int k = 1; k <= 4; ++k) {
    ChairSim s(Lab(), -1.0, 0.0, angles_deg[k - 1]);
    s.Drive(0, 0, 0.3);
    sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
    sim::RenderedImages img;
    renderer.RenderRgbd(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &img);
    renderer.RenderSegmentation(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &img);
    WritePng("/tmp/wheelchair_lab_d435_door_" + std::to_string(k) + ".png", img.rgb);
    const auto seen = VisibleGeoms(s.m(), img.segmentation);
    const std::string n = std::to_string(k);
    EXPECT_GT(PixelsWithPrefix(seen, "door_" + n + "_leaf"), 640 * 480 / 5) << "door_" << n;
    EXPECT_GT(PixelsWithPrefix(seen, "handle_" + n + "_"), 100) << "handle_" << n;
  }
}

TEST(WheelchairRender, CorridorStartViewShowsDoorsAndAHandle) {
  ChairSim s(Corridor(), -5.0, 0.0, 0.0);
  const Views v = RenderScene(s, "home_corridor");
  const auto seen = VisibleGeoms(s.m(), v.chair.segmentation);
  int doors_seen = 0;
  for (int k = 1; k <= 5; ++k) doors_seen += PixelsWithPrefix(seen, "door_" + std::to_string(k) + "_") > 100;
  EXPECT_GE(doors_seen, 3);
  EXPECT_GT(PixelsWithPrefix(seen, "handle_"), 10);
  for (const auto& [name, count] : seen) {
    const int g = mj_name2id(s.m(), mjOBJ_GEOM, name.c_str());
    EXPECT_FALSE(g >= 0 && s.IsChairGeom(g)) << "the chair sees its own " << name;
  }
}

// In the corridor, the chair pulled up to each side door (its back 4 cm from the opposite wall, facing the door, the
// camera aimed between the leaf's centre and the handle: 0.56 m from the leaf, the image is only 0.58 m wide there):
// a closed door fills the image and its handle is in view; through the open door_3 the chair sees into room C.
TEST(WheelchairRender, CorridorChairFacingEachSideDoor) {
  const sim::ModelPtr scene = sim::CompileMjcf(ReadText(Corridor()), "home_corridor.xml");
  sim::DataPtr scene_data(mj_makeData(scene.get()));
  mj_forward(scene.get(), scene_data.get());
  const double side[] = {1, -1, 1, -1};  // +1: left wall (+y)
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    const double door_x = scene_data->site_xpos[3 * mj_name2id(scene.get(), mjOBJ_SITE, ("doorway_" + n + "_centre").c_str())];
    const double handle_x = scene_data->site_xpos[3 * mj_name2id(scene.get(), mjOBJ_SITE, ("handle_" + n + "_centre").c_str())];
    const double x = k == 3 ? door_x : 0.5 * (door_x + handle_x);
    ChairSim s(Corridor(), x, -side[k - 1] * 0.40, side[k - 1] * 90.0);
    s.Drive(0, 0, 0.3);
    sim::OffscreenRenderer renderer(Gl(), s.m(), 640, 480);
    sim::RenderedImages img;
    renderer.RenderRgbd(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &img);
    renderer.RenderSegmentation(s.d(), s.Id(mjOBJ_CAMERA, "d435_color"), &img);
    WritePng("/tmp/home_corridor_d435_door_" + std::to_string(k) + ".png", img.rgb);
    const auto seen = VisibleGeoms(s.m(), img.segmentation);
    if (k == 3) {
      EXPECT_GT(PixelsWithPrefix(seen, "room_c_"), 640 * 480 / 4) << "room C through the open door";
      EXPECT_GT(PixelsWithPrefix(seen, "cabinet_"), 1000) << "the cabinet in room C";
    } else {
      EXPECT_GT(PixelsWithPrefix(seen, "door_" + n + "_leaf"), 640 * 480 / 2) << "door_" << n;
      EXPECT_GT(PixelsWithPrefix(seen, "handle_" + n + "_"), 300) << "handle_" << n;
    }
  }
}

// A bird's-eye view of the corridor and its rooms, for the documentation: the same scene without its ceiling,
// seen from a camera added above the -y side.
TEST(WheelchairRender, CorridorPlanView) {
  std::string xml = SceneWithChair(Corridor(), -5.0, 0.0, 0.0);
  const size_t c = xml.find("<geom name=\"ceiling\"");
  ASSERT_NE(c, std::string::npos);
  xml.erase(c, xml.find("/>", c) + 2 - c);
  xml.insert(xml.rfind("</worldbody>"),
             "<camera name=\"plan\" pos=\"0.6 -7.2 10.5\" xyaxes=\"1 0 0 0 0.8 0.6\" fovy=\"50\"/>\n");
  const sim::ModelPtr m = sim::CompileMjcf(xml, "home_corridor.xml without ceiling");
  sim::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  sim::OffscreenRenderer renderer(Gl(), m.get(), 640, 480);
  sim::RenderedImages img;
  renderer.RenderRgbd(d.get(), mj_name2id(m.get(), mjOBJ_CAMERA, "plan"), &img);
  WritePng("/tmp/home_corridor_plan.png", img.rgb);
  // Most of the image is the house, not the empty background.
  EXPECT_GT(cv::countNonZero(img.depth), 640 * 480 / 2);
}

}  // namespace
