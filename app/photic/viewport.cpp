#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "camera_control.h"
#include "gizmos.h"
#include "photic_shaders.h"
#include "viewport.h"

namespace photic::gui {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Matrix = std::array<float, 16>;  // column-major, as GL reads it

// Projector's mapping as a GL matrix. With c = (r·d, u·d, −f·d) the camera
// coordinates of d = p − eye, Projector gives x_px = W/2 + s·c.x and
// y_px = H/2 − s·c.y with s = k/depth (perspective, k = H/2 / tan(fov/2)) or
// s = H/orthoHeight. NDC x = (x_px − W/2)/(W/2) and y = (H/2 − y_px)/(H/2),
// which is the standard perspective/orthographic matrix below; GL's viewport
// puts NDC −1 at the left/bottom edge, i.e. at pixel 0 of x and at H of y, so
// a point falls in the same pixel square [x, x+1) as in cairo.
Matrix viewProjection(const Camera& c, int width, int height) {
  const Vec3 f = c.forward(), r = c.right(), u = c.trueUp();
  const double aspect = static_cast<double>(width) / height;
  const double centreDepth = dot(Vec3{0, 0, 0} - c.eye, f);
  // Working space holds the mesh inside the unit sphere.
  double nearZ = centreDepth - 1.01, farZ = centreDepth + 1.01;
  double sx, sy;
  std::array<double, 16> p{};  // column-major
  if (c.isPerspective()) {
    nearZ = std::max(nearZ, 1e-3);  // the near plane the lines and the rasteriser cut at
    farZ = std::max(farZ, nearZ * 2);
    const double t = std::tan(0.5 * c.fovYDegrees * kPi / 180);
    sx = 1 / (aspect * t);
    sy = 1 / t;
    p[0] = sx;
    p[5] = sy;
    p[10] = -(farZ + nearZ) / (farZ - nearZ);
    p[11] = -1;
    p[14] = -2 * farZ * nearZ / (farZ - nearZ);
  } else {
    sy = 2 / c.orthoHeight;
    sx = sy / aspect;
    p[0] = sx;
    p[5] = sy;
    p[10] = -2 / (farZ - nearZ);
    p[14] = -(farZ + nearZ) / (farZ - nearZ);
    p[15] = 1;
  }
  // View matrix rows r, u, −f; translation −R·eye.
  std::array<double, 16> v{};
  const Vec3 rows[3] = {r, u, -f};
  for (int i = 0; i < 3; ++i) {
    v[0 * 4 + i] = rows[i].x;
    v[1 * 4 + i] = rows[i].y;
    v[2 * 4 + i] = rows[i].z;
    v[3 * 4 + i] = -dot(rows[i], c.eye);
  }
  v[15] = 1;
  Matrix out{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += p[k * 4 + row] * v[col * 4 + k];
      out[col * 4 + row] = static_cast<float>(s);
    }
  return out;
}

unsigned compile(GLenum type, const char* source, std::string& error) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string(type == GL_VERTEX_SHADER ? "mesh.vert: " : "mesh.frag: ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

void uniform3(GLuint program, const char* name, Vec3 v) {
  glUniform3f(glGetUniformLocation(program, name), float(v.x), float(v.y), float(v.z));
}

ImU32 imColor(Vec3 c, float alpha = 1) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(float(c.x), float(c.y), float(c.z), alpha));
}

// The program for one variant of the shaders: `defines` go after #version.
unsigned linkProgram(const char* vertexSource, const char* fragmentSource, const std::string& defines,
                     std::string& error) {
  auto withDefines = [&](const char* source) {
    std::string s = source;
    const auto eol = s.find('\n');
    return s.substr(0, eol + 1) + defines + s.substr(eol + 1);
  };
  const std::string vertex = withDefines(vertexSource), fragment = withDefines(fragmentSource);
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex.c_str(), error);
  if (!vs) return 0;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment.c_str(), error);
  if (!fs) return 0;
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error = std::string("linking the mesh shaders: ") + log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

}  // namespace

ViewportRenderer::~ViewportRenderer() {
  if (!programs_[0]) return;
  const GLuint buffers[] = {positions_, normals_, tints_, indices_};
  glDeleteBuffers(4, buffers);
  glDeleteVertexArrays(1, &vao_);
  glDeleteTextures(1, &lineTexture_);
  glDeleteVertexArrays(1, &overlayVao_);
  glDeleteProgram(programs_[0]);
  glDeleteProgram(programs_[1]);
  glDeleteProgram(overlayProgram_);
}

bool ViewportRenderer::init(std::string& error) {
  programs_[0] = linkProgram(kShader_mesh_vert, kShader_mesh_frag, "", error);
  if (!programs_[0]) return false;
  programs_[1] = linkProgram(kShader_mesh_vert, kShader_mesh_frag, "#define EYE_LIGHT\n", error);
  if (!programs_[1]) return false;
  overlayProgram_ = linkProgram(kShader_overlay_vert, kShader_overlay_frag, "", error);
  if (!overlayProgram_) return false;
  glGenVertexArrays(1, &overlayVao_);
  glGenVertexArrays(1, &vao_);
  GLuint buffers[4];
  glGenBuffers(4, buffers);
  positions_ = buffers[0];
  normals_ = buffers[1];
  tints_ = buffers[2];
  indices_ = buffers[3];
  glGenTextures(1, &lineTexture_);
  glBindTexture(GL_TEXTURE_2D, lineTexture_);
  // Nearest: the overlay maps pixel to pixel; no resampling of cairo's antialiasing.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return true;
}

void ViewportRenderer::uploadMesh(const Document& document, const ViewState& view) {
  const SceneGeometry& g = document.scene().geometry;
  if (meshKey_ == view.meshRevision && smoothKey_ == g.smoothNormals && radiusKey_ == g.smoothingRadius) return;
  meshKey_ = view.meshRevision;
  smoothKey_ = g.smoothNormals;
  radiusKey_ = g.smoothingRadius;
  tintKey_ = ~0ull;
  const Geometry& geometry = document.session->geometry();
  const auto& P = geometry.mesh().positions;
  const auto& N = geometry.vertexNormals();  // the normals the lines are computed from
  std::vector<float> data(P.size() * 3);
  glBindVertexArray(vao_);
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int k = 0; k < 3; ++k) data[3 * i + k] = static_cast<float>(P[i][k]);
  glBindBuffer(GL_ARRAY_BUFFER, positions_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  for (std::size_t i = 0; i < N.size(); ++i)
    for (int k = 0; k < 3; ++k) data[3 * i + k] = static_cast<float>(N[i][k]);
  glBindBuffer(GL_ARRAY_BUFFER, normals_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  const auto& F = geometry.mesh().faces;
  std::vector<std::uint32_t> idx;
  idx.reserve(F.size() * 3);
  for (const auto& f : F)
    for (int c : f) idx.push_back(static_cast<std::uint32_t>(c));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
  indexCount_ = static_cast<int>(idx.size());
  vertexCount_ = P.size();
  const auto& boundary = geometry.topology().boundaryVertex;
  closed_ = std::find(boundary.begin(), boundary.end(), std::uint8_t(1)) == boundary.end();
  glBindVertexArray(0);
}

const std::vector<LightMarker>& ViewportRenderer::markers(const Document& document, const ViewState& view) {
  if (markersKey_ != view.regionRevision || markersMesh_ != view.meshRevision) {
    markers_ = lightMarkers(document);
    markersKey_ = view.regionRevision;
    markersMesh_ = view.meshRevision;
  }
  return markers_;
}

void ViewportRenderer::uploadTint(const Document& document, const ViewState& view, const Tools& tools) {
  if (tintKey_ == view.regionRevision && tintSelectionKey_ == tools.selectionRevision) return;
  tintKey_ = view.regionRevision;
  tintSelectionKey_ = tools.selectionRevision;
  std::vector<std::uint8_t> tint(vertexCount_ * 4, 0);
  auto paint = [&](const std::vector<int>& region, Vec3 c, double weight) {
    for (int v : region) {
      if (v < 0 || std::size_t(v) >= vertexCount_) continue;
      std::uint8_t* t = &tint[4 * std::size_t(v)];
      t[0] = std::uint8_t(std::lround(c.x * 255));
      t[1] = std::uint8_t(std::lround(c.y * 255));
      t[2] = std::uint8_t(std::lround(c.z * 255));
      t[3] = std::uint8_t(std::lround(weight * 255));
    }
  };
  if (view.showGizmos)
    for (const LightMarker& m : markers(document, view))
      paint(m.region, lightColor(m.index), !m.enabled ? 0.12 : m.index == tools.selectedLight ? 0.45 : 0.28);
  paint(tools.selection, {1.0, 0.55, 0.1}, 0.5);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, tints_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tint.size()), tint.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
  glBindVertexArray(0);
}

void ViewportRenderer::uploadLines(const ViewState& view) {
  if (!view.render.result || linesKey_ == view.render.serial) return;
  linesKey_ = view.render.serial;
  const auto start = std::chrono::steady_clock::now();
  const LineOverlay& overlay = view.render.overlay;
  textureX_ = overlay.x;
  textureY_ = overlay.y;
  textureWidth_ = overlay.image.width;
  textureHeight_ = overlay.image.height;
  if (textureWidth_ > 0) {
    glBindTexture(GL_TEXTURE_2D, lineTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, textureWidth_, textureHeight_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 overlay.image.rgba.data());
  }
  uploadMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void ViewportRenderer::drawScene(const Document& document, const ViewState& view, const Tools& tools,
                                 const ViewRect& rect, int framebufferHeight) {
  const int w = view.viewport.width, h = view.viewport.height;
  const int x = int(std::lround(rect.x * rect.scale));
  const int y = framebufferHeight - int(std::lround(rect.y * rect.scale)) - h;
  const Scene& scene = document.scene();
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glViewport(x, y, w, h);
  // The export's background: white, or grey standing for "transparent".
  if (scene.output.background == Background::White) glClearColor(1, 1, 1, 1);
  else glClearColor(0.80f, 0.80f, 0.82f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  if (!document.open || !programs_[0] || w < 1 || h < 1) return;
  uploadMesh(document, view);
  uploadTint(document, view, tools);

  const Camera camera = workingCamera(document, view);
  ShadingParameters p;  // the rasteriser's constants
  p.light = scene.lights.main;
  p.toonBands = scene.shading.toonBands;
  p.ambient = scene.shading.ambient;
  if (scene.shading.enabled) {
    p.style = scene.shading.style;
  } else if (view.ghostShading) {
    // Not part of the drawing: a pale Lambert so the model can be seen and painted.
    p.style = ShadingStyle::Lambert;
    p.ambient = 0.72;
  } else {
    p.style = ShadingStyle::FlatWhite;
  }
  const Matrix m = viewProjection(camera, w, h);
  // As the rasteriser: the headlight, or the eye point under perspective.
  const bool eyeLight = p.light == MainLight::EyePoint && camera.isPerspective();
  const GLuint program = programs_[eyeLight ? 1 : 0];
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "viewProjection"), 1, GL_FALSE, m.data());
  glUniform1i(glGetUniformLocation(program, "style"), static_cast<int>(p.style));
  uniform3(program, "baseColor", p.baseColor);
  glUniform1f(glGetUniformLocation(program, "ambient"), float(p.ambient));
  glUniform1i(glGetUniformLocation(program, "toonBands"), p.toonBands);
  uniform3(program, "goochBlue", p.goochBlue);
  uniform3(program, "goochYellow", p.goochYellow);
  glUniform1f(glGetUniformLocation(program, "goochAlpha"), float(p.goochAlpha));
  glUniform1f(glGetUniformLocation(program, "goochBeta"), float(p.goochBeta));
  uniform3(program, "skyColor", p.skyColor);
  uniform3(program, "groundColor", p.groundColor);
  uniform3(program, "hemisphereUp", camera.trueUp());
  uniform3(program, "lightDirection", -camera.forward());
  uniform3(program, "eye", camera.eye);
  glUniform1i(glGetUniformLocation(program, "twoSided"), p.twoSided);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Culling is exact only where no back face can show: a closed mesh seen
  // from outside its bounding sphere (perspective; orthographic views have
  // no near cut). It halves the triangle setup software GL does on one thread.
  const double centreDepth = dot(Vec3{0, 0, 0} - camera.eye, camera.forward());
  if (closed_ && (!camera.isPerspective() || centreDepth > 1.02)) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glUseProgram(0);
}

void ViewportRenderer::drawLines(const ViewState& view, const ViewRect& rect, int framebufferHeight) {
  const int w = view.viewport.width, h = view.viewport.height;
  // A view render exists exactly when a document is open (openDocument stores the first).
  if (!view.render.result || w < 1 || h < 1) return;
  uploadLines(view);
  if (textureWidth_ < 1) return;
  glViewport(int(std::lround(rect.x * rect.scale)), framebufferHeight - int(std::lround(rect.y * rect.scale)) - h, w, h);
  glUseProgram(overlayProgram_);
  glUniform4f(glGetUniformLocation(overlayProgram_, "rect"), float(textureX_), float(textureY_), float(textureWidth_),
              float(textureHeight_));
  glUniform2f(glGetUniformLocation(overlayProgram_, "viewSize"), float(w), float(h));
  glUniform1i(glGetUniformLocation(overlayProgram_, "lines"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, lineTexture_);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // straight alpha
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(overlayVao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glUseProgram(0);
}

std::vector<MarkerPlacement> ViewportRenderer::drawOverlay(const Document& document, const ViewState& view,
                                                           const Tools& tools, const ViewRect& rect,
                                                           int framebufferHeight, ImDrawList* list, Vec2 hoverPixel) {
  std::vector<MarkerPlacement> placed;
  if (!document.open) return placed;
  const double s = rect.scale;
  auto toWindow = [&](Vec2 px) { return ImVec2(float(rect.x + px.x / s), float(rect.y + px.y / s)); };
  list->PushClipRect(ImVec2(float(rect.x), float(rect.y)), ImVec2(float(rect.x + rect.width), float(rect.y + rect.height)));

  const Camera camera = workingCamera(document, view);
  const Projector projector(camera, view.viewport.width, view.viewport.height);
  if (view.showGizmos && !markers(document, view).empty()) {
    const std::vector<LightMarker>& lights = markers(document, view);
    // The model's pixels are those whose depth the mesh pass wrote (cleared to 1).
    const int viewX = int(std::lround(rect.x * s)), viewTop = int(std::lround(rect.y * s));
    std::vector<float> depth;
    const CoversModel coversModel = [&](Vec2 lo, Vec2 hi) {
      const int x0 = std::max(0, int(std::floor(lo.x))), x1 = std::min(view.viewport.width, int(std::ceil(hi.x)));
      const int y0 = std::max(0, int(std::floor(lo.y))), y1 = std::min(view.viewport.height, int(std::ceil(hi.y)));
      if (x1 <= x0 || y1 <= y0) return false;
      depth.resize(std::size_t(x1 - x0) * (y1 - y0));
      glPixelStorei(GL_PACK_ALIGNMENT, 4);
      glReadPixels(viewX + x0, framebufferHeight - viewTop - y1, x1 - x0, y1 - y0, GL_DEPTH_COMPONENT, GL_FLOAT,
                   depth.data());
      return std::any_of(depth.begin(), depth.end(), [](float d) { return d < 1.0f; });
    };
    const int hovered = hoverPixel.x >= 0 ? markerAt(document, view, lights, hoverPixel, kMarkerPickPixels) : -1;
    placed =
        placeMarkers(document, view, lights, coversModel, tools.selectedLight, hovered, [&](const std::string& text) {
          const ImVec2 t = ImGui::CalcTextSize(text.c_str());
          return Vec2{t.x * s, t.y * s};
        });
    for (const MarkerPlacement& p : placed) {
      const LightMarker* m = nullptr;
      for (const LightMarker& candidate : lights)
        if (candidate.index == p.index) m = &candidate;
      const ImVec2 at = toWindow(p.pixel);
      const Vec3 c = m->enabled ? lightColor(m->index) : Vec3{0.6, 0.6, 0.6};
      if (projector.depth(m->centroid) > 0)
        list->AddLine(at, toWindow(projector.toPixel(m->centroid)), imColor(c, 0.9f), 1.5f);
      const bool selected = m->index == tools.selectedLight;
      const float radius = selected ? 9.f : 7.f;
      if (p.edge) {
        // An arrow on the border pointing at the light, which is out of the view.
        const ImVec2 d(float(p.toward.x), float(p.toward.y)), n(-d.y, d.x);
        const float tip = radius + 9, base = radius + 1;
        list->AddTriangleFilled(ImVec2(at.x + d.x * tip, at.y + d.y * tip),
                                ImVec2(at.x + d.x * base + n.x * 6, at.y + d.y * base + n.y * 6),
                                ImVec2(at.x + d.x * base - n.x * 6, at.y + d.y * base - n.y * 6),
                                IM_COL32(20, 20, 20, 255));
      }
      list->AddCircleFilled(at, radius, imColor(c));
      list->AddCircle(at, radius, IM_COL32(20, 20, 20, 255), 0, 1.5f);
      if (selected) list->AddCircle(at, radius + 4, IM_COL32(20, 20, 20, 255), 0, 1.5f);
      const char* letter = m->type == AuxiliaryLight::Type::Spot ? "S" : m->type == AuxiliaryLight::Type::Point ? "P" : "D";
      list->AddText(ImVec2(at.x - 3.5f, at.y - 7), IM_COL32(255, 255, 255, 255), letter);
      if (p.label) {
        // A pale box keeps the name legible over lines (and over the model when it has to be there).
        const ImVec2 lo = toWindow(p.labelLo), hi = toWindow(p.labelHi);
        // A label placed away from its disc (to keep off the model) hangs on a leader line.
        const Vec2 near{std::clamp(p.pixel.x, p.labelLo.x, p.labelHi.x), std::clamp(p.pixel.y, p.labelLo.y, p.labelHi.y)};
        if (norm(near - p.pixel) > 20) list->AddLine(at, toWindow(near), IM_COL32(60, 60, 60, 200), 1.0f);
        list->AddRectFilled(lo, hi, IM_COL32(255, 255, 255, 215), 3);
        const float pad = float(kLabelPadPixels / s);
        list->AddText(ImVec2(lo.x + pad, lo.y + pad), IM_COL32(30, 30, 30, 255), p.text.c_str());
      }
    }
  }
  if (hoverPixel.x >= 0) {
    const ImVec2 at = toWindow(hoverPixel);
    if (tools.tool == Tool::Brush || tools.tool == Tool::Erase)
      list->AddCircle(at, float(tools.brushRadiusPixels / s),
                      tools.tool == Tool::Brush ? IM_COL32(255, 140, 26, 255) : IM_COL32(60, 60, 60, 255), 0, 1.5f);
    else if (tools.tool == Tool::Light) {
      list->AddLine(ImVec2(at.x - 8, at.y), ImVec2(at.x + 8, at.y), IM_COL32(30, 30, 30, 255), 1.5f);
      list->AddLine(ImVec2(at.x, at.y - 8), ImVec2(at.x, at.y + 8), IM_COL32(30, 30, 30, 255), 1.5f);
    }
  }
  // A blank view says why and what to try, at its foot (the top holds the
  // banners): the line photic-render prints (scene/empty_drawing.h),
  // worked out once per render (renderView), not every frame.
  if (const auto& hint = view.render.emptyHint) {
    const float wrap = float(rect.width - 24);
    const ImVec2 size = ImGui::CalcTextSize(hint->c_str(), nullptr, false, wrap);
    list->AddText(nullptr, 0.f, ImVec2(float(rect.x + 12), float(rect.y + rect.height) - size.y - 12),
                  IM_COL32(170, 40, 30, 255), hint->c_str(), nullptr, wrap);
  }
  // The brush cursor (docs/style.md): with the style on and the orbit tool,
  // a circle of the bodies' base width at the drawing's scale follows the
  // pointer, so the line weight can be judged against the model.
  const SceneStyle& style = document.scene().style;
  if (style.enabled && tools.tool == Tool::Orbit && hoverPixel.x >= 0) {
    const double diameter = style.thickness.constant.width * view.viewport.width / 1024.0;
    const float r = float(std::max(1.0, diameter / 2 / s));
    list->AddCircle(toWindow(hoverPixel), r, IM_COL32(30, 30, 30, 200), 0, 1.0f);
    list->AddCircle(toWindow(hoverPixel), r + 3, IM_COL32(255, 255, 255, 160), 0, 1.0f);
  }
  list->PopClipRect();
  return placed;
}

}  // namespace photic::gui
