// "Add light": the optimal light of SPEC 1.3 for a region, designed on a
// worker thread so the window keeps drawing; the UI shows the progress and
// can cancel. The result is a model-space SceneLight that the main thread
// commits through the history (the worker never touches the AppState).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_job.h"

#include "photic/lighting/optimal_light.h"
#include "photic/scene/light_design.h"
#include "photic/scene/pipeline.h"

namespace photic::gui {

class LightTool {
 public:
  struct Outcome {
    std::optional<SceneLight> light;  // set on success
    std::string error;                // set on failure
    bool cancelled = false;
    AuxiliaryLight::Type type = AuxiliaryLight::Type::Spot;
    LightGoal goal = LightGoal::AddDetail;
  };

  LightTool() = default;
  LightTool(const LightTool&) = delete;
  LightTool& operator=(const LightTool&) = delete;
  ~LightTool();

  // Starts one optimisation; the session is kept alive (and must not change
  // its mesh or geometry) until the worker is done. Throws std::logic_error
  // when one is already running.
  // `view` (designViewOf) is read by the worker: the lines it judges.
  void start(std::shared_ptr<RenderSession> session, std::vector<int> region, AuxiliaryLight::Type type,
             LightGoal goal, DesignView view);
  bool running() const { return job_.running(); }
  // A run was started and its outcome has not been collected by poll() yet.
  bool pending() const { return job_.pending(); }
  double progress() const { return job_.progress(); }
  // Asks the worker to stop; its outcome is then reported as cancelled.
  void cancel() { job_.cancel(); }
  // The outcome of a finished run, once (joins the worker). Empty while it runs.
  std::optional<Outcome> poll();
  // Cancels and waits: before the session's mesh or geometry may change.
  void stop();

 private:
  BackgroundJob<Outcome> job_;
  std::shared_ptr<RenderSession> session_;
};

}  // namespace photic::gui
