#include "style_stage.h"

#include <chrono>

#include "timing.h"

#include "photic/core/error.h"
#include "photic/photo/photograph.h"
#include "photic/render/shading.h"

namespace photic {

std::vector<float> surfaceBrightness(const Geometry& geometry, const Camera& camera, int width, int height,
                                     MainLight main) {
  ShadingParameters p;
  p.style = ShadingStyle::Lambert;
  p.light = main;
  p.samplesPerAxis = 1;
  p.background = Background::Transparent;
  const ShadedRender render = renderShadedBuffers(geometry, camera, width, height, p);
  std::vector<float> out(std::size_t(width) * std::size_t(height));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = render.coverage[i] == 0 ? -1.0f : float(render.image.rgba[4 * i]) / 255.0f;
  return out;
}

namespace {

std::optional<RasterImage> paperTile(const SceneStyle& style) {
  if (style.paper.image.empty()) return std::nullopt;
  return readPhotograph(style.paper.image);  // PNG or JPEG, as --paper and the GUI's picker take
}

}  // namespace

StyleResult runStyle(const Frame& frame, const Scene& scene, const Geometry& geometry) {
  StyleResult out;
  Frame f = frame;
  if (scene.style.thickness.isophote.enabled) {
    out.brightness = std::make_shared<const std::vector<float>>(surfaceBrightness(
        geometry, frame.projector.camera(), frame.projector.width(), frame.projector.height(), scene.lights.main));
    f.brightness = out.brightness;
  }
  out.styled = std::make_shared<const StyledFrame>(styleFrame(f, scene));
  out.stats = out.styled->stats;
  if (hasMedia(*out.styled, scene)) {
    const std::optional<RasterImage> tile = paperTile(scene.style);
    out.media = std::make_shared<const MediaLayers>(
        renderMediaLayers(*out.styled, f, scene, tile ? &*tile : nullptr, &out.stats));
  }
  return out;
}

}  // namespace photic

namespace photic::detail {

void StyleStage::run(Frame& frame, const Scene& scene, const Geometry& geometry, const Camera& camera,
                     std::uint64_t geometryGeneration, RenderResult& result,
                     const std::function<void(const std::string&)>& cached) {
  const int width = scene.output.width, height = scene.output.height;
  if (scene.style.thickness.isophote.enabled) {
    const BrightnessKey key{geometryGeneration, scene.camera, scene.lights.main, width, height};
    if (brightnessKey_ == key) {
      cached("brightness");
    } else {
      result.addTiming("brightness", detail::timedMs([&] {
        brightness_ = std::make_shared<const std::vector<float>>(
            surfaceBrightness(geometry, camera, width, height, scene.lights.main));
      }));
      brightnessKey_ = key;
    }
    frame.brightness = brightness_;
  }

  const StyleKey key = styleKey(frame, scene);
  if (styleKey_ == key) {
    cached("style");
  } else {
    styleKey_.reset();
    result.addTiming("style", detail::timedMs([&] { styled_ = std::make_shared<const StyledFrame>(styleFrame(frame, scene)); }));
    styleKey_ = key;
  }
  frame.styled = styled_;
  StyleStats stats = styled_->stats;

  if (hasMedia(*styled_, scene)) {
    MediaKey mkey{styled_, scene.style, scene.strokes, scene.lines, {}};
    std::error_code ec;
    if (!scene.style.paper.image.empty()) mkey.paperTime = std::filesystem::last_write_time(scene.style.paper.image, ec);
    if (mediaKey_ == mkey) {
      cached("media");
    } else {
      mediaKey_.reset();
      result.addTiming("media", detail::timedMs([&] {
        const std::optional<RasterImage> tile = paperTile(scene.style);
        media_ = std::make_shared<const MediaLayers>(
            renderMediaLayers(*styled_, frame, scene, tile ? &*tile : nullptr, &mediaStats_));
      }));
      mediaKey_ = mkey;
    }
    frame.media = media_;
    stats.mediaStrokes = mediaStats_.mediaStrokes;
    stats.mediaMs = mediaStats_.mediaMs;
  }
  result.style = stats;
}

}  // namespace photic::detail
