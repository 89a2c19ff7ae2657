#include "photic/scene/light_design.h"

#include <cmath>
#include <stdexcept>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "photic/visibility/visibility.h"

namespace photic {

std::string toString(LightGoal goal) { return goal == LightGoal::AddDetail ? "add-detail" : "remove-lines"; }

LightGoal lightGoalFromString(const std::string& s) {
  if (s == "add-detail") return LightGoal::AddDetail;
  if (s == "remove-lines") return LightGoal::RemoveLines;
  throw ParameterError("unknown light goal '" + s + "' (expected add-detail or remove-lines)");
}

DesignView designViewOf(RenderSession& session, const Scene& scene) {
  session.prepare(scene);
  const LoadedMesh& mesh = session.mesh();
  DesignView view;
  view.camera = resolveCamera(scene.camera, mesh.transform);
  view.lights = resolveLights(scene.lights, mesh.mesh, mesh.transform);
  const LineTypeSettings& pel = scene.lineType(LineType::Pel);
  view.pel.threshold = pel.threshold;
  view.pel.trim = pel.trim;
  view.visibility = scene.visibility;
  view.width = scene.output.width;
  view.height = scene.output.height;
  view.occlusion = &session.occlusion();
  return view;
}

std::vector<char> regionFaces(const Geometry& geometry, const std::vector<int>& region) {
  std::vector<char> in(geometry.vertexCount(), 0);
  for (int v : region) in.at(std::size_t(v)) = 1;
  const auto& faces = geometry.mesh().faces;
  std::vector<char> out(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f) out[f] = in[faces[f][0]] && in[faces[f][1]] && in[faces[f][2]];
  return out;
}

namespace {
bool onFace(const LineVertex& v, const std::vector<char>& faces) {
  return v.face >= 0 && std::size_t(v.face) < faces.size() && faces[v.face];
}

// The maximal runs of segments of `lines` that lie on marked faces, as open
// polylines (strength kept): visibility then costs only the region's lines.
std::vector<Polyline> cropToFaces(const std::vector<Polyline>& lines, const std::vector<char>& faces) {
  std::vector<Polyline> out;
  for (const Polyline& l : lines) {
    const auto& v = l.vertices;
    const std::size_t segments = v.size() < 2 ? 0 : (l.closed ? v.size() : v.size() - 1);
    Polyline piece;
    piece.strength = l.strength;
    auto flush = [&] {
      if (piece.vertices.size() >= 2) out.push_back(piece);
      piece.vertices.clear();
    };
    for (std::size_t i = 0; i < segments; ++i) {
      if (!onFace(v[i], faces)) {
        flush();
        continue;
      }
      if (piece.vertices.empty()) piece.vertices.push_back(v[i]);
      piece.vertices.push_back(v[(i + 1) % v.size()]);
    }
    flush();
  }
  return out;
}
}  // namespace

double regionLineLength(const std::vector<Polyline>& lines, const std::vector<char>& faces) {
  return totalLength(cropToFaces(lines, faces));
}

namespace {
// The judge of the second stage: the real extraction and visibility of the
// scene's PELs with the light added, measured on the region's faces.
struct LineJudge {
  const Geometry& geometry;
  const DesignView& view;
  std::vector<char> faces;
  LineWorkspace workspace;

  double operator()(const AuxiliaryLight* extra) {
    LightRig rig = view.lights;
    if (extra) rig.auxiliary.push_back(*extra);
    LineSet set = extractLines(LineType::Pel, geometry, prepareLights(geometry, rig), view.camera, view.pel, &workspace);
    set.lines = cropToFaces(set.lines, faces);
    const VisibleLines split =
        splitByVisibility(set, *view.occlusion, view.camera, geometry.meanEdgeLength(), view.visibility);
    // The length on screen, as the user sees the lines (foreshortened).
    const Projector projector(view.camera, view.width, view.height);
    double total = 0;
    for (const Polyline& l : split.visible) {
      const auto& v = l.vertices;
      for (std::size_t i = 1; i < v.size(); ++i)
        total += norm(projector.toPixel(v[i].position) - projector.toPixel(v[i - 1].position));
    }
    return total;
  }
};
}  // namespace

double visibleRegionLength(const Geometry& geometry, const DesignView& view, const std::vector<int>& region,
                           const AuxiliaryLight* extra, PelWorkspace* workspace) {
  if (!view.occlusion) throw std::logic_error("visibleRegionLength: the view has no occlusion tester");
  LineJudge judge{geometry, view, regionFaces(geometry, region), {}};
  if (workspace) std::swap(judge.workspace.pel, *workspace);
  const double length = judge(extra);
  if (workspace) std::swap(judge.workspace.pel, *workspace);
  return length;
}

DesignedLight designLight(const Geometry& geometry, const MeshTransform& transform, const std::vector<int>& region,
                          AuxiliaryLight::Type type, LightGoal goal, const DesignView& view,
                          const OptimizeProgress& progress, const std::atomic<bool>* cancel,
                          const DesignOptions& options) {
  if (!view.occlusion) throw std::logic_error("designLight: the view has no occlusion tester");
  const double scale = goal == LightGoal::AddDetail ? options.addDetailIntensity : options.removeLinesIntensity;
  if (!(std::isfinite(scale) && scale > 0)) throw ParameterError("light design: intensity multiples must be positive");
  // The first stage gets most of the progress bar: it makes ~1,000
  // evaluations of E, the second one extraction per judged light.
  constexpr double kFirst = 0.6;
  const OptimalLightProblem problem(geometry, region, type, goal, options.search);
  const OptimalLightResult r = problem.solve([&](double f) { if (progress) progress(kFirst * f); }, cancel);
  DesignedLight out;
  out.evaluations = r.evaluations;
  out.cancelled = r.cancelled;
  AuxiliaryLight chosen = r.light;
  if (!r.cancelled && options.judgeByLines) {
    // The energy's ranked lights, and the light from where the main light
    // shines: a directional one there is the headlight itself on the region,
    // so at another intensity it strengthens or weakens exactly the lines
    // the user already sees (spot and point lights only approximate it).
    std::vector<AuxiliaryLight> candidates;
    for (const LightCandidate& c : r.candidates) candidates.push_back(c.light);
    const Vec3 mainFrom = view.lights.main == MainLight::Headlight ? -view.camera.forward()
                                                                   : view.camera.toViewer(problem.centroid());
    candidates.push_back(problem.lightFrom(mainFrom));
    LineJudge judge{geometry, view, regionFaces(geometry, problem.region()), {}};
    out.lengthBefore = judge(nullptr);
    const double sign = goal == LightGoal::AddDetail ? 1.0 : -1.0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (cancel && cancel->load()) {
        out.cancelled = true;
        break;
      }
      AuxiliaryLight light = candidates[i];
      light.intensity *= scale;
      const double length = judge(&light);
      if (out.judged++ == 0 || sign * length > sign * out.lengthAfter) {
        out.lengthAfter = length;
        chosen = light;
      }
      if (progress) progress(kFirst + (1 - kFirst) * double(i + 1) / double(candidates.size()));
    }
  }
  out.energy = problem.energy(chosen);

  SceneLight& l = out.light;
  l.type = type;
  l.position = transform.toModel(chosen.position);
  // Directions are unchanged by the uniform normalisation. A spot keeps the
  // zero direction ("toward the region") and cutoff 0 ("cover the region"):
  // exactly what the solver evaluated, and still right if the region is edited.
  l.direction = type == AuxiliaryLight::Type::Directional ? chosen.direction : Vec3{0, 0, 0};
  l.intensity = chosen.intensity;
  l.kc = chosen.kc;
  l.kl = chosen.kl;
  l.kq = chosen.kq;
  l.cutoffDegrees = 0;
  l.region = VertexRegion(chosen.region.begin(), chosen.region.end());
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
