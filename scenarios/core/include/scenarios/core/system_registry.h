// Which system reads which scenario file: `kind: <kind>` in the file, looked up among the registered systems.
// The CLI registers every system it was built with (generated from the systems' CMake declarations).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/core/scenario_system.h"

namespace scenarios {

class SystemRegistry {
 public:
  // Throws std::logic_error when the kind is already registered.
  void Add(std::unique_ptr<ScenarioSystem> system);
  const ScenarioSystem* Find(const std::string& kind) const;  // nullptr when unknown
  std::vector<const ScenarioSystem*> systems() const;
  std::string KindList() const;  // "dataset_cell, furniture, wheelchair"

  // The file's `kind:` (required), then that system's loader. ScenarioError naming the file and "kind" when
  // it is missing or unknown; the loader's errors otherwise.
  std::unique_ptr<Scenario> Load(const std::string& file) const;

 private:
  std::vector<std::unique_ptr<ScenarioSystem>> systems_;
};

}  // namespace scenarios
