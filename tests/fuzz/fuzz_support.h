// What every libFuzzer harness of tests/fuzz shares: a scratch folder per process under /dev/shm laid out like the
// source tree (scenes/ and models/ linked in, so that a scenario's `scene: ../../scenes/x.xml` resolves), the input
// written to a file there (the loaders take paths), and the error contract of shared/CONVENTIONS.md (Errors): bad
// input is scenarios::ScenarioError or sim::SceneError, anything else escaping is a finding and aborts the run.
#pragma once

#include <cxxabi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <typeinfo>

#include "scenarios/core/scenario_error.h"
#include "sim/scene_composer.h"

namespace testbed_fuzz {

namespace fs = std::filesystem;

// /dev/shm/testbed-fuzz-<pid>/{scenes,models} -> the source tree's; removed at exit (libFuzzer's crash exits leave
// it behind: scripts/run_fuzz.sh removes those of finished processes).
inline const fs::path& ScratchRoot() {
  static const fs::path root = [] {
    const fs::path r = fs::path("/dev/shm") / ("testbed-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(r);
    for (const char* d : {"scenes", "models"}) {
      std::error_code ec;
      fs::create_directory_symlink(fs::path(TESTBED_SOURCE_DIR) / d, r / d, ec);
    }
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::path("/dev/shm") / ("testbed-fuzz-" + std::to_string(::getpid())), ec);
    });
    return r;
  }();
  return root;
}

// Writes the input to ScratchRoot()/<subdir>/<name> (subdir two levels down, like scenarios/<system>/) and
// returns its path.
inline std::string WriteInput(const uint8_t* data, size_t size, const std::string& subdir, const std::string& name) {
  const fs::path dir = ScratchRoot() / subdir;
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", file.c_str());
    std::abort();
  }
  return file.string();
}

inline std::string TypeName(const std::type_info& t) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(t.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? name.get() : t.name();
}

[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs `load`; returns normally for the user-error tier (and for the extra exception type `Allowed`, for readers
// whose documented contract is another type), aborts with the exception's type and message for anything else.
struct NoExtraAllowed {};
template <typename Allowed = NoExtraAllowed, typename Load>
void ExpectOnlyUserErrors(Load load) {
  try {
    load();
  } catch (const scenarios::ScenarioError&) {
  } catch (const sim::SceneError&) {
  } catch (const Allowed&) {
  } catch (const std::exception& e) {
    Finding("escaped " + TypeName(typeid(e)) + ": " + e.what());
  } catch (...) {
    Finding("escaped a non-std exception");
  }
}

}  // namespace testbed_fuzz
