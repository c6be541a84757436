// src/core/pattern/pattern_pdf_pages.h — the pieces of pattern_pdf (pattern_pdf.h), for a PDF
// that has pages of its own before the pattern (the sewing kit, doc/kit_pdf.h).
//
// Contract: pdf_surface(bytes, options) creates a cairo PDF surface of the options' paper,
// portrait, writing into `bytes`, with the fixed metadata pattern_pdf uses (same design, same
// bytes); draw_pattern_pages draws exactly the pages pattern_pdf prints (1:1, tiled, the test
// square on the first of them; their labels count these pages only) onto it; finish_pdf destroys
// the context and finishes the surface. \throw IoError when cairo failed.
#pragma once
#include <string>
#include <vector>

#include "core/pattern/layout.h"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace easytoy {

struct PdfOptions;  // pattern/pattern_pdf.h

cairo_surface_t* pdf_surface(std::string& bytes, const PdfOptions& options);
void draw_pattern_pages(cairo_t* cr, const std::vector<PatternPiece>& pieces, const Layout& layout, const PdfOptions& options);
void finish_pdf(cairo_t* cr, cairo_surface_t* surface);

}  // namespace easytoy
