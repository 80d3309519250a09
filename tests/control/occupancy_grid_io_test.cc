#include "control/occupancy_grid_io.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "control/planar_controller.h"

namespace control {
namespace {

namespace fs = std::filesystem;
using common::OccupancyGrid;

class OccupancyGridIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("occupancy_grid_io_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // A PGM given top row first, as the file stores it.
  std::string WritePgm(const std::string& name, int w, int h, const std::vector<unsigned char>& top_first) const {
    std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    s.append(top_first.begin(), top_first.end());
    return Write(name, s);
  }
  static std::string Yaml(const std::string& image, const std::string& extra = "") {
    return "image: " + image +
           "\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" +
           extra;
  }
  // Expects ReadOccupancyGrid to throw a MapFileError naming `file_suffix` and `field`.
  static void ExpectMapError(const std::string& yaml, const std::string& file_suffix, const std::string& field) {
    try {
      ReadOccupancyGrid(yaml);
      ADD_FAILURE() << "expected MapFileError for field " << field;
    } catch (const MapFileError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
      EXPECT_TRUE(e.file().size() >= file_suffix.size() &&
                  e.file().compare(e.file().size() - file_suffix.size(), file_suffix.size(), file_suffix) == 0)
          << e.file();
      EXPECT_NE(std::string(e.what()).find(e.file()), std::string::npos);
    }
  }

  fs::path dir_;
};

OccupancyGrid SampleGrid() {
  OccupancyGrid g;
  g.width = 7;
  g.height = 4;
  g.resolution = 0.05;
  g.origin_x = -3.25;
  g.origin_y = 1.1;
  g.cells.assign(28, OccupancyGrid::kFree);
  g.At(0, 0) = OccupancyGrid::kOccupied;  // lower-left
  g.At(6, 3) = OccupancyGrid::kOccupied;  // upper-right
  g.At(2, 3) = OccupancyGrid::kUnknown;
  g.At(5, 1) = OccupancyGrid::kUnknown;
  return g;
}

TEST_F(OccupancyGridIoTest, RoundTripKeepsCellsAndGeometry) {
  const OccupancyGrid g = SampleGrid();
  const std::string yaml = (dir_ / "map.yaml").string();
  WriteOccupancyGrid(g, yaml);
  EXPECT_TRUE(fs::exists(dir_ / "map.pgm"));
  EXPECT_FALSE(fs::exists(dir_ / "map.pgm.tmp"));
  MapFileMetadata meta;
  const OccupancyGrid back = ReadOccupancyGrid(yaml, &meta);
  EXPECT_EQ(meta.image, "map.pgm");
  EXPECT_EQ(back.width, g.width);
  EXPECT_EQ(back.height, g.height);
  EXPECT_DOUBLE_EQ(back.resolution, g.resolution);
  EXPECT_DOUBLE_EQ(back.origin_x, g.origin_x);
  EXPECT_DOUBLE_EQ(back.origin_y, g.origin_y);
  EXPECT_EQ(back.cells, g.cells);
}

TEST_F(OccupancyGridIoTest, WrittenPgmHasTopRowFirstWithMapSaverValues) {
  const std::string yaml = (dir_ / "m.yaml").string();
  WriteOccupancyGrid(SampleGrid(), yaml, "image.pgm");
  std::ifstream in(dir_ / "image.pgm", std::ios::binary);
  const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string pixels = s.substr(s.size() - 28);
  // File row 0 = grid iy 3: unknown at ix 2, occupied at ix 6.
  EXPECT_EQ(static_cast<unsigned char>(pixels[2]), 205);
  EXPECT_EQ(static_cast<unsigned char>(pixels[6]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pixels[0]), 254);
  // File row 3 = grid iy 0: occupied at ix 0.
  EXPECT_EQ(static_cast<unsigned char>(pixels[21]), 0);
}

TEST_F(OccupancyGridIoTest, ReadsMapServerFileWithRowsFlippedAndThresholds) {
  // 3 x 2, top row: black, white, grey 205; bottom row: grey 100 (p = 0.61: unknown), grey 50 (p = 0.80: occupied),
  // white 250.
  WritePgm("a.pgm", 3, 2, {0, 255, 205, 100, 50, 250});
  const OccupancyGrid g = ReadOccupancyGrid(Write("a.yaml", Yaml("a.pgm")));
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.height, 2);
  EXPECT_EQ(g.At(0, 1), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.At(1, 1), OccupancyGrid::kFree);
  EXPECT_EQ(g.At(2, 1), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.At(0, 0), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.At(1, 0), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.At(2, 0), OccupancyGrid::kFree);
  // Cell (0, 0) is the lower-left one, at the origin.
  EXPECT_EQ(g.CellX(-0.95), 0);
  EXPECT_EQ(g.CellY(2.05), 0);
}

TEST_F(OccupancyGridIoTest, NegateInvertsAndCommentsAndImagePathsWork) {
  fs::create_directories(dir_ / "maps");
  std::string s = "P5\n# a comment\n2 1\n# another\n255\n";
  s.push_back(static_cast<char>(0));
  s.push_back(static_cast<char>(255));
  Write("maps/n.pgm", s);
  // The image is found relative to the YAML's folder, not the working directory.
  const OccupancyGrid g =
      ReadOccupancyGrid(Write("maps/n.yaml", "image: n.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
                                             "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"));
  EXPECT_EQ(g.At(0, 0), OccupancyGrid::kFree);
  EXPECT_EQ(g.At(1, 0), OccupancyGrid::kOccupied);
}

TEST_F(OccupancyGridIoTest, BadFilesNameFileAndField) {
  WritePgm("ok.pgm", 2, 2, {0, 0, 0, 0});
  ExpectMapError((dir_ / "absent.yaml").string(), "absent.yaml", "file");
  ExpectMapError(Write("syntax.yaml", "image: [unclosed\n"), "syntax.yaml", "yaml");
  ExpectMapError(Write("noimage.yaml", "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                                        "free_thresh: 0.196\n"),
                 "noimage.yaml", "image");
  ExpectMapError(Write("res.yaml", Yaml("ok.pgm").replace(Yaml("ok.pgm").find("0.1"), 3, "abc")), "res.yaml",
                 "resolution");
  ExpectMapError(Write("neg_res.yaml", Yaml("ok.pgm").replace(Yaml("ok.pgm").find("0.1"), 3, "-0.1")),
                 "neg_res.yaml", "resolution");
  ExpectMapError(Write("origin.yaml", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0]\nnegate: 0\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "origin.yaml", "origin");
  ExpectMapError(Write("yaw.yaml", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\nnegate: 0\n"
                                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "yaw.yaml", "origin");
  ExpectMapError(Write("typo.yaml", Yaml("ok.pgm", "ocupied_thresh: 0.7\n")), "typo.yaml", "ocupied_thresh");
  ExpectMapError(Write("mode.yaml", Yaml("ok.pgm", "mode: scale\n")), "mode.yaml", "mode");
  ExpectMapError(Write("negate.yaml", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                 "negate.yaml", "negate");
  ExpectMapError(Write("thresh.yaml", "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                       "occupied_thresh: 0.3\nfree_thresh: 0.5\n"),
                 "thresh.yaml", "free_thresh");
  // Image problems name the image file.
  ExpectMapError(Write("missing_img.yaml", Yaml("nothere.pgm")), "nothere.pgm", "file");
  Write("p2.pgm", "P2\n2 2\n255\n0 0 0 0\n");
  ExpectMapError(Write("p2.yaml", Yaml("p2.pgm")), "p2.pgm", "header");
  Write("short.pgm", std::string("P5\n2 2\n255\n") + std::string(3, '\0'));
  ExpectMapError(Write("short.yaml", Yaml("short.pgm")), "short.pgm", "pixels");
  Write("dims.pgm", "P5\n2 x\n255\n");
  ExpectMapError(Write("dims.yaml", Yaml("dims.pgm")), "dims.pgm", "header");
}

TEST_F(OccupancyGridIoTest, WriteRejectsInconsistentGridAndUnwritablePath) {
  OccupancyGrid g = SampleGrid();
  g.cells.pop_back();
  EXPECT_THROW(WriteOccupancyGrid(g, (dir_ / "x.yaml").string()), std::invalid_argument);
  EXPECT_THROW(WriteOccupancyGrid(SampleGrid(), (dir_ / "no_such_dir" / "x.yaml").string()), MapFileError);
}

OccupancyGrid EmptyGrid(int w, int h, double res = 0.1) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution = res;
  g.cells.assign(static_cast<size_t>(w) * h, OccupancyGrid::kFree);
  return g;
}

TEST(InflateObstacles, LethalInscribedDecayingAndFree) {
  OccupancyGrid g = EmptyGrid(41, 41);
  g.At(20, 20) = OccupancyGrid::kOccupied;
  InflationConfig c;
  c.inscribed_radius_m = 0.3;
  c.inflation_radius_m = 1.0;
  c.cost_scaling_factor = 2.0;
  const CostMap m = InflateObstacles(g, c);
  EXPECT_EQ(m.At(20, 20), CostMap::kLethal);
  EXPECT_EQ(m.At(23, 20), CostMap::kInscribed);  // 0.3 m
  EXPECT_EQ(m.At(22, 22), CostMap::kInscribed);  // 0.28 m
  EXPECT_LT(m.At(24, 20), CostMap::kInscribed);  // 0.4 m
  EXPECT_EQ(m.At(24, 20), static_cast<uint8_t>(std::lround(252 * std::exp(-2.0 * 0.1))));
  EXPECT_EQ(m.At(20, 30), static_cast<uint8_t>(std::lround(252 * std::exp(-2.0 * 0.7))));  // 1.0 m: last inflated
  EXPECT_EQ(m.At(20, 31), CostMap::kFree);                                                  // 1.1 m
  EXPECT_FLOAT_EQ(m.DistanceAt(23, 24), 0.5f);
  // Cost never increases with distance.
  for (int ix = 21; ix < 41; ++ix) EXPECT_LE(m.At(ix, 20), m.At(ix - 1, 20));
  EXPECT_TRUE(m.IsBlocked(23, 20));
  EXPECT_FALSE(m.IsBlocked(24, 20));
  EXPECT_TRUE(m.IsBlocked(-1, 0));
}

TEST(InflateObstacles, DistancesAreExactEuclidean) {
  OccupancyGrid g = EmptyGrid(37, 23, 0.05);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(0, 37 * 23 - 1);
  for (int k = 0; k < 12; ++k) g.cells[static_cast<size_t>(cell(rng))] = OccupancyGrid::kOccupied;
  const CostMap m = InflateObstacles(g);
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      double best = std::numeric_limits<double>::infinity();
      for (int jy = 0; jy < g.height; ++jy)
        for (int jx = 0; jx < g.width; ++jx)
          if (g.At(jx, jy) == OccupancyGrid::kOccupied) best = std::min(best, std::hypot(ix - jx, iy - jy) * 0.05);
      ASSERT_NEAR(m.DistanceAt(ix, iy), best, 1e-6) << ix << ", " << iy;
    }
  }
}

TEST(InflateObstacles, UnknownCellsFollowTheConfig) {
  OccupancyGrid g = EmptyGrid(20, 5);
  g.At(0, 2) = OccupancyGrid::kUnknown;
  InflationConfig c;
  EXPECT_EQ(InflateObstacles(g, c).At(0, 2), CostMap::kLethal);
  EXPECT_EQ(InflateObstacles(g, c).At(3, 2), CostMap::kInscribed);
  c.unknown_is_obstacle = false;
  const CostMap m = InflateObstacles(g, c);
  EXPECT_EQ(m.At(0, 2), CostMap::kFree);
  EXPECT_TRUE(std::isinf(m.DistanceAt(10, 2)));
}

TEST(InflateObstacles, RejectsBadConfig) {
  InflationConfig c;
  c.inflation_radius_m = 0.2;  // below the inscribed radius
  try {
    InflateObstacles(EmptyGrid(3, 3), c);
    FAIL();
  } catch (const ControllerConfigError& e) {
    EXPECT_EQ(e.field, "inflation_radius_m");
  }
}

}  // namespace
}  // namespace control
