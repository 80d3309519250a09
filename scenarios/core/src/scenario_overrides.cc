#include "scenarios/core/scenario_overrides.h"

#include <filesystem>
#include <optional>

#include "scenarios/core/scenario_error.h"

namespace scenarios {
namespace {

struct Step {
  std::string name;
  std::optional<size_t> index;
};

bool NameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

// Splits "a.b[2].c" into steps; nullopt when malformed.
std::optional<std::vector<Step>> Steps(const std::string& path) {
  std::vector<Step> steps;
  size_t i = 0;
  while (true) {
    Step s;
    while (i < path.size() && NameChar(path[i])) s.name += path[i++];
    if (s.name.empty()) return std::nullopt;
    if (i < path.size() && path[i] == '[') {
      size_t j = i + 1, v = 0;
      while (j < path.size() && path[j] >= '0' && path[j] <= '9' && j - i <= 6) v = v * 10 + (path[j++] - '0');
      if (j == i + 1 || j >= path.size() || path[j] != ']') return std::nullopt;
      s.index = v;
      i = j + 1;
    }
    steps.push_back(s);
    if (i == path.size()) return steps;
    if (path[i] != '.') return std::nullopt;
    ++i;
  }
}

std::string NodeType(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsScalar()) return "a value ('" + n.Scalar() + "')";
  return "null";
}

std::string Normal(const std::string& file) { return std::filesystem::path(file).lexically_normal().string(); }

thread_local const ScopedOverrides* innermost = nullptr;

}  // namespace

std::string ValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << value;
  return e.c_str();
}

std::string OverrideText(const FieldOverride& o) { return o.path + "=" + ValueText(o.value); }

std::string OverridesText(const std::vector<FieldOverride>& overrides, const std::string& separator) {
  std::string out;
  for (const auto& o : overrides) out += (out.empty() ? "" : separator) + OverrideText(o);
  return out;
}

void CheckOverridePath(const std::string& file, const std::string& field, const std::string& path) {
  if (!Steps(path)) {
    throw ScenarioError(file, field,
                        "'" + path + "' is not a field path (names joined by '.', a list element as name[i], e.g. "
                        "control.params.linear_speed_mps or criteria[0].threshold)");
  }
}

FieldOverride ParseOverride(const std::string& file, const std::string& field, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) throw ScenarioError(file, field, "'" + text + "' is not PATH=VALUE");
  FieldOverride o;
  o.path = text.substr(0, eq);
  CheckOverridePath(file, field, o.path);
  const std::string value = text.substr(eq + 1);
  if (value.empty()) throw ScenarioError(file, field, "'" + text + "' has no value after '='");
  try {
    o.value = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file, field, "the value of '" + text + "' is not YAML: " + e.msg);
  }
  return o;
}

void ApplyOverrides(const std::string& file, YAML::Node root, const std::vector<FieldOverride>& overrides) {
  for (const FieldOverride& o : overrides) {
    const std::optional<std::vector<Step>> steps = Steps(o.path);
    if (!steps) CheckOverridePath(file, o.path, o.path);
    YAML::Node node = root;
    std::string at;  // the path walked so far, for messages
    for (size_t k = 0; k < steps->size(); ++k) {
      const Step& s = (*steps)[k];
      const bool last = k + 1 == steps->size();
      if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
        throw ScenarioError(file, o.path, (at.empty() ? "the top level" : "'" + at + "'") + " is " + NodeType(node) +
                                              ", not a mapping: cannot set '" + s.name + "' in it");
      }
      at += (at.empty() ? "" : ".") + s.name;
      if (!s.index) {
        if (last) {
          node[s.name] = YAML::Clone(o.value);
        } else {
          node.reset(node[s.name]);
        }
        continue;
      }
      YAML::Node list = node[s.name];
      if (!list.IsSequence()) {
        throw ScenarioError(file, o.path, "'" + at + "' is " + (list.IsDefined() ? NodeType(list) : "not in the file") +
                                              ", not a list: cannot take its element [" + std::to_string(*s.index) + "]");
      }
      if (*s.index >= list.size()) {
        throw ScenarioError(file, o.path, "'" + at + "' has " + std::to_string(list.size()) + " elements: no [" +
                                              std::to_string(*s.index) + "]");
      }
      at += "[" + std::to_string(*s.index) + "]";
      if (last) {
        list[*s.index] = YAML::Clone(o.value);
      } else {
        node.reset(list[*s.index]);
      }
    }
  }
}

ScopedOverrides::ScopedOverrides(const std::string& file, std::vector<FieldOverride> overrides)
    : outer_(innermost), file_(Normal(file)), overrides_(std::move(overrides)) {
  innermost = this;
}

ScopedOverrides::~ScopedOverrides() { innermost = outer_; }

void ApplyScopedOverrides(const std::string& file, YAML::Node root) {
  const std::string f = Normal(file);
  for (const ScopedOverrides* s = innermost; s; s = s->outer_) {
    if (s->file_ == f) {
      ApplyOverrides(file, root, s->overrides_);
      return;
    }
  }
}

}  // namespace scenarios
