// A fingerprint of the first rendered frames of a seed (runs.jsonl's frames_hash): FNV-1a, 64 bits, over the
// pixels of the images a seed's loop read, so that two runs of one command can be checked to have rendered the same
// thing, byte for byte, before anything downstream could differ. Not a cryptographic hash: it detects change.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include <opencv2/core.hpp>

namespace sim {

class FrameHash {
 public:
  // Frames beyond `max_frames` are ignored: the first few show whether rendering is deterministic, and hashing
  // every frame of a long run would cost what the run costs to render.
  explicit FrameHash(int max_frames = 3) : max_frames_(max_frames) {}

  // Adds one frame's images (any type; continuous or not) when fewer than max_frames were added.
  bool Wants() const { return frames_ < max_frames_; }
  void Add(const cv::Mat& image) {
    Mix(static_cast<uint64_t>(image.rows) << 32 | static_cast<uint32_t>(image.cols));
    Mix(static_cast<uint64_t>(image.type()));
    const size_t row_bytes = image.cols * image.elemSize();
    for (int r = 0; r < image.rows; ++r) {
      const unsigned char* p = image.ptr<unsigned char>(r);
      for (size_t i = 0; i < row_bytes; ++i) {
        hash_ = (hash_ ^ p[i]) * 1099511628211ull;
      }
    }
  }
  void EndFrame() { ++frames_; }
  int frames() const { return frames_; }
  // "" when no frame was added; else 16 hex digits.
  std::string Hex() const {
    if (frames_ == 0) return "";
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash_));
    return buf;
  }

 private:
  void Mix(uint64_t v) {
    for (int i = 0; i < 8; ++i) hash_ = (hash_ ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  }
  int max_frames_;
  int frames_ = 0;
  uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace sim
