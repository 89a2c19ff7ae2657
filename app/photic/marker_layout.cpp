#include "marker_layout.h"

#include <algorithm>
#include <cmath>

#include "camera_control.h"

namespace photic::gui {

namespace {

constexpr double kMarkerRadius = 9;  // the selected disc's radius (viewport pixels), for spacing
constexpr double kLabelGap = 6;      // between a disc and its label

bool overlaps(Vec2 aLo, Vec2 aHi, Vec2 bLo, Vec2 bHi) {
  return aLo.x < bHi.x && bLo.x < aHi.x && aLo.y < bHi.y && bLo.y < aHi.y;
}

}  // namespace

bool markerPixel(const Projector& projector, const LightMarker& marker, Vec2& pixel, bool& edge) {
  if (projector.depth(marker.position) <= 0) return false;
  const Vec2 p = projector.toPixel(marker.position);
  const double lo = kMarkerEdgeInset;
  const double hiX = std::max(lo, projector.width() - kMarkerEdgeInset);
  const double hiY = std::max(lo, projector.height() - kMarkerEdgeInset);
  edge = !(p.x >= lo && p.x <= hiX && p.y >= lo && p.y <= hiY);
  if (!edge) {
    pixel = p;
    return true;
  }
  // Along the line from the view's centre to the projection, up to the inset border.
  const Vec2 centre{projector.width() / 2.0, projector.height() / 2.0};
  const Vec2 d = p - centre;
  double t = 1;
  if (d.x != 0) t = std::min(t, ((d.x > 0 ? hiX : lo) - centre.x) / d.x);
  if (d.y != 0) t = std::min(t, ((d.y > 0 ? hiY : lo) - centre.y) / d.y);
  pixel = centre + d * std::max(0.0, t);
  return true;
}

std::vector<MarkerPlacement> placeMarkers(const Document& document, const ViewState& view,
                                          const std::vector<LightMarker>& markers, const CoversModel& coversModel,
                                          int selected, int hovered,
                                          const std::function<Vec2(const std::string&)>& textSize) {
  std::vector<MarkerPlacement> out;
  const Projector projector(workingCamera(document, view), view.viewport.width, view.viewport.height);
  const auto& lights = document.scene().lights.auxiliary;
  for (const LightMarker& m : markers) {
    MarkerPlacement p;
    p.index = m.index;
    if (!markerPixel(projector, m, p.pixel, p.edge)) continue;
    if (p.edge) {
      const Vec2 d = projector.toPixel(m.position) - p.pixel;
      p.toward = norm(d) > 0 ? d * (1 / norm(d)) : Vec2{1, 0};
    }
    const std::string& name = lights[m.index].name;
    p.text = name.empty() ? "light " + std::to_string(m.index + 1) : name;
    out.push_back(std::move(p));
  }

  // Labels, the selected light's first: the first box around its disc that
  // stays in the view and covers neither the model nor a disc or label placed so far.
  std::vector<std::pair<Vec2, Vec2>> taken;
  for (const auto& p : out) {
    const Vec2 r{kMarkerRadius + 4, kMarkerRadius + 4};
    taken.push_back({p.pixel - r, p.pixel + r});
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return out[i].index == selected; });
  const double W = view.viewport.width, H = view.viewport.height;
  for (std::size_t i : order) {
    MarkerPlacement& p = out[i];
    const Vec2 size = textSize(p.text) + Vec2{2 * kLabelPadPixels, 2 * kLabelPadPixels};
    // Right, left, above, below, then the diagonals, next to the disc and
    // then farther out (a leader line joins a label placed away from it).
    bool found = false, fallback = false;
    Vec2 bestLo;
    for (double g : {kMarkerRadius + kLabelGap, 40.0, 80.0, 140.0, 220.0}) {
      const Vec2 candidates[] = {{g, -size.y / 2},           {-g - size.x, -size.y / 2}, {-size.x / 2, -g - size.y},
                                 {-size.x / 2, g},           {g, -g - size.y},           {-g - size.x, -g - size.y},
                                 {g, g},                     {-g - size.x, g}};
      for (const Vec2& c : candidates) {
        const Vec2 lo = p.pixel + c, hi = lo + size;
        if (lo.x < 0 || lo.y < 0 || hi.x > W || hi.y > H) continue;
        bool free = true;
        for (std::size_t k = 0; k < taken.size() && free; ++k)
          if (k != i && overlaps(lo, hi, taken[k].first, taken[k].second)) free = false;
        if (!fallback) bestLo = lo, fallback = true;  // next to the disc, for a label that must show
        if (free && !coversModel(lo, hi)) {
          bestLo = lo;
          found = true;
          break;
        }
      }
      if (found) break;
    }
    const bool wanted = p.index == selected || p.index == hovered;
    if (!fallback || (!found && !wanted)) continue;
    p.label = true;
    p.labelLo = bestLo;
    p.labelHi = bestLo + size;
    p.labelCoversModel = coversModel(p.labelLo, p.labelHi);
    p.labelForced = !found;
    taken.push_back({p.labelLo, p.labelHi});
  }
  return out;
}

}  // namespace photic::gui
