// The 3D view: the shaded mesh with OpenGL, the pipeline's drawing on top
// (cairo-rasterised from the very Drawing an export writes, so the view is
// what the files will show), region tints and light markers.
#pragma once
#include <cstdint>
#include <string>

#include "app_state.h"
#include "gizmos.h"
#include "marker_layout.h"

struct ImDrawList;

namespace photic::gui {

// A rectangle in window coordinates (top-left origin), and its size in
// framebuffer pixels (the two differ on high-DPI screens).
struct ViewRect {
  double x = 0, y = 0, width = 0, height = 0;  // window coordinates
  double scale = 1;                            // framebuffer pixels per window unit
};

class ViewportRenderer {
 public:
  ViewportRenderer() = default;
  ViewportRenderer(const ViewportRenderer&) = delete;
  ViewportRenderer& operator=(const ViewportRenderer&) = delete;
  ~ViewportRenderer();

  // Compiles the shaders; false with a message if the GL driver refuses them.
  bool init(std::string& error);
  // GL pass: the view's background and the shaded mesh inside `rect`.
  // The tools give the selection's tint (and the selected light's).
  void drawScene(const Document& document, const ViewState& view, const Tools& tools, const ViewRect& rect,
                 int framebufferHeight);
  // GL pass: the drawing of view.render on top (uploaded when it is new).
  void drawLines(const ViewState& view, const ViewRect& rect, int framebufferHeight);
  // ImGui pass (background draw list, under the panels): light markers (kept
  // in the view, marker_layout.h) with their labels, and the brush cursor.
  // `hoverPixel` is the pointer in viewport pixels, or negative when it is
  // outside. Returns where the markers went.
  // Call it after drawScene: a label keeps off the pixels the model's
  // depth was written to in the framebuffer (`framebufferHeight` tall).
  std::vector<MarkerPlacement> drawOverlay(const Document& document, const ViewState& view, const Tools& tools,
                                           const ViewRect& rect, int framebufferHeight, ImDrawList* list,
                                           Vec2 hoverPixel);
  double uploadMs() const { return uploadMs_; }  // the last overlay texture upload

 private:
  void uploadMesh(const Document& document, const ViewState& view);
  void uploadTint(const Document& document, const ViewState& view, const Tools& tools);
  void uploadLines(const ViewState& view);
  // The lights' markers and regions, recomputed only when a region may have changed.
  const std::vector<LightMarker>& markers(const Document& document, const ViewState& view);

  // programs_[1] has EYE_LIGHT defined (the eye-point main light under
  // perspective); programs_[0] the cheaper directional-light variant.
  unsigned programs_[2] = {0, 0};
  unsigned overlayProgram_ = 0, overlayVao_ = 0;
  unsigned vao_ = 0, positions_ = 0, normals_ = 0, tints_ = 0, indices_ = 0, lineTexture_ = 0;
  int indexCount_ = 0;
  bool closed_ = false;  // no boundary edge: back faces are never seen from outside
  std::size_t vertexCount_ = 0;
  std::uint64_t meshKey_ = ~0ull, linesKey_ = ~0ull, markersKey_ = ~0ull, markersMesh_ = ~0ull;
  std::uint64_t tintKey_ = ~0ull, tintSelectionKey_ = ~0ull;  // ViewState::regionRevision, Tools::selectionRevision
  std::vector<LightMarker> markers_;
  bool smoothKey_ = false;
  double radiusKey_ = -1;
  int textureX_ = 0, textureY_ = 0, textureWidth_ = 0, textureHeight_ = 0;  // the overlay's place in the view
  double uploadMs_ = 0;
};

}  // namespace photic::gui
