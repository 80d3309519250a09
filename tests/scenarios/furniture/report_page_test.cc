// Tests of the furniture report page (report.html): plots per seed, escaping, gaps where the track was lost,
// and nothing external referenced.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/furniture/report_page.h"
#include "test_support/sample_summary.h"
#include "test_support/scenario_output_files.h"

namespace scenarios {
namespace {

using namespace test_support;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Fixtures.


// Straight line along x; estimate offset by 0.1 m in y, invalid for samples [gap_begin, gap_end).
ObjectTrajectory MakeTrajectory(const std::string& name, std::size_t n, std::size_t gap_begin, std::size_t gap_end) {
  ObjectTrajectory o;
  o.object_name = name;
  o.class_name = "chair";
  o.mobile = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    o.t.push_back(t);
    o.ground_truth.push_back({t, 0.0, 0.0});
    o.estimate.push_back({t, 0.1, 0.05});
    o.estimate_valid.push_back(i < gap_begin || i >= gap_end);
  }
  o.goal = common::PlanarPose{5.0, 0.0, 0.0};
  return o;
}

std::vector<FurnitureRun> MakeRuns() {
  std::vector<FurnitureRun> runs(3);
  for (int k = 0; k < 3; ++k) {
    FurnitureRun& r = runs[k];
    r.seed = k;
    r.completed = k != 2;
    r.sim_duration_s = k == 2 ? 2.0 : 5.0;
    r.wall_s = 4.0;
    r.metrics = {{"mean_ate_x_m", 0.03 + 0.001 * k}, {"yaw_err_deg", k == 1 ? kNaN : 2.0}};
    r.objects.push_back(MakeTrajectory("chair_left", 50, 20, 30));  // one gap
    r.timings = {{"render", 50, 4.0, 6.0, 9.0}, {"tracking", 50, 0.2, 0.3, 0.5}};
  }
  runs[2].failure_reason = "physics <unstable> & \"diverged\"";
  return runs;
}

// ---- HTML.

TEST(ReportHtml, HasEveryPlotKindEscapedNameAndNoExternalReferences) {
  const ScenarioSummary s = MakeSummary("furniture/<two>&\"chairs\"");
  std::vector<FurnitureRun> runs = MakeRuns();
  runs[0].objects.push_back(MakeTrajectory("table", 50, 50, 50));  // never lost
  const std::string path = TempPath("report.html");
  WriteFurnitureReportHtml(path, s, runs);

  const std::string html = ReadFile(path);
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  EXPECT_EQ(Count(html, "<svg class=\"plot xy\""), runs.size());
  EXPECT_EQ(Count(html, "<svg class=\"plot pos-err\""), runs.size());
  EXPECT_EQ(Count(html, "<svg class=\"plot yaw-err\""), runs.size());
  EXPECT_EQ(Count(html, "<svg class=\"plot timings\""), 1u);
  EXPECT_EQ(Count(html, "<svg"), Count(html, "</svg>"));

  EXPECT_NE(html.find("furniture/&lt;two&gt;&amp;&quot;chairs&quot;"), std::string::npos);
  EXPECT_EQ(html.find("<two>"), std::string::npos);
  EXPECT_NE(html.find("physics &lt;unstable&gt; &amp; &quot;diverged&quot;"), std::string::npos);
  EXPECT_NE(html.find("FAILED"), std::string::npos);

  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url(http"), std::string::npos);
}

TEST(ReportHtml, EstimateHasGapsWhereInvalidAndLostTrackIsShaded) {
  const ScenarioSummary s = MakeSummary("gaps");
  std::vector<FurnitureRun> runs = MakeRuns();
  runs.resize(1);
  runs[0].objects.push_back(MakeTrajectory("table", 50, 50, 50));  // never lost
  const std::string path = TempPath("gaps.html");
  WriteFurnitureReportHtml(path, s, runs);
  const std::string html = ReadFile(path);
  // chair_left: one gap -> two dashed pieces; table: one piece. Ground truth is never split.
  EXPECT_EQ(Count(html, "class=\"est\""), 3u);
  EXPECT_EQ(Count(html, "class=\"gt\""), 2u);
  // One lost interval, shaded in both error plots; error curves split like the estimate.
  EXPECT_EQ(Count(html, "class=\"lost\""), 2u);
  EXPECT_EQ(Count(html, "class=\"err\""), 2u * 3u);
  EXPECT_EQ(Count(html, "class=\"goal\""), 2u);
  EXPECT_EQ(Count(html, "class=\"start\""), 2u);
}

TEST(ReportHtml, PassedBadgeAndBackgroundHook) {
  ScenarioSummary s = MakeSummary("ok");
  s.passed = true;
  std::vector<FurnitureRun> runs = MakeRuns();
  runs.resize(2);
  const std::string fragment = "<rect class=\"room-wall\" x=\"-1\" y=\"-1\" width=\"8\" height=\"3\"/>";
  const std::string path = TempPath("passed.html");
  WriteFurnitureReportHtml(path, s, runs, fragment);
  const std::string html = ReadFile(path);
  EXPECT_NE(html.find("badge pass\">PASSED"), std::string::npos);
  EXPECT_EQ(html.find("badge fail"), std::string::npos);
  EXPECT_EQ(Count(html, fragment), runs.size());  // under every top view

  WriteFurnitureReportHtml(path, s, runs);
  EXPECT_EQ(ReadFile(path).find("room-wall"), std::string::npos);
}

TEST(ReportHtml, InconsistentTrajectoryIsRejected) {
  std::vector<FurnitureRun> runs = MakeRuns();
  runs[1].objects[0].estimate_valid.pop_back();
  const std::string path = TempPath("bad.html");
  try {
    WriteFurnitureReportHtml(path, MakeSummary("bad"), runs);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("chair_left"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("estimate_valid"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::ifstream(path).good()) << "nothing may be left behind";
}

}  // namespace
}  // namespace scenarios
