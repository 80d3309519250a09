// How pycocotools turns a COCO annotation's `segmentation` into a mask (COCO.annToMask), ported to C++ for the
// dataset export tests: rleFrPoly (polygon -> RLE, with its x5 upsampling and its roundings) and rleDecode from
// cocodataset/cocoapi common/maskApi.c, followed statement by statement (same integer types, same casts), and
// the dispatch of PythonAPI/pycocotools/coco.py annToRLE and _mask.pyx frPyObjects. Test-only: the writer
// must not share code with what checks it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace coco_port {

using siz = std::size_t;  // maskApi.h: typedef unsigned long siz
using uint = unsigned int;

struct Rle {
  siz h = 0, w = 0;
  std::vector<uint> cnts;
};

inline uint umax(uint a, uint b) { return (a > b) ? a : b; }

// maskApi.c rleFrPoly. The one change: a zero-length edge (two equal consecutive vertices after the x5
// rounding) divides 0 by 0 there and casts the NaN to int, undefined behaviour; it is refused here instead.
inline Rle RleFrPoly(const std::vector<double>& xy_in, siz h, siz w) {
  const double* xy = xy_in.data();
  siz k = xy_in.size() / 2;
  /* upsample and get discrete points densely along entire boundary */
  siz j, m = 0;
  double scale = 5;
  std::vector<int> x(k + 1), y(k + 1);
  for (j = 0; j < k; j++) x[j] = (int)(scale * xy[j * 2 + 0] + .5);
  x[k] = x[0];
  for (j = 0; j < k; j++) y[j] = (int)(scale * xy[j * 2 + 1] + .5);
  y[k] = y[0];
  for (j = 0; j < k; j++) m += umax(std::abs(x[j] - x[j + 1]), std::abs(y[j] - y[j + 1])) + 1;
  std::vector<int> u(m), v(m);
  m = 0;
  for (j = 0; j < k; j++) {
    int xs = x[j], xe = x[j + 1], ys = y[j], ye = y[j + 1], dx, dy, t, d;
    int flip;
    double s;
    dx = std::abs(xe - xs);
    dy = std::abs(ys - ye);
    if (dx == 0 && dy == 0) throw std::invalid_argument("polygon has a zero-length edge (undefined in rleFrPoly)");
    flip = (dx >= dy && xs > xe) || (dx < dy && ys > ye);
    if (flip) {
      t = xs; xs = xe; xe = t;
      t = ys; ys = ye; ye = t;
    }
    s = dx >= dy ? (double)(ye - ys) / dx : (double)(xe - xs) / dy;
    if (dx >= dy)
      for (d = 0; d <= dx; d++) {
        t = flip ? dx - d : d;
        u[m] = t + xs;
        v[m] = (int)(ys + s * t + .5);
        m++;
      }
    else
      for (d = 0; d <= dy; d++) {
        t = flip ? dy - d : d;
        v[m] = t + ys;
        u[m] = (int)(xs + s * t + .5);
        m++;
      }
  }
  /* get points along y-boundary and downsample */
  k = m;
  m = 0;
  double xd, yd;
  x.assign(k, 0);
  y.assign(k, 0);
  for (j = 1; j < k; j++)
    if (u[j] != u[j - 1]) {
      xd = (double)(u[j] < u[j - 1] ? u[j] : u[j] - 1);
      xd = (xd + .5) / scale - .5;
      if (std::floor(xd) != xd || xd < 0 || xd > w - 1) continue;
      yd = (double)(v[j] < v[j - 1] ? v[j] : v[j - 1]);
      yd = (yd + .5) / scale - .5;
      if (yd < 0) yd = 0;
      else if (yd > h) yd = h;
      yd = std::ceil(yd);
      x[m] = (int)xd;
      y[m] = (int)yd;
      m++;
    }
  /* compute rle encoding given y-boundary points */
  k = m;
  std::vector<uint> a(k + 1);
  for (j = 0; j < k; j++) a[j] = (uint)(x[j] * (int)(h) + y[j]);
  a[k++] = (uint)(h * w);
  std::sort(a.begin(), a.begin() + k);  // qsort with uintCompare
  uint p = 0;
  for (j = 0; j < k; j++) {
    uint t = a[j];
    a[j] -= p;
    p = t;
  }
  std::vector<uint> b(k);
  j = m = 0;
  b[m++] = a[j++];
  while (j < k)
    if (a[j] > 0) {
      b[m++] = a[j++];
    } else {
      j++;
      if (j < k) b[m - 1] += a[j++];
    }
  b.resize(m);
  return {h, w, b};
}

// maskApi.c rleDecode into an h x w CV_8UC1 (255 = object); the buffer is column-major, as there. The counts
// must cover the image exactly (rleDecode would write past its buffer or leave the rest unset).
inline cv::Mat RleDecode(const Rle& R) {
  std::vector<unsigned char> M(R.h * R.w, 0);
  siz at = 0;
  unsigned char v = 0;
  for (siz j = 0; j < R.cnts.size(); j++) {
    if (at + R.cnts[j] > M.size()) throw std::invalid_argument("RLE counts run past h * w");
    for (siz k = 0; k < R.cnts[j]; k++) M[at++] = v;
    v = !v;
  }
  if (at != M.size()) throw std::invalid_argument("RLE counts stop short of h * w");
  cv::Mat mask(static_cast<int>(R.h), static_cast<int>(R.w), CV_8UC1);
  for (siz c = 0; c < R.w; ++c)
    for (siz r = 0; r < R.h; ++r)
      mask.at<unsigned char>(static_cast<int>(r), static_cast<int>(c)) = M[c * R.h + r] ? 255 : 0;
  return mask;
}

// COCO.annToMask: polygons -> frPyObjects (frPoly per polygon) -> maskUtils.merge (union) -> decode; an
// uncompressed RLE {"counts": [...], "size": [h, w]} -> frUncompressedRLE -> decode. The union of the decoded
// polygons is what rleMerge with intersect = 0 computes. Compressed RLE strings are not written by us and are
// refused. Throws std::invalid_argument for what pycocotools would misread or reject.
inline cv::Mat AnnToMask(const nlohmann::json& segmentation, int h, int w) {
  if (segmentation.is_array()) {
    if (segmentation.empty()) throw std::invalid_argument("no polygons");
    // frPyObjects dispatches on the first element: 4 numbers would be read as a box [x, y, w, h].
    if (segmentation[0].size() == 4) throw std::invalid_argument("first polygon has 4 numbers: read as a bbox");
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8UC1);
    for (const nlohmann::json& polygon : segmentation) {
      if (polygon.size() < 6 || polygon.size() % 2) throw std::invalid_argument("polygon of fewer than 3 points");
      mask |= RleDecode(RleFrPoly(polygon.get<std::vector<double>>(), siz(h), siz(w)));
    }
    return mask;
  }
  if (!segmentation.is_object() || !segmentation.contains("counts") || !segmentation.at("counts").is_array())
    throw std::invalid_argument("segmentation is neither polygons nor an uncompressed RLE");
  if (segmentation.at("size") != nlohmann::json{h, w}) throw std::invalid_argument("RLE size is not [h, w]");
  Rle R{siz(h), siz(w), {}};
  for (const nlohmann::json& c : segmentation.at("counts")) R.cnts.push_back(c.get<uint>());
  return RleDecode(R);
}

}  // namespace coco_port
