// Writers for synthetic training datasets in the formats other tools read (shared/CONVENTIONS.md, Outputs):
// BOP scenes, camera.json and object models (bop_toolkit docs/bop_datasets_format.md; models read as
// bop_toolkit_lib/inout.py load_ply does), COCO instance annotations (cocodataset.org "Data format", decoded
// as pycocotools' common/maskApi.c does) and YOLO text labels with their data.yaml (Ultralytics
// ultralytics/data/utils.py check_det_dataset).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "perception/types.h"

namespace scenarios {

// Every writer throws std::runtime_error naming the path when a file or folder cannot be written, and
// std::invalid_argument naming the field when the input is inconsistent or not finite (JSON has no NaN).
// Whole-file writers write `path + ".tmp"` and rename it into place; a BOP scene is staged in a sibling
// folder `scene_dir + ".tmp"` and renamed into place by Finish(), so a failure never leaves a half-written
// file or scene under the final name.
//
// BOP bounding boxes are [x, y, w, h] in pixels, (x, y) the top-left extreme pixel and w = right - left,
// h = bottom - top, exactly as bop_toolkit's calc_gt_info.py (misc.calc_2d_bbox) writes them; an empty
// mask gives [-1, -1, -1, -1], BOP's "no box". COCO boxes use w = right - left + 1 (the pixel count across).

// One object instance in one image.
struct ObjectLabel {
  int obj_id = 0;  // BOP object id, 1-based
  Eigen::Isometry3d X_camera_object = Eigen::Isometry3d::Identity();  // metres; cam_R_m2c / cam_t_m2c (mm)
  // Written as given. All -1 and a non-empty mask: computed from that mask (mask for bbox_obj, mask_visib
  // for bbox_visib). An amodal box may reach outside the image, as bop_toolkit's are.
  std::array<int, 4> bbox_obj{-1, -1, -1, -1};    // of the full (amodal) silhouette
  std::array<int, 4> bbox_visib{-1, -1, -1, -1};  // of the visible part
  // Written as given; BOP's px_count_all counts the truncated part too, which an image-sized mask cannot.
  int px_count_all = 0, px_count_valid = 0, px_count_visib = 0;
  double visib_fract = 0.0;  // px_count_visib / px_count_all, [0, 1]
  cv::Mat mask, mask_visib;  // CV_8UC1, nonzero = object, image size; empty Mat = not written
  // Amodal 3D box: centre and size in the object frame (metres), axes along the object frame. Written to
  // scene_gt_3d_boxes.json, our extension (BOP keeps boxes per model in models_info.json):
  //   {"im_id": [{"obj_id", "center_m2c" (mm, camera frame), "R_m2c" (row-major), "size" (mm),
  //               "corners_2d" ([8][2] px)}]}
  // the i-th entry belonging to the i-th GT of scene_gt.json. Corner k is centre + (sx * (k & 4 ? 1 : -1),
  // sy * (k & 2 ? 1 : -1), sz * (k & 1 ? 1 : -1)) / 2 in the object frame (Objectron's order without its
  // centre point); a corner at or behind the camera plane (z <= 0) has no projection and is written null.
  Eigen::Vector3d box3d_centre_object = Eigen::Vector3d::Zero();
  Eigen::Vector3d box3d_size = Eigen::Vector3d::Zero();
};

struct DatasetImage {
  int im_id = 0;  // >= 0, unique within a scene; names the files (%06d)
  cv::Mat rgb;    // CV_8UC3 in RGB order; PNG
  // CV_32FC1 metres, 0 or NaN = invalid. Written as uint16 round(depth_mm / depth_scale); a value that would
  // not fit in 16 bits is written 0 (invalid) rather than saturated, which would be a wrong depth.
  cv::Mat depth;
  perception::CameraIntrinsics intrinsics;  // width and height are the image size
  Eigen::Isometry3d X_camera_world = Eigen::Isometry3d::Identity();  // cam_R_w2c / cam_t_w2c (mm)
  std::vector<ObjectLabel> objects;
};

struct BopSceneWriterOptions {
  std::string scene_dir;     // e.g. DIR/train/000001; must not exist, or be an empty folder
  double depth_scale = 0.1;  // mm per depth unit: 0.1 reaches 6.5535 m
  bool write_rgb = true, write_depth = true, write_masks = true;
};

// One BOP scene: rgb/%06d.png, depth/%06d.png, mask/%06d_%06d.png and mask_visib/%06d_%06d.png (image id,
// GT index) are written as images are added; scene_camera.json, scene_gt.json, scene_gt_info.json and
// scene_gt_3d_boxes.json at Finish(). Everything goes to `scene_dir + ".tmp"` first (a stale one from a
// crashed run is removed), renamed to scene_dir by Finish(); destroyed unfinished, the staging folder is
// removed, so scene_dir only ever holds a complete scene.
class BopSceneWriter {
 public:
  // Throws std::invalid_argument on bad options, std::runtime_error when the staging folder cannot be made.
  explicit BopSceneWriter(BopSceneWriterOptions options);
  ~BopSceneWriter();
  BopSceneWriter(const BopSceneWriter&) = delete;
  BopSceneWriter& operator=(const BopSceneWriter&) = delete;

  // Throws std::invalid_argument on inconsistent input (image sizes vs intrinsics, pixel types, duplicate
  // im_id, obj_id < 1, non-finite numbers) before writing anything of that image; std::logic_error after
  // Finish().
  void Add(const DatasetImage& image);
  void Finish();  // throws std::logic_error when called twice

 private:
  BopSceneWriterOptions options_;
  std::string staging_dir_;
  bool finished_ = false;
  std::map<int, nlohmann::json> camera_, gt_, gt_info_, gt_3d_boxes_;  // keyed by im_id
};

// camera.json at the dataset root: {"cx", "cy", "depth_scale", "fx", "fy", "height", "width"}.
void WriteBopCameraJson(const std::string& path, const perception::CameraIntrinsics& K, double depth_scale);

// models_info.json: {"obj_id": {"diameter", "min_x", "min_y", "min_z", "size_x", "size_y", "size_z"}} in mm.
struct BopModelInfo {
  int obj_id = 0;
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero(), size_m = Eigen::Vector3d::Zero();
  double diameter_m = 0.0;
};
void WriteBopModelsInfo(const std::string& path, const std::vector<BopModelInfo>& models);

// An object model: a triangle mesh in the object frame of the BOP labels (cam_R_m2c / cam_t_m2c map it into
// the camera), metres.
struct BopModelMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> normals;       // unit, one per vertex; or empty: written without nx ny nz
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise seen from outside
};
// A box of `size_m` centred on the origin, axes along the frame: 8 vertices (normals along the diagonals),
// 12 triangles.
BopModelMesh BoxModelMesh(const Eigen::Vector3d& size_m);
// bop_toolkit's calc_model_info.py from the vertices: min and size of their bounding box, and the diameter as
// misc.calc_pts_diameter computes it, the largest distance between two vertices (exact, all pairs). Throws
// std::invalid_argument for a mesh without vertices.
BopModelInfo BopModelInfoOfMesh(int obj_id, const BopModelMesh& mesh);
// An ASCII PLY in mm: `element vertex` with float x y z [nx ny nz], `element face` with `list uchar int
// vertex_indices`, the types and names bop_toolkit's load_ply reads (it knows float, double, int, uint and
// uchar, and triangles only). Numbers are the shortest text that reads back as the same float. Throws
// std::invalid_argument on non-finite values, indices out of range or a normals count that is neither 0 nor
// the vertex count.
void WriteBopModelPly(const std::string& path, const BopModelMesh& mesh);
struct BopModel {
  int obj_id = 0;  // >= 1, unique
  BopModelMesh mesh;
};
// DATASET/models/obj_%06d.ply per model and DATASET/models/models_info.json from their vertices
// (BopModelInfoOfMesh): where bop_toolkit's dataset_params (model_tpath, models_info_path) looks. Every model
// is checked before any file is written.
void WriteBopModels(const std::string& dataset_root, const std::vector<BopModel>& models);

// The bounding box of the nonzero pixels of a CV_8UC1 mask, in the convention above.
std::array<int, 4> BopBboxFromMask(const cv::Mat& mask);

// Reading back (tests, and users' own checks). Each map is keyed by im_id and holds the file's value for that
// image as written. scene_gt_3d_boxes.json is optional (a scene from another tool has none: empty map);
// the other three are required. Throws std::runtime_error naming the file when it is missing or malformed.
struct BopScene {
  std::map<int, nlohmann::json> camera, gt, gt_info, gt_3d_boxes;
};
BopScene ReadBopScene(const std::string& scene_dir);
// A BOP depth PNG (uint16) in metres, CV_32FC1, 0 where invalid. Throws std::runtime_error naming the file.
cv::Mat ReadBopDepth(const std::string& png_path, double depth_scale);

// COCO instance annotations. Ids are 1-based and unique; the output does not depend on the time of writing.
class CocoWriter {
 public:
  // Throws std::invalid_argument on a duplicate id.
  void AddCategory(int id, const std::string& name, const std::string& supercategory = "connector");
  int AddImage(const std::string& file_name, int width, int height);  // returns the image id (1-based)
  // mask: CV_8UC1 of the image's size, nonzero = object; it must not be empty (std::invalid_argument, as for an
  // unknown image or category). bbox from the mask's extreme pixels when omitted; area = mask pixel count;
  // iscrowd = 0. The segmentation decodes with pycocotools (COCO.annToMask: maskApi.c rleFrPoly per polygon,
  // merged) to exactly this mask, so area and segmentation agree:
  //  - polygons [x1, y1, x2, y2, ...], one per 4-connected component, tracing its outer boundary along the
  //    pixel edges, vertices at pixel corners (pixel (r, c) is the square [c, c + 1] x [r, r + 1]: rleFrPoly
  //    reads vertices as corners, so a polygon through pixel centres would lose half a pixel all round),
  //    only where the boundary turns. rleFrPoly fills by crossings of each column's centre line, which such
  //    a polygon meets exactly at the component's top and bottom pixel edges;
  //  - an uncompressed RLE {"counts", "size": [h, w]} (column-major runs starting with background, as
  //    pycocotools) when the mask has a hole (background not 8-connected to the image's outside), which an
  //    outer boundary cannot carry.
  void AddAnnotation(int image_id, int category_id, const cv::Mat& mask,
                     std::optional<std::array<double, 4>> bbox = std::nullopt);
  void Write(const std::string& path) const;  // {"info", "licenses", "images", "annotations", "categories"}

 private:
  struct Image {
    int id;
    std::string file_name;
    int width, height;
  };
  nlohmann::json categories_ = nlohmann::json::array();
  nlohmann::json annotations_ = nlohmann::json::array();
  std::vector<Image> images_;
  std::vector<int> category_ids_;
};

// YOLO labels: one line `class_index cx cy w h` per box, normalised to [0, 1] by the image size, 6 decimals.
// Boxes are clipped to the image (an amodal box of a truncated object); a box with nothing left inside the
// image is dropped, since YOLO cannot carry it. No boxes gives an empty file (a background image).
struct YoloBox {
  int class_index = 0;
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;  // pixels, top-left + size
};
void WriteYoloLabels(const std::string& path, int image_width, int image_height, const std::vector<YoloBox>& boxes);
// Back to pixels. Throws std::runtime_error naming the file and line on anything but five numbers a line.
std::vector<YoloBox> ReadYoloLabels(const std::string& path, int image_width, int image_height);
// Ultralytics data.yaml: path (dataset_root; omitted when empty), train / val (image folders or list files),
// nc, and names as {index: name}. Ultralytics' check_det_dataset roots the dataset at `path` when given (a
// relative one under its DATASETS_DIR setting, or the working directory, never beside the file) and, without
// `path`, at the data.yaml's own folder; train and val are then read relative to that root. So a relocatable
// dataset omits `path` and names its lists relative to the data.yaml (std::invalid_argument for a relative
// dataset_root). Ultralytics since PR #20607 (8.3.134, May 2025) finds that folder for any data= argument;
// older ones put the folder of a relative data= argument under DATASETS_DIR too (issue #9503): give them the
// data.yaml's absolute path. A list file's lines are relative to the list's folder only when they start with
// "./" (ultralytics/data/base.py get_img_files); others are relative to the trainer's working directory.
void WriteYoloDataYaml(const std::string& path, const std::string& dataset_root, const std::string& train_list,
                       const std::string& val_list, const std::vector<std::string>& class_names);

}  // namespace scenarios
