// Internal: the thickness schemes applied to one track (thickness.h gives
// the formulas), shared by strokeBodies (stroke_bodies.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "photic/style/thickness.h"
#include "stroke_track.h"

namespace photic::detail {

// The channels of a Track in the style stage, in this order.
enum TrackChannel { kDepth = 0, kStrength, kIsophoteDistance, kBrightness, kTrackChannels };

// What the schemes read from the whole set of inputs, found once.
struct ThicknessFrame {
  double nearDepth = 0, farDepth = 0;
  double strengthReference = 0;  // <= 0: the strength scheme gives factor 1
};
ThicknessFrame thicknessFrame(const std::vector<ThicknessInput>& inputs, const ThicknessParameters& params,
                              const ThicknessContext& context);

// The radius at every point of the track (finite, >= scale · minRadius).
std::vector<double> trackRadii(const Track& track, std::uint64_t id, const ThicknessParameters& params,
                               const ThicknessContext& context, const ThicknessFrame& frame);

}  // namespace photic::detail
