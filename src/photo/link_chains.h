// Internal to src/photo: the edge pixels of a Canny map linked into chains
// (docs/photo.md, "Linking"). Pure pixel topology, no OpenCV.
#pragma once
#include <cstdint>
#include <vector>

namespace photic::detail {

// Lengths in pixels of this image (already scaled from the 1024 px width).
struct LinkParameters {
  int minChainPixels = 16;   // shorter chains dropped, shorter spurs cut
  int tangentPixels = 8;     // how far along a branch its direction is measured
  double maxTurnDegrees = 50;
  bool linkGaps = true;
  double gapPixels = 4;
};

// A chain of pixels, each the index y · width + x of the map.
struct PixelChain {
  std::vector<int> pixels;
  bool closed = false;
};

// The chains of the pixels with edge[y · width + x] != 0 (docs/photo.md,
// "Linking"). The pixels form the m-adjacency graph of pixel_graph.h
// (staircase corners cleared, with linkGaps single missing pixels after
// free ends filled). Pixels with more than two neighbours are junctions;
// touching junctions, and junctions joined by a branch of at most four
// pixels, are one junction. Branches run between junctions and free ends;
// spurs (a junction to a free end) shorter than minChainPixels are cut,
// shortest first, never leaving a junction fewer than two branches. At a
// junction the two branches with the smallest turning angle continue each
// other while it is at most maxTurnDegrees, then the next pair (a junction
// left with two branches always joins them). With linkGaps, free chain ends
// at most gapPixels apart are then joined, closest first, when each points
// at the other within maxTurnDegrees (both ends of one chain: it closes).
// Loops come out with closed = true, the first pixel not repeated. Chains
// of fewer than minChainPixels pixels are dropped. Canonical form and
// order: an open chain runs from its end first in raster order, a closed
// one starts at its pixel first in raster order and goes on to the earlier
// of that pixel's two neighbours in the chain; chains are sorted
// lexicographically by their pixels. Deterministic (sequential).
std::vector<PixelChain> linkEdgePixels(const std::vector<std::uint8_t>& edge, int width, int height,
                                       const LinkParameters& params);

}  // namespace photic::detail
