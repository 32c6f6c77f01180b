#pragma once
// Test helper: one scratch folder per test process under the system temp folder, removed
// when the process exits.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace tilt::render::test {

/// The scratch folder `<tmp>/<prefix>_<pid>` (created on first use, removed at exit).
inline std::filesystem::path scratch_dir(const std::string& prefix) {
  struct Holder {
    std::filesystem::path path;
    ~Holder() {
      std::error_code ec;
      if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
  };
  static Holder h{[&] {
    auto p = std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }()};
  return h.path;
}

}  // namespace tilt::render::test
