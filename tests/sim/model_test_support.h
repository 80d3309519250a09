// Shared by the robot-model tests (wheelchair_model_test.cc, aimm_model_test.cc), which splice a model's MJCF into a
// scene's text and render its cameras: reading a file, the text between two tags, one OSMesa context for the test
// binary, and writing an RGB image as a PNG for inspection.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/offscreen_renderer.h"

namespace sim_test {

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text between the first `open` and the next `close` (both excluded).
inline std::string Between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t a = text.find(open);
  if (a == std::string::npos) throw std::runtime_error("missing " + open);
  const size_t b = text.find(close, a + open.size());
  if (b == std::string::npos) throw std::runtime_error("missing " + close);
  return text.substr(a + open.size(), b - a - open.size());
}

inline sim::GlContext& Gl() {
  static sim::GlContext gl(sim::GlBackend::kOsmesa, 640, 480);
  return gl;
}

// An RGB image (as the renderer returns it) written as a PNG, for looking at.
inline void WritePng(const std::string& path, const cv::Mat& rgb) {
  ASSERT_EQ(rgb.type(), CV_8UC3);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  EXPECT_TRUE(cv::imwrite(path, bgr)) << path;
}

}  // namespace sim_test
