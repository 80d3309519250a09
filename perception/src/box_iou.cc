#include "perception/box_iou.h"

#include <algorithm>

namespace perception {

double BoxIoU(const BoxDetection& a, const BoxDetection& b) {
  if (!(a.width > 0.0 && a.height > 0.0 && b.width > 0.0 && b.height > 0.0)) return 0.0;
  const double w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const double h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  const double intersection = w > 0.0 && h > 0.0 ? w * h : 0.0;
  const double uni = a.width * a.height + b.width * b.height - intersection;
  return uni > 0.0 ? intersection / uni : 0.0;
}

}  // namespace perception
