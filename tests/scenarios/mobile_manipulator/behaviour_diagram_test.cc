// The behaviour diagram (scenarios/mobile_manipulator/behaviour_diagram.h): from scripted runs of the fetch-part
// behaviour, every state and outcome is drawn with its counts (runs, entries, failed here), every transition is an
// arrow carrying the number of runs that took it (dashed when none did), boxes do not overlap, and the SVG's
// elements are balanced.
#include "scenarios/mobile_manipulator/behaviour_diagram.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "mobile_manipulator/fetch_part_behaviour.h"
#include "scenarios/mobile_manipulator/behaviour_config.h"

namespace scenarios {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class BehaviourDiagramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    behaviour_ = LoadBehaviour(YAML::Load(test::kFetchPartBehaviourYaml)["behaviour"], "fetch_part", "behaviour",
                               control::AimmSkillCatalogue());
    // Run 1: clean. Run 2: marker lost once, poor fit once. Run 3: no part (fails at estimate). Run 4: dock lost
    // twice, then exhausted on the third entry.
    Run({});
    Run({{{"dock", 1}, "marker_lost"}, {{"estimate", 1}, "poor_fit"}});
    Run({{{"estimate", 1}, "no_part"}});
    Run({{{"dock", 1}, "marker_lost"}, {{"dock", 2}, "timeout"}});
    svg_ = BehaviourDiagramSvg(behaviour_, traces_);
  }
  void Run(const std::map<std::pair<std::string, int>, std::string>& script) {
    double t = 0.0;
    traces_.push_back(control::RunBehaviour(
        behaviour_, control::AimmSkillCatalogue(),
        [&](const control::BehaviourState& s, int entry) {
          const auto it = script.find({s.name, entry});
          return it == script.end() ? std::string("succeeded") : it->second;
        },
        [&] { return t += 1.0; }));
  }
  // The attributes of the element with data-name="name" and the given class.
  std::string Element(const std::string& cls, const std::string& name) const {
    const std::regex re("<g class=\"" + cls + "\" data-name=\"" + name + "\"[^>]*>");
    std::smatch m;
    return std::regex_search(svg_, m, re) ? m.str() : std::string();
  }
  std::string TransitionRuns(const std::string& from, const std::string& outcome) const {
    const std::regex re("<path class=\"transition\" data-from=\"" + from + "\" data-outcome=\"" + outcome +
                        "\" data-runs=\"([0-9]+)\"[^>]*>");
    std::smatch m;
    return std::regex_search(svg_, m, re) ? m[1].str() : std::string("missing");
  }
  control::Behaviour behaviour_;
  std::vector<control::BehaviourTrace> traces_;
  std::string svg_;
};

TEST_F(BehaviourDiagramTest, TracesAreAsScripted) {
  ASSERT_EQ(traces_.size(), 4u);
  EXPECT_EQ(traces_[0].outcome, "finished");
  EXPECT_EQ(traces_[1].outcome, "finished");
  EXPECT_EQ(traces_[2].failed_state, "estimate");
  EXPECT_EQ(traces_[3].failed_state, "dock");
}

TEST_F(BehaviourDiagramTest, EveryStateAndOutcomeIsDrawnWithItsCounts) {
  for (const auto& s : behaviour_.states) {
    EXPECT_NE(svg_.find(">" + s.name + "</text>"), std::string::npos) << s.name;
    EXPECT_FALSE(Element("state", s.name).empty()) << s.name;
  }
  // dock: entered by all 4 runs; run 2 twice, run 4 twice (the third entry is the exhaustion, no step): 6 entries.
  EXPECT_NE(Element("state", "dock").find("data-runs=\"4\" data-entries=\"6\" data-failed=\"1\""), std::string::npos)
      << Element("state", "dock");
  EXPECT_NE(svg_.find("failed here: 1 (1 exhausted)"), std::string::npos);
  EXPECT_NE(Element("state", "estimate").find("data-runs=\"3\" data-entries=\"4\" data-failed=\"1\""),
            std::string::npos)
      << Element("state", "estimate");
  EXPECT_NE(Element("state", "deliver").find("data-runs=\"2\" data-entries=\"2\" data-failed=\"0\""),
            std::string::npos);
  EXPECT_NE(Element("outcome", "finished").find("data-runs=\"2\""), std::string::npos);
  EXPECT_NE(Element("outcome", "failed").find("data-runs=\"2\""), std::string::npos);
  EXPECT_NE(svg_.find("1 exhausted</text>"), std::string::npos);
}

TEST_F(BehaviourDiagramTest, EveryTransitionIsAnArrowWithItsRuns) {
  int transitions = 0;
  for (const auto& s : behaviour_.states) transitions += static_cast<int>(s.transitions.size());
  EXPECT_EQ(Count(svg_, "<path class=\"transition\""), transitions);
  EXPECT_EQ(TransitionRuns("navigate", "succeeded"), "4");
  EXPECT_EQ(TransitionRuns("dock", "marker_lost"), "2");
  EXPECT_EQ(TransitionRuns("dock", "timeout"), "1");
  EXPECT_EQ(TransitionRuns("redock", "succeeded"), "2");  // run 4 took it twice: 2 runs, 3 times
  EXPECT_NE(svg_.find("redock --succeeded--&gt; dock: 2 runs, 3 times"), std::string::npos);
  EXPECT_EQ(TransitionRuns("estimate", "no_part"), "1");
  EXPECT_EQ(TransitionRuns("grasp", "missed"), "0");
  // Never taken: dashed grey.
  const std::regex missed("data-from=\"grasp\" data-outcome=\"missed\"[^>]*stroke-dasharray");
  EXPECT_TRUE(std::regex_search(svg_, missed));
  const std::regex taken("data-from=\"navigate\" data-outcome=\"succeeded\"[^>]*stroke-dasharray");
  EXPECT_FALSE(std::regex_search(svg_, taken));
}

TEST_F(BehaviourDiagramTest, BoxesDoNotOverlap) {
  struct Box { double x, y, w, h; };
  std::vector<Box> boxes;
  const std::regex re(R"re(<rect x="([0-9.]+)" y="([0-9.]+)" width="([0-9.]+)" height="([0-9.]+)")re");
  for (auto it = std::sregex_iterator(svg_.begin(), svg_.end(), re); it != std::sregex_iterator(); ++it) {
    boxes.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  }
  ASSERT_EQ(boxes.size(), behaviour_.states.size() + behaviour_.outcomes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const Box& a = boxes[i];
      const Box& b = boxes[j];
      const bool apart = a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
      EXPECT_TRUE(apart) << "boxes " << i << " and " << j << " overlap";
    }
  }
}

TEST_F(BehaviourDiagramTest, SvgIsBalanced) {
  EXPECT_EQ(svg_.rfind("<svg ", 0), 0u);
  EXPECT_EQ(Count(svg_, "<svg"), 1);
  EXPECT_EQ(Count(svg_, "</svg>"), 1);
  EXPECT_EQ(Count(svg_, "<g "), Count(svg_, "</g>"));
  EXPECT_EQ(Count(svg_, "<text"), Count(svg_, "</text>"));
  EXPECT_EQ(Count(svg_, "<path class"), Count(svg_, "</path>"));
  EXPECT_EQ(Count(svg_, "<"), Count(svg_, ">"));
}

TEST(BehaviourDiagramOutsideTheCatalogue, ForeignOutcomeIsShownInRed) {
  control::Behaviour b;
  b.initial = "a";
  control::BehaviourState a;
  a.name = "a";
  a.skill = "undock";
  a.transitions = {{"succeeded", "finished"}, {"failed", "failed"}};
  b.states = {a};
  double t = 0.0;
  const control::BehaviourTrace trace = control::RunBehaviour(
      b, control::AimmSkillCatalogue(), [](const control::BehaviourState&, int) { return std::string("jammed"); },
      [&] { return t += 1.0; });
  const std::string svg = BehaviourDiagramSvg(b, {trace});
  EXPECT_NE(svg.find(">jammed</text>"), std::string::npos);
  EXPECT_NE(svg.find("1 (foreign)"), std::string::npos);
  EXPECT_NE(svg.find("1 foreign outcome"), std::string::npos);
}

}  // namespace
}  // namespace scenarios
