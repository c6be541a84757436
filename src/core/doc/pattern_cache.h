// src/core/doc/pattern_cache.h — the last built sewing patterns kept with the document, so that
// the exports after a `patterns` step (PDF, SVG, DXF, PNG, the report, the stuffed preview) do
// not cut and flatten everything again (about a second each for the teddy).
//
// Contract: cached_patterns(doc, settings) returns what build_patterns(doc.objects(), settings)
// would return. The document keeps one entry (Document::pattern_cache) together with a copy of
// everything build_patterns reads: per object with seams that is visible — its id, its mesh (the
// shared pointer: meshes are never edited in place, so the same pointer is the same mesh), its
// transform (the grain line follows the world's up), base colour, paint layers (kind, colour,
// width, visibility, surface path), seams (id, closed, surface path) and its opening — and the pattern
// settings that shape the pieces (seam allowances, fabric width, print_texture; paper, one piece
// per page and the strain target only matter when writing, so they are not compared). The entry
// is used only when all of that compares equal, so any edit, undo or redo that changes an input
// rebuilds, and one that changes nothing the patterns depend on (a camera move, painting another
// object without seams) does not. Comparing costs O(seam and paint anchors), far less than a build.
// Errors are those of build_patterns; a failed build leaves the previous entry.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "core/doc/document.h"
#include "core/doc/pattern_build.h"

namespace easytoy {

struct PatternCache {
    struct Object {
        std::string id;
        MeshPtr mesh;
        Affine transform;
        Color base_color;
        std::vector<PaintLayer> paint;
        std::vector<Seam> seams;
        SeamOpening opening;
    };
    std::vector<Object> objects;
    PatternSettings settings;  //!< with the fields that do not shape pieces reset to defaults
    std::shared_ptr<const PatternSet> set;
};

//! Whether `cache` was built from these objects and settings (see the contract).
bool pattern_cache_matches(const PatternCache& cache, const std::vector<SceneObject>& objects,
                           const PatternSettings& settings);

//! build_patterns(doc.objects(), settings) through the document's cache (see the contract).
std::shared_ptr<const PatternSet> cached_patterns(const Document& doc, const PatternSettings& settings,
                                                  const Progress& progress = {});
//! The same with the document's own pattern settings.
std::shared_ptr<const PatternSet> cached_patterns(const Document& doc, const Progress& progress = {});

}  // namespace easytoy
