// The IoU of two detection boxes (perception/box_detection.h), on which SORT associates tracks and the scorers
// match detections to the truth.
#pragma once

#include "perception/box_detection.h"

namespace perception {

// Intersection over union of the two boxes' areas; 0 when either box is empty (width or height <= 0) or
// both are. Classes and scores play no part.
double BoxIoU(const BoxDetection& a, const BoxDetection& b);

}  // namespace perception
