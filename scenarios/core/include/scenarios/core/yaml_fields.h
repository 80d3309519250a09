// Strict YAML field reading for every system's scenario loader: unknown keys, wrong types and out-of-range
// values become ScenarioError(file, field, what), never a silent default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "scenarios/core/criteria.h"
#include "scenarios/core/scenario_error.h"
#include "scenarios/core/scenario_overrides.h"

namespace scenarios::yaml_detail {

// Whether a file a scenario names exists. Never throws: the throwing std::filesystem overload turns a name that is
// too long (ENAMETOOLONG) or unreadable into a filesystem_error instead of the user error "no such file".
inline bool IsRegularFile(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

// The file's top-level node; a missing, unparsable or empty file is a ScenarioError naming the file (and the
// line, for a syntax error). Overrides in scope for the file (--set, a sweep's point) are applied to it here, before
// any loader reads it (scenarios/core/scenario_overrides.h).
inline YAML::Node LoadScenarioFile(const std::string& path) {
  if (!IsRegularFile(path)) throw ScenarioError(path, "file", "does not exist or is not a file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw ScenarioError(path, "(top level)", "file is empty");
  ApplyScopedOverrides(path, root);
  return root;
}

// A mapping key as text. YAML allows a list or a mapping as a key (`[a, b]: 1`, `? {a: 1}`); a scenario file's keys
// are names, so anything else is the user's error, not yaml-cpp's conversion exception escaping.
inline std::string KeyName(const std::string& file, const std::string& path, const YAML::Node& key) {
  if (!key.IsScalar()) throw ScenarioError(file, path, "a key must be a plain name, not a list, mapping or null");
  return key.Scalar();
}

// Reads one YAML mapping with a path prefix for error messages. Keys are checked against the mapping's
// schema before any value is read, so a misspelt key is reported as such (never a silent default, and
// never a confusing error about the field it was meant to be).
class Fields {
 public:
  Fields(const std::string& file, const std::string& path, const YAML::Node& node,
         std::initializer_list<const char*> allowed)
      : Fields(file, path, node, std::set<std::string>(allowed.begin(), allowed.end())) {}
  Fields(const std::string& file, const std::string& path, const YAML::Node& node, std::set<std::string> allowed)
      : file_(file), path_(path), node_(node), allowed_(std::move(allowed)) {
    if (!node.IsMap()) Fail(path.empty() ? "(top level)" : path, "expected a mapping");
    for (const auto& kv : node_) {
      const std::string key = KeyName(file_, path.empty() ? "(top level)" : path, kv.first);
      if (!allowed_.count(key)) {
        std::string list;
        for (const auto& a : allowed_) list += (list.empty() ? "" : ", ") + a;
        Fail(Path(key), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw ScenarioError(file_, field, what);
  }
  bool Has(const std::string& key) {
    Known(key);
    return node_[key].IsDefined() && !node_[key].IsNull();
  }
  YAML::Node Node(const std::string& key) {
    Known(key);
    return node_[key];
  }
  template <typename T>
  T Required(const std::string& key) {
    if (!Has(key)) Fail(Path(key), "required field missing");
    return As<T>(key);
  }
  template <typename T>
  void Optional(const std::string& key, T* value) {
    if (Has(key)) *value = As<T>(key);
  }
  double Positive(const std::string& key, double value) {
    Optional(key, &value);
    if (!(value > 0.0)) Fail(Path(key), "must be > 0, got " + std::to_string(value));
    return value;
  }
  double NonNegative(const std::string& key, double value) {
    Optional(key, &value);
    if (!(value >= 0.0)) Fail(Path(key), "must be >= 0, got " + std::to_string(value));
    return value;
  }
  double Rate(const std::string& key, double value) {
    Optional(key, &value);
    if (!(value >= 0.0 && value <= 1.0)) Fail(Path(key), "must be a rate in [0, 1], got " + std::to_string(value));
    return value;
  }
  // A camera's offscreen multisampling (sim::RendererOptions): 0 (none, the default: the loops' detectors read depth
  // and segmentation, which antialiasing only blurs) or a power of two up to 16 for a colour image that needs it.
  int Multisamples(const std::string& key, int value = 0) {
    Optional(key, &value);
    if (value != 0 && value != 2 && value != 4 && value != 8 && value != 16) {
      Fail(Path(key), "must be 0, 2, 4, 8 or 16 samples, got " + std::to_string(value));
    }
    return value;
  }
  const std::string& file() const { return file_; }

 private:
  template <typename T>
  T As(const std::string& key) {
    try {
      return node_[key].as<T>();
    } catch (const YAML::Exception&) {
      Fail(Path(key), std::string("expected ") + TypeName<T>());
    }
  }
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, std::string>) return "a string";
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    return "a number";
  }
  void Known(const std::string& key) const {
    if (!allowed_.count(key)) throw std::logic_error("scenario schema: '" + Path(key) + "' read but not declared");
  }
  std::string file_, path_;
  YAML::Node node_;
  std::set<std::string> allowed_;
};

// The scene file (`scene`, relative to the scenario file; it must exist) and the models folder (`models_dir`, relative
// to the scenario file, or ../models beside the scene), shared by every scenario kind.
inline void ReadSceneAndModels(Fields& f, const std::filesystem::path& scenario_dir, std::string* scene_file,
                               std::string* models_dir) {
  *scene_file = (scenario_dir / f.Required<std::string>("scene")).lexically_normal().string();
  if (!IsRegularFile(*scene_file)) f.Fail("scene", "no such file: " + *scene_file);
  *models_dir = f.Has("models_dir")
                    ? (scenario_dir / f.Required<std::string>("models_dir")).lexically_normal().string()
                    : (std::filesystem::path(*scene_file).parent_path() / "../models").lexically_normal().string();
}

// The part of every scenario file the core reads (ScenarioFile); each system's config derives from it.
struct ScenarioHead {
  std::string file;         // the YAML it came from
  std::string name;         // e.g. "furniture/two_chairs_swap"
  std::string description;
  std::string scene_file;   // resolved path
  std::string models_dir;   // resolved path
};

// A value named by a string key, parsed by `parse` (which throws std::invalid_argument, with the known names, for
// an unknown one): `fallback` when the key is absent.
template <typename Parse>
auto ReadParsed(Fields& f, const std::string& key, const std::string& fallback, Parse parse) {
  std::string text = fallback;
  f.Optional(key, &text);
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    f.Fail(f.Path(key), e.what());
  }
}

// The top level of a scenario file and the keys every kind has: `kind` (must be the loader's), name, description,
// scene and models_dir, read on opening; criteria is left for the loader to read last.
class ScenarioFile {
 public:
  ScenarioFile(const std::string& path, const std::string& kind, std::initializer_list<const char*> own_keys)
      : fields_(path, "", LoadScenarioFile(path), Keys(own_keys)) {
    const std::string k = fields_.Required<std::string>("kind");
    if (k != kind) fields_.Fail("kind", "expected '" + kind + "', got '" + k + "'");
    head_.file = path;
    head_.name = fields_.Required<std::string>("name");
    fields_.Optional("description", &head_.description);
    ReadSceneAndModels(fields_, std::filesystem::path(path).parent_path(), &head_.scene_file, &head_.models_dir);
  }
  Fields& fields() { return fields_; }
  const ScenarioHead& head() const { return head_; }
  // `seeds` (>= 1) and `ci_seeds` (1..seeds, default seeds) into the given defaults.
  void ReadSeeds(int* seeds, int* ci_seeds) {
    fields_.Optional("seeds", seeds);
    *ci_seeds = *seeds;
    fields_.Optional("ci_seeds", ci_seeds);
    if (*seeds < 1) fields_.Fail("seeds", "must be >= 1");
    if (*ci_seeds < 1 || *ci_seeds > *seeds) fields_.Fail("ci_seeds", "must be within 1..seeds");
  }

 private:
  static std::set<std::string> Keys(std::initializer_list<const char*> own) {
    std::set<std::string> keys(own.begin(), own.end());
    keys.insert({"kind", "name", "description", "scene", "models_dir", "criteria"});
    return keys;
  }
  Fields fields_;
  ScenarioHead head_;
};

// The pass criteria list, shared by every scenario kind: metric, "<=" or ">=", threshold, reference, and optionally
// confidence (in (0.5, 1); which metrics may have one is CheckCriteriaMetrics' check, against the catalogue).
inline std::vector<CriterionConfig> ReadCriteria(Fields& f, const std::string& key) {
  if (!f.Has(key)) f.Fail(f.Path(key), "required field missing: a scenario without pass criteria checks nothing");
  const YAML::Node crit = f.Node(key);
  if (!crit.IsSequence() || crit.size() == 0) f.Fail(f.Path(key), "expected a non-empty list");
  std::vector<CriterionConfig> out;
  for (size_t i = 0; i < crit.size(); ++i) {
    const std::string p = f.Path(key) + "[" + std::to_string(i) + "]";
    Fields k(f.file(), p, crit[i], {"metric", "op", "threshold", "reference", "confidence"});
    CriterionConfig cc;
    cc.metric = k.Required<std::string>("metric");
    cc.op = k.Required<std::string>("op");
    if (cc.op != "<=" && cc.op != ">=") k.Fail(p + ".op", "expected \"<=\" or \">=\", got \"" + cc.op + "\"");
    cc.threshold = k.Required<double>("threshold");
    k.Optional("reference", &cc.reference);
    if (k.Has("confidence")) {
      cc.confidence = k.Required<double>("confidence");
      if (!(cc.confidence > 0.5 && cc.confidence < 1.0)) {
        k.Fail(p + ".confidence", "must be a confidence level in (0.5, 1), e.g. 0.95, got " + std::to_string(cc.confidence));
      }
    }
    out.push_back(cc);
  }
  return out;
}

}  // namespace scenarios::yaml_detail
