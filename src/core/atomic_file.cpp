#include "photic/core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "photic/core/error.h"

namespace photic {

namespace fs = std::filesystem;

namespace {
// A sibling name that keeps the extension: "dir/.name.tmp-PID-N.ext".
std::string temporarySibling(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string stem = target.stem().string();
  const std::string ext = target.extension().string();
  const std::string name = "." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter.fetch_add(1)) + ext;
  return (dir / name).string();
}
}  // namespace

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& write) {
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path + ": is a directory, cannot write a file there");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(path + ": output folder '" + dir.string() + "' does not exist");
  const std::string tmp = temporarySibling(target);
  try {
    write(tmp);
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    const std::string what = e.what();
    // Writers name the file they were given (the temporary); report the target.
    if (what.rfind(path, 0) == 0) throw InputError(what);
    throw InputError(path + ": " + what);
  }
  if (!fs::exists(tmp, ec)) throw InputError(path + ": writer produced no file");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot write (" + reason + ")");
  }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) throw InputError(path + ": write failed (disk full?)");
  });
}

}  // namespace photic
