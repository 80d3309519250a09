// A scenario's output folder, staged: everything is written under DIR.partial and the folder is renamed to
// DIR only when the scenario is complete, so DIR never holds a half-written result; if the process dies, the
// seeds that finished stay in DIR.partial (runs.jsonl is appended per seed).
#pragma once

#include <filesystem>
#include <string>

namespace scenarios {

class OutputDir {
 public:
  enum class Staging {
    kFresh,  // remove a stale DIR.partial from an earlier crashed run and create a new one
    kKeep,   // keep what an earlier run left in DIR.partial (--jobs: its shards resume)
  };
  explicit OutputDir(std::filesystem::path final_dir, Staging staging = Staging::kFresh);

  const std::filesystem::path& final_dir() const { return final_; }
  const std::filesystem::path& staging() const { return staging_; }
  // staging / relative, with its parent folders created.
  std::filesystem::path Path(const std::string& relative) const;
  // A whole file, written atomically.
  void WriteFile(const std::string& relative, const std::string& content) const;
  // Replaces DIR with the staging folder. Throws std::runtime_error when the rename fails.
  void Commit();
  bool committed() const { return committed_; }

 private:
  std::filesystem::path final_, staging_;
  bool committed_ = false;
};

}  // namespace scenarios
