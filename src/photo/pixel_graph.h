// Internal to src/photo: the m-adjacency graph of a Canny edge map's pixels,
// after its staircase corners are cleared and (optionally) one-pixel gaps
// after free ends are filled (docs/photo.md, "Linking").
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace photic::detail {

// Ids follow raster order; neighbours are m-adjacent: 4-neighbours, and
// diagonal neighbours only where no 4-neighbour of both is an edge pixel,
// so a thin edge is a path and its pixels of degree > 2 are junctions.
struct PixelGraph {
  int width = 0;
  std::vector<int> pixel;  // id → y · width + x
  std::vector<int> start;  // id's neighbours: neighbour[start[id] .. start[id + 1])
  std::vector<int> neighbour;
  int size() const { return int(pixel.size()); }
  int degree(int id) const { return start[std::size_t(id) + 1] - start[std::size_t(id)]; }
  std::span<const int> neighbours(int id) const {
    return {neighbour.data() + start[std::size_t(id)], std::size_t(degree(id))};
  }
  double x(int id) const { return pixel[std::size_t(id)] % width; }
  double y(int id) const { return pixel[std::size_t(id)] / width; }
};

// The graph of the pixels with edge[y · width + x] != 0, staircase corners
// cleared; with bridgeGaps, single missing pixels after free ends filled.
// Sequential, raster order: deterministic.
PixelGraph buildGraph(const std::vector<std::uint8_t>& edge, int width, int height, bool bridgeGaps);

}  // namespace photic::detail
