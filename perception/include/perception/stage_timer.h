// Per-stage wall-clock accounting for the localization pipeline (lifting, registration, tracking).
// Mirrors the stage split of the reference paper, section III-E; figures are reported by bench/,
// never asserted in tests.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace perception {

class StageTimer {
 public:
  struct StageStats {
    int count = 0;
    double mean_ms = 0.0;
    double p95_ms = 0.0;  // nearest-rank 95th percentile
    double max_ms = 0.0;
  };

  // Measures its own lifetime with steady_clock and adds it to `stage`. A null timer makes it a no-op,
  // so callers can time unconditionally.
  class ScopedStage {
   public:
    ScopedStage(StageTimer* timer, std::string stage)
        : timer_(timer), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
    ~ScopedStage() {
      if (timer_ == nullptr) return;
      const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start_;
      timer_->Add(stage_, elapsed.count());
    }
    ScopedStage(const ScopedStage&) = delete;
    ScopedStage& operator=(const ScopedStage&) = delete;

   private:
    StageTimer* timer_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_;
  };

  void Add(const std::string& stage, double ms) { samples_ms_[stage].push_back(ms); }
  std::map<std::string, StageStats> Stats() const;
  void Clear() { samples_ms_.clear(); }

 private:
  std::map<std::string, std::vector<double>> samples_ms_;
};

}  // namespace perception
