// The line stages' reusable workspaces are scratch only: a frame drawn with
// one (fresh, reused across other frames, moved, or moved from) equals the
// frame drawn without. And the tracer's result says what it applied.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <utility>

#include "photic/geometry/Geometry.h"
#include "photic/lines/contours.h"
#include "photic/lines/pel.h"
#include "photic/lines/suggestive.h"
#include "photic/lines/workspace.h"
#include "photic/lines/trace.h"
#include "support/analytic_meshes.h"
#include "support/cameras.h"

using namespace photic;

static_assert(!std::is_copy_constructible_v<PelWorkspace>, "two frames must not share scratch");
static_assert(std::is_nothrow_move_constructible_v<PelWorkspace> && std::is_nothrow_move_assignable_v<PelWorkspace>);
static_assert(!std::is_copy_constructible_v<LineWorkspace>);
static_assert(std::is_nothrow_move_constructible_v<LineWorkspace> && std::is_nothrow_move_assignable_v<LineWorkspace>);
static_assert(!std::is_copy_constructible_v<TraceWorkspace>);
static_assert(std::is_nothrow_move_constructible_v<TraceWorkspace>);

namespace {
double bump(double x, double y) { return 0.3 * std::exp(-3 * (x * x + y * y)) + 0.05 * std::sin(4 * x) * y; }

void expectSameLines(const LineSet& a, const LineSet& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.candidates, b.candidates);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    EXPECT_EQ(a.lines[i].strength, b.lines[i].strength);
    EXPECT_EQ(a.lines[i].closed, b.lines[i].closed);
    ASSERT_EQ(a.lines[i].vertices.size(), b.lines[i].vertices.size());
    for (std::size_t k = 0; k < a.lines[i].vertices.size(); ++k) {
      EXPECT_EQ(a.lines[i].vertices[k].position, b.lines[i].vertices[k].position);
      EXPECT_EQ(a.lines[i].vertices[k].face, b.lines[i].vertices[k].face);
    }
  }
}
}  // namespace

TEST(Workspaces, PelFramesWithAnyWorkspaceEqualFramesWithout) {
  Geometry G(photic::testing::heightField(60, 60, -1, 1, -1, 1, bump));
  AuxiliaryLight spot;
  spot.type = AuxiliaryLight::Type::Spot;
  spot.position = {0.2, 0.1, 1};
  for (std::size_t v = 0; v < G.vertexCount(); ++v)
    if (norm(G.mesh().positions[v] - Vec3{0.3, 0, 0}) < 0.4) spot.region.push_back(int(v));
  LightRig rig;
  rig.auxiliary.push_back(spot);
  const PreparedLights lit = prepareLights(G, rig), plain = prepareLights(G, LightRig{});
  PelParameters params;
  params.threshold = {StrengthThreshold::Mode::Percentile, 30};
  const Camera a = photic::testing::lookingAtOrigin(Camera::Projection::Perspective, {0.3, -0.4, 3});
  const Camera b = photic::testing::lookingAtOrigin(Camera::Projection::Orthographic, {-1, 0.5, 2});

  const LineSet litA = photicExtremumLines(G, lit, a, params), plainB = photicExtremumLines(G, plain, b, params);
  ASSERT_FALSE(litA.lines.empty());
  ASSERT_FALSE(plainB.lines.empty());
  PelWorkspace ws;
  // Frames with other lights (another number of functions) and cameras run in between.
  expectSameLines(photicExtremumLines(G, lit, a, params, &ws), litA);
  expectSameLines(photicExtremumLines(G, plain, b, params, &ws), plainB);
  PelWorkspace moved = std::move(ws);
  expectSameLines(photicExtremumLines(G, lit, a, params, &moved), litA);
  expectSameLines(photicExtremumLines(G, plain, b, params, &ws), plainB);  // moved from: starts afresh
  ws = std::move(moved);
  expectSameLines(photicExtremumLines(G, lit, a, params, &ws), litA);
  EXPECT_GE(ws.timings.tracing, 0.0);
}

// Contours and suggestive contours share one LineWorkspace's buffers, one
// extraction at a time, on meshes of different sizes in turn.
TEST(Workspaces, ZeroSetFramesWithASharedWorkspaceEqualFramesWithout) {
  Geometry small(photic::testing::heightField(30, 30, -1, 1, -1, 1, bump));
  Geometry large(photic::testing::heightField(70, 50, -1, 1, -1, 1, bump));
  const Camera a = photic::testing::lookingAtOrigin(Camera::Projection::Perspective, {0.8, -0.6, 1.5});
  const Camera b = photic::testing::lookingAtOrigin(Camera::Projection::Orthographic, {-1, 0.5, 1});
  SuggestiveParameters numeric;
  numeric.derivative = SuggestiveParameters::DerivativeEstimate::Numeric;
  LineWorkspace ws;
  for (int pass = 0; pass < 2; ++pass)
    for (const Geometry* G : {&large, &small}) {
      const LineSet c = smoothContours(*G, a), sc = suggestiveContours(*G, b), sh = suggestiveHighlights(*G, a, numeric);
      ASSERT_FALSE(sc.lines.empty());
      ASSERT_FALSE(sh.lines.empty());
      expectSameLines(smoothContours(*G, a, {}, &ws), c);
      expectSameLines(suggestiveContours(*G, b, {}, &ws), sc);
      expectSameLines(suggestiveHighlights(*G, a, numeric, &ws), sh);
    }
  LineWorkspace moved = std::move(ws);
  expectSameLines(suggestiveContours(small, b, {}, &moved), suggestiveContours(small, b));
}

TEST(Workspaces, TraceReportsCandidatesAndTheThresholdItApplied) {
  Geometry G(photic::testing::heightField(40, 40, -1, 1, -1, 1, bump));
  const auto& topo = G.topology();
  // The zero sets of x·y - 0.05 (two open hyperbola branches) and of a circle
  // inside them (a loop, the shortest line).
  EdgeCrossings x;
  for (std::size_t e = 0; e < topo.edgeCount(); ++e) {
    const Vec3 p = G.mesh().positions[topo.edgeVertices[e][0]], q = G.mesh().positions[topo.edgeVertices[e][1]];
    float t = zeroCrossing(p.x * p.y - 0.05, q.x * q.y - 0.05);
    if (t < 0) t = zeroCrossing(p.x * p.x + p.y * p.y - 0.02, q.x * q.x + q.y * q.y - 0.02);
    x.t.push_back(t);
    x.gradientMagnitude.push_back(t >= 0 ? 1.f : 0.f);
  }
  const TracedLines all = traceEdgeCrossings(G, x);
  EXPECT_EQ(all.appliedThreshold, 0.0);
  EXPECT_EQ(all.candidates, all.lines.size());
  ASSERT_GE(all.lines.size(), 3u);
  TraceWorkspace ws;
  const TracedLines cut = traceEdgeCrossings(G, x, StrengthThreshold{StrengthThreshold::Mode::Percentile, 50}, &ws);
  EXPECT_EQ(cut.candidates, all.candidates);
  EXPECT_GT(cut.appliedThreshold, 0.0);
  EXPECT_LT(cut.lines.size(), all.lines.size());
  for (const Polyline& l : cut.lines) EXPECT_GE(l.strength, cut.appliedThreshold);
  const LineSet set = lineSetOf(LineType::Isophote, traceEdgeCrossings(G, x, std::nullopt, &ws));
  EXPECT_EQ(set.type, LineType::Isophote);
  EXPECT_EQ(set.candidates, all.candidates);
  EXPECT_EQ(set.lines.size(), all.lines.size());
}
