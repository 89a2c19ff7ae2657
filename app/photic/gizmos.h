// Where each auxiliary light and its region are, for drawing the light
// markers and tints and for dragging a light in the view.
#pragma once
#include <vector>

#include "app_state.h"

namespace photic::gui {

struct LightMarker {
  int index = -1;       // into lights.auxiliary
  bool enabled = true;
  AuxiliaryLight::Type type = AuxiliaryLight::Type::Spot;
  Vec3 position;        // working space: the light, or for a directional light a point up-light of the region
  Vec3 centroid;        // working space: area-weighted centroid of the region
  std::vector<int> region;
};

// One marker per light whose region resolves (disabled lights included).
std::vector<LightMarker> lightMarkers(const Document& document);

// How close (viewport pixels) a press must be to a marker to grab it.
inline constexpr double kMarkerPickPixels = 10;

// The marker nearest to `pixel` within `radiusPixels` (viewport pixels), or -1.
int markerAt(const Document& document, const ViewState& view, const std::vector<LightMarker>& markers, Vec2 pixel,
             double radiusPixels);

// Moves a light in the view plane through its current position so that it
// lands under `pixel`: one command per drag (mergeKey). Spot lights turn to
// keep aiming at their region; a directional light changes its direction.
void dragLightTo(AppState& state, int index, Vec2 pixel, const std::string& mergeKey);

// A distinct colour per light (display values), shared by tints and markers.
Vec3 lightColor(int index);

}  // namespace photic::gui
