// Tests of the scenario result writers: each output is read back the way its consumer would read it
// (TUM parser, JSON parser, an XML parser standing in for the CI's JUnit reader, a text search of the HTML).
#include "scenarios/report_writer.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scenarios {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "report_writer_test_" + name;
  std::remove(path.c_str());
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

// ---- A strict little XML parser: throws on anything a conforming parser would reject that our writer could
// plausibly produce (unbalanced tags, raw '<' or '&' in text or attributes, unknown entities, bad quoting).
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // unescaped
  std::vector<XmlElement> children;
  std::string text;  // unescaped, direct text only

  std::vector<const XmlElement*> All(const std::string& n) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children) {
      if (c.name == n) out.push_back(&c);
      for (const XmlElement* d : c.All(n)) out.push_back(d);
    }
    return out;
  }
};

class StrictXmlParser {
 public:
  explicit StrictXmlParser(std::string s) : s_(std::move(s)) {}

  XmlElement ParseDocument() {
    SkipMisc();
    XmlElement root = ParseElement();
    SkipMisc();
    if (i_ != s_.size()) Fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + what);
  }
  bool StartsWith(const char* p) const { return s_.compare(i_, std::char_traits<char>::length(p), p) == 0; }
  void SkipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void SkipMisc() {
    for (;;) {
      SkipSpace();
      if (StartsWith("<?")) {
        const auto e = s_.find("?>", i_);
        if (e == std::string::npos) Fail("unterminated processing instruction");
        i_ = e + 2;
      } else if (StartsWith("<!--")) {
        const auto e = s_.find("-->", i_);
        if (e == std::string::npos) Fail("unterminated comment");
        i_ = e + 3;
      } else {
        return;
      }
    }
  }
  std::string Name() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '-' ||
                              s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (b == i_) Fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string Unescape(const std::string& raw) const {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') throw std::runtime_error("raw '<' in character data: " + raw);
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const auto semi = raw.find(';', k);
      if (semi == std::string::npos) throw std::runtime_error("raw '&' in character data: " + raw);
      const std::string ent = raw.substr(k + 1, semi - k - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (ent.size() > 1 && ent[0] == '#') {
        const long code = ent[1] == 'x' ? std::stol(ent.substr(2), nullptr, 16) : std::stol(ent.substr(1));
        if (code >= 0x80) throw std::runtime_error("test parser handles ASCII references only");
        if (code < 0x20 && code != 9 && code != 10 && code != 13)
          throw std::runtime_error("reference to a character XML 1.0 forbids");
        out += static_cast<char>(code);
      } else {
        throw std::runtime_error("unknown entity &" + ent + ";");
      }
      k = semi;
    }
    return out;
  }
  XmlElement ParseElement() {
    if (!StartsWith("<")) Fail("expected '<'");
    ++i_;
    XmlElement e;
    e.name = Name();
    for (;;) {
      SkipSpace();
      if (StartsWith("/>")) {
        i_ += 2;
        return e;
      }
      if (StartsWith(">")) {
        ++i_;
        break;
      }
      const std::string attr = Name();
      SkipSpace();
      if (!StartsWith("=")) Fail("expected '=' after attribute " + attr);
      ++i_;
      SkipSpace();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) Fail("unquoted attribute " + attr);
      const char q = s_[i_++];
      const auto end = s_.find(q, i_);
      if (end == std::string::npos) Fail("unterminated attribute " + attr);
      if (e.attributes.count(attr)) Fail("duplicate attribute " + attr);
      e.attributes[attr] = Unescape(s_.substr(i_, end - i_));
      i_ = end + 1;
    }
    for (;;) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) Fail("unterminated element " + e.name);
      e.text += Unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (StartsWith("</")) {
        i_ += 2;
        const std::string closing = Name();
        if (closing != e.name) Fail("</" + closing + "> closes <" + e.name + ">");
        SkipSpace();
        if (!StartsWith(">")) Fail("expected '>'");
        ++i_;
        return e;
      }
      if (StartsWith("<!--")) {
        SkipMisc();
        continue;
      }
      e.children.push_back(ParseElement());
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

TEST(StrictXmlParser, RejectsWhatTheWriterMustNotProduce) {
  // The JUnit test relies on this parser; make sure it is not a pushover.
  EXPECT_NO_THROW(StrictXmlParser("<a b=\"x&amp;y\"><c/>t&lt;</a>").ParseDocument());
  EXPECT_THROW(StrictXmlParser("<a b=\"x<y\"/>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a b=\"x&y\"/>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a>&</a>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a><b></a>").ParseDocument(), std::runtime_error);
  EXPECT_THROW(StrictXmlParser("<a b=\"1\" b=\"2\"/>").ParseDocument(), std::runtime_error);
}

// ---- Fixtures.

ScenarioSummary MakeSummary(const std::string& name) {
  ScenarioSummary s;
  s.scenario_name = name;
  s.scenario_file = "scenarios/furniture/two_chairs_swap.yaml";
  s.seeds = {0, 1, 2};
  s.metrics = {{"mean_ate_x_m", 0.031}, {"yaw_err_deg", kNaN}, {"success_rate", 1.0}};
  s.criteria = {
      {"mean_ate_x", "mean_ate_x_m", "<=", 0.042, "reference Sec. V-B3: mean ATE x 0.042 m", 0.031, true},
      {"yaw <&\" check", "yaw_err_deg", "<=", 5.0, "ref <b>&\"", kNaN, false},
      {"success", "success_rate", ">=", 0.95, "", 0.5, false},
  };
  s.passed = false;
  s.wall_s = 12.5;
  return s;
}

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

std::vector<RunRecord> MakeRuns() {
  std::vector<RunRecord> runs(3);
  for (int k = 0; k < 3; ++k) {
    RunRecord& r = runs[k];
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

// ---- TUM.

TEST(TumTrajectory, LinesParseBackToThePosesAndInvalidRowsAreSkipped) {
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  const std::vector<common::PlanarPose> poses = {
      {1.0, 2.0, 0.0}, {1.25, -2.5, common::kPi}, {-3.0, 0.125, -common::kPi / 2},
      {0.5, 0.5, 3.0}, {7.0, 8.0, 1.0},           {0.25, -0.75, 4.0},  // 4.0 rad is not wrapped
  };
  const std::vector<bool> valid = {true, true, true, true, false, true};
  const std::string path = TempPath("traj.tum");
  WriteTumTrajectory(path, t, poses, &valid);

  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), 1u + 5u);
  EXPECT_EQ(lines[0].rfind("# ", 0), 0u);
  EXPECT_NE(lines[0].find("t x y z qx qy qz qw"), std::string::npos);

  std::size_t row = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!valid[i]) continue;
    ASSERT_LT(row, lines.size());
    std::istringstream in(lines[row++]);
    double tt, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(in >> tt >> x >> y >> z >> qx >> qy >> qz >> qw) << lines[row - 1];
    std::string extra;
    EXPECT_FALSE(in >> extra) << "more than 8 columns: " << lines[row - 1];
    EXPECT_NEAR(tt, t[i], 1e-6);
    EXPECT_NEAR(x, poses[i].x, 1e-6);
    EXPECT_NEAR(y, poses[i].y, 1e-6);
    EXPECT_EQ(z, 0.0);
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-5);
    EXPECT_GE(qw, 0.0);
    const double yaw = 2.0 * std::atan2(qz, qw);
    EXPECT_NEAR(common::AngleDiff(yaw, poses[i].yaw), 0.0, 1e-5) << "row for t=" << t[i];
  }
  // The skipped pose (7, 8) must not appear anywhere.
  EXPECT_EQ(ReadFile(path).find("7.000000 8.000000"), std::string::npos);
}

TEST(TumTrajectory, WithoutMaskEveryFiniteRowIsWritten) {
  const std::string path = TempPath("all.tum");
  WriteTumTrajectory(path, {0.0, 1.0, 2.0}, {{0, 0, 0}, {kNaN, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(Lines(ReadFile(path)).size(), 1u + 2u);
}

TEST(TumTrajectory, MismatchedLengthsAreRejected) {
  const std::string path = TempPath("bad.tum");
  EXPECT_THROW(WriteTumTrajectory(path, {0.0, 1.0}, {{0, 0, 0}}), std::invalid_argument);
  const std::vector<bool> valid = {true};
  EXPECT_THROW(WriteTumTrajectory(path, {0.0, 1.0}, {{0, 0, 0}, {1, 1, 1}}, &valid), std::invalid_argument);
}

// ---- JSON.

TEST(SummaryJson, ParsesBackWithCriteriaAndNullForNonFinite) {
  ScenarioSummary s = MakeSummary("furniture/two_chairs_swap");
  s.metrics["inf_metric"] = std::numeric_limits<double>::infinity();
  const std::string path = TempPath("summary.json");
  WriteSummaryJson(path, s);

  const std::string text = ReadFile(path);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);  // throws on invalid JSON
  EXPECT_EQ(j.at("scenario"), "furniture/two_chairs_swap");
  EXPECT_EQ(j.at("scenario_file"), s.scenario_file);
  EXPECT_EQ(j.at("seeds"), nlohmann::json::array({0, 1, 2}));
  EXPECT_EQ(j.at("passed"), false);
  EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), 12.5);

  const nlohmann::json& m = j.at("metrics");
  ASSERT_TRUE(m.is_object());
  EXPECT_DOUBLE_EQ(m.at("mean_ate_x_m").get<double>(), 0.031);
  EXPECT_TRUE(m.at("yaw_err_deg").is_null());
  EXPECT_TRUE(m.at("inf_metric").is_null());

  const nlohmann::json& c = j.at("criteria");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].at("name"), "mean_ate_x");
  EXPECT_EQ(c[0].at("metric"), "mean_ate_x_m");
  EXPECT_EQ(c[0].at("op"), "<=");
  EXPECT_DOUBLE_EQ(c[0].at("threshold").get<double>(), 0.042);
  EXPECT_DOUBLE_EQ(c[0].at("value").get<double>(), 0.031);
  EXPECT_EQ(c[0].at("passed"), true);
  EXPECT_EQ(c[0].at("reference"), "reference Sec. V-B3: mean ATE x 0.042 m");
  EXPECT_EQ(c[1].at("name"), "yaw <&\" check");
  EXPECT_TRUE(c[1].at("value").is_null());
  EXPECT_EQ(c[1].at("passed"), false);
  EXPECT_EQ(c[2].at("op"), ">=");

  // In memory too, not only after dump(): callers may embed the object in other JSON.
  const nlohmann::json mem = SummaryToJson(s);
  EXPECT_TRUE(mem.at("metrics").at("yaw_err_deg").is_null());
  EXPECT_TRUE(mem.at("criteria")[1].at("value").is_null());
}

TEST(RunJsonl, AppendsOneCompactLinePerRunWithoutTrajectories) {
  const std::string path = TempPath("runs.jsonl");
  const std::vector<RunRecord> runs = MakeRuns();
  for (const RunRecord& r : runs) AppendRunJsonl(path, r);

  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const nlohmann::json j = nlohmann::json::parse(lines[k]);
    EXPECT_EQ(j.at("seed"), runs[k].seed);
    EXPECT_EQ(j.at("completed"), runs[k].completed);
    EXPECT_EQ(j.at("failure_reason"), runs[k].failure_reason);
    EXPECT_DOUBLE_EQ(j.at("sim_duration_s").get<double>(), runs[k].sim_duration_s);
    EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), runs[k].wall_s);
    EXPECT_DOUBLE_EQ(j.at("metrics").at("mean_ate_x_m").get<double>(), runs[k].metrics.at("mean_ate_x_m"));
    ASSERT_EQ(j.at("timings").size(), 2u);
    EXPECT_EQ(j.at("timings")[0].at("stage"), "render");
    EXPECT_EQ(j.at("timings")[0].at("count"), 50);
    EXPECT_DOUBLE_EQ(j.at("timings")[0].at("p95_ms").get<double>(), 6.0);
    EXPECT_FALSE(j.contains("objects"));
    EXPECT_EQ(lines[k].find("ground_truth"), std::string::npos);
  }
  EXPECT_TRUE(nlohmann::json::parse(lines[1]).at("metrics").at("yaw_err_deg").is_null());
}

// ---- JUnit.

TEST(JUnit, OneTestcasePerCriterionAndAbortedSeedWithEscaping) {
  const ScenarioSummary s = MakeSummary("furniture/<two>&\"chairs\"");
  const std::vector<RunRecord> runs = MakeRuns();
  const std::string path = TempPath("junit.xml");
  WriteJUnit(path, s, runs);

  const std::string text = ReadFile(path);
  const XmlElement root = StrictXmlParser(text).ParseDocument();
  const std::vector<const XmlElement*> suites =
      root.name == "testsuite" ? std::vector<const XmlElement*>{&root} : root.All("testsuite");
  ASSERT_EQ(suites.size(), 1u);
  const XmlElement& suite = *suites[0];
  EXPECT_EQ(suite.attributes.at("name"), "furniture/<two>&\"chairs\"");
  EXPECT_EQ(suite.attributes.at("tests"), "4");     // 3 criteria + 1 aborted seed
  EXPECT_EQ(suite.attributes.at("failures"), "3");  // 2 failed criteria + 1 aborted seed
  EXPECT_NO_THROW(std::stod(suite.attributes.at("time")));

  const std::vector<const XmlElement*> cases = suite.All("testcase");
  ASSERT_EQ(cases.size(), 4u);
  std::size_t failures = 0;
  for (const XmlElement* c : cases) {
    EXPECT_EQ(c->attributes.at("classname"), s.scenario_name);
    failures += c->All("failure").size();
  }
  EXPECT_EQ(failures, 3u);
  EXPECT_EQ(cases[0]->attributes.at("name"), "mean_ate_x");
  EXPECT_TRUE(cases[0]->All("failure").empty());
  EXPECT_EQ(cases[1]->attributes.at("name"), "yaw <&\" check");
  const std::vector<const XmlElement*> f2 = cases[2]->All("failure");
  ASSERT_EQ(f2.size(), 1u);
  EXPECT_EQ(f2[0]->attributes.at("message"), "0.5 >= 0.95 failed");
  EXPECT_EQ(cases[3]->attributes.at("name"), "seed_2");
  const std::vector<const XmlElement*> f3 = cases[3]->All("failure");
  ASSERT_EQ(f3.size(), 1u);
  EXPECT_NE(f3[0]->attributes.at("message").find("physics <unstable> & \"diverged\""), std::string::npos);
  EXPECT_NE(f3[0]->text.find("physics <unstable> & \"diverged\""), std::string::npos);
  // Raw special characters must not survive in the file text.
  EXPECT_EQ(text.find("<two>"), std::string::npos);
  EXPECT_EQ(text.find("<unstable>"), std::string::npos);
}

TEST(EscapeXml, EscapesMarkupAndDropsWhatXmlCannotCarry) {
  EXPECT_EQ(EscapeXml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(EscapeXml("x\ny"), "x&#10;y");
  EXPECT_EQ(EscapeXml(std::string("bell\x07")), "bell?");
  EXPECT_EQ(EscapeXml("\xC3\xA9t\xC3\xA9"), "\xC3\xA9t\xC3\xA9");  // valid UTF-8 kept
  EXPECT_EQ(EscapeXml("bad\xFF\xC3"), "bad??");                      // invalid byte, truncated sequence
  EXPECT_EQ(EscapeXml("\xED\xA0\x80"), "???");                        // encoded surrogate
}

// ---- HTML.

TEST(ReportHtml, HasEveryPlotKindEscapedNameAndNoExternalReferences) {
  const ScenarioSummary s = MakeSummary("furniture/<two>&\"chairs\"");
  std::vector<RunRecord> runs = MakeRuns();
  runs[0].objects.push_back(MakeTrajectory("table", 50, 50, 50));  // never lost
  const std::string path = TempPath("report.html");
  WriteReportHtml(path, s, runs);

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
  std::vector<RunRecord> runs = MakeRuns();
  runs.resize(1);
  runs[0].objects.push_back(MakeTrajectory("table", 50, 50, 50));  // never lost
  const std::string path = TempPath("gaps.html");
  WriteReportHtml(path, s, runs);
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
  std::vector<RunRecord> runs = MakeRuns();
  runs.resize(2);
  const std::string fragment = "<rect class=\"room-wall\" x=\"-1\" y=\"-1\" width=\"8\" height=\"3\"/>";
  const std::string path = TempPath("passed.html");
  WriteReportHtml(path, s, runs, fragment);
  const std::string html = ReadFile(path);
  EXPECT_NE(html.find("badge pass\">PASSED"), std::string::npos);
  EXPECT_EQ(html.find("badge fail"), std::string::npos);
  EXPECT_EQ(Count(html, fragment), runs.size());  // under every top view

  WriteReportHtml(path, s, runs);
  EXPECT_EQ(ReadFile(path).find("room-wall"), std::string::npos);
}

TEST(ReportHtml, InconsistentTrajectoryIsRejected) {
  std::vector<RunRecord> runs = MakeRuns();
  runs[1].objects[0].estimate_valid.pop_back();
  const std::string path = TempPath("bad.html");
  try {
    WriteReportHtml(path, MakeSummary("bad"), runs);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("chair_left"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("estimate_valid"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::ifstream(path).good()) << "nothing may be left behind";
}

}  // namespace
}  // namespace scenarios
