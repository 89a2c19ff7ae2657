// The script's commands of the Style panel and of the shading example
// (docs/gui.md, "Scripts"): the same edits the panels make, and what the
// view must show after them.
#include "script.h"

#include "ui.h"

namespace photic::gui {

bool ScriptRunner::runShadingCommand(AppState& s, const std::vector<std::string>& w) {
  Document& document = s.document;
  ViewState& view = s.view;
  const std::string& c = w[0];
  auto need = [&](std::size_t n, const char* usage) {
    if (w.size() != n + 1) fail(std::string("usage: ") + usage);
  };
  if (c == "style") {
    // style on|off, or style medium|grade|width|pressure|paper VALUE, or
    // style thickness|modifier NAME on|off: the Style panel's edits.
    if (w.size() < 2 || w.size() > 4)
      fail("usage: style on|off | style medium|grade|width|pressure|paper|paper-image VALUE | style thickness|modifier NAME on|off");
    SceneStyle next = document.scene().style;
    if (w.size() == 2) next.enabled = onOff(w[1]);
    else if (w[1] == "medium") next.medium = mediumFromString(w[2]);
    else if (w[1] == "grade") next.grade = pencilGradeFromString(w[2]);
    else if (w[1] == "width") next.thickness.constant.width = number(w[2]);
    else if (w[1] == "pressure") next.pressure = number(w[2]);
    else if (w[1] == "paper") next.paper.kind = w[2], next.paper.image.clear();
    else if (w[1] == "paper-image") {
      setPaperImage(s, w[2]);
      return true;
    }
    else if (w[1] == "thickness" && w.size() == 4) setEnabled(next.thickness, thicknessSchemeFromString(w[2]), onOff(w[3]));
    else if (w[1] == "modifier" && w.size() == 4) setEnabled(next.modifiers, strokeModifierFromString(w[2]), onOff(w[3]));
    else fail("unknown style setting '" + w[1] + "'");
    setStyle(s, next, "Style (script)");
  } else if (c == "example") {
    // example none | example NAME (a bundled pair) | example STYLE.png [SOURCE.png]
    if (w.size() < 2 || w.size() > 3) fail("usage: example none | example NAME | example STYLE.png [SOURCE.png]");
    if (w[1] == "none") {
      SceneShadingExample e = document.scene().shading.example;
      e.style.clear(), e.source.clear();
      setExample(s, e, "No shading example");
      return true;
    }
    for (const BundledExample& b : bundledExamples())
      if (b.name == w[1] && w.size() == 2) return setExampleFile(s, b.style, b.source), true;
    setExampleFile(s, w[1], w.size() == 3 ? w[2] : "");
  } else if (c == "example-set") {
    need(2, "example-set method|features|kappa-near|kappa-far|kappa|w|sigma|patch|levels|colour VALUE");
    SceneShadingExample e = document.scene().shading.example;
    if (w[1] == "method") e.method = exampleMethodFromString(w[2]);
    else if (w[1] == "features") e.features = exampleFeaturesFromString(w[2]);
    else if (w[1] == "kappa-near") e.kappaNear = number(w[2]);
    else if (w[1] == "kappa-far") e.kappaFar = number(w[2]);
    else if (w[1] == "kappa") e.kappa = number(w[2]);
    else if (w[1] == "w") e.w = number(w[2]);
    else if (w[1] == "sigma") e.sigma = number(w[2]);
    else if (w[1] == "patch") e.patch = integer(w[2]);
    else if (w[1] == "levels") e.levels = integer(w[2]);
    else if (w[1] == "colour") e.colour = onOff(w[2]);
    else fail("unknown example setting '" + w[1] + "'");
    setExample(s, e, "Example (script)");
  } else if (c == "example-full") {
    requestFullExample(s);
  } else if (c == "expect-example") {
    // expect-example none|preview|full: what the view's underlay is.
    need(1, "expect-example none|preview|full");
    const ViewState::Example& e = view.example;
    const bool drawn = view.render.result && view.render.result->drawing.underlay && e.key;
    const bool full = drawn && e.key->width == view.viewport.width && e.key->height == view.viewport.height;
    const std::string is = !drawn ? "none" : full ? "full" : "preview";
    if (is != w[1]) fail("expected the view's example shading " + w[1] + ", it is " + is);
  } else if (c == "expect-bodies") {
    // expect-bodies none|some|N [media]: filled DBSC outlines in the view's
    // drawing; with "media", some layer must also carry a media image.
    if (w.size() != 2 && !(w.size() == 3 && w[2] == "media")) fail("usage: expect-bodies none|some|N [media]");
    std::size_t n = 0;
    bool media = false;
    if (view.render.result)
      for (const DrawingLayer& l : view.render.result->drawing.layers) n += l.shapes.size(), media |= bool(l.media);
    const bool ok = w[1] == "none" ? n == 0 : w[1] == "some" ? n > 0 : int(n) == integer(w[1]);
    if (!ok) fail("expected " + w[1] + " bodies in the view, found " + std::to_string(n));
    if (w.size() > 2 && w[2] == "media" && !media) fail("expected a media layer in the view, found none");
  } else {
    return false;
  }
  return true;
}

}  // namespace photic::gui
