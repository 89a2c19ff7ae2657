// Buffers the per-frame line stages reuse from frame to frame, so that a
// steady stream of frames allocates and clears nothing large (fresh memory is
// costly: every page must be faulted in and zeroed; docs/performance.md,
// issue 8). One per caller that extracts frame after frame (a render session,
// a benchmark loop), used by one extraction at a time.
#pragma once
#include "photic/core/scratch.h"
#include "photic/lines/pel.h"

namespace photic {

struct LineWorkspace {
  PelWorkspace pel;
  // Smooth contours and suggestive contours and highlights: their per-vertex
  // fields, edge crossings and tracer. Opaque (src/lines/zero_set_buffers.h).
  struct Buffers;
  Scratch<Buffers> buffers;
};

}  // namespace photic
