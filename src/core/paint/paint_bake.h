// src/core/paint/paint_bake.h — an object's baked paint (its PaintField and TextureAtlas) kept
// current as its layers change: what the window does after every paint step, edit and undo.
//
// A change re-bakes only the faces it touches when it is one of: up to two layers edited in place
// (same ids, e.g. a curve's control point dragged), one or two layers put on top (a new fill or
// stroke), one layer taken out (an erase, or the undo of a new layer). Anything else (the
// geometry, the base colour, a reordered stack) bakes everything again. Either way the result is
// the atlas a fresh bake of the same layers gives, up to where the fragments sit in it.
#pragma once
#include <memory>
#include <vector>

#include "core/paint/atlas.h"
#include "core/paint/paint_field.h"
#include "core/paint/paint_layer.h"

namespace easytoy {

//! Whether two layers colour the surface the same (id, kind, colour, width, visibility, path).
bool same_layer(const PaintLayer& a, const PaintLayer& b);

class PaintBake {
public:
    //! texel_mm: the field's texel (1 / options.texels_per_mm for what the exports print).
    PaintBake(double texel_mm, const AtlasOptions& options) : texel_(texel_mm), options_(options) {}

    enum class Sync {
        Unchanged,  //!< the bake already showed these layers
        Updated,    //!< only the faces the change touches were baked again
        Rebaked     //!< everything was baked again
    };
    //! Brings the bake to (mesh, base, layers). mesh_changed: the mesh is not the one baked last.
    //! Cost: a full bake O(F + painted texels), else O(faces the change touches · their texels);
    //! either on the cores (PaintField's layers, TextureAtlas's faces and fragments:
    //! util/parallel.h), giving the same bytes whatever the thread count. A full bake of a 13-layer
    //! 28k-triangle toy: ~29 ms on one core, ~20 on two (bench/paint_bench.cpp).
    //! \throw InvalidInput as PaintField and TextureAtlas (then the next call bakes everything)
    Sync sync(const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers, bool mesh_changed);

    //! Null before the first sync (and after one that threw).
    const PaintField* field() const { return field_.get(); }
    const TextureAtlas* atlas() const { return atlas_.get(); }
    //! The faces the last Updated sync baked again (empty after Rebaked).
    const std::vector<std::uint32_t>& dirty() const { return dirty_; }

private:
    //! The faces to bake again, if the change from layers_ to `layers` is one update() handles;
    //! false if everything must be baked.
    bool update_field(const std::vector<PaintLayer>& layers);

    double texel_;
    AtlasOptions options_;
    std::unique_ptr<PaintField> field_;
    std::unique_ptr<TextureAtlas> atlas_;
    std::vector<PaintLayer> layers_;
    Color base_{};
    std::vector<std::uint32_t> dirty_;
};

}  // namespace easytoy
