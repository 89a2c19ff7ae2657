// The optimal auxiliary light (SPEC 1.3): contrast energy of a region and its
// constrained multi-start + Nelder–Mead optimisation. docs/optimal-light.md.
#include "photic/lighting/optimal_light.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "../core/parallel.h"
#include "photic/core/error.h"
#include "photic/geometry/Geometry.h"
#include "photic/lighting/illumination.h"
#include "nelder_mead.h"

namespace photic {

namespace detail {
// What E needs of a region: the region (sorted, unique), its 1-ring closure
// (the columns of its gradient-operator rows) with positions and normals, and
// per region vertex i its operator row renumbered onto closure indices,
// rowStart[i] .. rowStart[i+1], and its area A_i.
struct RegionStencil {
  std::vector<int> region;
  std::vector<Vec3> closurePosition, closureNormal;
  std::vector<int> rowStart, column;
  std::vector<double> coefficient;  // (cu, cw) interleaved, as VertexGradientOperator
  std::vector<double> area;
  // Σ_i A_i |∇f_i|² for f = the light on the closure; `f` is scratch.
  double energy(const AuxiliaryLight& light, std::vector<double>& f) const;
};
}  // namespace detail

namespace {
constexpr double kDegree = M_PI / 180.0;
using detail::Coords;
using detail::kNaN;
using detail::NelderMead;
using detail::Reporter;
using detail::Simplex;

[[noreturn]] void fail(const std::string& what) { throw ParameterError("optimal light: " + what); }

// Sorted, duplicate-free, range-checked copy of a region.
std::vector<int> cleanRegion(std::vector<int> region, std::size_t vertexCount) {
  if (region.empty()) fail("the region contains no vertex");
  for (int v : region)
    if (v < 0 || std::size_t(v) >= vertexCount)
      fail("region vertex " + std::to_string(v) + " is out of range (mesh has " + std::to_string(vertexCount) +
           " vertices)");
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  return region;
}

// The region's rows of the per-vertex gradient operator (SPEC 1.4), with
// columns renumbered onto the region's 1-ring closure, so that one evaluation
// of E touches ~|S̄| vertices instead of the whole mesh.
detail::RegionStencil buildStencil(const Geometry& geometry, std::vector<int> region) {
  detail::RegionStencil s;
  s.region = cleanRegion(std::move(region), geometry.vertexCount());
  const auto& op = geometry.vertexGradient();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& A = geometry.vertexAreas();
  std::vector<int> closure;
  for (int v : s.region)
    for (int k = op.rowStart[v]; k < op.rowStart[v + 1]; ++k) closure.push_back(op.column[k]);
  std::sort(closure.begin(), closure.end());
  closure.erase(std::unique(closure.begin(), closure.end()), closure.end());
  for (int v : closure) {
    s.closurePosition.push_back(P[v]);
    s.closureNormal.push_back(N[v]);
  }
  s.rowStart.push_back(0);
  for (int v : s.region) {
    // Same entry order as the full operator, so ∇f matches it bit for bit.
    for (int k = op.rowStart[v]; k < op.rowStart[v + 1]; ++k) {
      s.column.push_back(int(std::lower_bound(closure.begin(), closure.end(), op.column[k]) - closure.begin()));
      s.coefficient.push_back(op.coefficient[2 * k]);
      s.coefficient.push_back(op.coefficient[2 * k + 1]);
    }
    s.rowStart.push_back(int(s.column.size()));
    s.area.push_back(A[v]);
  }
  return s;
}

void checkLightConstants(double intensity, double kc, double kl, double kq) {
  if (!std::isfinite(intensity) || !std::isfinite(kc) || !std::isfinite(kl) || !std::isfinite(kq))
    fail("light parameters must be finite numbers");
  if (kc < 0 || kl < 0 || kq < 0 || kc + kl + kq <= 0) fail("attenuation factors must be >= 0 and not all 0");
}

Vec3 areaCentroid(const Geometry& geometry, const std::vector<int>& region, double* totalArea) {
  const auto& P = geometry.mesh().positions;
  const auto& A = geometry.vertexAreas();
  Vec3 c;
  double total = 0;
  for (int v : region) {
    c += A[v] * P[v];
    total += A[v];
  }
  if (totalArea) *totalArea = total;
  return total > 0 ? c / total : P[region.front()];  // as prepareLights
}

}  // namespace

namespace detail {
double RegionStencil::energy(const AuxiliaryLight& light, std::vector<double>& f) const {
  f.resize(closurePosition.size());
  for (std::size_t j = 0; j < f.size(); ++j) f[j] = auxiliaryIllumination(light, closurePosition[j], closureNormal[j]);
  double E = 0;
  for (std::size_t i = 0; i < area.size(); ++i) {
    double gu = 0, gw = 0;
    for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) {
      gu += coefficient[2 * k] * f[column[k]];
      gw += coefficient[2 * k + 1] * f[column[k]];
    }
    E += area[i] * (gu * gu + gw * gw);
  }
  return E;
}
}  // namespace detail

double contrastEnergy(const Geometry& geometry, const AuxiliaryLight& light, const std::vector<int>& region) {
  if (!isFinite(light.position) || !isFinite(light.direction) || !std::isfinite(light.cutoffDegrees))
    fail("light parameters must be finite numbers");
  checkLightConstants(light.intensity, light.kc, light.kl, light.kq);
  const detail::RegionStencil stencil = buildStencil(geometry, region);
  AuxiliaryLight l = light;
  // Resolve the axis as prepareLights does (SPEC 1.2).
  if (l.type == AuxiliaryLight::Type::Directional) {
    if (squaredNorm(l.direction) == 0) fail("a directional light needs a non-zero direction");
    l.direction = normalized(l.direction);
  } else if (l.type == AuxiliaryLight::Type::Spot) {
    if (squaredNorm(l.direction) == 0) l.direction = areaCentroid(geometry, stencil.region, nullptr) - l.position;
    l.direction = normalized(l.direction);
  }
  std::vector<double> f;
  return stencil.energy(l, f);
}

OptimalLightProblem::OptimalLightProblem(const Geometry& geometry, std::vector<int> region, AuxiliaryLight::Type type,
                                         LightGoal goal, const OptimizeOptions& options)
    : geometry_(geometry), type_(type), goal_(goal), options_(options) {
  const OptimizeOptions& o = options;
  auto positive = [](double x) { return std::isfinite(x) && x > 0; };
  if (!positive(o.minDistance)) fail("minDistance must be a positive number");
  if (!std::isfinite(o.maxDistance) || o.maxDistance <= o.minDistance) fail("maxDistance must exceed minDistance");
  if (!std::isfinite(o.minDistanceBounding) || o.minDistanceBounding < 0)
    fail("minDistanceBounding must be a number >= 0");
  if (!std::isfinite(o.maxPolarDegrees) || o.maxPolarDegrees <= 0 || o.maxPolarDegrees >= 90)
    fail("maxPolarDegrees must lie in (0, 90) so that the light stays in front of the region");
  if (o.startDirections < 1 || o.startRadii < 1 || o.refinedStarts < 1)
    fail("startDirections, startRadii and refinedStarts must be at least 1");
  if (o.candidateCount < 1) fail("candidateCount must be at least 1");
  if (o.maxEvaluationsPerRun < 4) fail("maxEvaluationsPerRun must be at least 4 (one simplex)");
  if (!positive(o.valueTolerance) || !positive(o.angleTolerance)) fail("tolerances must be positive numbers");
  checkLightConstants(o.intensity, o.kc, o.kl, o.kq);

  stencil_ = std::make_shared<const detail::RegionStencil>(buildStencil(geometry, std::move(region)));
  double total = 0;
  centroid_ = areaCentroid(geometry, stencil_->region, &total);
  if (!(total > 0)) fail("the region has zero area");
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();
  const auto& A = geometry.vertexAreas();
  Vec3 n;
  for (int v : stencil_->region) {
    n += A[v] * N[v];
    regionRadius_ = std::max(regionRadius_, norm(P[v] - centroid_));
  }
  // A region whose normals cancel (a whole closed surface) has no front side.
  if (norm(n) <= 1e-6 * total) fail("the region's normals cancel out, so it has no front side");
  meanNormal_ = normalized(n);
  // The shell, scaled by the region (SPEC 1.3); the floor keeps a light for
  // a region of a few vertices off the surface's small-scale relief.
  rMin_ = std::max(o.minDistance * regionRadius_, o.minDistanceBounding * geometry.boundingRadius());
  if (!(rMin_ > 0)) fail("the region has radius 0; set minDistanceBounding > 0");
  rMax_ = rMin_ * o.maxDistance / o.minDistance;
  maxPolar_ = o.maxPolarDegrees * kDegree;
  // Fixed tangent axes: the coordinate axis least aligned with n̄, made orthogonal.
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(meanNormal_[i]) < std::abs(meanNormal_[axis])) axis = i;
  Vec3 e;
  e[axis] = 1;
  tangentU_ = normalized(cross(meanNormal_, e));
  tangentW_ = cross(meanNormal_, tangentU_);
}

const std::vector<int>& OptimalLightProblem::region() const { return stencil_->region; }

AuxiliaryLight OptimalLightProblem::lightAtTangent(double a, double b, double r) const {
  const double theta = std::hypot(a, b);
  const double s = theta > 0 ? std::sin(theta) / theta : 1.0;
  const Vec3 toward = normalized(std::cos(theta) * meanNormal_ + s * (a * tangentU_ + b * tangentW_));
  AuxiliaryLight light;
  light.type = type_;
  light.intensity = options_.intensity;
  light.kc = options_.kc;
  light.kl = options_.kl;
  light.kq = options_.kq;
  light.region = stencil_->region;
  if (type_ == AuxiliaryLight::Type::Directional) {
    light.direction = -toward;
    light.position = centroid_ + rMax_ * toward;
  } else {
    light.position = centroid_ + r * toward;
    if (type_ == AuxiliaryLight::Type::Spot) light.direction = normalized(centroid_ - light.position);
  }
  return light;
}

AuxiliaryLight OptimalLightProblem::lightAt(double theta, double phi, double r) const {
  return lightAtTangent(theta * std::cos(phi), theta * std::sin(phi), r);
}

AuxiliaryLight OptimalLightProblem::lightFrom(Vec3 toward) const {
  if (!isFinite(toward) || squaredNorm(toward) == 0) fail("a light direction must be a finite, non-zero vector");
  const Vec3 d = normalized(toward);
  const double theta = std::min(maxPolar_, std::acos(std::clamp(dot(d, meanNormal_), -1.0, 1.0)));
  // Azimuth in the tangent axes; a direction along ±n̄ has none (θ = 0 or, for
  // −n̄, any azimuth serves).
  const double phi = std::atan2(dot(d, tangentW_), dot(d, tangentU_));
  return withCutoff(lightAt(theta, phi, rMax_));
}

AuxiliaryLight OptimalLightProblem::withCutoff(AuxiliaryLight light) const {
  if (type_ != AuxiliaryLight::Type::Spot) return light;
  // The automatic cut-off of prepareLights (SPEC 1.2: the cone covers the
  // whole domain the PELs read), stated explicitly in every returned spot.
  LightRig rig;
  rig.auxiliary.push_back(std::move(light));
  return prepareLights(geometry_, rig).rig.auxiliary.front();
}

double OptimalLightProblem::energy(const AuxiliaryLight& light) const {
  std::vector<double> f;
  return stencil_->energy(light, f);
}

bool OptimalLightProblem::feasible(const AuxiliaryLight& light) const {
  constexpr double slack = 1e-9;
  auto inCap = [&](Vec3 d) {
    return std::acos(std::clamp(dot(normalized(d), meanNormal_), -1.0, 1.0)) <= maxPolar_ + slack;
  };
  if (light.type != type_) return false;
  if (type_ == AuxiliaryLight::Type::Directional) return inCap(-light.direction);
  const Vec3 d = light.position - centroid_;
  const double r = norm(d);
  if (r < rMin_ * (1 - slack) || r > rMax_ * (1 + slack) || !inCap(d) || dot(d, meanNormal_) <= 0) return false;
  return type_ != AuxiliaryLight::Type::Spot || dot(normalized(light.direction), -d / r) > 1 - slack;
}

OptimalLightResult OptimalLightProblem::solve(const OptimizeProgress& progress, const std::atomic<bool>* cancel) const {
  const OptimizeOptions& o = options_;
  const bool directional = type_ == AuxiliaryLight::Type::Directional;
  const int dims = directional ? 2 : 3;
  // Everything minimises sign·E.
  const double sign = goal_ == LightGoal::AddDetail ? -1.0 : 1.0;
  // Coordinates (a, b, s): (a, b) = θ (cos φ, sin φ) — the spherical angles
  // held as a point of the tangent disc |(a, b)| ≤ θ_max, so n̄ itself (a
  // likely optimum for RemoveLines) is no coordinate singularity — and
  // s = ln r, so distance steps are relative, like the angle steps.
  const double sMin = std::log(rMin_), sMax = std::log(rMax_);
  auto project = [&](Coords& x) {
    const double theta = std::hypot(x[0], x[1]);
    if (theta > maxPolar_) {
      x[0] *= maxPolar_ / theta;
      x[1] *= maxPolar_ / theta;
    }
    x[2] = directional ? 0.5 * (sMin + sMax) : std::clamp(x[2], sMin, sMax);
  };
  auto light = [&](const Coords& x) { return lightAtTangent(x[0], x[1], std::exp(x[2])); };

  // Multi-start lattice: Fibonacci points, equal-area on the cap, × radii.
  const int nDir = o.startDirections, nRad = directional ? 1 : o.startRadii;
  const double cosMax = std::cos(maxPolar_);
  const double golden = M_PI * (3 - std::sqrt(5.0));
  std::vector<Simplex> starts(std::size_t(nDir) * nRad);
  for (int i = 0; i < nDir; ++i)
    for (int k = 0; k < nRad; ++k) {
      const double theta = std::acos(1 - (i + 0.5) / nDir * (1 - cosMax)), phi = i * golden;
      Simplex& s = starts[std::size_t(i) * nRad + k];
      s.x = {theta * std::cos(phi), theta * std::sin(phi),
             nRad == 1 ? 0.5 * (sMin + sMax) : sMin + (sMax - sMin) * k / (nRad - 1)};
      project(s.x);
    }
  // Angular spacing of the lattice: sets the first simplex and how far apart
  // the refined starts must be.
  const double spacing = std::sqrt(2 * M_PI * (1 - cosMax) / nDir);
  const int refined = std::min<int>(o.refinedStarts, int(starts.size()));
  Reporter reporter(progress, double(starts.size()) + double(refined) * o.maxEvaluationsPerRun);
  std::atomic<bool> refused{false};  // an evaluation was skipped for `cancel`
  auto objective = [&](const Coords& x, double& f, std::vector<double>& scratch) {
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      refused.store(true, std::memory_order_relaxed);
      return false;
    }
    f = sign * stencil_->energy(light(x), scratch);
    reporter.add(1);
    return true;
  };

  // Evaluate every start; each evaluation is serial, so values do not depend
  // on how the starts are spread over threads.
  detail::parallelFor(starts.size(), 4, [&](std::size_t i) {
    std::vector<double> scratch;
    double f;
    if (objective(starts[i].x, f, scratch)) starts[i].f = f;
  });
  int evaluations = 0;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < starts.size(); ++i)
    if (!std::isnan(starts[i].f)) {
      order.push_back(i);
      ++evaluations;
    }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return starts[a].f < starts[b].f; });
  // The best starts whose directions are at least two lattice steps apart
  // (distinct basins), topped up with the next best if too few are.
  std::vector<std::size_t> chosen;
  auto direction = [&](std::size_t i) { return normalized(light(starts[i].x).position - centroid_); };
  auto angle = [](Vec3 a, Vec3 b) { return std::acos(std::clamp(dot(a, b), -1.0, 1.0)); };
  for (std::size_t i : order) {
    if (int(chosen.size()) == refined) break;
    bool apart = true;
    for (std::size_t j : chosen) apart = apart && angle(direction(i), direction(j)) >= 2 * spacing;
    if (apart) chosen.push_back(i);
  }
  for (std::size_t i : order)
    if (int(chosen.size()) < refined && std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);

  // Refine each chosen start. A converged run is restarted from its best
  // point with smaller steps while that still improves: NM can converge
  // falsely on a simplex flattened against the shell's faces.
  const Coords step{spacing, spacing, (sMax - sMin) / (2.0 * std::max(nRad - 1, 1))};
  std::vector<Simplex> refinedBest(chosen.size());
  std::vector<int> refinedEvaluations(chosen.size(), 0);
  detail::parallelFor(chosen.size(), 1, [&](std::size_t r) {
    std::vector<double> scratch;
    auto f = [&](const Coords& x, double& out) { return objective(x, out, scratch); };
    NelderMead<decltype(f), decltype(project)> nm{
        dims, f, project, o.maxEvaluationsPerRun, o.valueTolerance, o.angleTolerance};
    Simplex best = nm.run(starts[chosen[r]], step);
    Coords restartStep = step;
    for (int restart = 0; restart < 3 && !nm.stopped; ++restart) {
      for (double& s : restartStep) s *= 0.25;
      const Simplex again = nm.run(best, restartStep);
      const bool improved = again.f < best.f - o.valueTolerance * std::abs(best.f);
      if (again.f < best.f) best = again;
      if (!improved) break;
    }
    refinedBest[r] = best;
    refinedEvaluations[r] = nm.evaluations;
    reporter.add(o.maxEvaluationsPerRun - nm.evaluations);  // a run that converged early is done
  });

  OptimalLightResult result;
  Simplex best = order.empty() ? starts.front() : starts[order.front()];
  for (std::size_t r = 0; r < chosen.size(); ++r) {
    evaluations += refinedEvaluations[r];
    if (refinedBest[r].f < best.f) best = refinedBest[r];
  }
  auto finished = [&](const Coords& x) { return withCutoff(light(x)); };
  result.light = finished(best.x);
  result.energy = std::isnan(best.f) ? kNaN : sign * best.f;
  result.evaluations = evaluations;
  result.cancelled = refused.load();
  // Candidates for a judge that sees the lines (scene/light_design.h): the
  // local optima and the lattice starts ranked by E, each a lattice step in
  // direction or a quarter of the ln-range in distance away from every
  // better one, so they are different lights, not one basin.
  std::vector<Simplex> pool(refinedBest.begin(), refinedBest.end());
  for (std::size_t i : order) pool.push_back(starts[i]);
  std::stable_sort(pool.begin(), pool.end(), [](const Simplex& a, const Simplex& b) { return a.f < b.f; });
  pool.insert(pool.begin(), best);
  auto distinct = [&](const Simplex& a, const Simplex& b) {
    const Vec3 da = normalized(light(a.x).position - centroid_), db = normalized(light(b.x).position - centroid_);
    return angle(da, db) >= spacing || std::abs(a.x[2] - b.x[2]) >= 0.25 * (sMax - sMin) + 1e-12;
  };
  std::vector<const Simplex*> kept;
  for (const Simplex& c : pool) {
    if (int(kept.size()) == o.candidateCount) break;
    if (std::isnan(c.f)) continue;
    bool apart = true;
    for (const Simplex* k : kept) apart = apart && distinct(c, *k);
    if (!apart) continue;
    kept.push_back(&c);
    result.candidates.push_back({finished(c.x), sign * c.f});
  }
  if (!result.cancelled) reporter.finish();
  return result;
}

OptimalLightResult optimizeLight(const Geometry& geometry, const std::vector<int>& region, AuxiliaryLight::Type type,
                                 LightGoal goal, const OptimizeOptions& options, const OptimizeProgress& progress,
                                 const std::atomic<bool>* cancel) {
  return OptimalLightProblem(geometry, region, type, goal, options).solve(progress, cancel);
}

}  // namespace photic
