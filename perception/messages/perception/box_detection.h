// A 2D detection box as a YOLO-style detector hands it over (class, score, float box). Follows the reference
// paper (001), Sec. 4 (YOLOv3 boxes of doors and handles). A plain message type; the IoU that SORT associates on
// is perception/box_iou.h.
#pragma once

#include <string>

namespace perception {

// Axis-aligned box in continuous pixel coordinates with pixel centres at integers, as CameraIntrinsics:
// the box covers [x, x + width) x [y, y + height), and a pixel belongs to it when its centre does. So the
// centre (x + width / 2, y + height / 2) back-projects directly with CameraIntrinsics, and the exact box
// of pixels 10..14 is x = 9.5, width = 5. A detector that puts pixel edges at integers (the image spans
// [0, W], as YOLO and COCO) gives boxes half a pixel to the right and down: subtract 0.5 from x and y.
struct BoxDetection {
  std::string class_name;
  double score = 0;                            // [0, 1]
  double x = 0, y = 0, width = 0, height = 0;  // pixels: top-left corner and size
};

}  // namespace perception
