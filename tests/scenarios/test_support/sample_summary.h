// A scenario summary with every kind of field a writer must handle (a passed and two failed criteria, a NaN value,
// characters XML must escape), shared by the tests of the result files and of the report pages.
#pragma once

#include <limits>
#include <string>

#include "scenarios/core/run_record.h"

namespace scenarios::test_support {

inline ScenarioSummary MakeSummary(const std::string& name) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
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
  s.kind = "furniture";
  s.revision = "0123abc";
  s.command = "testbed run 'a b.yaml' --seed 3";
  return s;
}

}  // namespace scenarios::test_support
