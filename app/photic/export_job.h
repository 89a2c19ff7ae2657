// A full-size export on a worker thread (docs/gui.md, "Export"): the window
// keeps drawing and shows the export's progress in the status bar, with a
// cancel button. The worker renders the saved scene (a JSON round trip of the
// current one, exportScene) with a RenderSession of its own, so the view's
// session stays the UI thread's; its stages are kept between exports, so a
// second export of an unchanged model skips the mesh and the geometry. A
// cancelled export writes nothing; the writers go through a temporary file,
// so a file is never half written.
#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "background_job.h"
#include "photic/scene/pipeline.h"

namespace photic::gui {

struct ExportOutcome {
  std::string path;
  std::string error;  // "" when written or cancelled
  bool cancelled = false;
  double seconds = 0;
};

class ExportJob {
 public:
  enum class Stage { Rendering, Writing };

  ExportJob();
  ~ExportJob();
  ExportJob(const ExportJob&) = delete;
  ExportJob& operator=(const ExportJob&) = delete;

  // Starts rendering `scene` (as exportScene gives it) into `path` (.png,
  // .svg or .pdf: checked here, before the worker starts). Throws
  // ParameterError for another extension or while an export runs.
  void start(Scene scene, std::string path);
  bool running() const { return job_.running(); }
  // Started and not yet collected.
  bool pending() const { return job_.pending(); }
  // 0…1: the strokes stage's and the example shading's share of the render
  // (when they are on; never decreasing), then the writing.
  double progress() const { return job_.progress(); }
  Stage stage() const { return stage_.load(); }
  const std::string& path() const { return path_; }
  void cancel() { job_.cancel(); }
  std::optional<ExportOutcome> poll() { return job_.poll(); }

 private:
  std::shared_ptr<RenderSession> session_;
  std::string path_;
  std::atomic<Stage> stage_{Stage::Rendering};
  BackgroundJob<ExportOutcome> job_;  // last: stopped before the members its worker reads go
};

}  // namespace photic::gui
