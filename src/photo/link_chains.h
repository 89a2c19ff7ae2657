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

// The chains of the pixels with edge[y · width + x] != 0. Pixels are linked
// by m-adjacency (4-neighbours, and diagonal neighbours only where no
// 4-neighbour of both is an edge pixel), so a staircase of a thin edge is one
// path, not a row of three-way junctions. Pixels with more than two such
// neighbours are junctions; touching junctions form one junction; chains
// run between junctions and free ends, spurs shorter than minChainPixels are
// cut (never below two branches at a junction), the two branches with the
// smallest turn continue each other through a junction while the turn is at
// most maxTurnDegrees (a junction left with two branches always joins them),
// and with linkGaps free ends are joined across gaps (gapPixels, turn of
// each end towards the other at most maxTurnDegrees; closest pairs first).
// Closed loops come out with closed = true, the first pixel not repeated.
// Chains of fewer than minChainPixels pixels are dropped. Canonical form
// and order: an open chain runs from its end first in raster order, a
// closed one starts at its pixel first in raster order and goes on to the
// earlier of that pixel's two neighbours in the chain; chains are sorted
// lexicographically by their pixels. Deterministic (sequential).
std::vector<PixelChain> linkEdgePixels(const std::vector<std::uint8_t>& edge, int width, int height,
                                       const LinkParameters& params);

}  // namespace photic::detail
