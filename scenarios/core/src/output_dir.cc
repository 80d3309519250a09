#include "scenarios/core/output_dir.h"

#include <stdexcept>
#include <system_error>

#include "scenarios/core/text_format.h"

namespace scenarios {
namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path final_dir, Staging staging)
    : final_(std::move(final_dir)), staging_(final_.string() + ".partial") {
  if (staging == Staging::kFresh) fs::remove_all(staging_);
  fs::create_directories(staging_);
}

fs::path OutputDir::Path(const std::string& relative) const {
  const fs::path p = staging_ / relative;
  fs::create_directories(p.parent_path());
  return p;
}

void OutputDir::WriteFile(const std::string& relative, const std::string& content) const {
  WriteFileAtomically(Path(relative).string(), content);
}

void OutputDir::Commit() {
  if (committed_) throw std::logic_error("OutputDir::Commit called twice for " + final_.string());
  std::error_code ec;
  fs::remove_all(final_, ec);
  if (ec) throw std::runtime_error("cannot remove the old " + final_.string() + ": " + ec.message());
  fs::rename(staging_, final_, ec);
  if (ec) throw std::runtime_error("cannot rename " + staging_.string() + " to " + final_.string() + ": " + ec.message());
  committed_ = true;
}

}  // namespace scenarios
