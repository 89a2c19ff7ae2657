#include "export_job.h"

#include <algorithm>
#include <chrono>
#include <functional>

#include "app_state.h"
#include "photic/core/error.h"

namespace photic::gui {

// The strokes stage and the example shading report their fractions; the
// render's other stages do not, so the bar moves through those and then
// jumps to the writing.
constexpr double kRenderShare = 0.9;

ExportJob::ExportJob() : session_(std::make_shared<RenderSession>()) {}
ExportJob::~ExportJob() { job_.stop(); }

void ExportJob::start(Scene scene, std::string path) {
  if (job_.pending()) throw ParameterError("an export of " + path_ + " is running: wait for it or cancel it");
  checkExportPath(path);
  path_ = path;
  stage_.store(Stage::Rendering);
  job_.start([this, scene = std::move(scene), path = std::move(path)] {
    const auto begin = std::chrono::steady_clock::now();
    ExportOutcome out;
    out.path = path;
    catchInto(out.error, [&] {
      // The strokes and then the example shading report 0 … 1 each: the bar
      // keeps the furthest, so it never runs backwards.
      const std::function<bool(double)> progress = [this](double f) {
        job_.setProgress(std::max(job_.progress(), kRenderShare * f));
        return !job_.cancelled();
      };
      const RenderResult result = session_->render(scene, &progress);
      if (job_.cancelled()) {
        out.cancelled = true;
        return;
      }
      stage_.store(Stage::Writing);
      job_.setProgress(kRenderShare);
      writeDrawing(result, scene, path);
      job_.setProgress(1);
    });
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return out;
  });
}

}  // namespace photic::gui
