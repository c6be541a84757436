// src/core/doc/kit_pdf.h — the sewing kit as one PDF (issue 24, "one kit file": `export` of a
// .pdf with "kit": true).
//
// Contract: kit_pdf(set, settings) returns a PDF on the settings' paper whose first pages are the
// instructions, then exactly the pages pattern_pdf prints (1:1, test square on the first of them):
//   - materials (doc/materials.h): fabric per colour with a swatch, thread, stuffing, the time
//     estimate and its model;
//   - the opening of every object (pattern/opening_place.h): seam, length, pieces;
//   - the sewing order (doc/sewing_order.h), one block per step: its number and text, and for a
//     dart or seam a small picture of the pieces of its first stretch, each outline in grey with
//     that seam's edges in red and the opening dashed.
// Text in millimetres at 3.2 mm, wrapped by cairo's measure of each word. Deterministic (the
// fixed PDF metadata of pattern_pdf). Cost: the pattern PDF's plus O(steps · outline points).
// \throw IoError when cairo fails; the errors of pattern_pdf.
#pragma once
#include <string>

#include "core/doc/pattern_build.h"

namespace easytoy {

std::string kit_pdf(const PatternSet& set, const PatternSettings& settings);

//! The same instructions as HTML (the window's Instructions tab): headings, the materials and
//! openings as lists, the sewing order as a numbered list of the steps' texts. Escaped for HTML.
std::string kit_instructions_html(const PatternSet& set, const PatternSettings& settings);

//! How many instruction pages kit_pdf puts before the pattern (for the export dialog's sentence).
int kit_instruction_pages(const PatternSet& set, const PatternSettings& settings);

}  // namespace easytoy
