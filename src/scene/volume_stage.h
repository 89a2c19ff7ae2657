// Internal to src/scene: a volume scene's stages (docs/volumes.md). The
// volume is read once and kept; each surface is extracted when its isovalue,
// smoothing or the step change, and drawn by a RenderSession of its own fed
// the isosurface (RenderSession::useMesh), so every later stage caches per
// surface exactly as for a mesh. The drawings are merged in surface order.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "file_key.h"
#include "photic/scene/pipeline.h"
#include "photic/volume/volume.h"

namespace photic::detail {

class VolumeStage {
 public:
  VolumeStage();
  ~VolumeStage();

  // Reads the volume (when its file or raw header changed) and extracts the
  // surfaces whose key changed. Throws InputError (the file) or
  // ParameterError (an isovalue outside the data).
  void prepare(const Scene& scene);
  RenderResult render(const Scene& scene, const std::function<bool(double)>* progress);
  // The focus surface's session after prepare(); nullptr for a mesh scene.
  RenderSession* focus() const;
  const std::shared_ptr<const Volume>& volume() const { return volume_; }
  // Forgets the volume (the scene went back to a mesh).
  void clear();
  // RenderSession::setInteractive.
  void setInteractive(bool interactive) { interactive_ = interactive; }
  // The step an interactive view samples `volume` at (setInteractive).
  static int interactiveStep(const Volume& volume);

  // The volume's working space: its bounding box's centre at the origin,
  // the box's half diagonal 1, shared by every surface.
  static MeshTransform workingSpace(const Volume& volume);
  // The scene one surface is drawn with (the focus gets the scene's lights,
  // shading, strokes, style; the others plain lines under the main light).
  static Scene surfaceScene(const Scene& scene, std::size_t index);

 private:
  struct VolumeKey {
    FileKey file;
    std::optional<RawVolumeHeader> raw;
    bool operator==(const VolumeKey&) const = default;
  };
  struct SurfaceKey {
    double isovalue = 0;
    int smoothing = 0, step = 1;
    bool operator==(const SurfaceKey&) const = default;
  };
  struct Surface {
    std::optional<SurfaceKey> key;
    std::unique_ptr<RenderSession> session;
    double extractMs = 0;  // since the last render
    int step = 1;          // the step it was extracted at
  };
  void extract(Surface& surface, const SceneVolume& volume, std::size_t index, int step);

  std::optional<VolumeKey> key_;
  std::shared_ptr<const Volume> volume_;
  ValueRange range_;
  MeshTransform transform_;
  double readMs_ = 0;
  bool interactive_ = false;
  std::vector<Surface> surfaces_;
};

}  // namespace photic::detail
