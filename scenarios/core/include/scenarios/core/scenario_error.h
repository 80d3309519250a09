// The one error type for bad user input to a scenario (a scenario file, a model it names, a command-line
// argument about it): it carries the file and the field, and the CLI turns it into one line and exit code 2
// (shared/CONVENTIONS.md, Errors). Broken invariants inside the code are other exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace scenarios {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + field + ": " + what), file_(file), field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

}  // namespace scenarios
