#include "scenarios/core/system_registry.h"

#include <stdexcept>

#include "scenarios/core/scenario_error.h"
#include "scenarios/core/yaml_fields.h"

namespace scenarios {

std::map<std::string, double> Scenario::PoolSeeds(const std::vector<const SeedResult*>&) const { return {}; }
std::string Scenario::SeedHeadline(const SeedResult&) const { return ""; }

void SystemRegistry::Add(std::unique_ptr<ScenarioSystem> system) {
  if (Find(system->kind())) throw std::logic_error("system kind '" + system->kind() + "' registered twice");
  systems_.push_back(std::move(system));
}

const ScenarioSystem* SystemRegistry::Find(const std::string& kind) const {
  for (const auto& s : systems_) {
    if (s->kind() == kind) return s.get();
  }
  return nullptr;
}

std::vector<const ScenarioSystem*> SystemRegistry::systems() const {
  std::vector<const ScenarioSystem*> out;
  for (const auto& s : systems_) out.push_back(s.get());
  return out;
}

std::string SystemRegistry::KindList() const {
  std::string out;
  for (const auto& s : systems_) out += (out.empty() ? "" : ", ") + s->kind();
  return out;
}

std::unique_ptr<Scenario> SystemRegistry::Load(const std::string& file) const {
  const YAML::Node root = yaml_detail::LoadScenarioFile(file);
  if (!root.IsMap()) throw ScenarioError(file, "(top level)", "expected a mapping");
  const YAML::Node kind = root["kind"];
  if (!kind.IsDefined() || kind.IsNull()) {
    throw ScenarioError(file, "kind", "required field missing (one of: " + KindList() + ")");
  }
  std::string k;
  try {
    k = kind.as<std::string>();
  } catch (const YAML::Exception&) {
    throw ScenarioError(file, "kind", "expected a string (one of: " + KindList() + ")");
  }
  const ScenarioSystem* system = Find(k);
  if (!system) throw ScenarioError(file, "kind", "unknown kind '" + k + "' (known: " + KindList() + ")");
  return system->Load(file);
}

}  // namespace scenarios
