// The PEL light model (SPEC 1.2): evaluation and region bookkeeping.
#include "photic/lighting/illumination.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"

namespace photic {

namespace {
constexpr double kDegree = M_PI / 180.0;
// Extra cone angle beyond the farthest domain vertex, so that the spot's
// cut-off edge stays clear of every stencil that reads this light.
constexpr double kCutoffMarginDegrees = 5.0;
constexpr int kDomainRings = 4;

bool finite(double x) { return std::isfinite(x); }

void validate(const AuxiliaryLight& light, std::size_t index, std::size_t vertexCount) {
  const std::string name = "light " + std::to_string(index + 1);
  if (!isFinite(light.position) || !isFinite(light.direction) || !finite(light.intensity) || !finite(light.kc) ||
      !finite(light.kl) || !finite(light.kq) || !finite(light.cutoffDegrees))
    throw ParameterError(name + ": parameters must be finite numbers");
  if (light.kc < 0 || light.kl < 0 || light.kq < 0 || light.kc + light.kl + light.kq <= 0)
    throw ParameterError(name + ": attenuation factors must be >= 0 and not all 0");
  if (light.cutoffDegrees >= 180) throw ParameterError(name + ": spot cut-off must be below 180 degrees");
  if (light.type == AuxiliaryLight::Type::Directional && squaredNorm(light.direction) == 0)
    throw ParameterError(name + ": a directional light needs a non-zero direction");
  if (light.region.empty()) throw ParameterError(name + ": its region contains no vertex");
  for (int v : light.region)
    if (v < 0 || std::size_t(v) >= vertexCount)
      throw ParameterError(name + ": region vertex " + std::to_string(v) + " is out of range (mesh has " +
                           std::to_string(vertexCount) + " vertices)");
}

// Grows a sorted vertex set by one ring.
std::vector<int> dilate(const MeshTopology& topo, const std::vector<int>& set, std::vector<char>& member) {
  std::vector<int> out = set;
  for (int v : set)
    for (int k = topo.vertexNeighborStart[v]; k < topo.vertexNeighborStart[v + 1]; ++k) {
      const int n = topo.vertexNeighbors[k];
      if (!member[n]) {
        member[n] = 1;
        out.push_back(n);
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

PreparedLights prepareLights(const Geometry& geometry, const LightRig& rig) {
  const std::size_t V = geometry.vertexCount();
  if (!finite(rig.mainIntensity)) throw ParameterError("main light: intensity must be a finite number");
  for (std::size_t i = 0; i < rig.auxiliary.size(); ++i) validate(rig.auxiliary[i], i, V);

  PreparedLights out;
  out.rig = rig;
  out.vertexRegion.assign(V, -1);
  for (std::size_t L = 0; L < rig.auxiliary.size(); ++L)
    for (int v : rig.auxiliary[L].region) out.vertexRegion[v] = int(L);

  const auto& topo = geometry.topology();
  const auto& P = geometry.mesh().positions;
  const auto& area = geometry.vertexAreas();
  out.domain.resize(rig.auxiliary.size());
  out.regionCentroid.resize(rig.auxiliary.size());
  for (std::size_t L = 0; L < rig.auxiliary.size(); ++L) {
    std::vector<char> member(V, 0);
    std::vector<int> ring0;
    for (std::size_t v = 0; v < V; ++v)
      if (out.vertexRegion[v] == int(L)) {
        ring0.push_back(int(v));
        member[v] = 1;
      }
    out.domain[L].push_back(ring0);
    for (int d = 1; d <= kDomainRings; ++d) out.domain[L].push_back(dilate(topo, out.domain[L].back(), member));

    // Area-weighted centroid of the light's whole region (as the user chose it).
    Vec3 c;
    double total = 0;
    for (int v : rig.auxiliary[L].region) {
      c += area[v] * P[v];
      total += area[v];
    }
    out.regionCentroid[L] = total > 0 ? c / total : P[rig.auxiliary[L].region.front()];

    AuxiliaryLight& light = out.rig.auxiliary[L];
    if (light.type == AuxiliaryLight::Type::Directional) {
      light.direction = normalized(light.direction);
    } else if (light.type == AuxiliaryLight::Type::Spot) {
      if (squaredNorm(light.direction) == 0) light.direction = out.regionCentroid[L] - light.position;
      light.direction = normalized(light.direction);
      if (squaredNorm(light.direction) == 0)
        throw ParameterError("light " + std::to_string(L + 1) + ": spot sits on its region's centroid, no axis");
      if (light.cutoffDegrees <= 0) {
        double widest = 0;
        for (int v : out.domain[L].back()) {
          const Vec3 d = normalized(P[v] - light.position);
          widest = std::max(widest, std::acos(std::clamp(dot(d, light.direction), -1.0, 1.0)) / kDegree);
        }
        light.cutoffDegrees = std::min(179.0, widest + kCutoffMarginDegrees);
      }
    }
  }
  return out;
}

void mainIllumination(const Camera& camera, MainLight kind, double intensity, const std::vector<Vec3>& p,
                      const std::vector<Vec3>& n, std::vector<double>& f) {
  f.resize(p.size());
  const Vec3 headlight = -camera.forward();
  const bool eyePoint = kind == MainLight::EyePoint && camera.isPerspective();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, p.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      const Vec3 l = eyePoint ? normalized(camera.eye - p[v]) : headlight;
      f[v] = intensity * dot(n[v], l);  // unclamped: f must stay smooth (SPEC 1.2)
    }
  });
}

double auxiliaryIllumination(const AuxiliaryLight& light, Vec3 p, Vec3 n) {
  if (light.type == AuxiliaryLight::Type::Directional) return light.intensity * dot(n, -light.direction);
  const Vec3 d = light.position - p;
  const double delta = norm(d);
  if (!(delta > 0)) return 0;
  const Vec3 l = d / delta;
  if (light.type == AuxiliaryLight::Type::Spot && light.cutoffDegrees > 0 &&
      dot(-l, light.direction) < std::cos(light.cutoffDegrees * kDegree))
    return 0;
  return light.intensity / (light.kc + light.kl * delta + light.kq * delta * delta) * dot(n, l);
}

}  // namespace photic
