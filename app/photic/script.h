// Scripted sessions (`photic --script FILE`): one command per line, `#`
// comments, replayed in order with frames drawn in between. Commands call the
// AppState commands and the pointer handlers the window uses, so a script
// exercises what an artist's clicks do. docs/gui.md lists the language.
#pragma once
#include <deque>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ui.h"

namespace photic::gui {

// "SCRIPT:LINE: problem", printed as `photic: error: ...`.
struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Frame times of the frames a `spin` command measured.
struct FrameStats {
  bool measuring = false;
  std::vector<double> frameMs, coreMs, overlayMs;
};

class ScriptRunner {
 public:
  // Reads the script; throws ScriptError for a missing file.
  explicit ScriptRunner(const std::string& path);

  // Runs what is due this frame (at most one command). Throws ScriptError.
  void step(Ui& ui, AppState& state);
  bool done() const { return next_ >= lines_.size() && actions_.empty() && !waiting_ && !waitingStrokes_ && !waitingExport_; }

  // Set for one frame when a `screenshot` is due: the frame loop writes the
  // frame it has just drawn there and clears it.
  std::optional<std::string> screenshot;
  FrameStats stats;

 private:
  struct Line {
    int number = 0;
    std::vector<std::string> words;
  };
  void run(Ui& ui, AppState& state, const Line& line);
  [[noreturn]] void fail(const std::string& message) const;
  Vec2 pixel(Viewport viewport, const std::string& x, const std::string& y) const;
  void waitForLight(bool quietly);
  double number(const std::string& text) const;
  int integer(const std::string& text) const;
  bool onOff(const std::string& text) const;
  // style, example and their expectations (script_shading.cpp); false when
  // w[0] is none of them.
  bool runShadingCommand(AppState& s, const std::vector<std::string>& w);
  // The Volume section's edits and expect-surfaces (script_volume.cpp).
  bool runVolumeCommand(AppState& s, const std::vector<std::string>& w);

  std::string path_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
  int lineNumber_ = 0;  // of the command being run (for messages)
  // Multi-frame commands queue one action per frame here.
  std::deque<std::function<void()>> actions_;
  bool waiting_ = false;  // for the light optimiser
  bool waitingStrokes_ = false;  // for the view's strokes (wait-strokes)
  bool waitingExport_ = false;   // for a background export (wait-export)
  std::string expectedExport_;   // what wait-export expects: written or cancelled
  int exportsBefore_ = 0;
  int waitedFrames_ = 0;
  bool waitQuietly_ = false;  // a failed or cancelled run does not fail the script
  int lightRunsBefore_ = 0;
  std::uint64_t errorsBefore_ = 0;
};

// Median of a list (0 when empty), for the frame statistics.
double median(std::vector<double> values);

}  // namespace photic::gui
