// The workshop of paper 002 (scenes/workshop.xml, models/parts/, models/textures/) against its scene contract
// (docs/mobile_manipulator_design.md): it composes with the six parts without MuJoCo warnings, the committed
// textures are the generator's and OpenCV decodes them, the rendered dock marker gives the pose of site
// `dock_marker` to OpenCV's ArUco pose, the rendered chessboard's first corner lies at site `chessboard_origin`,
// 2 m aisles connect every area, and the parts follow the model contract (models/README.md).
// With WORKSHOP_IMAGE_DIR set, the rendered views are written there as PNGs (docs/images/workshop*.png).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "sim/offscreen_renderer.h"
#include "sim/world.h"
#include "sim_test_support.h"
#include "workshop_textures.h"

namespace {

using sim_test::SourcePath;
namespace wt = workshop_textures;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kMarkerSide = 0.15;  // m, the black square
constexpr double kSquare = 0.03;      // m, a chessboard square

sim::GlContext& Gl() {
  static sim::GlContext gl(sim::GlBackend::kOsmesa, kWidth, kHeight);
  return gl;
}

std::string PartName(int k) { return "part_" + std::to_string(k); }

sim::SceneSpec WorkshopSpec() {
  sim::SceneSpec spec;
  spec.scene_file = SourcePath("scenes/workshop.xml");
  for (int k = 1; k <= 6; ++k) spec.static_objects.push_back({PartName(k), SourcePath("models/parts/" + PartName(k) + ".xml")});
  return spec;
}

// The six parts on the table's wall-side two thirds (the chessboard stands on the +x third), yawed differently.
void PlacePartsOnTable(sim::World& w) {
  const Eigen::Isometry3d X_world_top = w.SitePose(w.FindSite("part_table_top"));
  const double xs[3] = {-0.45, -0.25, -0.05}, ys[2] = {-0.17, 0.15}, yaw_deg[6] = {20, -35, 0, 60, 15, -80};
  for (int k = 1; k <= 6; ++k) {
    Eigen::Isometry3d X_top_part = Eigen::Isometry3d::Identity();
    X_top_part.translation() << xs[(k - 1) % 3], ys[(k - 1) / 3], 0.0;
    X_top_part.linear() = Eigen::AngleAxisd(yaw_deg[k - 1] * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    w.SetStaticPose(PartName(k), X_world_top * X_top_part);
  }
  w.Forward();
}

cv::Mat RenderGray(sim::OffscreenRenderer& r, const sim::World& w, int camera, cv::Mat* rgb = nullptr) {
  sim::RenderedImages img;
  r.RenderRgbd(w, camera, &img);
  if (const char* dir = std::getenv("WORKSHOP_IMAGE_DIR")) {
    cv::Mat bgr;
    cv::cvtColor(img.rgb, bgr, cv::COLOR_RGB2BGR);
    cv::imwrite(std::string(dir) + "/" + (w.model()->names + w.model()->name_camadr[camera]) + ".png", bgr);
  }
  if (rgb) *rgb = img.rgb.clone();
  cv::Mat gray;
  cv::cvtColor(img.rgb, gray, cv::COLOR_RGB2GRAY);
  return gray;
}

double AngleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

Eigen::Isometry3d FromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Re;
  X.translation() << tvec[0], tvec[1], tvec[2];
  return X;
}

cv::Matx33d CameraMatrix(const perception::CameraIntrinsics& K) {
  return cv::Matx33d(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
}

// Axis-aligned bounds of a geom in the world: exact for boxes, rim samples for cylinders.
void GeomBounds(const mjModel* m, const mjData* d, int g, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
  const Eigen::Vector3d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  const mjtNum* s = m->geom_size + 3 * g;
  std::vector<Eigen::Vector3d> pts;
  if (m->geom_type[g] == mjGEOM_BOX) {
    for (int i = 0; i < 8; ++i) pts.emplace_back((i & 1 ? 1 : -1) * s[0], (i & 2 ? 1 : -1) * s[1], (i & 4 ? 1 : -1) * s[2]);
  } else if (m->geom_type[g] == mjGEOM_CYLINDER) {
    for (int i = 0; i < 360; ++i) {
      const double a = i * M_PI / 180.0;
      for (double z : {-s[1], s[1]}) pts.emplace_back(s[0] * std::cos(a), s[0] * std::sin(a), z);
    }
  } else {
    ADD_FAILURE() << "geom " << g << ": bounds of type " << m->geom_type[g] << " not handled";
    return;
  }
  *lo = Eigen::Vector3d::Constant(1e9);
  *hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& q : pts) {
    const Eigen::Vector3d wq = p + R * q;
    *lo = lo->cwiseMin(wq);
    *hi = hi->cwiseMax(wq);
  }
}

TEST(WorkshopTextures, CommittedPngsAreTheGeneratorsOutput) {
  const cv::Mat marker = cv::imread(SourcePath("models/textures/") + wt::kMarkerFile, cv::IMREAD_GRAYSCALE);
  const cv::Mat board = cv::imread(SourcePath("models/textures/") + wt::kChessboardFile, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(marker.empty());
  ASSERT_FALSE(board.empty());
  const cv::Mat marker_expected = wt::MarkerImage(), board_expected = wt::ChessboardImage();
  ASSERT_EQ(marker.size(), marker_expected.size());
  ASSERT_EQ(board.size(), board_expected.size());
  EXPECT_EQ(cv::countNonZero(marker != marker_expected), 0);
  EXPECT_EQ(cv::countNonZero(board != board_expected), 0);
  EXPECT_EQ(marker.cols, 600);
  const cv::Mat charging = cv::imread(SourcePath("models/textures/") + wt::kChargingMarkerFile, cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(charging.size(), marker_expected.size());
  EXPECT_EQ(cv::countNonZero(charging != wt::MarkerImage(wt::kChargingMarkerId)), 0);
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(charging, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], wt::kChargingMarkerId);
}

TEST(WorkshopTextures, MarkerPngDecodesToItsIdWithAQuietZone) {
  const cv::Mat marker = cv::imread(SourcePath("models/textures/") + wt::kMarkerFile, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(marker.empty());
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(marker, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 7);
  // The black square spans 6 of the 8 cells: a white border of one cell (75 px) all round.
  const cv::Rect square(75, 75, 450, 450);
  EXPECT_EQ(cv::countNonZero(marker(cv::Rect(0, 0, 600, 75))), 600 * 75);
  EXPECT_EQ(cv::countNonZero(marker(cv::Rect(0, 0, 75, 600))), 600 * 75);
  for (const auto& c : corners[0]) {
    const double dx = std::min(std::abs(c.x - square.x), std::abs(c.x - square.br().x));
    const double dy = std::min(std::abs(c.y - square.y), std::abs(c.y - square.br().y));
    EXPECT_LT(dx, 1.5);
    EXPECT_LT(dy, 1.5);
  }
  // A mirrored print decodes to another id or none: the scene test below relies on that to catch a mirrored plane.
  cv::Mat mirrored;
  cv::flip(marker, mirrored, 1);
  ids.clear();
  cv::aruco::detectMarkers(mirrored, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  EXPECT_TRUE(ids.empty() || ids[0] != 7);
}

TEST(WorkshopTextures, ChessboardPngShowsItsPattern) {
  const cv::Mat board = cv::imread(SourcePath("models/textures/") + wt::kChessboardFile, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(board.empty());
  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCorners(board, cv::Size(9, 6), corners));
  ASSERT_EQ(corners.size(), 54u);
}

TEST(WorkshopScene, ComposesWithSixPartsAndTheContractsNames) {
  sim::World w(WorkshopSpec());  // the test main fails on any MuJoCo warning
  const mjModel* m = w.model();
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(w.offscreen_width(), 640);
  EXPECT_EQ(w.offscreen_height(), 480);
  for (const char* body : {"dock_station", "part_table", "chessboard"}) EXPECT_GE(mj_name2id(m, mjOBJ_BODY, body), 0) << body;
  for (const char* site : {"dock_marker", "dock_pose", "part_table_top", "chessboard_origin"}) EXPECT_GE(w.FindSite(site), 0) << site;
  for (const char* cam : {"overview", "dock_view", "chessboard_view", "part_table_view"}) EXPECT_GE(w.FindCamera(cam), 0) << cam;
  for (int k = 1; k <= 6; ++k) EXPECT_GE(mj_name2id(m, mjOBJ_BODY, PartName(k).c_str()), 0);
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m->geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_contype[floor], 1);
  EXPECT_EQ(m->geom_conaffinity[floor], 1);
  EXPECT_GE(m->geom_matid[floor], 0);
  EXPECT_GE(m->mat_texid[m->geom_matid[floor]], 0);
  // The textures came from models/textures/: at their file's size.
  const int marker_tex = mj_name2id(m, mjOBJ_TEXTURE, "workshop_marker_tex");
  ASSERT_GE(marker_tex, 0);
  EXPECT_EQ(m->tex_width[marker_tex], 600);
  EXPECT_EQ(m->tex_height[marker_tex], 600);
  for (const char* wall : {"wall_px", "wall_nx", "wall_py", "wall_ny"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, wall);
    ASSERT_GE(g, 0) << wall;
    EXPECT_EQ(m->geom_contype[g], 3);
    EXPECT_EQ(m->geom_conaffinity[g], 3);
    EXPECT_NEAR(2.0 * m->geom_size[3 * g + 2], 4.0, 1e-9) << wall;
  }
}

TEST(WorkshopScene, DockSitesFollowTheContract) {
  sim::World w(WorkshopSpec());
  const Eigen::Isometry3d X_marker = w.SitePose(w.FindSite("dock_marker"));
  const Eigen::Isometry3d X_dock = w.SitePose(w.FindSite("dock_pose"));
  // The marker faces into the room (+x from the -x wall), x to its right as seen facing it, y up.
  EXPECT_LT((X_marker.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((X_marker.linear().col(1) - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_NEAR(X_marker.translation().z(), 0.35, 1e-9);
  // dock_pose: on the floor, x into the station, where the AIMM's docking camera (0.631 m ahead of its base origin)
  // stands 0.40 m from the marker: close enough to dock accurately, far enough for the 0.15 m marker to fill under half
  // of the camera's 45 deg view.
  EXPECT_NEAR(X_dock.translation().z(), 0.0, 1e-12);
  EXPECT_LT((X_dock.linear().col(0) + X_marker.linear().col(2)).norm(), 1e-9);
  EXPECT_LT((X_dock.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  const Eigen::Vector3d face_to_dock = X_dock.translation() - X_marker.translation();
  EXPECT_NEAR(face_to_dock.dot(X_marker.linear().col(2)), 0.40 + 0.631, 1e-9);
  EXPECT_NEAR(face_to_dock.dot(X_marker.linear().col(0)), 0.0, 1e-9);
  // The station's housing ends at the face: nothing of it sticks out toward the robot beyond the 1 mm prints.
  const mjModel* m = w.model();
  const int station = mj_name2id(m, mjOBJ_BODY, "dock_station");
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != station || m->geom_type[g] == mjGEOM_PLANE) continue;
    Eigen::Vector3d lo, hi;
    GeomBounds(m, w.data(), g, &lo, &hi);
    EXPECT_LE(hi.x(), X_marker.translation().x() + 0.01) << m->names + m->name_geomadr[g];
  }
  // The docked base (1.20 x 0.80 m around dock_pose) touches nothing, and the part table is 0.3-0.5 m beside it.
  const int table = mj_name2id(m, mjOBJ_BODY, "part_table");
  const double bx0 = X_dock.translation().x() - 0.6, bx1 = X_dock.translation().x() + 0.6;
  const double by0 = X_dock.translation().y() - 0.4, by1 = X_dock.translation().y() + 0.4;
  double table_gap = 1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!(m->geom_contype[g] & 2) || m->geom_type[g] == mjGEOM_PLANE) continue;
    Eigen::Vector3d lo, hi;
    GeomBounds(m, w.data(), g, &lo, &hi);
    const bool overlaps = lo.x() < bx1 && hi.x() > bx0 && lo.y() < by1 && hi.y() > by0;
    EXPECT_FALSE(overlaps) << m->names + m->name_geomadr[g];
    if (m->geom_bodyid[g] == table) table_gap = std::min(table_gap, std::max(lo.y() - by1, by0 - hi.y()));
  }
  EXPECT_GE(table_gap, 0.3 - 1e-9);
  EXPECT_LE(table_gap, 0.5);
  EXPECT_NEAR(w.SitePosition(w.FindSite("part_table_top")).z(), 0.80, 1e-9);
}

// A disc of radius 1.0 m (a 2 m wide aisle) travels between every area of the workshop, and the docked base's
// straight 2 m approach to the station is free.
TEST(WorkshopScene, TwoMetreAislesConnectEveryArea) {
  sim::World w(WorkshopSpec());
  const mjModel* m = w.model();
  struct Box2 {
    double x0, y0, x1, y1;
  };
  std::vector<Box2> obstacles;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!((m->geom_contype[g] | m->geom_conaffinity[g]) & 2) || m->geom_type[g] == mjGEOM_PLANE) continue;
    if (m->body_mocapid[m->geom_bodyid[g]] >= 0) continue;  // the parts (parked outside until placed)
    Eigen::Vector3d lo, hi;
    GeomBounds(m, w.data(), g, &lo, &hi);
    obstacles.push_back({lo.x(), lo.y(), hi.x(), hi.y()});
  }
  ASSERT_GT(obstacles.size(), 50u);
  const double cell = 0.05, radius = 1.0;
  const int nx = 400, ny = 300;  // x in [-10, 10], y in [-7.5, 7.5]
  auto centre = [&](int i, int j) { return Eigen::Vector2d(-10 + (i + 0.5) * cell, -7.5 + (j + 0.5) * cell); };
  auto clearance = [&](const Eigen::Vector2d& p) {
    double d = 1e9;
    for (const auto& b : obstacles) {
      const double dx = std::max({b.x0 - p.x(), 0.0, p.x() - b.x1}), dy = std::max({b.y0 - p.y(), 0.0, p.y() - b.y1});
      d = std::min(d, std::hypot(dx, dy));
    }
    return d;
  };
  std::vector<char> free(nx * ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) free[i * ny + j] = clearance(centre(i, j)) >= radius;
  }
  // Flood fill from the middle of the north aisle.
  auto index = [&](const Eigen::Vector2d& p) {
    return static_cast<int>((p.x() + 10) / cell) * ny + static_cast<int>((p.y() + 7.5) / cell);
  };
  std::vector<char> reached(nx * ny, 0);
  std::deque<int> open = {index({0.0, 3.5})};
  ASSERT_TRUE(free[open.front()]);
  reached[open.front()] = 1;
  while (!open.empty()) {
    const int c = open.front();
    open.pop_front();
    const int i = c / ny, j = c % ny;
    const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= ny) continue;
      const int k = n[0] * ny + n[1];
      if (free[k] && !reached[k]) {
        reached[k] = 1;
        open.push_back(k);
      }
    }
  }
  const std::map<std::string, Eigen::Vector2d> areas = {
      {"docking bay", {-7.6, 3.0}},      {"in front of rack_north", {0.0, 5.2}}, {"north aisle, east", {8.0, 5.5}},
      {"in front of bench_east", {8.0, 3.5}}, {"east aisle", {8.5, 0.0}},         {"south aisle", {-0.5, -3.5}},
      {"in front of bench_island", {2.0, -5.25}}, {"in front of rack_south", {5.5, -5.2}},
      {"in front of bench_west", {-8.0, -2.5}}, {"west aisle", {-7.0, 0.0}}};
  for (const auto& [name, p] : areas) EXPECT_TRUE(reached[index(p)]) << name << " (" << p.transpose() << ")";
  // The approach: the base's footprint swept from dock_pose 2 m straight out.
  const Eigen::Vector3d dock = w.SitePosition(w.FindSite("dock_pose"));
  const Box2 sweep{dock.x() - 0.6, dock.y() - 0.4, dock.x() + 2.6, dock.y() + 0.4};
  for (const auto& b : obstacles) {
    EXPECT_FALSE(b.x0 < sweep.x1 && b.x1 > sweep.x0 && b.y0 < sweep.y1 && b.y1 > sweep.y0)
        << "obstacle " << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
  }
}

TEST(WorkshopScene, DockViewDecodesTheMarkerAtSiteDockMarker) {
  sim::World w(WorkshopSpec());
  PlacePartsOnTable(w);
  sim::OffscreenRenderer r(Gl(), w, kWidth, kHeight);
  const int cam = w.CameraId("dock_view");
  const cv::Mat gray = RenderGray(r, w, cam);
  const auto cal = sim::CameraCalibrationOf(w, cam, kWidth, kHeight);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids, params);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], wt::kMarkerId);
  std::vector<cv::Vec3d> rvecs, tvecs;
  cv::aruco::estimatePoseSingleMarkers(corners, kMarkerSide, CameraMatrix(cal.intrinsics), cv::noArray(), rvecs, tvecs);
  ASSERT_EQ(rvecs.size(), 1u);
  // OpenCV 4.6's marker frame: x right, y up, z out of the face toward the camera; the contract's site frame.
  const Eigen::Isometry3d X_world_marker = cal.X_world_camera * FromRvecTvec(rvecs[0], tvecs[0]);
  const Eigen::Isometry3d X_world_site = w.SitePose(w.FindSite("dock_marker"));
  const double err_mm = 1e3 * (X_world_marker.translation() - X_world_site.translation()).norm();
  const double err_deg = AngleDeg(X_world_marker.linear(), X_world_site.linear());
  EXPECT_LT(err_mm, 5.0);
  EXPECT_LT(err_deg, 1.0);
  // The detected corners lie where the site's square projects (top-left first, clockwise): not mirrored, not shifted.
  const double h = 0.5 * kMarkerSide;
  const Eigen::Vector3d local[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  double worst_px = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d uv = cal.intrinsics.Project(cal.X_world_camera.inverse() * (X_world_site * local[i]));
    worst_px = std::max(worst_px, (uv - Eigen::Vector2d(corners[0][i].x, corners[0][i].y)).norm());
  }
  EXPECT_LT(worst_px, 1.0);
  std::printf("dock_view: id %d, pose error %.2f mm, %.3f deg, worst corner %.2f px\n", ids[0], err_mm, err_deg, worst_px);
}

TEST(WorkshopScene, ChessboardViewFindsAllCornersWithTheFirstAtSiteChessboardOrigin) {
  sim::World w(WorkshopSpec());
  PlacePartsOnTable(w);
  sim::OffscreenRenderer r(Gl(), w, kWidth, kHeight);
  const int cam = w.CameraId("chessboard_view");
  const cv::Mat gray = RenderGray(r, w, cam);
  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCorners(gray, cv::Size(wt::kBoardInnerCols, wt::kBoardInnerRows), corners,
                                        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE));
  ASSERT_EQ(corners.size(), 54u);
  cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  const auto cal = sim::CameraCalibrationOf(w, cam, kWidth, kHeight);
  const Eigen::Isometry3d X_world_origin = w.SitePose(w.FindSite("chessboard_origin"));
  auto project = [&](const Eigen::Vector3d& p_origin) {
    return cal.intrinsics.Project(cal.X_world_camera.inverse() * (X_world_origin * p_origin));
  };
  auto pixel = [&](int i) { return Eigen::Vector2d(corners[i].x, corners[i].y); };
  // Corner 0 at the site; corner 1 one square along its x (the first row), corner 9 one square along its y
  // (the first column); and every corner at its grid position in the site's frame.
  EXPECT_LT((project(Eigen::Vector3d::Zero()) - pixel(0)).norm(), 1.0);
  EXPECT_LT((project(kSquare * Eigen::Vector3d::UnitX()) - pixel(1)).norm(), 1.0);
  EXPECT_LT((project(kSquare * Eigen::Vector3d::UnitY()) - pixel(wt::kBoardInnerCols)).norm(), 1.0);
  double worst_px = 0;
  for (int row = 0; row < wt::kBoardInnerRows; ++row) {
    for (int col = 0; col < wt::kBoardInnerCols; ++col) {
      const int i = row * wt::kBoardInnerCols + col;
      worst_px = std::max(worst_px, (project(Eigen::Vector3d(kSquare * col, kSquare * row, 0)) - pixel(i)).norm());
    }
  }
  EXPECT_LT(worst_px, 1.0);
  std::printf("chessboard_view: corner 0 at (%.1f, %.1f) px, worst corner %.2f px\n", corners[0].x, corners[0].y, worst_px);
}

// Renders the overview and the table close-up (for the docs images when WORKSHOP_IMAGE_DIR is set) and checks that
// they show something: the parts on the table differ from the empty table.
TEST(WorkshopScene, ViewsRenderAndThePartsShowOnTheTable) {
  sim::World w(WorkshopSpec());
  sim::OffscreenRenderer r(Gl(), w, kWidth, kHeight);
  const int table_cam = w.CameraId("part_table_view");
  w.Forward();
  cv::Mat empty_rgb, parts_rgb;
  {
    // The empty table, not written out.
    sim::RenderedImages img;
    r.RenderRgbd(w, table_cam, &img);
    empty_rgb = img.rgb.clone();
  }
  PlacePartsOnTable(w);
  RenderGray(r, w, table_cam, &parts_rgb);
  cv::Mat overview;
  RenderGray(r, w, w.CameraId("overview"), &overview);
  cv::Scalar mean, stddev;
  cv::meanStdDev(overview, mean, stddev);
  EXPECT_GT(mean[0], 60.0);  // lit, not black
  EXPECT_GT(stddev[0], 20.0);  // structure, not a flat wall
  cv::Mat diff;
  cv::absdiff(empty_rgb, parts_rgb, diff);
  cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
  EXPECT_GT(cv::countNonZero(diff > 30), 6 * 200);  // six parts of a few hundred pixels each at least
}

// models/README.md's part table (mass, centroid = body ipos in the part frame), which the compiled model must match.
struct PartFacts {
  double mass_kg;
  Eigen::Vector3d centroid_mm;
};
const PartFacts kReadmeParts[6] = {{0.2278, {-19.31, 0.55, 20.94}}, {0.6563, {1.02, 9.80, 24.11}},
                                   {0.8084, {0.0, 0.0, 23.46}},     {0.3854, {6.83, 0.0, 17.33}},
                                   {0.4551, {0.0, 0.0, 35.00}},     {0.2004, {0.0, 0.0, 14.34}}};

TEST(WorkshopParts, FollowTheModelContract) {
  sim::World w(WorkshopSpec());
  const mjModel* m = w.model();
  for (int k = 1; k <= 6; ++k) {
    SCOPED_TRACE(PartName(k));
    w.SetStaticPose(PartName(k), Eigen::Isometry3d::Identity());
    w.Forward();
    const int body = mj_name2id(m, mjOBJ_BODY, PartName(k).c_str());
    ASSERT_GE(body, 0);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    bool all_on_axis_cylinders = true;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      EXPECT_EQ(m->geom_contype[g], 4);
      EXPECT_EQ(m->geom_conaffinity[g], 4);
      const std::string mat = m->names + m->name_matadr[m->geom_matid[g]];
      EXPECT_EQ(mat.rfind(PartName(k) + "_", 0), 0u) << mat;
      Eigen::Vector3d glo, ghi;
      GeomBounds(m, w.data(), g, &glo, &ghi);
      lo = lo.cwiseMin(glo);
      hi = hi.cwiseMax(ghi);
      const mjtNum* gp = m->geom_pos + 3 * g;
      const mjtNum* gq = m->geom_quat + 4 * g;
      all_on_axis_cylinders &= m->geom_type[g] == mjGEOM_CYLINDER && std::hypot(gp[0], gp[1]) < 1e-12 &&
                               std::abs(std::abs(gq[0]) - 1.0) < 1e-12;
    }
    // Resting on z = 0, centred on its footprint, 5-20 cm.
    EXPECT_NEAR(lo.z(), 0.0, 1e-4);
    EXPECT_NEAR(0.5 * (lo.x() + hi.x()), 0.0, 1e-3);
    EXPECT_NEAR(0.5 * (lo.y() + hi.y()), 0.0, 1e-3);
    const double size = (hi - lo).maxCoeff();
    EXPECT_GE(size, 0.05);
    EXPECT_LE(size, 0.20);
    EXPECT_EQ(all_on_axis_cylinders, k == 3 || k == 5 || k == 6);
    const Eigen::Vector3d ipos(m->body_ipos[3 * body], m->body_ipos[3 * body + 1], m->body_ipos[3 * body + 2]);
    EXPECT_NEAR(m->body_mass[body], kReadmeParts[k - 1].mass_kg, 1e-4);
    EXPECT_LT((1e3 * ipos - kReadmeParts[k - 1].centroid_mm).norm(), 0.01);
    std::printf("%s: size %.1f x %.1f x %.1f mm, mass %.4f kg, centroid (%.2f, %.2f, %.2f) mm\n", PartName(k).c_str(),
                1e3 * (hi.x() - lo.x()), 1e3 * (hi.y() - lo.y()), 1e3 * (hi.z() - lo.z()), m->body_mass[body],
                1e3 * ipos.x(), 1e3 * ipos.y(), 1e3 * ipos.z());
  }
  const int steel = mj_name2id(m, mjOBJ_MATERIAL, "part_4_steel");
  ASSERT_GE(steel, 0);
  EXPECT_GE(m->mat_specular[steel], 0.9);
  EXPECT_GE(m->mat_shininess[steel], 0.9);
  EXPECT_GE(m->mat_reflectance[steel], 0.5);
}

// The unmapped obstacles of aimm/nav_dock (models/obstacles/): the model contract (collision 2/2 with the robot's
// chassis, above z = 0.003, masses, materials prefixed), and what each shows the S300s' scan plane (z = 0.20 m, from
// models/robots/aimm.xml): the pallet nothing, the trolley its legs only, the carton stack its full width.
TEST(WorkshopObstacles, FollowTheModelContractAndMeetTheLaserPlaneAsDocumented) {
  const std::vector<std::string> names = {"carton_stack", "pallet_empty", "tool_trolley"};
  sim::SceneSpec spec;
  spec.scene_file = SourcePath("scenes/workshop.xml");
  for (const auto& n : names) spec.static_objects.push_back({n, SourcePath("models/obstacles/" + n + ".xml")});
  sim::World w(spec);
  const mjModel* m = w.model();
  // In the open west aisle, apart.
  for (size_t i = 0; i < names.size(); ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(-7.0, -3.0 + 3.0 * static_cast<double>(i), 0.0);
    w.SetStaticPose(names[i], X);
  }
  w.Forward();
  for (size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    const int body = mj_name2id(m, mjOBJ_BODY, names[i].c_str());
    ASSERT_GE(body, 0);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      if (m->geom_contype[g] != 0) {
        EXPECT_EQ(m->geom_contype[g], 2);
        EXPECT_EQ(m->geom_conaffinity[g], 2);
      }
      const std::string mat = m->names + m->name_matadr[m->geom_matid[g]];
      EXPECT_EQ(mat.rfind(names[i] + "_", 0), 0u) << mat;
      Eigen::Vector3d glo, ghi;
      GeomBounds(m, w.data(), g, &glo, &ghi);
      EXPECT_GE(glo.z(), 0.003 - 1e-9);
      lo = lo.cwiseMin(glo);
      hi = hi.cwiseMax(ghi);
    }
    const double mass = m->body_mass[body];
    EXPECT_GT(mass, 5.0);
    // A horizontal ray across the obstacle at the laser plane, and one at 0.6 m (what the D435 sees of it).
    auto hits = [&](double z, double y) {
      const mjtNum from[3] = {lo.x() - 1.0, y, z}, dir[3] = {1.0, 0.0, 0.0};
      int geom = -1;
      const mjtNum d = mj_ray(m, w.data(), from, dir, nullptr, 1, -1, &geom);
      return d >= 0 && geom >= 0 && m->geom_bodyid[geom] == body;
    };
    const double cy = 0.5 * (lo.y() + hi.y());
    const double leg_y = hi.y() - 0.03;  // the trolley's legs stand 3 cm inside its tray's edge
    if (names[i] == "pallet_empty") {
      EXPECT_LT(hi.z(), 0.20);
      EXPECT_FALSE(hits(0.20, cy));
    } else if (names[i] == "tool_trolley") {
      EXPECT_FALSE(hits(0.20, cy));  // between the legs
      EXPECT_TRUE(hits(0.20, leg_y));
      EXPECT_TRUE(hits(0.87, cy));  // the top tray
    } else {
      EXPECT_TRUE(hits(0.20, cy));
      EXPECT_TRUE(hits(0.60, cy));
    }
    std::printf("%s: %.2f x %.2f x %.2f m, %.1f kg\n", names[i].c_str(), hi.x() - lo.x(), hi.y() - lo.y(), hi.z(), mass);
  }
}

}  // namespace
