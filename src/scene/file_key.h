// Internal to scene/: a file as the caches key it — its absolute path and
// modification time, so a file re-exported while the GUI is open (same
// path, new time) is read again.
#pragma once
#include <filesystem>
#include <string>

namespace photic::detail {

struct FileKey {
  std::string path;
  std::filesystem::file_time_type time{};
  bool operator==(const FileKey&) const = default;
};

inline FileKey fileKey(const std::string& path) {
  namespace fs = std::filesystem;
  FileKey k;
  std::error_code ec;
  k.path = fs::absolute(path, ec).lexically_normal().string();
  if (ec) k.path = path;
  k.time = fs::last_write_time(path, ec);
  return k;
}

}  // namespace photic::detail
