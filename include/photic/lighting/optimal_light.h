// The optimal auxiliary light of SPEC 1.3: the light position (or, for a
// directional light, the direction) that maximises or minimises the contrast
// energy of a region S̄,
//
//   E = ∫∫_S̄ |∇f|² dA  ≈  Σ_{v∈S̄} A_v |∇f(v)|²,   f = I_aux of that light alone,
//
// with A_v the mixed Voronoi vertex area and ∇f the per-vertex gradient of
// SPEC 1.4 (Geometry::vertexGradient()). Everything is in the geometry's
// working space; the caller maps the light to model space. E is the smooth
// first stage: it also hands on a ranked set of distinct lights, which
// scene/light_design.h judges by the PELs they draw (this stage sees no
// lines). See docs/optimal-light.md for the constraints, the method and
// timings.
//
// Constraints (SPEC 1.3: without them the minimum runs away, E → 0 as the
// light recedes or goes behind the surface). With c the region's
// area-weighted centroid, n̄ its area-weighted mean normal, R the largest
// distance of a region vertex from c and B the bounding radius:
//   r_min ≤ |x − c| ≤ r_max,  r_min = max(minDistance·R, minDistanceBounding·B),
//                             r_max = r_min · maxDistance / minDistance;
//   angle(x − c, n̄) ≤ maxPolarDegrees < 90°, so (x − c)·n̄ > 0 (the front side).
// Spot lights point at c; their cut-off is the automatic one of prepareLights
// (covers the light's whole 4-ring domain), so no cut-off edge falls inside
// the region and E of a spot equals E of a point light at the same place.
// Directional lights: only the direction varies, over the same cap of the
// hemisphere around n̄ (the light arrives from the front: −direction in the cap).
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "photic/lighting/lights.h"

namespace photic {

class Geometry;

namespace detail {
struct RegionStencil;  // what E needs of a region; src/lighting/optimal_light.cpp
}  // namespace detail

enum class LightGoal {
  AddDetail,    // maximise E: the light brings out the region's shape
  RemoveLines,  // minimise E: the light flattens the region's shading
};

struct OptimizeOptions {
  // The shell (see above); minDistance > 1 keeps the light outside the ball
  // of radius R around c that holds every region vertex, so δ ≥ (minDistance − 1)R.
  double minDistance = 1.5;          // × R
  double maxDistance = 6.0;          // × R
  double minDistanceBounding = 0.1;  // × B: floor for tiny regions
  double maxPolarDegrees = 80;       // largest angle between x − c and n̄, in (0, 90)
  // Multi-start: a Fibonacci lattice of startDirections directions on the cap
  // × startRadii distances (geometric steps from r_min to r_max; directional
  // lights use one), all evaluated; Nelder–Mead then refines refinedStarts of
  // the best, mutually separated starts with at most maxEvaluationsPerRun
  // evaluations each.
  int startDirections = 64;
  int startRadii = 3;
  int refinedStarts = 4;
  int maxEvaluationsPerRun = 300;
  // How many distinct lights the result ranks in `candidates` (at most).
  int candidateCount = 16;
  // Nelder–Mead stops when the simplex's values agree to this relative
  // tolerance and its vertices to angleTolerance (radians; log-distance alike).
  double valueTolerance = 1e-7;
  double angleTolerance = 1e-4;
  // The light's own constants, kept as given: intensity k_aux I_aux and the
  // attenuation 1 / (kc + kl δ + kq δ²) (spot and point).
  double intensity = 1.0;
  double kc = 1.0, kl = 0.0, kq = 0.0;
};

// One light of the ranked set a second stage chooses from, with its E.
struct LightCandidate {
  AuxiliaryLight light;
  double energy = 0;
};

struct OptimalLightResult {
  // Working space. region = the input region, sorted and without duplicates.
  // Spot: direction = unit vector toward c, cutoffDegrees resolved as
  // prepareLights would. Directional: position = c + r_max·(−direction), only
  // so that a user interface has a place to draw it.
  AuxiliaryLight light;
  double energy = 0;       // E of `light` (NaN when cancelled before any evaluation)
  int evaluations = 0;     // of E, in all
  bool cancelled = false;  // then `light` is the best feasible light found so far
  // At most candidateCount distinct lights ranked by E, best first (the
  // first is `light`): the Nelder–Mead optima and the multi-start points,
  // each one lattice step in direction (or a quarter of the log-distance
  // range) away from every better one. Spots carry their resolved cut-off.
  std::vector<LightCandidate> candidates;
};

// Called with the fraction of the work done, in [0, 1], non-decreasing; the
// last call is 1 unless cancelled. It may be called from a worker thread, but
// never by two threads at once.
using OptimizeProgress = std::function<void(double fraction)>;

// E of one light over `region` (a vertex set: order and duplicates do not
// matter). The light is evaluated as given (auxiliaryIllumination, unclamped
// n·l, SPEC 1.2); a spot with a zero axis points at the region's centroid.
// f is evaluated on the region's 1-ring closure only, which is all its
// gradient reads. Throws ParameterError for an empty region, an out-of-range
// vertex or non-finite light parameters.
double contrastEnergy(const Geometry& geometry, const AuxiliaryLight& light, const std::vector<int>& region);

// One region, light type and goal, with everything an evaluation of E needs
// precomputed: the region's rows of the gradient operator renumbered onto its
// 1-ring closure, the closure's positions and normals, the shell.
// Keeps a reference to `geometry`, which must outlive it.
class OptimalLightProblem {
 public:
  // Throws ParameterError (one line) for an empty region, an out-of-range
  // vertex, a region of zero area or whose normals cancel out (no front
  // side), or bad options.
  OptimalLightProblem(const Geometry& geometry, std::vector<int> region, AuxiliaryLight::Type type, LightGoal goal,
                      const OptimizeOptions& options = {});

  const std::vector<int>& region() const;
  Vec3 centroid() const { return centroid_; }
  Vec3 meanNormal() const { return meanNormal_; }
  double regionRadius() const { return regionRadius_; }
  double minDistance() const { return rMin_; }
  double maxDistance() const { return rMax_; }
  double maxPolarAngle() const { return maxPolar_; }  // radians
  AuxiliaryLight::Type type() const { return type_; }
  LightGoal goal() const { return goal_; }

  // The light at shell coordinates: polar angle θ from n̄, azimuth φ about n̄
  // (from a fixed tangent axis), distance r from c (ignored by directional
  // lights). Not clamped: the caller keeps them feasible. Spot cut-off 0 (automatic).
  AuxiliaryLight lightAt(double theta, double phi, double r) const;
  // The feasible light nearest to shining from `toward` (seen from c): the
  // direction tilted back into the polar bound if needed, at distance r_max
  // (directional lights: travelling along −toward). Spots carry the
  // resolved cut-off, as solve()'s lights do. Throws ParameterError for a
  // zero or non-finite direction.
  AuxiliaryLight lightFrom(Vec3 toward) const;
  // E of a light over the region, the light taken exactly as given (contrastEnergy
  // also resolves a spot's zero axis and normalises directions).
  double energy(const AuxiliaryLight& light) const;
  // Whether a light satisfies the constraints (to a relative slack of 1e-9).
  bool feasible(const AuxiliaryLight& light) const;

  // Multi-start + Nelder–Mead (see docs/optimal-light.md). Bit-identical
  // results for any thread count unless cancelled. `cancel` is read before
  // every evaluation of E.
  OptimalLightResult solve(const OptimizeProgress& progress = {}, const std::atomic<bool>* cancel = nullptr) const;

 private:
  // The light whose direction from c is n̄ rotated by θ = |(a, b)| toward
  // a·u + b·w (the tangent axes), at distance r.
  AuxiliaryLight lightAtTangent(double a, double b, double r) const;
  // A spot with prepareLights' automatic cut-off; other lights unchanged.
  AuxiliaryLight withCutoff(AuxiliaryLight light) const;

  const Geometry& geometry_;
  std::shared_ptr<const detail::RegionStencil> stencil_;  // shared by copies: it never changes
  AuxiliaryLight::Type type_;
  LightGoal goal_;
  OptimizeOptions options_;
  Vec3 centroid_, meanNormal_, tangentU_, tangentW_;
  double regionRadius_ = 0, rMin_ = 0, rMax_ = 0, maxPolar_ = 0;
};

// OptimalLightProblem(geometry, region, type, goal, options).solve(progress, cancel).
OptimalLightResult optimizeLight(const Geometry& geometry, const std::vector<int>& region, AuxiliaryLight::Type type,
                                 LightGoal goal, const OptimizeOptions& options = {},
                                 const OptimizeProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace photic
