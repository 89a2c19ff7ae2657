// photic: the interactive shell. Arguments, the window, the frame loop.
//   photic [MESH|SCENE] [--script FILE] [--screenshot OUT.png] [--size WxH] [--stats FILE]
// Everything that computes is in photic_core; this program shows the state
// (app_state.h) and turns input into its commands.
#define GLFW_INCLUDE_NONE
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "persistence.h"
#include "photic/core/memory.h"
#include "photic/output/writers.h"
#include "script.h"
#include "ui.h"
#include "viewport.h"

namespace fs = std::filesystem;
using namespace photic;
using namespace photic::gui;

namespace {

constexpr double kAutosaveSeconds = 30;

struct Options {
  std::string input, script, screenshot, stats;
  int width = 1280, height = 800;
};

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: photic [MESH|SCENE] [--script FILE] [--screenshot OUT.png] [--size WxH] [--stats FILE]\n"
    "  MESH|SCENE       a mesh (.obj .off .ply .stl .om), a volume (.nii .nii.gz .mhd .mha .vti .vtk .inr)\n"
    "                   or a scene (.json); default assets/meshes/spot.obj\n"
    "  --script FILE    replay the commands in FILE (docs/gui.md), then exit\n"
    "  --screenshot P   after the script (or the first frames), write the window to P (PNG) and exit\n"
    "  --size WxH       window size (default 1280x800)\n"
    "  --stats FILE     write the frame times measured by the script's spin commands (JSON)\n";

Options parseArguments(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Usage(a + ": needs a value");
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--script") {
      o.script = value();
    } else if (a == "--screenshot") {
      o.screenshot = value();
    } else if (a == "--stats") {
      o.stats = value();
    } else if (a == "--size") {
      const std::string v = value();
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 64 || h < 64 || w > 16384 ||
          h > 16384)
        throw Usage("--size: expected WIDTHxHEIGHT, each 64..16384 (got '" + v + "')");
      o.width = w;
      o.height = h;
    } else if (!a.empty() && a[0] == '-') {
      throw Usage("unknown option '" + a + "'");
    } else if (o.input.empty()) {
      o.input = a;
    } else {
      throw Usage("more than one input file ('" + o.input + "' and '" + a + "')");
    }
  }
  return o;
}

// The bundled cow-like model, wherever the program is run from.
std::string defaultModel(const char* argv0) {
  const fs::path rel = fs::path("assets") / "meshes" / "spot.obj";
  std::error_code ec;
  std::vector<fs::path> candidates{fs::current_path(ec) / rel, fs::path(PHOTIC_SOURCE_DIR) / rel};
  const fs::path exe = fs::weakly_canonical(fs::path(argv0), ec);
  for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) candidates.push_back(p / rel);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.string();
  return "";
}

struct Context {
  Ui* ui;
  AppState* state;
};

void writeScreenshot(const std::string& path, int width, int height) {
  RasterImage image;
  image.width = width;
  image.height = height;
  image.rgba.resize(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  std::vector<std::uint8_t> rows(image.rgba.size());
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // GL's rows run bottom-up; PNG's top-down. The window is opaque.
  const std::size_t stride = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&rows[std::size_t(height - 1 - y) * stride], stride, &image.rgba[std::size_t(y) * stride]);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  writePng(image, path);
}

// The last frame's layout (Ui::Layout) as JSON: the panel, its sections, the
// status bar, the markers, and what layoutProblems finds wrong.
std::string layoutJson(const Ui& ui, Viewport viewport) {
  const Ui::Layout& l = ui.layout;
  std::ostringstream out;
  out << "{\"panel\": {\"top\": " << l.panelTop << ", \"height\": " << l.panelHeight
      << ", \"scroll_max\": " << l.panelScrollMax << ", \"sections\": [";
  for (std::size_t i = 0; i < l.sections.size(); ++i)
    out << (i ? ", " : "") << "{\"name\": \"" << l.sections[i].name << "\", \"top\": " << l.sections[i].top
        << ", \"height\": " << l.sections[i].height << "}";
  out << "]}, \"status\": {\"top\": " << l.statusTop << ", \"width\": " << l.statusWidth
      << ", \"content_width\": " << l.statusContentWidth << "}, \"markers\": [";
  for (std::size_t i = 0; i < l.markers.size(); ++i) {
    const MarkerPlacement& m = l.markers[i];
    out << (i ? ", " : "") << "{\"light\": " << m.index + 1 << ", \"x\": " << m.pixel.x << ", \"y\": " << m.pixel.y
        << ", \"edge\": " << (m.edge ? "true" : "false") << ", \"label\": " << (m.label ? "true" : "false")
        << ", \"label_covers_model\": " << (m.labelCoversModel ? "true" : "false") << "}";
  }
  out << "], \"problems\": [";
  const auto problems = layoutProblems(ui, viewport);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    std::string text = problems[i];
    std::replace(text.begin(), text.end(), '"', '\'');
    out << (i ? ", " : "") << "\"" << text << "\"";
  }
  out << "]}";
  return out.str();
}

void writeStats(const FrameStats& s, const ViewRect& view, const std::string& layout, const std::string& path) {
  std::ofstream out(path);
  const double frame = median(s.frameMs);
  // The view's rectangle in the window (framebuffer pixels), so a test can
  // cut it out of a screenshot and compare it with an export of that size.
  out << "{\"view\": {\"x\": " << std::lround(view.x * view.scale) << ", \"y\": " << std::lround(view.y * view.scale)
      << ", \"width\": " << std::lround(view.width * view.scale) << ", \"height\": " << std::lround(view.height * view.scale)
      << "}, \"frames\": " << s.frameMs.size() << ", \"median_frame_ms\": " << frame
      << ", \"median_fps\": " << (frame > 0 ? 1000 / frame : 0) << ", \"median_core_ms\": " << median(s.coreMs)
      << ", \"median_overlay_ms\": " << median(s.overlayMs) << ", \"layout\": " << layout << "}\n";
  if (!out) throw std::runtime_error(path + ": cannot write the statistics");
}

int run(const Options& options, const char* argv0) {
  glfwSetErrorCallback([](int, const char*) {});  // failures are reported below, in one line
  if (!glfwInit()) {
    std::cerr << "photic: error: no display is available (DISPLAY is not set or the X server cannot be reached); "
                 "photic-render draws without one\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "photic", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    std::cerr << "photic: error: cannot create an OpenGL 3.3 window on this display; photic-render draws without one\n";
    return 1;
  }
  glfwMakeContextCurrent(window);
  const bool scripted = !options.script.empty() || !options.screenshot.empty();
  glfwSwapInterval(scripted ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the artist's files
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  // Opaque dialogs: the drawing behind them must not show through the file list.
  style.Colors[ImGuiCol_PopupBg].w = 1;
  // The light style's fields and check boxes are white, which vanishes on the
  // white dialogs: grey fields with a border read on every background.
  style.Colors[ImGuiCol_FrameBg] = ImVec4(0.86f, 0.87f, 0.89f, 1);
  style.Colors[ImGuiCol_Border] = ImVec4(0, 0, 0, 0.35f);
  style.FrameBorderSize = 1;
  style.ScrollbarSize = 16;  // the side panel scrolls: a bar that is easy to grab
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  {
    AppState state;
    Document& document = state.document;
    ViewState& view = state.view;
    Tools& tools = state.tools;
    Feedback& feedback = state.feedback;
    Ui ui;
    ui.scripted = scripted;
    ViewportRenderer renderer;
    std::string glError;
    if (!renderer.init(glError)) throw std::runtime_error("OpenGL: " + glError);
    std::unique_ptr<ScriptRunner> script;
    if (!options.script.empty()) script = std::make_unique<ScriptRunner>(options.script);

    Context context{&ui, &state};
    glfwSetWindowUserPointer(window, &context);
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
      auto* c = static_cast<Context*>(glfwGetWindowUserPointer(w));
      if (count > 0) requestOpen(*c->ui, *c->state, paths[0]);
    });
    glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {
      auto* c = static_cast<Context*>(glfwGetWindowUserPointer(w));
      glfwSetWindowShouldClose(w, GLFW_FALSE);  // the prompt decides
      requestQuit(*c->ui, c->state->document, c->state->view);
    });

    const std::string input = options.input.empty() ? defaultModel(argv0) : options.input;
    if (!input.empty()) requestOpen(ui, state, input);
    else reportInfo(feedback, "open a mesh or scene (File > Open, or drop a file on the window)");
    if (scripted && feedback.errorCount > 0) throw std::runtime_error(feedback.banners.back().text);
    if (!scripted && hasRecovery()) ui.askRecovery = true;

    int finalFrames = -1;  // frames left before the final screenshot
    int eagerFrames = 0;   // frames to draw without waiting, after input (ImGui settles over a few)
    auto previous = std::chrono::steady_clock::now();
    std::string title;
    while (!ui.quit) {
      const bool animate =
          scripted || ui.busy || tools.lightTool.running() || tools.exporter.running() || tools.example.running() ||
          eagerFrames > 0;
      if (animate) glfwPollEvents();
      else glfwWaitEventsTimeout(0.25);  // idle: no busy loop on a shared machine
      if (eagerFrames > 0) --eagerFrames;

      const auto workStart = std::chrono::steady_clock::now();  // after the wait for events
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      {
        const ImGuiIO& io = ImGui::GetIO();
        bool input = io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 ||
                     io.InputQueueCharacters.Size > 0 || ImGui::IsAnyItemActive();
        for (bool down : io.MouseDown) input |= down;
        for (bool up : io.MouseReleased) input |= up;
        for (bool down : io.KeysDown) input |= down;
        if (input) eagerFrames = 4;
      }
      pollLightTool(state);
      pollExport(state);
      if (script) {
        script->step(ui, state);
        if (script->done() && finalFrames < 0) finalFrames = 3;
      } else if (scripted && finalFrames < 0) {
        finalFrames = 3;
      }
      if (ui.busy && ui.busy->framesShown >= 1) {
        auto job = std::move(*ui.busy);
        ui.busy.reset();
        guard(feedback, job.run);
      }

      int winW = 0, winH = 0, fbW = 0, fbH = 0;
      glfwGetWindowSize(window, &winW, &winH);
      glfwGetFramebufferSize(window, &fbW, &fbH);
      const double scale = winW > 0 ? double(fbW) / winW : 1;
      const double menu = drawMenuBar(ui, state);
      const double statusHeight = ImGui::GetFrameHeight() + 8;
      const double panel = std::clamp(winW * 0.3, 260.0, 360.0);
      ui.view = {panel, menu, std::max(1.0, winW - panel), std::max(1.0, winH - menu - statusHeight), scale};
      view.viewport = {std::max(1, int(std::lround(ui.view.width * scale))),
                       std::max(1, int(std::lround(ui.view.height * scale)))};
      // A scripted run sends its own events: the pointer Xvfb leaves in the
      // window must not paint or orbit behind the script's back.
      if (!scripted) {
        handleViewportInput(ui, state);
        handleShortcuts(ui, state);
      }

      // The panels come first: their edits render synchronously. Then the
      // pipeline computes the view's lines on other threads while this one
      // draws the mesh (software GL sets triangles up on one thread).
      drawSidePanel(ui, state, 0, menu, panel, winH - menu - statusHeight);
      drawStatusBar(ui, document, view, tools, winH - statusHeight, winW, statusHeight);
      drawBanners(ui, feedback);
      drawModals(ui, state);
      const std::uint64_t before = view.render.serial;
      auto pending = beginViewRender(document, view);
      renderer.drawScene(document, view, tools, ui.view, fbH);
      endViewRender(document, view, feedback, std::move(pending));
      updateStrokes(state);
      renderer.drawLines(view, ui.view, fbH);
      ui.layout.markers =
          renderer.drawOverlay(document, view, tools, ui.view, fbH, ImGui::GetBackgroundDrawList(), ui.hoverPixel);
      ImGui::Render();
      glViewport(0, 0, fbW, fbH);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      if (script && script->screenshot) {
        writeScreenshot(*script->screenshot, fbW, fbH);
        std::cout << "wrote " << *script->screenshot << "\n";
        script->screenshot.reset();
      }
      if (finalFrames == 0 && !options.screenshot.empty()) {
        writeScreenshot(options.screenshot, fbW, fbH);
        std::cout << "wrote " << options.screenshot << "\n";
      }
      glfwSwapBuffers(window);
      if (ui.busy) ++ui.busy->framesShown;

      const auto now = std::chrono::steady_clock::now();
      const double frameMs = std::chrono::duration<double, std::milli>(now - previous).count();
      previous = now;
      ui.lastFrameMs = std::chrono::duration<double, std::milli>(now - workStart).count();
      ui.fps = ui.fps == 0 ? 1000 / std::max(frameMs, 1e-3) : 0.9 * ui.fps + 0.1 * 1000 / std::max(frameMs, 1e-3);
      if (script && script->stats.measuring) {
        script->stats.frameMs.push_back(frameMs);
        script->stats.coreMs.push_back(view.render.serial != before ? view.render.renderMs : 0);
        script->stats.overlayMs.push_back(view.render.serial != before ? view.render.overlay.ms : 0);
        script->stats.measuring = false;
      }
      if (finalFrames == 0) break;
      if (finalFrames > 0) --finalFrames;

      if (!scripted) autosave(document, view, feedback, kAutosaveSeconds);
      std::string name =
          document.openedPath.empty()
              ? ""
              : fs::path(document.scenePath.empty() ? document.openedPath : document.scenePath).filename().string();
      const std::string t = "photic" + (name.empty() ? "" : " - " + name) + (dirty(document, view) ? " *" : "");
      if (t != title) glfwSetWindowTitle(window, (title = t).c_str());
    }
    tools.lightTool.stop();
    if (!scripted) removeRecovery();  // a clean exit: nothing to recover
    if (script && !options.stats.empty()) {
      writeStats(script->stats, ui.view, layoutJson(ui, view.viewport), options.stats);
      std::cout << "wrote " << options.stats << "\n";
    }
    if (script && !script->stats.frameMs.empty()) {
      const double frame = median(script->stats.frameMs);
      std::printf("photic: %zu measured frames: median %.1f fps (%.2f ms), core render %.2f ms, overlay %.2f ms\n",
                  script->stats.frameMs.size(), frame > 0 ? 1000 / frame : 0, frame, median(script->stats.coreMs),
                  median(script->stats.overlayMs));
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  tuneAllocatorForLargeArrays();
  Options options;
  try {
    options = parseArguments(argc, argv);
  } catch (const Usage& e) {
    std::cerr << "photic: error: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    return run(options, argv[0]);
  } catch (const std::exception& e) {
    std::string message = e.what();
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::cerr << "photic: error: " << message << "\n";
    return 1;
  }
}
