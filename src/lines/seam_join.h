// Internal to src/lines: joining the pieces of geometry-image lines that
// stop at chart seams (SPEC §1.6: each patch is processed on its own). A
// line crossing a seam is found in both charts, each piece cut within a
// cell of the seam, so the two pieces' ends face each other across a gap
// below a texel or two. Joined before strengths are taken, a line keeps its
// whole length against the threshold, as the mesh PELs' lines do.
#pragma once
#include <vector>

#include "photic/lines/LineSet.h"

namespace photic::detail {

// Joins, closest pairs first, two open lines of different charts (chart[i]
// of lines[i]) whose ends lie within `reach` of each other and head toward
// each other (their end tangents within 60° of opposite). A chain of joins
// that comes round to its start becomes one closed line. Returns the number
// of joins.
std::size_t joinAtSeams(std::vector<Polyline>& lines, const std::vector<int>& chart, double reach);

}  // namespace photic::detail
