// Designing an auxiliary light for a region in the scene's terms (SPEC 1.3):
// the optimal-light solver (lighting/optimal_light.h) runs in working space;
// this maps its result into a model-space SceneLight that the scene file, the
// CLI and the GUI store. Thread use: the solver reads only the Geometry
// (whose caches are thread-safe), so a GUI runs it on a worker thread while
// it keeps drawing — as long as the Geometry outlives the call.
#pragma once
#include <atomic>
#include <string>
#include <vector>

#include "photic/lighting/optimal_light.h"
#include "photic/mesh/TriMesh.h"
#include "photic/scene/Scene.h"
#include "photic/scene/pipeline.h"

namespace photic {

std::string toString(LightGoal goal);               // "add-detail", "remove-lines"
LightGoal lightGoalFromString(const std::string& s);  // throws ParameterError

struct DesignedLight {
  SceneLight light;  // model space; region = the given vertices; cutoff 0 (= cover the region)
  double energy = 0;
  int evaluations = 0;
  bool cancelled = false;  // the light is then the best found so far
};

// `region`: vertex ids of the geometry's (cleaned) mesh. Throws
// ParameterError from the solver (empty region, ...).
DesignedLight designLight(const Geometry& geometry, const MeshTransform& transform, const std::vector<int>& region,
                          AuxiliaryLight::Type type, LightGoal goal, const OptimizeProgress& progress = {},
                          const std::atomic<bool>* cancel = nullptr, const OptimizeOptions& options = {});

// The vertices a scene light's region selects in the session's mesh (a
// sphere resolved as the pipeline resolves it). Throws ParameterError for a
// region that holds no vertex.
std::vector<int> regionVertices(RenderSession& session, const Scene& scene, const LightRegion& region);

}  // namespace photic
