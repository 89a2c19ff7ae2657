#include "photic/scene/light_design.h"

#include "photic/core/error.h"

namespace photic {

std::string toString(LightGoal goal) { return goal == LightGoal::AddDetail ? "add-detail" : "remove-lines"; }

LightGoal lightGoalFromString(const std::string& s) {
  if (s == "add-detail") return LightGoal::AddDetail;
  if (s == "remove-lines") return LightGoal::RemoveLines;
  throw ParameterError("unknown light goal '" + s + "' (expected add-detail or remove-lines)");
}

DesignedLight designLight(const Geometry& geometry, const MeshTransform& transform, const std::vector<int>& region,
                          AuxiliaryLight::Type type, LightGoal goal, const OptimizeProgress& progress,
                          const std::atomic<bool>* cancel, const OptimizeOptions& options) {
  const OptimalLightResult r = optimizeLight(geometry, region, type, goal, options, progress, cancel);
  DesignedLight out;
  out.energy = r.energy;
  out.evaluations = r.evaluations;
  out.cancelled = r.cancelled;
  SceneLight& l = out.light;
  l.type = type;
  l.position = transform.toModel(r.light.position);
  // Directions are unchanged by the uniform normalisation. A spot keeps the
  // zero direction ("toward the region") and cutoff 0 ("cover the region"):
  // exactly what the solver evaluated, and still right if the region is edited.
  l.direction = type == AuxiliaryLight::Type::Directional ? r.light.direction : Vec3{0, 0, 0};
  l.intensity = options.intensity;
  l.kc = options.kc;
  l.kl = options.kl;
  l.kq = options.kq;
  l.cutoffDegrees = 0;
  l.region = VertexRegion(r.light.region.begin(), r.light.region.end());
  return out;
}

std::vector<int> regionVertices(RenderSession& session, const Scene& scene, const LightRegion& region) {
  session.prepare(scene);
  SceneLights one;
  SceneLight probe;
  probe.region = region;
  one.auxiliary.push_back(probe);
  const LightRig rig = resolveLights(one, session.mesh().mesh, session.mesh().transform);
  return rig.auxiliary.front().region;
}

}  // namespace photic
