// Evaluating the light model at the vertices (SPEC 1.2), with the region
// bookkeeping that lets each vertex be differentiated with ONE function.
#pragma once
#include <vector>

#include "photic/core/Camera.h"
#include "photic/lighting/lights.h"

namespace photic {

class Geometry;

// The view-independent part of a LightRig bound to one mesh: region labels,
// area-weighted centroids, resolved spot axes and cut-offs, and for every
// auxiliary light the vertices where its function must be known so that the
// derivative chain f → ∇f → ∇|∇f| → ∇D_w|∇f| is evaluated with that function
// alone on the region and on every edge leaving it.
struct PreparedLights {
  LightRig rig;                  // with spot axes / cut-offs resolved
  std::vector<int> vertexRegion;  // -1: main light; otherwise index into rig.auxiliary
  std::vector<Vec3> regionCentroid;
  // domain[L][d]: vertices within d rings of region L (d = 0..4), sorted.
  // f is needed on ring 4, |∇f| on ring 3, D_w|∇f| on ring 2, D_wD_w|∇f| on ring 1
  // (ring 1 covers both ends of every edge that touches the region).
  std::vector<std::vector<std::vector<int>>> domain;
};

// Throws ParameterError for a region with an out-of-range vertex index or an
// empty region, or a light with non-finite parameters.
PreparedLights prepareLights(const Geometry& geometry, const LightRig& rig);

// Region that owns an edge (a, b): the higher of the two labels, so an
// auxiliary region takes priority over the main light and a later light over
// an earlier one (SPEC 1.2: one function per edge, a fixed priority).
inline int edgeRegion(const PreparedLights& lights, int a, int b) {
  const int ra = lights.vertexRegion[a], rb = lights.vertexRegion[b];
  return ra > rb ? ra : rb;
}

// Unclamped diffuse term of the main light, I = k (n · l), at vertex positions
// `p` with normals `n`, written to f[v] for every v.
void mainIllumination(const Camera& camera, MainLight kind, double intensity,
                      const std::vector<Vec3>& p, const std::vector<Vec3>& n, std::vector<double>& f);

// Unclamped diffuse term of one auxiliary light at vertex v (spot cut-off
// applied as 0 outside the cone).
double auxiliaryIllumination(const AuxiliaryLight& light, Vec3 p, Vec3 n);

}  // namespace photic
