// Scoring of the mobile-manipulator scenarios against ground truth (paper 002, Sec. 4): docking success and final
// error against the true docked pose, and the envelope (attack angle x distance) with where its failures lie
// against the reference's (> 45 deg closer than 60 cm).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenarios/core/metric_catalogue.h"
#include "scenarios/core/run_record.h"

namespace scenarios {

class MobileManipulatorSeedResult;

const MetricCatalogue& MobileManipulatorMetrics();

// The kPooled metrics from the completed seeds; `envelope`: of the docking envelope (the rates inside and outside the
// reference's failure region), else of navigation (the closest approach over all runs).
std::map<std::string, double> PoolMobileManipulatorMetrics(const std::vector<const MobileManipulatorSeedResult*>& seeds,
                                                           bool envelope);

}  // namespace scenarios
