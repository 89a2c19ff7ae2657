// The GUI tests' runner: photic under Xvfb with a script, private XDG
// folders, photic-render beside it, and pixel counts of screenshots.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "photic/output/writers.h"
#include "photic/scene/scene_io.h"
#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

// The window size every scripted run uses: small, so Xvfb's software GL is quick.
constexpr const char* kSize = "960x640";

std::string guiBinary() {
  if (const char* env = std::getenv("PHOTIC_GUI")) return env;
#ifdef PHOTIC_GUI
  return PHOTIC_GUI;
#else
  return (fs::read_symlink("/proc/self/exe").parent_path() / "photic").string();
#endif
}

std::string renderBinary() {
  if (const char* env = std::getenv("PHOTIC_RENDER")) return env;
  return (fs::read_symlink("/proc/self/exe").parent_path() / "photic-render").string();
}

std::string source(const std::string& rel) { return (fs::path(PHOTIC_SOURCE_DIR) / rel).string(); }

using photic::testing::quote;
using photic::testing::readFile;

// photic as a shell word, with what a sanitized build needs in front of it.
// Only the program gets it: preloaded into xvfb-run's own helpers (xauth, rm)
// the driver made xvfb-run's clean-up fail and exit 5 whatever photic returned.
std::string guiCommand() {
#if defined(__SANITIZE_ADDRESS__)
  // Mesa unloads its driver at exit and LeakSanitizer then reports its
  // allocations as leaks; preloading the driver keeps it mapped
  // (STACK-NOTES.md). The order check would object to the preload.
  const char* asan = std::getenv("ASAN_OPTIONS");
  return "env LD_PRELOAD=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so ASAN_OPTIONS=" +
         quote(std::string(asan ? asan : "") + ":verify_asan_link_order=0") + " " + quote(guiBinary());
#else
  return quote(guiBinary());
#endif
}

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// CMake defines PHOTIC_GUI when it builds the program; without GLFW/ImGui it
// builds neither, and there is nothing to test.
#ifdef PHOTIC_GUI
constexpr bool kGuiBuilt = true;
#else
constexpr bool kGuiBuilt = false;
#endif
#define REQUIRE_GUI()                                                                          \
  if (!kGuiBuilt && !std::getenv("PHOTIC_GUI"))                                                \
    GTEST_SKIP() << "photic was not built (needs GLFW, OpenGL and Dear ImGui)";                \
  ASSERT_TRUE(fs::exists(guiBinary())) << guiBinary()

struct Outcome {
  int code = -1;
  std::string out, err;
};

class Gui : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("photic-gui-" + std::string(info->name()) + "-" + std::to_string(::getpid()) +
                                        "-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_ / "config");
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "tmp");
    REQUIRE_GUI();
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs a shell command with the test's private XDG folders, shader cache
  // and temporary folder (xvfb-run keeps its X authority file there).
  Outcome shell(const std::string& command) const {
    const std::string out = path("stdout.txt"), err = path("stderr.txt");
    const std::string env = "env HOME=" + quote(dir_.string()) + " XDG_CONFIG_HOME=" + quote(path("config")) +
                      " XDG_STATE_HOME=" + quote(path("state")) + " MESA_SHADER_CACHE_DIR=" +
                      quote(path("mesa-cache")) + " TMPDIR=" + quote(path("tmp")) + " ";
    const std::string full = "cd " + quote(PHOTIC_SOURCE_DIR) + " && " + env + command + " >" + quote(out) + " 2>" +
                             quote(err);
    const int status = std::system(full.c_str());
    Outcome o;
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = readFile(out);
    o.err = readFile(err);
    return o;
  }

  // photic under Xvfb with a script (written to the test folder).
  Outcome gui(const std::string& script, const std::string& extra = "",
              const std::string& mesh = "assets/meshes/spot.obj") const {
    const std::string file = path("script.txt");
    std::ofstream(file) << script;
    return shell("xvfb-run -a -s '-screen 0 1280x800x24' " + guiCommand() + " " + quote(source(mesh)) +
                 " --size " + kSize + " --script " + quote(file) + " " + extra);
  }

  fs::path dir_;
};

#define REQUIRE_XVFB() \
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed"

// Counts in a rectangle of an image.
struct Counts {
  int notWhite = 0, dark = 0, total = 0;
};
Counts count(const photic::RasterImage& img, int x0, int y0, int x1, int y1) {
  Counts c;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      const std::uint8_t* p = &img.rgba[(std::size_t(y) * img.width + x) * 4];
      ++c.total;
      if (p[0] < 250 || p[1] < 250 || p[2] < 250) ++c.notWhite;
      if (p[0] < 90 && p[1] < 90 && p[2] < 90) ++c.dark;
    }
  return c;
}

}  // namespace
