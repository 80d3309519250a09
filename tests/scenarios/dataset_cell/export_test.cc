// Tests of the dataset exporters: each output is read back the way its consumer would read it (JSON parser,
// OpenCV's PNG reader, the YOLO line format and data.yaml resolution, COCO segmentations decoded by a port of
// pycocotools' maskApi.c, object models parsed as bop_toolkit's load_ply does) and compared with the input.
#include "scenarios/dataset_cell/export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset_cell/coco_mask_api_port.h"

namespace scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDepthScale = 0.1;  // mm per unit

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("dataset_export_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Every file under dir, relative to it.
std::set<std::string> FilesUnder(const std::string& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).generic_string());
  return files;
}

// Expects `f` to throw E with a message containing `needle`.
template <typename E, typename F>
void ExpectThrowContaining(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << needle << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

perception::CameraIntrinsics TestIntrinsics() {
  perception::CameraIntrinsics K;
  K.width = 64;
  K.height = 48;
  K.fx = 61.25;
  K.fy = 60.75;
  K.cx = 31.5;
  K.cy = 23.25;
  return K;
}

Eigen::Isometry3d Pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = t;
  return X;
}

// Independent of the writer: scans the pixels.
std::array<int, 4> ExtremesBox(const cv::Mat& mask) {
  int x0 = mask.cols, y0 = mask.rows, x1 = -1, y1 = -1;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<uchar>(r, c)) {
        x0 = std::min(x0, c), y0 = std::min(y0, r), x1 = std::max(x1, c), y1 = std::max(y1, r);
      }
  if (x1 < 0) return {-1, -1, -1, -1};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// bop_toolkit's calc_2d_bbox: w = right - left, h = bottom - top.
std::array<int, 4> BopExtremesBox(const cv::Mat& mask) {
  std::array<int, 4> b = ExtremesBox(mask);
  if (b[0] >= 0) {
    b[2] -= 1;
    b[3] -= 1;
  }
  return b;
}

// Three images, 1-2 objects each, with masks, an occluder, invalid and out-of-range depth.
std::vector<DatasetImage> SyntheticScene() {
  const perception::CameraIntrinsics K = TestIntrinsics();
  cv::RNG rng(7);
  std::vector<DatasetImage> images;
  const int ids[] = {0, 3, 7};
  for (int n = 0; n < 3; ++n) {
    DatasetImage im;
    im.im_id = ids[n];
    im.intrinsics = K;
    im.rgb.create(K.height, K.width, CV_8UC3);
    rng.fill(im.rgb, cv::RNG::UNIFORM, 0, 256);
    im.depth.create(K.height, K.width, CV_32FC1);
    for (int r = 0; r < K.height; ++r)
      for (int c = 0; c < K.width; ++c) im.depth.at<float>(r, c) = 0.5f + 0.031f * c + 0.0173f * r + 0.1f * n;
    im.depth.at<float>(0, 0) = 0.0f;
    im.depth.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
    im.depth.at<float>(0, 2) = 7.0f;   // 70000 units at 0.1 mm: does not fit 16 bits
    im.depth.at<float>(0, 3) = -1.0f;  // negative: invalid
    for (int r = 10; r < 20; ++r) im.depth.at<float>(r, 12 + 4 * n) = 0.0f;  // a hole through object 0
    im.X_camera_world = Pose(0.3 + 0.2 * n, {1, 2, 3}, {0.1 * n, -0.25, 1.75});

    const int n_objects = n == 1 ? 1 : 2;
    for (int i = 0; i < n_objects; ++i) {
      ObjectLabel o;
      o.obj_id = i + 1 + n % 2;
      o.X_camera_object = Pose(0.7 * (i + 1) + n, {0.2, -1, 0.5}, {0.05 * (i - 0.5), 0.02 * n, 0.9 + 0.3 * i});
      o.mask = cv::Mat::zeros(K.height, K.width, CV_8UC1);
      if (i == 0) {
        cv::circle(o.mask, {12 + 4 * n, 16}, 9, 255, cv::FILLED);
      } else {
        cv::rectangle(o.mask, cv::Rect(30, 20 + n, 25, 15), 255, cv::FILLED);
      }
      o.mask_visib = o.mask.clone();
      cv::rectangle(o.mask_visib, cv::Rect(0, 0, 16 + 2 * n, 13), 0, cv::FILLED);  // occluded top-left
      o.px_count_all = cv::countNonZero(o.mask);
      o.px_count_visib = cv::countNonZero(o.mask_visib);
      int valid = 0;
      for (int r = 0; r < K.height; ++r)
        for (int c = 0; c < K.width; ++c) valid += o.mask.at<uchar>(r, c) && im.depth.at<float>(r, c) > 0.0f;
      o.px_count_valid = valid;
      o.visib_fract = double(o.px_count_visib) / o.px_count_all;
      // Object 1 carries an amodal box reaching out of the image (written as given); object 0 leaves its
      // boxes to be computed from the masks.
      if (i == 1) o.bbox_obj = {-3, 20 + n, 60, 15};
      o.box3d_centre_object = {0.01, -0.02, 0.03 * (i + 1)};
      o.box3d_size = {0.08, 0.12, 0.05 + 0.01 * n};
      im.objects.push_back(o);
    }
    images.push_back(im);
  }
  return images;
}

void ExpectMatrixRowMajor(const json& j, const Eigen::Matrix3d& R, const std::string& what) {
  ASSERT_TRUE(j.is_array()) << what;
  ASSERT_EQ(j.size(), 9u) << what;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(j[3 * r + c].is_number()) << what;
      EXPECT_NEAR(j[3 * r + c].get<double>(), R(r, c), 1e-15) << what << " (" << r << ", " << c << ")";
    }
}

// In mm from metres; 1e-9 mm is far below the 1e-6 mm the format promises.
void ExpectMillimetres(const json& j, const Eigen::Vector3d& p_m, const std::string& what) {
  ASSERT_TRUE(j.is_array()) << what;
  ASSERT_EQ(j.size(), 3u) << what;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(j[k].is_number()) << what;
    EXPECT_NEAR(j[k].get<double>(), 1000.0 * p_m[k], 1e-9) << what << "[" << k << "]";
  }
}

std::array<int, 4> JsonBox(const json& j) {
  EXPECT_TRUE(j.is_array() && j.size() == 4u);
  for (const json& v : j) EXPECT_TRUE(v.is_number_integer());
  return {j[0].get<int>(), j[1].get<int>(), j[2].get<int>(), j[3].get<int>()};
}

// ------------------------------------------------------------------------------------------------------------
// BOP.

TEST(BopSceneWriter, WritesEveryFileUnderItsBopNameAndReadsBackEveryField) {
  const std::string root = TempDir("bop_scene");
  const std::string scene_dir = root + "/train/000001";
  const std::vector<DatasetImage> images = SyntheticScene();
  {
    BopSceneWriterOptions options;
    options.scene_dir = scene_dir;
    options.depth_scale = kDepthScale;
    BopSceneWriter writer(options);
    for (const DatasetImage& im : images) writer.Add(im);
    EXPECT_FALSE(fs::exists(scene_dir)) << "the scene appears only when complete";
    writer.Finish();
  }
  EXPECT_FALSE(fs::exists(scene_dir + ".tmp"));

  std::set<std::string> expected = {"scene_camera.json", "scene_gt.json", "scene_gt_info.json",
                                    "scene_gt_3d_boxes.json"};
  for (const char* id : {"000000", "000003", "000007"}) {
    expected.insert(std::string("rgb/") + id + ".png");
    expected.insert(std::string("depth/") + id + ".png");
  }
  for (const char* name : {"000000_000000", "000000_000001", "000003_000000", "000007_000000", "000007_000001"}) {
    expected.insert(std::string("mask/") + name + ".png");
    expected.insert(std::string("mask_visib/") + name + ".png");
  }
  EXPECT_EQ(FilesUnder(scene_dir), expected);

  // BOP's key layout: string image ids at the top level.
  const json raw_gt = json::parse(ReadFile(scene_dir + "/scene_gt.json"));
  std::set<std::string> keys;
  for (const auto& [k, v] : raw_gt.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"0", "3", "7"}));

  const BopScene scene = ReadBopScene(scene_dir);
  ASSERT_EQ(scene.camera.size(), 3u);
  ASSERT_EQ(scene.gt.size(), 3u);
  ASSERT_EQ(scene.gt_info.size(), 3u);
  ASSERT_EQ(scene.gt_3d_boxes.size(), 3u);
  const perception::CameraIntrinsics K = TestIntrinsics();
  for (const DatasetImage& im : images) {
    SCOPED_TRACE("im_id " + std::to_string(im.im_id));
    const json& cam = scene.camera.at(im.im_id);
    const std::vector<double> cam_K = cam.at("cam_K").get<std::vector<double>>();
    EXPECT_EQ(cam_K, (std::vector<double>{K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1}));
    ASSERT_TRUE(cam.at("depth_scale").is_number());
    EXPECT_DOUBLE_EQ(cam.at("depth_scale").get<double>(), kDepthScale);
    ExpectMatrixRowMajor(cam.at("cam_R_w2c"), im.X_camera_world.linear(), "cam_R_w2c");
    ExpectMillimetres(cam.at("cam_t_w2c"), im.X_camera_world.translation(), "cam_t_w2c");

    const json& gts = scene.gt.at(im.im_id);
    const json& infos = scene.gt_info.at(im.im_id);
    const json& boxes = scene.gt_3d_boxes.at(im.im_id);
    ASSERT_EQ(gts.size(), im.objects.size());
    ASSERT_EQ(infos.size(), im.objects.size());
    ASSERT_EQ(boxes.size(), im.objects.size());
    for (std::size_t i = 0; i < im.objects.size(); ++i) {
      SCOPED_TRACE("gt " + std::to_string(i));
      const ObjectLabel& o = im.objects[i];
      EXPECT_EQ(gts[i].at("obj_id").get<int>(), o.obj_id);
      ExpectMatrixRowMajor(gts[i].at("cam_R_m2c"), o.X_camera_object.linear(), "cam_R_m2c");
      ExpectMillimetres(gts[i].at("cam_t_m2c"), o.X_camera_object.translation(), "cam_t_m2c");

      const json& info = infos[i];
      EXPECT_EQ(JsonBox(info.at("bbox_obj")), i == 1 ? o.bbox_obj : BopExtremesBox(o.mask));
      EXPECT_EQ(JsonBox(info.at("bbox_visib")), BopExtremesBox(o.mask_visib));
      EXPECT_EQ(info.at("px_count_all").get<int>(), o.px_count_all);
      EXPECT_EQ(info.at("px_count_valid").get<int>(), o.px_count_valid);
      EXPECT_EQ(info.at("px_count_visib").get<int>(), o.px_count_visib);
      if (i == 0) {
        EXPECT_LT(o.px_count_valid, o.px_count_all) << "the test's depth hole must reach object 0";
      }
      EXPECT_DOUBLE_EQ(info.at("visib_fract").get<double>(), o.visib_fract);

      // The 3D box: centre in the camera frame, rotation, size, and the corners projected by a plain K.
      const json& box = boxes[i];
      EXPECT_EQ(box.at("obj_id").get<int>(), o.obj_id);
      ExpectMillimetres(box.at("center_m2c"), o.X_camera_object * o.box3d_centre_object, "center_m2c");
      ExpectMatrixRowMajor(box.at("R_m2c"), o.X_camera_object.linear(), "R_m2c");
      ExpectMillimetres(box.at("size"), o.box3d_size, "size");
      const json& corners = box.at("corners_2d");
      ASSERT_EQ(corners.size(), 8u);
      Eigen::Matrix3d Kmat;
      Kmat << K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1;
      int k = 0;
      for (double sx : {-0.5, 0.5})
        for (double sy : {-0.5, 0.5})
          for (double sz : {-0.5, 0.5}) {
            const Eigen::Vector3d corner_object =
                o.box3d_centre_object +
                Eigen::Vector3d(sx * o.box3d_size.x(), sy * o.box3d_size.y(), sz * o.box3d_size.z());
            const Eigen::Vector3d uvw = Kmat * (o.X_camera_object * corner_object);
            ASSERT_TRUE(corners[k].is_array()) << "corner " << k;
            ASSERT_EQ(corners[k].size(), 2u);
            EXPECT_NEAR(corners[k][0].get<double>(), uvw.x() / uvw.z(), 1e-9) << "corner " << k;
            EXPECT_NEAR(corners[k][1].get<double>(), uvw.y() / uvw.z(), 1e-9) << "corner " << k;
            ++k;
          }

      // Masks: identical, 0 / 255, single channel.
      char name[32];
      std::snprintf(name, sizeof name, "%06d_%06d.png", im.im_id, static_cast<int>(i));
      const cv::Mat mask = cv::imread(scene_dir + "/mask/" + name, cv::IMREAD_UNCHANGED);
      const cv::Mat mask_visib = cv::imread(scene_dir + "/mask_visib/" + name, cv::IMREAD_UNCHANGED);
      ASSERT_EQ(mask.type(), CV_8UC1);
      ASSERT_EQ(mask_visib.type(), CV_8UC1);
      EXPECT_EQ(cv::countNonZero(mask != o.mask), 0);
      EXPECT_EQ(cv::countNonZero(mask_visib != o.mask_visib), 0);
    }

    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", im.im_id);
    // RGB: PNG stores BGR for OpenCV; read back and converted it is the input exactly.
    const cv::Mat bgr = cv::imread(scene_dir + "/rgb/" + name, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(bgr.type(), CV_8UC3);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    EXPECT_EQ(cv::norm(rgb, im.rgb, cv::NORM_INF), 0.0);

    // Depth: uint16 of depth_mm / depth_scale; back within half a unit; invalid and too far give 0.
    const std::string depth_path = scene_dir + "/depth/" + name;
    const cv::Mat raw = cv::imread(depth_path, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(raw.type(), CV_16UC1);
    const cv::Mat depth = ReadBopDepth(depth_path, kDepthScale);
    ASSERT_EQ(depth.type(), CV_32FC1);
    ASSERT_EQ(depth.size(), im.depth.size());
    int checked = 0;
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < depth.cols; ++c) {
        const float in = im.depth.at<float>(r, c);
        const float out = depth.at<float>(r, c);
        if (std::isfinite(in) && in > 0.0f && in * 1000.0 / kDepthScale < 65535.0) {
          EXPECT_LE(std::abs(out - in) * 1000.0, kDepthScale / 2 + 1e-4) << r << ", " << c;
          ++checked;
        } else {
          EXPECT_EQ(out, 0.0f) << r << ", " << c;
        }
      }
    EXPECT_GT(checked, depth.rows * depth.cols - 20);
    EXPECT_EQ(raw.at<std::uint16_t>(0, 2), 0) << "7 m does not fit 16 bits at 0.1 mm and must not saturate";
  }
}

TEST(BopSceneWriter, BoxCornersBehindTheCameraAreNull) {
  const std::string root = TempDir("bop_behind");
  BopSceneWriterOptions options;
  options.scene_dir = root + "/000000";
  options.write_rgb = options.write_depth = options.write_masks = false;
  BopSceneWriter writer(options);
  DatasetImage im;
  im.intrinsics = TestIntrinsics();
  ObjectLabel o;
  o.obj_id = 4;
  o.X_camera_object.translation() = Eigen::Vector3d(0, 0, 0.1);
  o.box3d_size = Eigen::Vector3d(0.1, 0.1, 0.4);  // z from -0.1 to 0.3 in the camera frame
  im.objects.push_back(o);
  writer.Add(im);
  writer.Finish();
  EXPECT_EQ(FilesUnder(options.scene_dir), (std::set<std::string>{"scene_camera.json", "scene_gt.json",
                                                                   "scene_gt_info.json", "scene_gt_3d_boxes.json"}));
  const BopScene scene = ReadBopScene(options.scene_dir);
  const json& corners = scene.gt_3d_boxes.at(0).at(0).at("corners_2d");
  for (int k = 0; k < 8; ++k) EXPECT_EQ(corners[k].is_null(), (k & 1) == 0) << "corner " << k;
  // No masks and no boxes given: BOP's "no box".
  EXPECT_EQ(JsonBox(scene.gt_info.at(0).at(0).at("bbox_obj")), (std::array<int, 4>{-1, -1, -1, -1}));
  EXPECT_EQ(JsonBox(scene.gt_info.at(0).at(0).at("bbox_visib")), (std::array<int, 4>{-1, -1, -1, -1}));
}

TEST(BopSceneWriter, RejectsInconsistentImagesWithoutRecordingThem) {
  const std::string root = TempDir("bop_reject");
  BopSceneWriterOptions options;
  options.scene_dir = root + "/000000";
  BopSceneWriter writer(options);
  std::vector<DatasetImage> images = SyntheticScene();

  DatasetImage wrong_depth = images[0];
  wrong_depth.depth = cv::Mat::zeros(wrong_depth.intrinsics.height, wrong_depth.intrinsics.width + 1, CV_32FC1);
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(wrong_depth); }, "depth");
  DatasetImage depth_in_mm = images[0];
  depth_in_mm.depth.convertTo(depth_in_mm.depth, CV_16UC1, 1000.0);
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(depth_in_mm); }, "depth");
  DatasetImage wrong_mask = images[0];
  wrong_mask.objects[1].mask_visib = cv::Mat::zeros(10, 10, CV_8UC1);
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(wrong_mask); }, "objects[1].mask_visib");
  DatasetImage zero_id = images[0];
  zero_id.objects[0].obj_id = 0;
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(zero_id); }, "obj_id");
  DatasetImage nan_pose = images[0];
  nan_pose.objects[0].X_camera_object.translation().x() = std::nan("");
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(nan_pose); }, "not finite");
  DatasetImage scaled = images[0];
  scaled.X_camera_world.linear() *= 2.0;
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(scaled); }, "orthonormal");

  writer.Add(images[0]);  // none of the rejected ones took im_id 0
  ExpectThrowContaining<std::invalid_argument>([&] { writer.Add(images[0]); }, "duplicate im_id");
  writer.Finish();
  EXPECT_EQ(ReadBopScene(options.scene_dir).gt.size(), 1u);
  EXPECT_THROW(writer.Add(images[1]), std::logic_error);
  EXPECT_THROW(writer.Finish(), std::logic_error);
}

TEST(BopSceneWriter, LeavesNothingWhenNotFinished) {
  const std::string root = TempDir("bop_unfinished");
  const std::string scene_dir = root + "/000002";
  {
    BopSceneWriterOptions options;
    options.scene_dir = scene_dir + "/";  // a trailing separator names the same folder
    BopSceneWriter writer(options);
    writer.Add(SyntheticScene()[0]);
    EXPECT_TRUE(fs::exists(scene_dir + ".tmp/rgb/000000.png"));
  }
  EXPECT_FALSE(fs::exists(scene_dir));
  EXPECT_FALSE(fs::exists(scene_dir + ".tmp"));
}

TEST(BopSceneWriter, RefusesToOverwriteAScene) {
  const std::string root = TempDir("bop_existing");
  fs::create_directories(root + "/000000");
  WriteFile(root + "/000000/scene_gt.json", "{}");
  BopSceneWriterOptions options;
  options.scene_dir = root + "/000000";
  ExpectThrowContaining<std::runtime_error>([&] { BopSceneWriter w(options); }, options.scene_dir);
  EXPECT_EQ(ReadFile(root + "/000000/scene_gt.json"), "{}");
  // An empty folder is no scene: it is replaced.
  fs::create_directories(root + "/000001");
  options.scene_dir = root + "/000001";
  BopSceneWriter writer(options);
  writer.Add(SyntheticScene()[1]);
  writer.Finish();
  EXPECT_TRUE(fs::exists(root + "/000001/rgb/000003.png"));
}

TEST(DatasetExport, UnwritablePathsThrowNamingThePath) {
  // Under a regular file nothing can be created, whoever runs the test (root included).
  const std::string root = TempDir("unwritable");
  const std::string file = root + "/not_a_folder";
  WriteFile(file, "x");
  const std::string bad = file + "/sub/out.json";

  BopSceneWriterOptions options;
  options.scene_dir = file + "/train/000000";
  ExpectThrowContaining<std::runtime_error>([&] { BopSceneWriter w(options); }, file + "/train/000000");
  ExpectThrowContaining<std::runtime_error>([&] { WriteBopCameraJson(bad, TestIntrinsics(), 1.0); }, bad);
  ExpectThrowContaining<std::runtime_error>([&] { WriteBopModelsInfo(bad, {}); }, bad);
  ExpectThrowContaining<std::runtime_error>(
      [&] { WriteBopModels(file + "/sub", {{1, BoxModelMesh({0.1, 0.1, 0.1})}}); }, file + "/sub/models");
  CocoWriter coco;
  ExpectThrowContaining<std::runtime_error>([&] { coco.Write(bad); }, bad);
  ExpectThrowContaining<std::runtime_error>([&] { WriteYoloLabels(bad, 10, 10, {}); }, bad);
  ExpectThrowContaining<std::runtime_error>([&] { WriteYoloDataYaml(bad, "/d", "train.txt", "val.txt", {"a"}); },
                                            bad);
  EXPECT_EQ(FilesUnder(root), (std::set<std::string>{"not_a_folder"}));
}

TEST(ReadBopScene, NamesTheMissingOrMalformedFile) {
  const std::string dir = TempDir("read_bad");
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopScene(dir); }, dir + "/scene_camera.json");
  WriteFile(dir + "/scene_camera.json", "{\"0\": {}}");
  WriteFile(dir + "/scene_gt.json", "{\"0\": [}");
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopScene(dir); }, dir + "/scene_gt.json");
  WriteFile(dir + "/scene_gt.json", "{\"zero\": []}");
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopScene(dir); }, "zero");
  WriteFile(dir + "/scene_gt.json", "{\"0\": []}");
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopScene(dir); }, dir + "/scene_gt_info.json");
  WriteFile(dir + "/scene_gt_info.json", "{\"0\": []}");
  const BopScene scene = ReadBopScene(dir);  // no scene_gt_3d_boxes.json: a scene from another tool
  EXPECT_EQ(scene.camera.size(), 1u);
  EXPECT_TRUE(scene.gt_3d_boxes.empty());
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopDepth(dir + "/missing.png", 1.0); }, "missing.png");
  cv::imwrite(dir + "/rgb.png", cv::Mat::zeros(4, 4, CV_8UC3));
  ExpectThrowContaining<std::runtime_error>([&] { ReadBopDepth(dir + "/rgb.png", 1.0); }, "rgb.png");
}

TEST(BopDatasetFiles, CameraAndModelsInfoInMillimetres) {
  const std::string dir = TempDir("bop_root");
  WriteBopCameraJson(dir + "/camera.json", TestIntrinsics(), 0.25);
  const json cam = json::parse(ReadFile(dir + "/camera.json"));
  EXPECT_EQ(cam, (json{{"cx", 31.5}, {"cy", 23.25}, {"depth_scale", 0.25}, {"fx", 61.25}, {"fy", 60.75},
                       {"height", 48}, {"width", 64}}));
  EXPECT_TRUE(cam.at("width").is_number_integer());

  WriteBopModelsInfo(dir + "/models_info.json", {{2, {-0.05, -0.1, 0.0}, {0.1, 0.2, 0.0305}, 0.2258},
                                                 {1, {-0.01, -0.02, -0.03}, {0.02, 0.04, 0.06}, 0.0748}});
  const json info = json::parse(ReadFile(dir + "/models_info.json"));
  ASSERT_EQ(info.size(), 2u);
  const json& m2 = info.at("2");
  EXPECT_DOUBLE_EQ(m2.at("diameter").get<double>(), 225.8);
  EXPECT_DOUBLE_EQ(m2.at("min_x").get<double>(), -50.0);
  EXPECT_DOUBLE_EQ(m2.at("min_y").get<double>(), -100.0);
  EXPECT_DOUBLE_EQ(m2.at("min_z").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(m2.at("size_x").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(m2.at("size_y").get<double>(), 200.0);
  EXPECT_DOUBLE_EQ(m2.at("size_z").get<double>(), 30.5);
  EXPECT_DOUBLE_EQ(info.at("1").at("size_z").get<double>(), 60.0);
  const BopModelInfo unit{1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1), 0.17};
  EXPECT_THROW(WriteBopModelsInfo(dir + "/m.json", {unit, unit}), std::invalid_argument);  // duplicate id
  BopModelInfo zero_id = unit;
  zero_id.obj_id = 0;
  EXPECT_THROW(WriteBopModelsInfo(dir + "/m.json", {zero_id}), std::invalid_argument);
}

// What bop_toolkit_lib/inout.py load_ply returns, parsed the way it parses: header lines by prefix ("element
// vertex", "element face", another "element", "property" in the vertex section as (name, type), "property
// list" in the face section with vertex_indices or vertex_index, "format", "end_header"), then one line of
// whitespace-separated values per vertex and per face, faces triangles only. The types must be among those its
// binary reader knows (float, double, int, uint, uchar), which the ASCII reader does not check.
struct LoadedPly {
  std::vector<Eigen::Vector3d> pts, normals;
  std::vector<std::array<int, 3>> faces;
};

LoadedPly LoadPlyLikeBopToolkit(const std::string& path) {
  const std::set<std::string> known_types = {"float", "double", "int", "uint", "uchar"};
  std::istringstream in(ReadFile(path));
  std::size_t n_pts = 0, n_faces = 0;
  std::vector<std::pair<std::string, std::string>> pt_props;  // (name, type)
  std::vector<std::string> face_props;
  bool vertex_section = false, face_section = false, ascii = false, ended = false;
  std::string line;
  EXPECT_TRUE(std::getline(in, line) && line == "ply");
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> e;
    std::istringstream words(line);
    for (std::string w; words >> w;) e.push_back(w);
    auto starts = [&](const std::string& prefix) { return line.rfind(prefix, 0) == 0; };
    if (starts("element vertex")) {
      n_pts = std::stoul(e.back());
      vertex_section = true, face_section = false;
    } else if (starts("element face")) {
      n_faces = std::stoul(e.back());
      vertex_section = false, face_section = true;
    } else if (starts("element")) {
      vertex_section = face_section = false;
    } else if (starts("property") && vertex_section) {
      pt_props.emplace_back(e.back(), e[e.size() - 2]);
      EXPECT_TRUE(known_types.count(e[e.size() - 2])) << line;
    } else if (starts("property list") && face_section) {
      EXPECT_TRUE(e.back() == "vertex_indices" || e.back() == "vertex_index") << line;
      EXPECT_TRUE(known_types.count(e[2]) && known_types.count(e[3])) << line;
      face_props.push_back(e.back());
    } else if (starts("format")) {
      ascii = line == "format ascii 1.0";
    } else if (starts("end_header")) {
      ended = true;
      break;
    }
  }
  EXPECT_TRUE(ended && ascii) << path;
  LoadedPly ply;
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < pt_props.size(); ++i) column[pt_props[i].first] = i;
  EXPECT_TRUE(column.count("x") && column.count("y") && column.count("z"));
  const bool normals = column.count("nx") && column.count("ny") && column.count("nz");
  for (std::size_t i = 0; i < n_pts && std::getline(in, line); ++i) {
    std::vector<double> v;
    std::istringstream words(line);
    for (std::string w; words >> w;) v.push_back(std::stod(w));
    EXPECT_EQ(v.size(), pt_props.size()) << line;
    if (v.size() != pt_props.size()) return ply;
    ply.pts.emplace_back(v[column["x"]], v[column["y"]], v[column["z"]]);
    if (normals) ply.normals.emplace_back(v[column["nx"]], v[column["ny"]], v[column["nz"]]);
  }
  EXPECT_EQ(ply.pts.size(), n_pts);
  EXPECT_EQ(face_props.size(), n_faces > 0 ? 1u : face_props.size());
  for (std::size_t i = 0; i < n_faces && std::getline(in, line); ++i) {
    std::vector<int> v;
    std::istringstream words(line);
    for (std::string w; words >> w;) v.push_back(std::stoi(w));
    EXPECT_EQ(v.size(), 4u) << line;
    EXPECT_EQ(v.empty() ? -1 : v[0], 3) << "only triangular faces are supported";
    if (v.size() == 4) ply.faces.push_back({v[1], v[2], v[3]});
  }
  EXPECT_EQ(ply.faces.size(), n_faces);
  std::string rest;
  while (std::getline(in, line)) rest += line;
  EXPECT_EQ(rest, "") << "data after the last face";
  return ply;
}

// bop_toolkit misc.calc_pts_diameter, written independently of the exporter.
double PointsDiameter(const std::vector<Eigen::Vector3d>& pts) {
  double d = 0;
  for (const auto& a : pts)
    for (const auto& b : pts) d = std::max(d, (a - b).norm());
  return d;
}

// A closed cylinder along z (rings of `n` at z = +-h/2, radius r, and the two cap centres), wound outwards.
BopModelMesh CylinderMesh(double r, double h, int n) {
  BopModelMesh m;
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < n; ++k)
      m.vertices.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), (ring ? 0.5 : -0.5) * h);
  m.vertices.emplace_back(0, 0, -0.5 * h);
  m.vertices.emplace_back(0, 0, 0.5 * h);
  for (int k = 0; k < n; ++k) {
    const int a = k, b = (k + 1) % n;
    m.triangles.push_back({2 * n, b, a});
    m.triangles.push_back({a, b, n + b});
    m.triangles.push_back({a, n + b, n + a});
    m.triangles.push_back({2 * n + 1, n + a, n + b});
  }
  return m;
}

// Signed volume by the divergence theorem: positive for a closed mesh wound outwards.
double SignedVolume(const BopModelMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

TEST(BopModels, BoxMeshIsClosedWoundOutwardsWithCornerNormals) {
  const Eigen::Vector3d size(0.0459, 0.0145, 0.0338);
  const BopModelMesh box = BoxModelMesh(size);
  ASSERT_EQ(box.vertices.size(), 8u);
  ASSERT_EQ(box.triangles.size(), 12u);
  ASSERT_EQ(box.normals.size(), 8u);
  EXPECT_NEAR(SignedVolume(box), size.prod(), 1e-18);
  std::map<std::pair<int, int>, int> edges;  // closed: every directed edge once, and its reverse once
  for (const auto& t : box.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  EXPECT_EQ(edges.size(), 36u);
  for (const auto& [e, count] : edges) EXPECT_TRUE(count == 1 && edges.count({e.second, e.first})) << e.first;
  for (int i = 0; i < 8; ++i) {
    EXPECT_LT((box.vertices[i].cwiseAbs() - size / 2).cwiseAbs().maxCoeff(), 1e-15) << i;
    EXPECT_LT((box.normals[i] - box.vertices[i].cwiseSign() / std::sqrt(3.0)).norm(), 1e-15) << i;
  }
  EXPECT_THROW(BoxModelMesh({0.1, -0.1, 0.1}), std::invalid_argument);
}

TEST(BopModels, DiameterIsTheFarthestPairOfVerticesNotTheBoxDiagonal) {
  // A box: its diagonal. A cylinder (an even number of segments has opposite rim vertices): sqrt(h^2 + d^2).
  const Eigen::Vector3d size(0.0146, 0.0117, 0.0087);
  const BopModelInfo box = BopModelInfoOfMesh(3, BoxModelMesh(size));
  EXPECT_EQ(box.obj_id, 3);
  EXPECT_NEAR(box.diameter_m, size.norm(), 1e-15);
  EXPECT_LT((box.min_m + size / 2).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((box.size_m - size).cwiseAbs().maxCoeff(), 1e-15);
  const double r = 0.0026, h = 0.0025;
  const BopModelInfo cyl = BopModelInfoOfMesh(1, CylinderMesh(r, h, 64));
  EXPECT_NEAR(cyl.diameter_m, std::hypot(h, 2 * r), 1e-15);
  EXPECT_LT((cyl.size_m - Eigen::Vector3d(2 * r, 2 * r, h)).cwiseAbs().maxCoeff(), 1e-15);
  // Its bounding-box diagonal, the old models_info diameter, is sqrt(h^2 + 2 d^2).
  EXPECT_GT(cyl.size_m.norm(), 1.1 * cyl.diameter_m);
  // A regular tetrahedron in the cube [-1, 1]^3: the diameter is an edge, 2 sqrt(2), not the cube's 2 sqrt(3).
  BopModelMesh tet;
  tet.vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tet.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const BopModelInfo t = BopModelInfoOfMesh(4, tet);
  EXPECT_NEAR(t.diameter_m, 2 * std::sqrt(2.0), 1e-15);
  EXPECT_EQ(t.min_m, Eigen::Vector3d(-1, -1, -1));
  EXPECT_EQ(t.size_m, Eigen::Vector3d(2, 2, 2));
  EXPECT_NEAR(PointsDiameter(tet.vertices), t.diameter_m, 1e-15);
  EXPECT_THROW(BopModelInfoOfMesh(1, BopModelMesh{}), std::invalid_argument);
}

TEST(BopModels, PlyAndModelsInfoReadBackAsBopToolkitReadsThem) {
  const std::string root = TempDir("bop_models");
  const Eigen::Vector3d size(0.0459, 0.0145, 0.0338);
  BopModelMesh cylinder = CylinderMesh(0.0026, 0.0025, 64);  // no normals: written without nx ny nz
  for (auto& v : cylinder.vertices) v += Eigen::Vector3d(0.009, 0.001, 0.01565);  // off-centre, as in a part
  WriteBopModels(root, {{7, BoxModelMesh(size)}, {2, cylinder}});
  EXPECT_EQ(FilesUnder(root), (std::set<std::string>{"models/models_info.json", "models/obj_000002.ply",
                                                     "models/obj_000007.ply"}));
  const std::string header = ReadFile(root + "/models/obj_000007.ply").substr(0, 300);
  EXPECT_EQ(header.substr(0, header.find("end_header")),
            "ply\nformat ascii 1.0\ncomment object model in millimetres (BOP)\nelement vertex 8\n"
            "property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
            "property float nz\nelement face 12\nproperty list uchar int vertex_indices\n");

  const json info = json::parse(ReadFile(root + "/models/models_info.json"));
  ASSERT_EQ(info.size(), 2u);
  for (const auto& [obj_id, mesh] : std::vector<std::pair<int, BopModelMesh>>{{7, BoxModelMesh(size)}, {2, cylinder}}) {
    SCOPED_TRACE("obj_id " + std::to_string(obj_id));
    const LoadedPly ply = LoadPlyLikeBopToolkit(root + "/models/" + cv::format("obj_%06d.ply", obj_id));
    ASSERT_EQ(ply.pts.size(), mesh.vertices.size());
    ASSERT_EQ(ply.normals.size(), mesh.normals.size());
    for (std::size_t i = 0; i < ply.pts.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        // Millimetres; the text reads back as exactly the float nearest to the value.
        EXPECT_EQ(float(ply.pts[i][k]), float(1000.0 * mesh.vertices[i][k])) << i;
        EXPECT_NEAR(ply.pts[i][k], 1000.0 * mesh.vertices[i][k], 1e-5) << i;
        if (!ply.normals.empty()) {
          EXPECT_EQ(float(ply.normals[i][k]), float(mesh.normals[i][k])) << i;
        }
      }
    EXPECT_EQ(ply.faces, mesh.triangles);
    // models_info.json as calc_model_info.py would compute it from the PLY (float vertices: 1e-4 mm).
    const json& m = info.at(std::to_string(obj_id));
    EXPECT_EQ(m.size(), 7u);
    Eigen::Vector3d lo = ply.pts[0], hi = lo;
    for (const auto& p : ply.pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    EXPECT_NEAR(m.at("diameter").get<double>(), PointsDiameter(ply.pts), 1e-4);
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m.at(std::string("min_") + axes[k]).get<double>(), lo[k], 1e-4);
      EXPECT_NEAR(m.at(std::string("size_") + axes[k]).get<double>(), hi[k] - lo[k], 1e-4);
    }
  }
  EXPECT_NEAR(info.at("7").at("diameter").get<double>(), 1000.0 * size.norm(), 1e-9);

  // Everything is checked before anything is written.
  const std::string bad_root = TempDir("bop_models_bad");
  BopModelMesh bad_index = BoxModelMesh(size);
  bad_index.triangles[3][1] = 8;
  ExpectThrowContaining<std::invalid_argument>(
      [&] { WriteBopModels(bad_root, {{1, BoxModelMesh(size)}, {2, bad_index}}); }, "vertex index 8");
  BopModelMesh few_normals = BoxModelMesh(size);
  few_normals.normals.pop_back();
  ExpectThrowContaining<std::invalid_argument>([&] { WriteBopModels(bad_root, {{1, few_normals}}); }, "7 normals");
  BopModelMesh nan_vertex = BoxModelMesh(size);
  nan_vertex.vertices[2].y() = std::nan("");
  ExpectThrowContaining<std::invalid_argument>([&] { WriteBopModels(bad_root, {{1, nan_vertex}}); }, "not finite");
  ExpectThrowContaining<std::invalid_argument>([&] { WriteBopModels(bad_root, {{1, cylinder}, {1, cylinder}}); },
                                               "duplicate obj_id");
  ExpectThrowContaining<std::invalid_argument>([&] { WriteBopModels(bad_root, {{0, cylinder}}); }, "obj_id");
  EXPECT_TRUE(FilesUnder(bad_root).empty());
  EXPECT_FALSE(fs::exists(bad_root + "/models"));
}

// ------------------------------------------------------------------------------------------------------------
// COCO.

TEST(CocoWriter, AnnotationsMatchTheirMasks) {
  const int W = 80, H = 60;
  std::vector<cv::Mat> masks;
  cv::Mat disc = cv::Mat::zeros(H, W, CV_8UC1);
  cv::circle(disc, {20, 25}, 14, 255, cv::FILLED);
  masks.push_back(disc);
  cv::Mat ell = cv::Mat::zeros(H, W, CV_8UC1);  // an L: a concave outline
  cv::rectangle(ell, cv::Rect(40, 5, 8, 40), 255, cv::FILLED);
  cv::rectangle(ell, cv::Rect(40, 37, 30, 8), 255, cv::FILLED);
  masks.push_back(ell);
  cv::Mat two = cv::Mat::zeros(H, W, CV_8UC1);  // two blobs: two polygons
  cv::rectangle(two, cv::Rect(2, 48, 10, 10), 1, cv::FILLED);  // nonzero, not only 255
  cv::ellipse(two, {50, 52}, {12, 5}, 20.0, 0.0, 360.0, 1, cv::FILLED);
  masks.push_back(two);
  cv::Mat line = cv::Mat::zeros(H, W, CV_8UC1);  // one pixel thin: a polygon all the same
  cv::line(line, {70, 2}, {78, 2}, 255);
  masks.push_back(line);
  cv::Mat ring = cv::Mat::zeros(H, W, CV_8UC1);  // a hole: RLE
  cv::circle(ring, {60, 30}, 8, 255, 3);
  masks.push_back(ring);

  CocoWriter coco;
  coco.AddCategory(1, "usb_c");
  coco.AddCategory(7, "rj45", "plug");
  EXPECT_THROW(coco.AddCategory(7, "again"), std::invalid_argument);
  const int im1 = coco.AddImage("rgb/000000.png", W, H);
  const int im2 = coco.AddImage("rgb/000001.png", W, H);
  EXPECT_EQ(im1, 1);
  EXPECT_EQ(im2, 2);
  coco.AddAnnotation(im1, 1, masks[0]);
  coco.AddAnnotation(im1, 7, masks[1]);
  coco.AddAnnotation(im2, 1, masks[2]);
  coco.AddAnnotation(im2, 7, masks[3]);
  coco.AddAnnotation(im2, 1, masks[4]);
  const std::array<double, 4> given{38.5, 4.0, 33.0, 42.0};
  coco.AddAnnotation(im2, 7, masks[1], given);
  EXPECT_THROW(coco.AddAnnotation(3, 1, masks[0]), std::invalid_argument);
  EXPECT_THROW(coco.AddAnnotation(im1, 2, masks[0]), std::invalid_argument);
  EXPECT_THROW(coco.AddAnnotation(im1, 1, cv::Mat::zeros(H, W, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(coco.AddAnnotation(im1, 1, cv::Mat::zeros(H, W + 1, CV_8UC1)), std::invalid_argument);

  const std::string path = TempDir("coco") + "/annotations.json";
  coco.Write(path);
  const json j = json::parse(ReadFile(path));
  for (const char* key : {"info", "licenses", "images", "annotations", "categories"})
    EXPECT_TRUE(j.contains(key)) << key;

  std::set<int> image_ids, category_ids, annotation_ids;
  for (const json& im : j.at("images")) {
    EXPECT_TRUE(image_ids.insert(im.at("id").get<int>()).second);
    EXPECT_EQ(im.at("width").get<int>(), W);
    EXPECT_EQ(im.at("height").get<int>(), H);
  }
  EXPECT_EQ(j.at("images")[1].at("file_name").get<std::string>(), "rgb/000001.png");
  for (const json& c : j.at("categories")) EXPECT_TRUE(category_ids.insert(c.at("id").get<int>()).second);
  EXPECT_EQ(j.at("categories")[1].at("supercategory").get<std::string>(), "plug");
  EXPECT_EQ(j.at("categories")[0].at("supercategory").get<std::string>(), "connector");

  const json& anns = j.at("annotations");
  ASSERT_EQ(anns.size(), 6u);
  for (std::size_t i = 0; i < anns.size(); ++i) {
    SCOPED_TRACE("annotation " + std::to_string(i));
    const json& a = anns[i];
    EXPECT_TRUE(annotation_ids.insert(a.at("id").get<int>()).second);
    EXPECT_TRUE(image_ids.count(a.at("image_id").get<int>()));
    EXPECT_TRUE(category_ids.count(a.at("category_id").get<int>()));
    EXPECT_EQ(a.at("iscrowd").get<int>(), 0);
    const cv::Mat mask = masks[i < 5 ? i : 1] != 0;
    EXPECT_DOUBLE_EQ(a.at("area").get<double>(), cv::countNonZero(mask));
    ASSERT_EQ(a.at("bbox").size(), 4u);
    for (const json& v : a.at("bbox")) EXPECT_TRUE(v.is_number_float());
    const std::vector<double> bbox = a.at("bbox").get<std::vector<double>>();
    if (i == 5) {
      EXPECT_EQ(bbox, std::vector<double>(given.begin(), given.end()));
    } else {
      const std::array<int, 4> e = ExtremesBox(mask);
      EXPECT_EQ(bbox, (std::vector<double>{double(e[0]), double(e[1]), double(e[2]), double(e[3])}));
    }

    // pycocotools decodes exactly the mask; polygons unless there is a hole.
    const json& seg = a.at("segmentation");
    const cv::Mat decoded = coco_port::AnnToMask(seg, H, W);
    EXPECT_EQ(cv::countNonZero(decoded != mask), 0);
    EXPECT_EQ(seg.is_object(), i == 4);
    if (seg.is_array()) {
      EXPECT_EQ(seg.size(), i == 2 ? 2u : 1u);
    }
  }
}

// Independent of the writer: does some background pixel not reach the image's outside through 8-connected
// background?
bool HasHole(const cv::Mat& mask) {
  const int H = mask.rows + 2, W = mask.cols + 2;
  auto bg = [&](int r, int c) {
    return r == 0 || c == 0 || r == H - 1 || c == W - 1 || mask.at<uchar>(r - 1, c - 1) == 0;
  };
  std::vector<char> seen(std::size_t(H) * W, 0);
  std::deque<std::pair<int, int>> queue{{0, 0}};
  seen[0] = 1;
  while (!queue.empty()) {
    const auto [r, c] = queue.front();
    queue.pop_front();
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || cc < 0 || rr >= H || cc >= W || seen[std::size_t(rr) * W + cc] || !bg(rr, cc)) continue;
        seen[std::size_t(rr) * W + cc] = 1;
        queue.emplace_back(rr, cc);
      }
  }
  for (int r = 1; r < H - 1; ++r)
    for (int c = 1; c < W - 1; ++c)
      if (bg(r, c) && !seen[std::size_t(r) * W + c]) return true;
  return false;
}

// Masks that break boundary tracers: single pixels in the corners, lines one pixel thin (straight and
// diagonal, 8-connected only), pixels touching only at corners (a checkerboard, a ring with a diagonal gap),
// holes (with an island inside one), the whole image, shapes on the border, spirals and combs.
std::vector<cv::Mat> AdversarialMasks() {
  std::vector<cv::Mat> out;
  auto blank = [](int h, int w) { return cv::Mat(cv::Mat::zeros(h, w, CV_8UC1)); };
  for (const cv::Size sz : {cv::Size(1, 1), cv::Size(1, 9), cv::Size(9, 1), cv::Size(64, 48)}) {
    const int h = sz.height, w = sz.width;
    for (const cv::Point p : {cv::Point(0, 0), cv::Point(w - 1, 0), cv::Point(0, h - 1), cv::Point(w - 1, h - 1),
                              cv::Point(w / 2, h / 2)}) {
      cv::Mat m = blank(h, w);
      m.at<uchar>(p) = 255;
      out.push_back(m);
    }
    out.push_back(cv::Mat(h, w, CV_8UC1, cv::Scalar(255)));  // the whole image
  }
  const int H = 48, W = 64;
  cv::Mat m = blank(H, W);
  cv::line(m, {0, 0}, {W - 1, 0}, 255);  // along the top border
  out.push_back(m.clone());
  m = blank(H, W);
  cv::line(m, {W - 1, 0}, {W - 1, H - 1}, 255);  // along the right border
  out.push_back(m.clone());
  m = blank(H, W);
  cv::line(m, {3, 5}, {40, 42}, 255, 1, cv::LINE_8);  // diagonal: pixels touching at corners only
  out.push_back(m.clone());
  m = blank(H, W);
  cv::line(m, {60, 2}, {10, 45}, 255, 1, cv::LINE_8);  // anti-diagonal, steps of two slopes
  out.push_back(m.clone());
  m = blank(H, W);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) m.at<uchar>(r, c) = (r + c) % 2 ? 255 : 0;  // checkerboard
  out.push_back(m.clone());
  m = blank(H, W);
  cv::rectangle(m, cv::Rect(10, 10, 9, 9), 255, 1);  // a square ring: a hole
  out.push_back(m.clone());
  m.at<uchar>(14, 14) = 255;  // an island inside the hole
  out.push_back(m.clone());
  m = blank(H, W);  // a 3 x 3 ring with one corner missing: its centre meets the outside diagonally
  for (const cv::Point p : {cv::Point(20, 20), cv::Point(21, 20), cv::Point(22, 20), cv::Point(20, 21),
                            cv::Point(22, 21), cv::Point(20, 22), cv::Point(21, 22)})
    m.at<uchar>(p) = 255;
  out.push_back(m.clone());
  m = blank(H, W);  // two blocks touching at one corner, and a pixel pair likewise
  cv::rectangle(m, cv::Rect(5, 5, 4, 4), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(9, 9, 4, 4), 255, cv::FILLED);
  m.at<uchar>(30, 30) = m.at<uchar>(31, 31) = 255;
  out.push_back(m.clone());
  m = blank(H, W);  // a U open to the bottom border
  cv::rectangle(m, cv::Rect(20, 20, 20, H - 20), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(24, 24, 12, H - 24), 0, cv::FILLED);
  out.push_back(m.clone());
  m = blank(H, W);  // a comb: one-pixel teeth one pixel apart
  cv::rectangle(m, cv::Rect(4, 30, 41, 3), 255, cv::FILLED);
  for (int c = 4; c < 45; c += 2) cv::line(m, {c, 10}, {c, 29}, 255);
  out.push_back(m.clone());
  m = blank(H, W);  // a square spiral, one pixel wide with one-pixel gaps
  {
    int x0 = 2, y0 = 2, x1 = W - 3, y1 = H - 3;
    while (x0 < x1 && y0 < y1) {
      cv::line(m, {x0, y0}, {x1, y0}, 255);
      cv::line(m, {x1, y0}, {x1, y1}, 255);
      cv::line(m, {x1, y1}, {x0, y1}, 255);
      cv::line(m, {x0, y1}, {x0, y0 + 2}, 255);
      cv::line(m, {x0, y0 + 2}, {x0 + 2, y0 + 2}, 255);
      x0 += 2, y0 += 2, x1 -= 2, y1 -= 2;
    }
  }
  out.push_back(m.clone());
  return out;
}

// Random masks: noise of every density (many components, holes), unions of filled and outlined shapes, and
// random star polygons (concave, self-touching), on images from 1 x 1 to 64 x 48.
std::vector<cv::Mat> RandomMasks(int count) {
  cv::RNG rng(20261218);
  std::vector<cv::Mat> out;
  while (static_cast<int>(out.size()) < count) {
    const int kind = rng.uniform(0, 3);
    const int h = rng.uniform(1, 49), w = rng.uniform(1, 65);
    cv::Mat m = cv::Mat::zeros(h, w, CV_8UC1);
    if (kind == 0) {
      const double density = rng.uniform(0.02, 0.98);
      for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) m.at<uchar>(r, c) = rng.uniform(0.0, 1.0) < density ? 255 : 0;
    } else if (kind == 1) {
      for (int n = rng.uniform(1, 6); n > 0; --n) {
        const cv::Point c(rng.uniform(-3, w + 3), rng.uniform(-3, h + 3));
        const int thickness = rng.uniform(0, 3) == 0 ? 1 : cv::FILLED;
        switch (rng.uniform(0, 4)) {
          case 0: cv::circle(m, c, rng.uniform(0, 15), 255, thickness); break;
          case 1: cv::rectangle(m, cv::Rect(c.x, c.y, rng.uniform(1, 20), rng.uniform(1, 20)), 255, thickness); break;
          case 2:
            cv::ellipse(m, c, {rng.uniform(1, 20), rng.uniform(1, 8)}, rng.uniform(0.0, 180.0), 0, 360, 255, thickness);
            break;
          default: cv::line(m, c, {rng.uniform(0, w), rng.uniform(0, h)}, 255, rng.uniform(1, 3)); break;
        }
      }
    } else {
      std::vector<cv::Point> star;
      const cv::Point2d centre(rng.uniform(0.0, double(w)), rng.uniform(0.0, double(h)));
      const int n = rng.uniform(3, 14);
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * (k + rng.uniform(0.0, 0.9)) / n, radius = rng.uniform(0.5, 0.7 * std::max(h, w));
        star.emplace_back(cvRound(centre.x + radius * std::cos(a)), cvRound(centre.y + radius * std::sin(a)));
      }
      cv::fillPoly(m, std::vector<std::vector<cv::Point>>{star}, 255, rng.uniform(0, 2) ? cv::LINE_8 : cv::LINE_4);
    }
    if (cv::countNonZero(m) > 0) out.push_back(m);
  }
  return out;
}

TEST(CocoWriter, SegmentationDecodesWithPycocotoolsToExactlyTheMask) {
  std::vector<cv::Mat> masks = AdversarialMasks();
  const std::size_t adversarial = masks.size();
  for (const cv::Mat& m : RandomMasks(1500)) masks.push_back(m);
  CocoWriter coco;
  coco.AddCategory(1, "part");
  for (const cv::Mat& m : masks) coco.AddAnnotation(coco.AddImage("x.png", m.cols, m.rows), 1, m);
  const std::string path = TempDir("coco_exact") + "/annotations.json";
  coco.Write(path);
  const json anns = json::parse(ReadFile(path)).at("annotations");
  ASSERT_EQ(anns.size(), masks.size());
  int polygons = 0, rles = 0, holes = 0;
  for (std::size_t i = 0; i < masks.size(); ++i) {
    SCOPED_TRACE((i < adversarial ? "adversarial mask " : "random mask ") + std::to_string(i));
    const cv::Mat& mask = masks[i];
    const json& seg = anns[i].at("segmentation");
    cv::Mat decoded;
    try {
      decoded = coco_port::AnnToMask(seg, mask.rows, mask.cols);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "pycocotools would not decode it: " << e.what();
      continue;
    }
    ASSERT_EQ(cv::countNonZero(decoded != mask), 0) << seg.dump().substr(0, 400);
    EXPECT_EQ(anns[i].at("area").get<double>(), cv::countNonZero(decoded));
    // Polygons wherever they can carry the mask; their vertices are pixel corners, joined by axis-parallel
    // edges, inside [0, w] x [0, h].
    const bool hole = HasHole(mask);
    holes += hole;
    EXPECT_EQ(seg.is_object(), hole);
    if (seg.is_object()) {
      ++rles;
      continue;
    }
    ++polygons;
    for (const json& poly : seg) {
      const std::size_t n = poly.size() / 2;
      ASSERT_GE(n, 4u);
      for (std::size_t k = 0; k < n; ++k) {
        const double x = poly[2 * k].get<double>(), y = poly[2 * k + 1].get<double>();
        const double xn = poly[2 * ((k + 1) % n)].get<double>(), yn = poly[2 * ((k + 1) % n) + 1].get<double>();
        EXPECT_TRUE(x == std::floor(x) && y == std::floor(y) && x >= 0 && y >= 0 && x <= mask.cols && y <= mask.rows);
        EXPECT_TRUE((x == xn) != (y == yn)) << "edge " << k << " is not axis-parallel or has no length";
      }
    }
  }
  // Both forms were exercised, and most masks came out as polygons.
  EXPECT_GT(rles, 50);
  EXPECT_GT(polygons, 900);
  EXPECT_EQ(rles, holes);
}

// What the exporter wrote before: cv::findContours polygons run through the boundary pixels' centres, but
// rleFrPoly takes vertices for pixel corners, so a 10 x 10 square decodes as 9 x 9 (and a one-pixel line as
// nothing at all). The port must see that, or the test above would prove nothing.
TEST(CocoWriter, PycocotoolsPortDecodesCentreTracedPolygonsAPixelShort) {
  cv::Mat square = cv::Mat::zeros(30, 40, CV_8UC1);
  cv::rectangle(square, cv::Rect(12, 7, 10, 10), 255, cv::FILLED);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(square.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  ASSERT_EQ(contours.size(), 1u);
  json centre_traced = json::array({json::array()});
  for (const cv::Point& p : contours[0]) {
    centre_traced[0].push_back(double(p.x));
    centre_traced[0].push_back(double(p.y));
  }
  const cv::Mat decoded = coco_port::AnnToMask(centre_traced, 30, 40);
  EXPECT_EQ(cv::countNonZero(decoded), 81);
  EXPECT_EQ(cv::countNonZero(decoded & square), 81);  // rows 7..15, columns 12..20: one row and column lost
  // Corner-traced, the same square is exact.
  const cv::Mat exact = coco_port::AnnToMask(json::array({{12, 7, 22, 7, 22, 17, 12, 17}}), 30, 40);
  EXPECT_EQ(cv::countNonZero(exact != square), 0);
}

// ------------------------------------------------------------------------------------------------------------
// YOLO.

TEST(Yolo, LabelsRoundTripInTheUltralyticsLineFormat) {
  const std::string dir = TempDir("yolo");
  const int W = 640, H = 480;
  const std::vector<YoloBox> boxes = {{0, 10.0, 20.0, 100.0, 50.0}, {3, 600.5, 0.25, 39.5, 479.75}, {1, 0, 0, W, H}};
  WriteYoloLabels(dir + "/a.txt", W, H, boxes);
  const std::string text = ReadFile(dir + "/a.txt");
  const std::regex line(R"(\d+ [01]\.\d{6} [01]\.\d{6} [01]\.\d{6} [01]\.\d{6})");
  std::istringstream lines(text);
  int n = 0;
  for (std::string l; std::getline(lines, l); ++n) EXPECT_TRUE(std::regex_match(l, line)) << l;
  EXPECT_EQ(n, 3);
  EXPECT_EQ(text.substr(0, text.find('\n')), "0 0.093750 0.093750 0.156250 0.104167");

  const std::vector<YoloBox> back = ReadYoloLabels(dir + "/a.txt", W, H);
  ASSERT_EQ(back.size(), boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(back[i].class_index, boxes[i].class_index);
    // 6 decimals of the normalised value: half a millionth of the image size.
    EXPECT_NEAR(back[i].x, boxes[i].x, 1e-6 * W) << i;
    EXPECT_NEAR(back[i].y, boxes[i].y, 1e-6 * H) << i;
    EXPECT_NEAR(back[i].w, boxes[i].w, 1e-6 * W) << i;
    EXPECT_NEAR(back[i].h, boxes[i].h, 1e-6 * H) << i;
  }

  // A truncated object's box is clipped to the image; one wholly outside is dropped; none: empty file.
  WriteYoloLabels(dir + "/b.txt", W, H, {{2, -20.0, 400.0, 60.0, 200.0}, {2, 700.0, 10.0, 5.0, 5.0}});
  const std::vector<YoloBox> clipped = ReadYoloLabels(dir + "/b.txt", W, H);
  ASSERT_EQ(clipped.size(), 1u);
  EXPECT_NEAR(clipped[0].x, 0.0, 1e-3);
  EXPECT_NEAR(clipped[0].y, 400.0, 1e-3);
  EXPECT_NEAR(clipped[0].w, 40.0, 1e-3);
  EXPECT_NEAR(clipped[0].h, 80.0, 1e-3);
  WriteYoloLabels(dir + "/c.txt", W, H, {});
  EXPECT_EQ(ReadFile(dir + "/c.txt"), "");
  EXPECT_THROW(WriteYoloLabels(dir + "/d.txt", W, H, {{-1, 0, 0, 1, 1}}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir + "/d.txt"));

  WriteFile(dir + "/bad.txt", "0 0.5 0.5 0.1 0.1\n1 0.5 0.5 0.1\n");
  ExpectThrowContaining<std::runtime_error>([&] { ReadYoloLabels(dir + "/bad.txt", W, H); }, "bad.txt' line 2");
  WriteFile(dir + "/bad2.txt", "x 0.5 0.5 0.1 0.1\n");
  ExpectThrowContaining<std::runtime_error>([&] { ReadYoloLabels(dir + "/bad2.txt", W, H); }, "line 1");
}

TEST(Yolo, DataYaml) {
  const std::string dir = TempDir("yolo_yaml");
  WriteYoloDataYaml(dir + "/data.yaml", "/data/connectors", "train.txt", "val.txt", {"usb_c", "rj45: \"shielded\""});
  EXPECT_EQ(ReadFile(dir + "/data.yaml"),
            "# YOLO dataset (Ultralytics data.yaml); class indices are the label files' first column.\n"
            "path: \"/data/connectors\"\n"
            "train: \"train.txt\"\n"
            "val: \"val.txt\"\n"
            "nc: 2\n"
            "names:\n"
            "  0: \"usb_c\"\n"
            "  1: \"rj45: \\\"shielded\\\"\"\n");
  EXPECT_THROW(WriteYoloDataYaml(dir + "/e.yaml", "/d", "t", "v", {}), std::invalid_argument);
  // A relative path is read under Ultralytics' datasets_dir, not beside the file: refused.
  ExpectThrowContaining<std::invalid_argument>(
      [&] { WriteYoloDataYaml(dir + "/r.yaml", ".", "train.txt", "train.txt", {"a"}); }, "datasets_dir");
  EXPECT_FALSE(fs::exists(dir + "/r.yaml"));
}

// The dataset cell's form: no `path`, so check_det_dataset roots the dataset at the data.yaml's folder
// (path = Path(yaml_file).parent) and resolves train / val against it; list lines starting with "./" are
// then relative to the list (get_img_files: x.replace("./", parent)). Emulated here on the written files.
TEST(Yolo, DataYamlWithoutPathResolvesBesideTheFile) {
  const std::string dir = TempDir("yolo_relocatable");
  fs::create_directories(dir + "/images");
  fs::create_directories(dir + "/labels");
  cv::imwrite(dir + "/images/000001_000000.png", cv::Mat::zeros(12, 16, CV_8UC3));
  WriteYoloLabels(dir + "/labels/000001_000000.txt", 16, 12, {{0, 2, 3, 4, 5}});
  WriteFile(dir + "/train.txt", "./images/000001_000000.png\n");
  WriteYoloDataYaml(dir + "/data.yaml", "", "train.txt", "train.txt", {"A0", "F"});
  const std::string yaml = ReadFile(dir + "/data.yaml");
  EXPECT_EQ(yaml,
            "# YOLO dataset (Ultralytics data.yaml); class indices are the label files' first column.\n"
            "# No `path`: the dataset root is this file's folder, and train / val are relative to it.\n"
            "train: \"train.txt\"\n"
            "val: \"train.txt\"\n"
            "nc: 2\n"
            "names:\n"
            "  0: \"A0\"\n"
            "  1: \"F\"\n");
  EXPECT_EQ(yaml.find("\npath:"), std::string::npos);

  // Move the dataset: it still resolves, as nothing in it names where it was written.
  const std::string moved = TempDir("yolo_relocatable_moved") + "/dataset";
  fs::rename(dir, moved);
  const fs::path root = fs::path(moved + "/data.yaml").parent_path();
  const fs::path list = root / "train.txt";
  ASSERT_TRUE(fs::is_regular_file(list));
  std::istringstream lines(ReadFile(list.string()));
  int images = 0;
  for (std::string line; std::getline(lines, line); ++images) {
    ASSERT_EQ(line.rfind("./", 0), 0u) << line;
    const std::string image = (root / line.substr(2)).string();
    EXPECT_TRUE(fs::is_regular_file(image)) << image;
    // img2label_paths: /images/ -> /labels/, extension -> .txt
    std::string label = image;
    label.replace(label.rfind("/images/"), 8, "/labels/");
    label = label.substr(0, label.rfind('.')) + ".txt";
    EXPECT_EQ(ReadYoloLabels(label, 16, 12).size(), 1u) << label;
  }
  EXPECT_EQ(images, 1);
}

}  // namespace
}  // namespace scenarios
