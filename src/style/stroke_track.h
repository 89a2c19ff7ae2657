// Internal: a stroke polyline with per-point channels (depth, strength,
// isophote distance, brightness, later the radius) and the arc-length
// operations the modifiers and the schemes share.
#pragma once
#include <vector>

#include "photic/core/vec.h"

namespace photic::detail {

struct Track {
  std::vector<Vec2> points;
  // Each channel empty (the attribute is missing) or one value per point.
  std::vector<std::vector<double>> channels;
  bool closed = false;
};

// s[0] = 0, s[i] = s[i-1] + |p_i - p_{i-1}|; a closed track has one entry
// more, s[n] = the loop's length (back to the first point).
std::vector<double> arcLengths(const std::vector<Vec2>& points, bool closed);

// The neighbours of point i at arc distance >= h along the track: `before`
// the nearest such point behind it, `after` ahead (wrapping round a closed
// track, at most half the loop; an open track's end point when none is that
// far). before == i or after == i at the ends of an open track.
struct Neighbours {
  int before, after;
};
Neighbours neighboursAt(const std::vector<double>& s, bool closed, int i, double h);

// The piece of an open track, or of a closed one read as a loop, between arc
// lengths a < b (closed: 0 <= a < loop length, b <= a + loop length; the
// piece may run over the first point): the end points interpolated, the
// vertices strictly between kept (those within 1e-9 px of an end dropped, so
// no two consecutive points coincide). The piece is open.
Track subTrack(const Track& track, const std::vector<double>& s, double a, double b);

// Splits every segment longer than `spacing` into ceil(length / spacing)
// equal parts, channels interpolated linearly; the vertices stay.
void subdivide(Track& track, double spacing);

// Drops non-finite points and points within 1e-9 px of the previous one (and
// a closed track's last point when it repeats the first), with their channel
// values; a non-finite channel value stays and reads as missing there.
void cleanTrack(Track& track);

}  // namespace photic::detail
