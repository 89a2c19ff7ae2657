// Writers for the 2D drawing. Every writer is atomic (temporary file + rename).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "photic/output/Drawing.h"

namespace photic {

// SVG 1.1: one <g> per layer (inkscape:groupmode="layer", inkscape:label),
// stroke colour/width/opacity on the group, <polyline>/<polygon> elements,
// then one <path d="M x,y C x,y x,y x,y … Z"> per filled shape (each contour
// a subpath; fill, fill-opacity = layer × shape, fill-rule="nonzero",
// stroke="none"); viewBox "0 0 width height". Coordinates are printed with
// three decimals so the same drawing always gives the same bytes. Images are
// <image> elements holding a base64 PNG data URI, each in its own locked
// layer: the paper as the bottom layer "paper", the underlay above it as
// "shading", a layer's media (only when mediaInSvg) as the sub-layer
// "<name> media" above the layer's shapes.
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

// PDF through cairo at print size: the page is width × height pixels at
// `dpi` pixels per inch, i.e. width · 72 / dpi by height · 72 / dpi points
// (--dpi 300 puts a 2048 px drawing on a 6.83 in page). The same painter as
// rasterize, so the same order, widths, round caps and joins, dashes, fills
// (nonzero) and media; everything is vector except the images (paper,
// underlay, media). Background::White paints a white page; Transparent
// leaves the page empty (viewers show it white). No creation date is
// written, so the same drawing always gives the same bytes (with one cairo
// version). Throws ParameterError for a bad drawing or page (validatePdfPage).
std::string pdfDocument(const Drawing& drawing, double dpi, Background background);
void writePdf(const Drawing& drawing, const std::string& path, double dpi, Background background);
// The page sizes PDF readers accept (ISO 32000-1 Annex C, without UserUnit,
// which cairo 1.16 does not write): each side 3 .. 14400 points.
constexpr double kPdfMinPageSide = 3, kPdfMaxPageSide = 14400;
// Throws ParameterError (one line) unless dpi is a finite number > 0 and the
// width × height px page at dpi, width · 72 / dpi by height · 72 / dpi
// points, has both sides in [kPdfMinPageSide, kPdfMaxPageSide]; e.g. a
// 32768 px side needs at least 164 dpi.
void validatePdfPage(int width, int height, double dpi);
// The resolution photic-render's PDFs get without --dpi: CSS pixels (96 per
// inch), the unit of the SVG's width and height, so both vector files of a
// drawing open at the same physical size.
constexpr double kDefaultPdfDpi = 96;

// Reads a PNG back (used by tests and the comparison tool); throws InputError.
RasterImage readPng(const std::string& path);

}  // namespace photic
