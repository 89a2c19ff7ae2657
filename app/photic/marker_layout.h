// Where the light markers and their name labels go in the view: a marker
// whose light projects outside the view becomes an edge indicator (still
// grabbed and dragged like a marker), and a label takes the first place
// around its marker that covers neither the model nor another label.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "gizmos.h"

namespace photic::gui {

// Whether any pixel of the model lies in the rectangle [lo, hi) of the view
// (viewport pixels); the viewport answers from the depth buffer it just drew.
using CoversModel = std::function<bool(Vec2 lo, Vec2 hi)>;

// Space kept between an edge indicator and the view's border (viewport pixels).
inline constexpr double kMarkerEdgeInset = 24;  // room for the disc and its arrow

// Where light `marker` is drawn and grabbed (viewport pixels): its
// projection when it lies in the view, otherwise the point on the view's
// border (inset by kMarkerEdgeInset) toward it, with `edge` set. False when
// the light is behind the eye (it has no place in the picture).
bool markerPixel(const Projector& projector, const LightMarker& marker, Vec2& pixel, bool& edge);

inline constexpr double kLabelPadPixels = 3;  // around a label's text, inside its box

struct MarkerPlacement {
  int index = -1;   // the light
  Vec2 pixel;       // the disc's centre (viewport pixels)
  bool edge = false;
  Vec2 toward;      // for an edge indicator: the unit direction to the light's projection
  bool label = false;          // the name is drawn
  Vec2 labelLo, labelHi;       // its box (viewport pixels)
  bool labelCoversModel = false;
  bool labelForced = false;    // no place around the disc was free: shown anyway (selected or hovered)
  std::string text;
};

// Places every marker in front of the eye and its label. A label that
// cannot avoid the model is shown only for the selected or hovered light.
// `selected` and `hovered` are light indices (-1 = none); `textSize`
// measures a label in viewport pixels.
std::vector<MarkerPlacement> placeMarkers(const Document& document, const ViewState& view,
                                          const std::vector<LightMarker>& markers, const CoversModel& coversModel,
                                          int selected, int hovered,
                                          const std::function<Vec2(const std::string&)>& textSize);

}  // namespace photic::gui
