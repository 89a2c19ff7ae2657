// A fresh temporary folder per test, removed with everything in it afterwards.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace photic::testing {

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag = "photic-test") {
    static int counter = 0;
    path = std::filesystem::temp_directory_path() /
           (tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path)) names.push_back(e.path().filename().string());
    return names;
  }
};

}  // namespace photic::testing
