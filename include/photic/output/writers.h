// Writers for the 2D drawing. Every writer is atomic (temporary file + rename).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/output/Drawing.h"

namespace photic {

// SVG 1.1: one <g> per layer (inkscape:groupmode="layer", inkscape:label),
// stroke colour/width/opacity on the group, <polyline>/<polygon> elements,
// viewBox "0 0 width height". Coordinates are printed with a fixed number of
// decimals so the same drawing always gives the same bytes. An underlay
// becomes a bottom layer "shading" holding one <image> (base64 PNG data URI).
std::string svgDocument(const Drawing& drawing);
void writeSvg(const Drawing& drawing, const std::string& path);

// Anti-aliased rendering of the drawing (round caps and joins) with cairo:
// background, then the underlay, then the layers.
RasterImage rasterize(const Drawing& drawing, Background background);
// The PNG file's bytes, encoded in memory (OpenImageIO); the same image always
// gives the same bytes. Throws ParameterError on an inconsistent image.
std::vector<std::uint8_t> encodePng(const RasterImage& image);
// PNG through OpenImageIO.
void writePng(const RasterImage& image, const std::string& path);
void writePng(const Drawing& drawing, const std::string& path, Background background);

// Reads a PNG back (used by tests and the comparison tool); throws InputError.
RasterImage readPng(const std::string& path);

}  // namespace photic
