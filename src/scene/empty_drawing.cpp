#include "photic/scene/empty_drawing.h"

#include <sstream>

#include "photic/core/Camera.h"

namespace photic {

namespace {

// Whether any vertex lies in front of the camera and inside the image.
bool modelInView(const Scene& scene, const LoadedMesh& mesh) {
  const Camera camera = resolveCamera(scene.camera, mesh.transform);
  const Projector projector(camera, scene.output.width, scene.output.height);
  for (const Vec3& p : mesh.mesh.positions) {
    if (camera.isPerspective() && projector.depth(p) <= 0) continue;
    const Vec2 q = projector.toPixel(p);
    if (q.x >= 0 && q.y >= 0 && q.x <= scene.output.width && q.y <= scene.output.height) return true;
  }
  return false;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::optional<std::string> emptyDrawingHint(const Scene& scene, const RenderResult& result, const LoadedMesh& mesh) {
  double drawn = 0;
  for (const LineTypeStats& s : result.lines)
    drawn += s.visibleLengthPixels + (scene.output.hiddenLines ? s.hiddenLengthPixels : 0);
  if (drawn > 0) return std::nullopt;
  const std::string empty = "the drawing is empty: ";
  if (result.lines.empty()) {
    if (scene.shading.enabled) return std::nullopt;
    return empty + "no line type is enabled; enable one, e.g. pel, contours or boundaries";
  }
  if (!modelInView(scene, mesh))
    return empty + "the model is outside the view (the camera looks away from it or is too close); "
                   "try the default orbit view";

  std::vector<std::string> kept, belowThreshold, names;
  std::vector<double> thresholds;
  for (const LineTypeStats& s : result.lines) {
    names.push_back(toString(s.type));
    if (s.polylines > 0) kept.push_back(toString(s.type));
    else if (s.candidates > 0) {
      std::ostringstream t;
      t << toString(s.type) << " (" << s.candidates << " candidates, threshold " << s.threshold << ")";
      belowThreshold.push_back(t.str());
    }
  }
  std::size_t hidden = 0, visible = 0;
  for (const LineTypeStats& s : result.lines) hidden += s.hiddenPieces, visible += s.visiblePieces;
  if (!kept.empty() && visible == 0 && hidden > 0 && !scene.output.hiddenLines)
    return empty + "every line of " + join(kept) + " is hidden behind the surface; show hidden lines or turn the view";
  if (!kept.empty())
    return empty + "the lines of " + join(kept) + " fall outside the image or its near plane; frame the model";
  if (!belowThreshold.empty())
    return empty + "every line falls below its strength threshold: " + join(belowThreshold) + "; lower the threshold";
  return empty + "no line of " + join(names) + " on this model from this view (a flat or featureless model?); "
                 "try boundaries, creases or another view";
}

}  // namespace photic
