// The photic GUI as a user runs it: the real program under Xvfb, driven by
// its --script language, checked through the files it writes (scenes,
// exports byte-compared with photic-render, screenshots) and its exit codes.
// Skipped when xvfb-run is not installed.
#include "gui_fixture.h"

namespace {

TEST(GuiNoDisplay, SaysSoAndSuggestsPhoticRender) {
  REQUIRE_GUI();
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + guiCommand() + " " +
                          quote(source("assets/meshes/spot.obj")) + " >/dev/null 2>" + "/tmp/photic-gui-nodisplay-" +
                          std::to_string(::getpid()) + ".txt";
  const int status = std::system(cmd.c_str());
  const std::string err = readFile("/tmp/photic-gui-nodisplay-" + std::to_string(::getpid()) + ".txt");
  fs::remove("/tmp/photic-gui-nodisplay-" + std::to_string(::getpid()) + ".txt");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(err.find("photic: error: no display"), std::string::npos) << err;
  EXPECT_NE(err.find("photic-render"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

// The whole artist's path: toggle lines, paint, add an optimised light, undo
// and redo it, save, reload, export; the exports are what photic-render makes
// of the saved scene, byte for byte.
TEST_F(Gui, PaintLightUndoRedoSaveReloadExport) {
  REQUIRE_XVFB();
  const std::string script = "lines suggestive-contours on\n"
                             "lines ridges on\n"
                             "lines ridges off\n"
                             "threshold pel 0.25\n"
                             "view 30 15\n"
                             "frames 2\n"
                             "tool brush\n"
                             "brush-radius 25\n"
                             "paint 50% 40%\n"
                             "paint 53% 43%\n"
                             "expect-selection some\n"
                             "grow 1\n"
                             "add-light spot add-detail\n"
                             "expect-lights 1\n"
                             "expect-selection none\n"
                             "undo\n"
                             "expect-lights 0\n"
                             "save " + path("undone.json") + "\n"
                             "redo\n"
                             "expect-lights 1\n"
                             "expect-dirty yes\n"
                             "save " + path("scene.json") + "\n"
                             "expect-dirty no\n"
                             "export " + path("gui.svg") + "\n"
                             "export " + path("gui.png") + "\n"
                             "load " + path("scene.json") + "\n"
                             "expect-lights 1\n"
                             "expect-dirty no\n";
  const Outcome o = gui(script, "--screenshot " + quote(path("shot.png")));
  ASSERT_EQ(o.code, 0) << o.err << o.out;

  for (const char* f : {"undone.json", "scene.json", "gui.svg", "gui.png", "shot.png"})
    EXPECT_TRUE(fs::exists(path(f))) << f;
  const photic::Scene undone = photic::loadScene(path("undone.json"));
  const photic::Scene saved = photic::loadScene(path("scene.json"));
  EXPECT_TRUE(undone.lights.auxiliary.empty());
  ASSERT_EQ(saved.lights.auxiliary.size(), 1u);
  const auto* region = std::get_if<photic::VertexRegion>(&saved.lights.auxiliary[0].region);
  ASSERT_NE(region, nullptr);
  EXPECT_GT(region->size(), 3u);
  EXPECT_TRUE(saved.lineType(photic::LineType::SuggestiveContour).enabled);
  EXPECT_FALSE(saved.lineType(photic::LineType::Ridge).enabled);
  EXPECT_EQ(photic::toString(saved.lineType(photic::LineType::Pel).threshold), "0.25");

  // The CLI on the saved scene writes the same bytes.
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("scene.json")) + " -o " + quote(path("cli.svg")) +
                            " -o " + quote(path("cli.png")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  EXPECT_TRUE(readFile(path("gui.svg")) == readFile(path("cli.svg"))) << "SVG exports differ";
  EXPECT_TRUE(readFile(path("gui.png")) == readFile(path("cli.png"))) << "PNG exports differ";

  // The screenshot: the window at --size, the model in the middle of the
  // view (right of the side panel), and dark line pixels on it.
  const photic::RasterImage shot = photic::readPng(path("shot.png"));
  ASSERT_EQ(shot.width, 960);
  ASSERT_EQ(shot.height, 640);
  const Counts centre = count(shot, 600, 290, 660, 350);
  EXPECT_GT(centre.notWhite, centre.total / 2) << "the model should cover the view's centre";
  const Counts view = count(shot, 320, 40, 940, 600);
  EXPECT_GT(view.dark, 200) << "the lines should show as dark pixels";
}

// What the view shows is what an export of the view's size holds: the
// OpenGL shading (the rasteriser's formulas and Projector's mapping) under
// cairo's picture of the same Drawing. Only antialiased edges may differ.
// The view (the screenshot's rectangle at x, y of the export's size) against
// an export: pixels differing by more than 24 in a channel, and export pixels
// whose red is below `inked`.
struct ViewComparison {
  int differing = 0, covered = 0;
};
ViewComparison compareViewWithExport(const photic::RasterImage& shot, int x, int y,
                                     const photic::RasterImage& exported, int inked) {
  ViewComparison c;
  for (int j = 0; j < exported.height; ++j)
    for (int i = 0; i < exported.width; ++i) {
      const std::uint8_t* a = &shot.rgba[(std::size_t(y + j) * shot.width + x + i) * 4];
      const std::uint8_t* b = &exported.rgba[(std::size_t(j) * exported.width + i) * 4];
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
      if (d > 24) ++c.differing;
      if (b[0] < inked) ++c.covered;
    }
  return c;
}

TEST_F(Gui, ViewMatchesAnExportOfItsSize) {
  REQUIRE_XVFB();
  const std::string script = "shading lambert\n"
                             "view 30 15\n"
                             "save " + path("lambert.json") + "\n"
                             "screenshot " + path("shot.png") + "\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto view = nlohmann::json::parse(readFile(path("stats.json")))["view"];
  const int x = view["x"], y = view["y"], w = view["width"], h = view["height"];
  ASSERT_GT(w, 100);
  ASSERT_GT(h, 100);
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("lambert.json")) + " --size " + std::to_string(w) +
                            "x" + std::to_string(h) + " -o " + quote(path("export.png")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  const photic::RasterImage shot = photic::readPng(path("shot.png"));
  const photic::RasterImage exported = photic::readPng(path("export.png"));
  ASSERT_EQ(exported.width, w);
  ASSERT_EQ(exported.height, h);
  const auto [differing, covered] = compareViewWithExport(shot, x, y, exported, 250);
  EXPECT_GT(covered, w * h / 10) << "the model should fill a good part of the view";
  EXPECT_LT(differing, w * h / 50) << differing << " of " << w * h << " pixels differ";
}

// The light tool adds a light for a clicked disc in one step; dragging its
// marker moves it as one undo step; orbiting is not undone.
TEST_F(Gui, LightToolClickAndMarkerDrag) {
  REQUIRE_XVFB();
  const std::string script = "view 20 10\n"
                             "tool light\n"
                             "light-radius 0.15\n"
                             "click 50% 45%\n"
                             "expect-lights 1\n"
                             "save " + path("added.json") + "\n"
                             "tool orbit\n"
                             "drag-light 1 80% 20%\n"
                             "expect-dirty yes\n"
                             "save " + path("moved.json") + "\n"
                             "orbit-drag 40% 50% 55% 50%\n"
                             "expect-dirty yes\n"
                             "undo\n"
                             "expect-lights 1\n"
                             "save " + path("undone.json") + "\n";
  const Outcome o = gui(script);
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const photic::Scene added = photic::loadScene(path("added.json"));
  const photic::Scene moved = photic::loadScene(path("moved.json"));
  const photic::Scene undone = photic::loadScene(path("undone.json"));
  ASSERT_EQ(added.lights.auxiliary.size(), 1u);
  ASSERT_EQ(moved.lights.auxiliary.size(), 1u);
  ASSERT_EQ(undone.lights.auxiliary.size(), 1u);
  EXPECT_NE(added.lights.auxiliary[0].position, moved.lights.auxiliary[0].position);
  EXPECT_EQ(added.lights.auxiliary[0].position, undone.lights.auxiliary[0].position);
  // The orbit drag stayed: it is a view change, outside undo.
  EXPECT_TRUE(std::holds_alternative<photic::OrbitView>(moved.camera.view));
  EXPECT_TRUE(std::holds_alternative<photic::LookAtView>(undone.camera.view));
}

// The optimiser runs on a worker thread: frames go on, and a cancelled run
// adds no light and leaves the scene as it was.
TEST_F(Gui, CancelledOptimisationAddsNothing) {
  REQUIRE_XVFB();
  // A large region of the 100K-face model: the solver takes long enough
  // (about half a second) for the cancel two frames later to reach it.
  const std::string script = "tool brush\n"
                             "brush-radius 200\n"
                             "paint 50% 45%\n"
                             "grow 10\n"
                             "start-light point remove-lines\n"
                             "frames 1\n"
                             "cancel-light\n"
                             "wait-light\n"
                             "expect-lights 0\n"
                             "expect-dirty no\n"
                             "expect-selection some\n";
  const Outcome o = gui(script, "", "assets/meshes/nefertiti.obj");
  ASSERT_EQ(o.code, 0) << o.err;
}

// A bad value or a bad file is an in-app error; the scene stays as it was.
TEST_F(Gui, ErrorsKeepTheScene) {
  REQUIRE_XVFB();
  const std::string script = "threshold pel 0.4\n"
                             "contours-on-creases off\n"
                             "expect-error contours-on-creases maybe\n"
                             "expect-error threshold pel p200\n"
                             "expect-error threshold pel zero\n"
                             "expect-error open " + path("missing.obj") + "\n"
                             "expect-error shading velvet\n"
                             "expect-error delete-light 1\n"
                             "save " + path("after.json") + "\n";
  const Outcome ok = gui(script);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const photic::Scene after = photic::loadScene(path("after.json"));
  EXPECT_EQ(photic::toString(after.lineType(photic::LineType::Pel).threshold), "0.4");
  EXPECT_FALSE(after.lineType(photic::LineType::Contour).onCreases);
  EXPECT_EQ(fs::path(after.mesh.path).filename(), "spot.obj");

  // Outside expect-error, a failing command ends the run, naming its line.
  const Outcome failed = gui("lines pel on\nundo\n");
  EXPECT_EQ(failed.code, 1);
  EXPECT_NE(failed.err.find("script.txt:2: nothing to undo"), std::string::npos) << failed.err;
}

// Weld off reloads the teapot with its patches apart (their seams become
// boundaries), undo welds again, and a painted region freezes the switch.
TEST_F(Gui, WeldSwitchReloadsTheMeshAndUndoes) {
  REQUIRE_XVFB();
  const std::string script = "weld off\n"
                             "export " + path("apart.svg") + "\n"
                             "save " + path("apart.json") + "\n"
                             "undo\n"
                             "export " + path("welded.svg") + "\n"
                             "tool brush\n"
                             "brush-radius 25\n"
                             "paint 50% 50%\n"
                             "add-light spot add-detail\n"
                             "expect-lights 1\n"
                             "expect-error weld off\n";
  const Outcome o = gui(script, "", "assets/meshes/teapot.obj");
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  EXPECT_FALSE(photic::loadScene(path("apart.json")).mesh.weldVertices);
  // The boundaries layer: everything after its label up to the next layer.
  auto boundaryPieces = [&](const char* file) {
    const std::string svg = readFile(path(file));
    const std::size_t at = svg.find("inkscape:label=\"boundaries\"");
    if (at == std::string::npos) return std::size_t{0};
    const std::string layer = svg.substr(at, svg.find("<g ", at + 1) - at);
    std::size_t n = 0;
    for (const char* tag : {"<polyline ", "<polygon "})
      for (std::size_t k = layer.find(tag); k != std::string::npos; k = layer.find(tag, k + 1)) ++n;
    return n;
  };
  const std::size_t apart = boundaryPieces("apart.svg"), welded = boundaryPieces("welded.svg");
  EXPECT_GT(apart, welded + 3) << "the patch seams should be drawn as boundaries";
}

TEST_F(Gui, UnknownCommandNamesTheLine) {
  REQUIRE_XVFB();
  const Outcome o = gui("# a comment\nlines pel on\nwiggle 3\n");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("photic: error: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("script.txt:3: unknown command 'wiggle'"), std::string::npos) << o.err;
}

// Autosave writes the recovery file, saving removes it; opened and saved
// files go to the recent list; spin measures frames into --stats.
TEST_F(Gui, RecoveryRecentAndStats) {
  REQUIRE_XVFB();
  const std::string script = "expect-recovery no\n"
                             "lines ridges on\n"
                             "autosave\n"
                             "expect-recovery yes\n"
                             "spin 5 1\n"
                             "save " + path("saved.json") + "\n"
                             "expect-recovery no\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string recent = readFile(path("config") + "/photic/recent.txt");
  EXPECT_NE(recent.find("spot.obj"), std::string::npos) << recent;
  EXPECT_NE(recent.find("saved.json"), std::string::npos) << recent;
  EXPECT_LT(recent.find("saved.json"), recent.find("spot.obj")) << "most recent first";
  EXPECT_FALSE(fs::exists(path("state") + "/photic/recovery.json"));
  const std::string stats = readFile(path("stats.json"));
  EXPECT_NE(stats.find("\"frames\": 5"), std::string::npos) << stats;
  EXPECT_NE(o.out.find("measured frames"), std::string::npos) << o.out;
}

// At 1280x800 with every line type on and a light: every panel section can
// be scrolled to, the panel stops at the status bar, the status bar fits,
// the marker is in the view and its label off the model (script checks
// `expect-layout` and the --stats layout, printed here).
TEST_F(Gui, LayoutFitsWithEveryLineType) {
  REQUIRE_XVFB();
  std::string script;
  for (photic::LineType t : photic::sceneLineTypes()) script += "lines " + photic::toString(t) + " on\n";
  script += "tool light\nclick 50% 45%\nselect-light 1\nexpect-layout\n";
  for (const char* section : {"Strokes", "Style", "Lights", "Shading, geometry, export", "bottom", "top"})
    script += std::string("scroll-panel ") + section + "\nexpect-layout\n";
  script += "save " + path("scene.json") + "\n";
  const Outcome o = gui(script, "--size 1280x800 --stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto layout = nlohmann::json::parse(readFile(path("stats.json")))["layout"];
  std::printf("layout: %s\n", layout.dump().c_str());
  EXPECT_TRUE(layout["problems"].empty()) << layout["problems"].dump();
  const auto& panel = layout["panel"];
  EXPECT_LE(double(panel["top"]) + double(panel["height"]), double(layout["status"]["top"]) + 0.5);
  EXPECT_GT(double(panel["scroll_max"]), 0) << "every type on: the panel must scroll";
  ASSERT_EQ(panel["sections"].size(), 6u);
  for (const auto& s : panel["sections"])
    EXPECT_LE(double(s["top"]) + double(s["height"]), double(panel["scroll_max"]) + double(panel["height"])) << s["name"];
  EXPECT_LE(double(layout["status"]["content_width"]), double(layout["status"]["width"]));
  ASSERT_EQ(layout["markers"].size(), 1u);
  EXPECT_FALSE(layout["markers"][0]["edge"]);
  EXPECT_TRUE(layout["markers"][0]["label"]);
  EXPECT_FALSE(layout["markers"][0]["label_covers_model"]);
  // The default colours tell ridges from valleys.
  const photic::Scene scene = photic::loadScene(path("scene.json"));
  EXPECT_NE(scene.lineType(photic::LineType::Ridge).visible.color, scene.lineType(photic::LineType::Valley).visible.color);

  // A script's layout check fails, naming the problem, when the status bar cannot fit (a 200 px window).
  const Outcome narrow = gui("expect-layout\n", "--size 200x300");
  EXPECT_EQ(narrow.code, 1);
  EXPECT_NE(narrow.err.find("layout: "), std::string::npos) << narrow.err;
}

// A light whose projection leaves the view (here: under the side panel)
// shows as an edge indicator inside the view, and dragging it brings the
// light back under the pointer.
TEST_F(Gui, OffViewLightIsAnEdgeIndicatorThatDrags) {
  REQUIRE_XVFB();
  const std::string script = "tool light\nclick 50% 45%\ntool orbit\nzoom 6\npan-drag 70% 50% 2% 50%\n"
                             "expect-layout\nexpect-marker 1 edge\nsave " + path("off.json") + "\n"
                             "drag-light 1 60% 50%\nexpect-marker 1 inside\nexpect-layout\nsave " + path("on.json") + "\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto stats = nlohmann::json::parse(readFile(path("stats.json")));
  const auto after = stats["layout"]["markers"];
  std::printf("dragged: %s\n", after.dump().c_str());
  ASSERT_EQ(after.size(), 1u);
  EXPECT_FALSE(after[0]["edge"]);
  EXPECT_NEAR(double(after[0]["x"]), 0.6 * double(stats["view"]["width"]), 2.0);
  EXPECT_NEAR(double(after[0]["y"]), 0.5 * double(stats["view"]["height"]), 2.0);
  const auto p0 = photic::loadScene(path("off.json")).lights.auxiliary.at(0).position;
  const auto p1 = photic::loadScene(path("on.json")).lights.auxiliary.at(0).position;
  EXPECT_GT(photic::norm(p1 - p0), 1e-6);

}

}  // namespace

// Strokes come from the worker a moment after the clean lines: the view then
// shows them, matches photic-render's export of its size, restyles without a
// new run, undoes (and redoes from the kept strokes), and a cancelled run
// leaves the clean lines.
TEST_F(Gui, StrokesPanelRunsOnTheWorkerAndMatchesTheExport) {
  REQUIRE_XVFB();
  // Samples 4 px apart: half the default's, so the sanitizer build runs it quickly.
  const std::string script = "shading lambert\n"
                             "view 30 15\n"
                             "strokes spacing 4\n"
                             "strokes on\n"
                             "wait-strokes\n"
                             "expect-strokes some\n"
                             "save " + path("strokes.json") + "\n"
                             "screenshot " + path("shot.png") + "\n"
                             "strokes colour on\n"
                             "wait-strokes\n"
                             "expect-strokes some\n"
                             "undo\n"
                             "undo\n"
                             "wait-strokes\n"
                             "expect-strokes none\n"
                             // Back on: the kept strokes are shown again at once.
                             "strokes on\n"
                             "wait-strokes\n"
                             "expect-strokes some\n"
                             // A new sigma needs a new run; cancelled, the clean lines stay.
                             "strokes sigma 12\n"
                             "cancel-strokes\n"
                             "wait-strokes\n"
                             "expect-strokes none\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")), "assets/meshes/bunny.obj");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto view = nlohmann::json::parse(readFile(path("stats.json")))["view"];
  const int x = view["x"], y = view["y"], w = view["width"], h = view["height"];
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("strokes.json")) + " --size " + std::to_string(w) +
                            "x" + std::to_string(h) + " -o " + quote(path("export.png")) + " -o " +
                            quote(path("export.svg")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  EXPECT_NE(readFile(path("export.svg")).find("strokes K="), std::string::npos);
  const photic::RasterImage shot = photic::readPng(path("shot.png"));
  const photic::RasterImage exported = photic::readPng(path("export.png"));
  const auto [differing, covered] = compareViewWithExport(shot, x, y, exported, 200);
  std::printf("view %dx%d: %d inked pixels in the export, %d differ from the view\n", w, h, covered, differing);
  EXPECT_GT(covered, w * h / 100);
  EXPECT_LT(differing, w * h / 50) << differing << " of " << w * h << " pixels differ";
}

// The Style panel's edits reach the view from the worker: ink bodies first,
// then a pencil drawing with its media layer, each one undoable; the saved
// scene renders the same bodies from photic-render.
TEST_F(Gui, StylePanelDrawsBodiesAndMediaAndMatchesTheExport) {
  REQUIRE_XVFB();
  const std::string script = "shading lambert\n"
                             "view 30 15\n"
                             "style on\n"
                             "wait-strokes\n"
                             "expect-bodies some\n"
                             "save " + path("ink.json") + "\n"
                             "screenshot " + path("ink.png") + "\n"
                             "style width 4\n"
                             "wait-strokes\n"
                             "expect-bodies some\n"
                             "style medium pencil\n"
                             "style grade 6B\n"
                             "wait-strokes\n"
                             "expect-bodies some media\n"
                             "screenshot " + path("pencil.png") + "\n"
                             "undo\n"
                             "undo\n"
                             "undo\n"
                             "undo\n"
                             "wait-strokes\n"
                             "expect-bodies none\n"
                             "redo\n"
                             "wait-strokes\n"
                             "expect-bodies some\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")), "assets/meshes/spot.obj");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto view = nlohmann::json::parse(readFile(path("stats.json")))["view"];
  const int x = view["x"], y = view["y"], w = view["width"], h = view["height"];
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("ink.json")) + " --size " + std::to_string(w) +
                            "x" + std::to_string(h) + " -o " + quote(path("export.png")) + " -o " +
                            quote(path("export.svg")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  EXPECT_NE(readFile(path("export.svg")).find("fill-rule=\"nonzero\" stroke=\"none\" d=\"M "), std::string::npos);
  const photic::RasterImage shot = photic::readPng(path("ink.png"));
  const photic::RasterImage exported = photic::readPng(path("export.png"));
  const auto [differing, covered] = compareViewWithExport(shot, x, y, exported, 200);
  std::printf("style view %dx%d: %d inked pixels in the export, %d differ from the view\n", w, h, covered, differing);
  // The bodies themselves are in the view: where the export is ink-dark,
  // so is the view (the shading alone never is).
  int dark = 0, shown = 0;
  for (int j = 0; j < exported.height; ++j)
    for (int i = 0; i < exported.width; ++i)
      if (exported.rgba[(std::size_t(j) * exported.width + i) * 4] < 60) {
        ++dark;
        if (shot.rgba[(std::size_t(y + j) * shot.width + x + i) * 4] < 120) ++shown;
      }
  std::printf("%d ink-dark pixels in the export, %d of them dark in the view\n", dark, shown);
  EXPECT_GT(dark, 200);
  EXPECT_GT(shown, dark * 9 / 10);
  EXPECT_GT(covered, w * h / 200);
  EXPECT_LT(differing, w * h / 50) << differing << " of " << w * h << " pixels differ";
}

// The dialog's export runs on its worker while the window goes on drawing:
// what it writes is the synchronous export's bytes (photic-render's), and a
// cancelled one leaves no file, not even a temporary one.
TEST_F(Gui, BackgroundExportWritesTheSameFileAndACancelledOneWritesNothing) {
  REQUIRE_XVFB();
  const std::string script = "view 30 15\n"
                             "style on\n"
                             "export-size 512x512\n"
                             "export " + path("sync.png") + "\n"
                             "export-in-background " + path("worker.png") + "\n"
                             "wait-export\n"
                             // Seconds of work (strokes, a pencil at 3000²): still running two frames on.
                             "export-size 3000x3000\n"
                             "strokes on\n"
                             "style medium pencil\n"
                             "export-in-background " + path("cancelled.png") + "\n"
                             "expect-error export-in-background " + path("second.png") + "\n"
                             "cancel-export\n"
                             "wait-export cancelled\n"
                             "expect-error wait-export\n";
  const Outcome o = gui(script);
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  ASSERT_TRUE(fs::exists(path("worker.png")));
  EXPECT_TRUE(readFile(path("worker.png")) == readFile(path("sync.png"))) << "the worker's export differs";
  EXPECT_FALSE(fs::exists(path("second.png")));
  EXPECT_FALSE(fs::exists(path("cancelled.png")));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find("cancelled"), std::string::npos) << entry.path();
}

// The brush cursor: with the style on, a ring of the bodies' base width (at
// the view's scale) round the resting pointer, and nothing else changes.
TEST_F(Gui, BrushCursorIsARingOfTheBaseWidthAtThePointer) {
  REQUIRE_XVFB();
  const double width = 24;  // px at 1024: large enough to measure the ring
  const std::string script = "style on\n"
                             "style width " + std::to_string(width) + "\n"
                             "wait-strokes\n"
                             "hover 40% 50%\n"
                             "frames 3\n"
                             "screenshot " + path("with.png") + "\n"
                             "hover off\n"
                             "frames 3\n"
                             "screenshot " + path("without.png") + "\n"
                             "expect-error hover 1\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const auto view = nlohmann::json::parse(readFile(path("stats.json")))["view"];
  const double x = view["x"], y = view["y"], w = view["width"], h = view["height"];
  const double cx = x + 0.4 * w, cy = y + 0.5 * h;
  const double radius = width * w / 1024 / 2;  // the view's scale is 1 under Xvfb
  const photic::RasterImage with = photic::readPng(path("with.png")), without = photic::readPng(path("without.png"));
  ASSERT_EQ(with.width, without.width);
  int changed = 0, outsideRing = 0, nearInner = 0, nearOuter = 0;
  // The view only: the status bar's frame times change from frame to frame.
  for (int j = int(y); j < int(y + h); ++j)
    for (int i = int(x); i < int(x + w); ++i) {
      const std::size_t k = (std::size_t(j) * with.width + i) * 4;
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(with.rgba[k + c]) - int(without.rgba[k + c])));
      if (d <= 24) continue;
      ++changed;
      const double r = std::hypot(i + 0.5 - cx, j + 0.5 - cy);
      if (r < radius - 2 || r > radius + 5) ++outsideRing;
      if (std::abs(r - radius) < 1.5) ++nearInner;
      if (std::abs(r - radius - 3) < 1.5) ++nearOuter;
    }
  std::printf("brush ring radius %.1f px: %d pixels changed, %d outside the ring\n", radius, changed, outsideRing);
  EXPECT_GT(nearInner, int(2 * radius));  // the dark circle, most of the way round
  EXPECT_GT(nearOuter, int(2 * radius));  // the light halo outside it
  EXPECT_EQ(outsideRing, 0);
}

// Shading from an example in the view: a preview at a reduced size first,
// the full view size on demand, and that full size is what an export of the
// view's size draws (the same B, lines and analogy); undo takes it away.
TEST_F(Gui, ExampleShadingPreviewThenFullSizeMatchesTheExport) {
  REQUIRE_XVFB();
  const std::string script = "shading lambert\n"
                             "view 30 15\n"
                             "example hatching-pencil\n"
                             "wait-strokes\n"
                             "expect-example preview\n"
                             "screenshot " + path("preview.png") + "\n"
                             "example-full\n"
                             "wait-strokes\n"
                             "expect-example full\n"
                             "save " + path("example.json") + "\n"
                             "screenshot " + path("full.png") + "\n"
                             "expect-error example " + path("missing.png") + "\n"
                             "undo\n"
                             "wait-strokes\n"
                             "expect-example none\n";
  const Outcome o = gui(script, "--stats " + quote(path("stats.json")));
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const photic::Scene saved = photic::loadScene(path("example.json"));
  EXPECT_NE(saved.shading.example.style.find("hatching-pencil-style.png"), std::string::npos);
  const auto view = nlohmann::json::parse(readFile(path("stats.json")))["view"];
  const int x = view["x"], y = view["y"], w = view["width"], h = view["height"];
  const Outcome cli = shell(quote(renderBinary()) + " " + quote(path("example.json")) + " --size " + std::to_string(w) +
                            "x" + std::to_string(h) + " -o " + quote(path("export.png")));
  ASSERT_EQ(cli.code, 0) << cli.err;
  const photic::RasterImage shot = photic::readPng(path("full.png")), preview = photic::readPng(path("preview.png"));
  const photic::RasterImage exported = photic::readPng(path("export.png"));
  const auto [differing, covered] = compareViewWithExport(shot, x, y, exported, 200);
  const auto previewDiff = compareViewWithExport(preview, x, y, exported, 200);
  std::printf("example view %dx%d: full size %d pixels differ from the export, preview %d\n", w, h, differing,
              previewDiff.differing);
  EXPECT_GT(covered, w * h / 100);
  EXPECT_LT(differing, w * h / 200) << differing << " of " << w * h << " pixels differ";
  EXPECT_GT(previewDiff.differing, differing);  // the preview is a smaller, upscaled synthesis
}
