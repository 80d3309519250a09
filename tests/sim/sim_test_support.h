// Shared by the sim/ tests: paths into the source tree and scratch folders for temporary scene and
// model files (each test gets its own folder, removed when it ends).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sim_test {

// A file or folder of the repository, e.g. SourcePath("scenes/living_room.xml").
inline std::string SourcePath(const std::string& relative) { return std::string(TESTBED_SOURCE_DIR) + "/" + relative; }

inline std::string LivingRoom() { return SourcePath("scenes/living_room.xml"); }
inline std::string Chair() { return SourcePath("models/furniture/chair.xml"); }
inline std::string Bookshelf() { return SourcePath("models/furniture/bookshelf.xml"); }
inline std::string Omnibot() { return SourcePath("models/robots/omnibot.xml"); }

// A fresh folder named after the running test; removed with its contents on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    for (char& ch : name) {
      if (ch == '/') ch = '_';
    }
    path_ = std::filesystem::temp_directory_path() / ("testbed_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  // Writes `text` to a file in the folder and returns its path.
  std::string Write(const std::string& file_name, const std::string& text) const {
    const std::filesystem::path p = path_ / file_name;
    std::ofstream out(p);
    out << text;
    out.close();
    EXPECT_TRUE(out.good()) << "cannot write " << p;
    return p.string();
  }
  std::string Path(const std::string& file_name) const { return (path_ / file_name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace sim_test
