// The script's commands of the Volume section (docs/gui.md, "Scripts"):
// the same edits the section makes, surfaces numbered from 1, and what the
// view must show after them.
#include "script.h"

#include "ui.h"

namespace photic::gui {

bool ScriptRunner::runVolumeCommand(AppState& s, const std::vector<std::string>& w) {
  const std::string& c = w[0];
  auto need = [&](std::size_t n, const char* usage) {
    if (w.size() != n + 1) fail(std::string("usage: ") + usage);
  };
  auto surface = [&](const std::string& text) { return integer(text) - 1; };
  if (c == "iso") {
    need(2, "iso SURFACE VALUE");
    setIsovalue(s, surface(w[1]), number(w[2]));
  } else if (c == "iso-add") {
    need(1, "iso-add VALUE");
    addSurface(s, number(w[1]));
  } else if (c == "iso-remove") {
    need(1, "iso-remove SURFACE");
    removeSurface(s, surface(w[1]));
  } else if (c == "iso-smooth") {
    need(2, "iso-smooth SURFACE PASSES");
    setSurfaceSmoothing(s, surface(w[1]), integer(w[2]));
  } else if (c == "iso-step") {
    need(1, "iso-step N");
    setVoxelStep(s, integer(w[1]));
  } else if (c == "iso-edit") {
    need(1, "iso-edit SURFACE");
    editSurface(s, surface(w[1]));
  } else if (c == "expect-surfaces") {
    // expect-surfaces N: the view's render drew N surfaces, each with lines.
    need(1, "expect-surfaces N");
    const auto& result = s.view.render.result;
    const std::size_t n = result ? result->surfaces.size() : 0;
    if (n != std::size_t(integer(w[1])))
      fail("expected " + w[1] + " surfaces in the view, found " + std::to_string(n));
    for (const SurfaceResult& r : result->surfaces) {
      std::size_t pieces = 0;
      for (const LineTypeStats& l : r.lines) pieces += l.visiblePieces;
      if (pieces == 0) fail("surface " + r.label + " drew no visible line");
    }
  } else {
    return false;
  }
  return true;
}

}  // namespace photic::gui
