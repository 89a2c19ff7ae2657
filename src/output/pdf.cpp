#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <string>

#include "../core/number_text.h"
#include "photic/core/atomic_file.h"
#include "photic/core/error.h"
#include "photic/output/writers.h"
#include "cairo_paint.h"

namespace photic {

namespace {
cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}
}  // namespace

void validatePdfPage(int width, int height, double dpi) {
  if (!(std::isfinite(dpi) && dpi > 0))
    throw ParameterError("PDF resolution " + detail::numberText(dpi) + " dpi: must be a finite number > 0");
  const double pageWidth = width * 72.0 / dpi, pageHeight = height * 72.0 / dpi;
  const auto fits = [](double side) { return side >= kPdfMinPageSide && side <= kPdfMaxPageSide; };
  if (!fits(pageWidth) || !fits(pageHeight))
    throw ParameterError("PDF page of " + std::to_string(width) + "x" + std::to_string(height) + " px at " +
                         detail::numberText(dpi) + " dpi would be " + detail::numberText(pageWidth) + "x" +
                         detail::numberText(pageHeight) + " points; each side must be " +
                         detail::numberText(kPdfMinPageSide) + ".." + detail::numberText(kPdfMaxPageSide) +
                         " points (1/24 in to 200 in), the page sizes PDF readers accept");
}

std::string pdfDocument(const Drawing& drawing, double dpi, Background background) {
  validateDrawing(drawing);
  validatePdfPage(drawing.width, drawing.height, dpi);
  // Points are 1/72 in: a pixel is 72 / dpi points.
  const double scale = 72.0 / dpi;
  const double pageWidth = drawing.width * scale, pageHeight = drawing.height * scale;

  // Declared before the surface: destroying an unfinished surface (when the
  // painter throws) still writes into it.
  std::string bytes;
  detail::CairoSurface surface(cairo_pdf_surface_create_for_stream(appendBytes, &bytes, pageWidth, pageHeight));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("PDF page could not be created: ") +
                         cairo_status_to_string(cairo_surface_status(surface.get())));
  // Cairo 1.16 stamps /CreationDate with the current time. A date given here
  // in its ISO 8601 form is written without the "D:" prefix PDF dates need
  // (seen with 1.16.0: "(20000101000000Z)"), while an empty one removes the
  // entry, which the PDF format allows (the Info dictionary is optional).
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "Photic");
  {
    detail::CairoContext context(cairo_create(surface.get()));
    cairo_scale(context.get(), scale, scale);
    detail::paintDrawing(context.get(), drawing, background);
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw ParameterError(std::string("PDF could not be written: ") +
                         cairo_status_to_string(cairo_surface_status(surface.get())));
  return bytes;
}

void writePdf(const Drawing& drawing, const std::string& path, double dpi, Background background) {
  // Built fully in memory first: a bad drawing throws before any file exists.
  writeFileAtomically(path, pdfDocument(drawing, dpi, background));
}

}  // namespace photic
