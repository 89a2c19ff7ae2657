// Photic Extremum Lines (SPEC 1.1, 1.4): points where the variation of
// illumination along its own gradient direction is a maximum,
//   D_w |∇f| = 0  and  D_w D_w |∇f| < 0,   w = ∇f / |∇f|.
#pragma once
#include <vector>

#include "photic/core/Camera.h"
#include "photic/core/scratch.h"
#include "photic/lighting/illumination.h"
#include "photic/lines/LineSet.h"
#include "photic/lines/strength.h"

namespace photic {

class Geometry;

struct PelParameters {
  StrengthThreshold threshold{StrengthThreshold::Mode::Absolute, 0.0};
  // Vertices with |∇f| below this (1/length, working space) have no defined
  // w and take part in no crossing.
  double minGradient = 1e-9;
};

// The derivative chain of one illumination function, per vertex.
struct PelFields {
  std::vector<double> f;    // illumination
  std::vector<double> g;    // |∇f|
  std::vector<double> wu, ww;  // w = ∇f/|∇f| in the vertex frame (0 where undefined)
  std::vector<double> h;    // D_w |∇f|
  std::vector<double> k;    // D_w D_w |∇f|
};

// Buffers reused from frame to frame (no allocation in steady state), and
// the last frame's timings. The buffers are opaque (src/lines/pel.cpp); they
// are made on first use, and the workspace moves, never copies.
struct PelWorkspace {
  // Milliseconds spent in each step of the last frame (for --stats and profiling).
  struct Timings {
    double illumination = 0, derivatives = 0, crossings = 0, tracing = 0;
  } timings;

  struct Buffers;  // defined in src/lines/pel.cpp
  Scratch<Buffers> buffers;
};

// One frame: evaluates f for the main light everywhere and for each auxiliary
// light on its domain, runs the derivative chain, finds kept zero crossings of
// h per edge with the function of the edge's region (edgeRegion), traces,
// measures strength and applies the threshold. `workspace` may be null.
LineSet photicExtremumLines(const Geometry& geometry, const PreparedLights& lights, const Camera& camera,
                            const PelParameters& params, PelWorkspace* workspace = nullptr);

// The derivative chain for an arbitrary per-vertex function f (already in
// fields.f), evaluated on every vertex. Exposed for tests and for other line
// types built on the same operator.
void pelDerivativeChain(const Geometry& geometry, PelFields& fields, double minGradient);

}  // namespace photic
