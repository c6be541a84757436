#include "core/paint/paint_bake.h"

#include <algorithm>

namespace easytoy {

namespace {
// Edited or added layers handled in place; more bake everything (a recipe replayed, a merge).
constexpr std::size_t kMaxChanged = 2;
}  // namespace

bool same_layer(const PaintLayer& a, const PaintLayer& b) {
    return a.id == b.id && a.kind == b.kind && a.color == b.color && a.width_mm == b.width_mm &&
           a.visible == b.visible && a.path == b.path;
}

bool PaintBake::update_field(const std::vector<PaintLayer>& layers) {
    const std::size_t before = layers_.size(), after = layers.size();
    auto add = [&](const std::vector<std::uint32_t>& faces) { dirty_.insert(dirty_.end(), faces.begin(), faces.end()); };
    if (after == before) {
        std::vector<std::size_t> changed;
        for (std::size_t i = 0; i < after; ++i)
            if (!same_layer(layers_[i], layers[i])) {
                if (layers_[i].id != layers[i].id || changed.size() == kMaxChanged) return false;  // reordered
                changed.push_back(i);
            }
        for (std::size_t i : changed) add(field_->set_layer(i, layers[i]));
    } else if (after > before && after - before <= kMaxChanged) {
        // New layers on top of the same stack.
        for (std::size_t i = 0; i < before; ++i)
            if (!same_layer(layers_[i], layers[i])) return false;
        for (std::size_t i = before; i < after; ++i) add(field_->add_layer(layers[i]));
    } else if (after + 1 == before) {
        // One layer taken out: the first place the stacks differ.
        std::size_t i = 0;
        while (i < after && same_layer(layers_[i], layers[i])) ++i;
        for (std::size_t j = i; j < after; ++j)
            if (!same_layer(layers_[j + 1], layers[j])) return false;
        add(field_->remove_layer(i));
    } else {
        return false;
    }
    return true;
}

PaintBake::Sync PaintBake::sync(const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers, bool mesh_changed) {
    dirty_.clear();
    try {
        if (!mesh_changed && field_ && atlas_ && base == base_) {
            if (update_field(layers)) {
                if (dirty_.empty() && layers_.size() == layers.size()) return Sync::Unchanged;
                std::sort(dirty_.begin(), dirty_.end());
                dirty_.erase(std::unique(dirty_.begin(), dirty_.end()), dirty_.end());
                atlas_->update(*field_, dirty_);
                layers_ = layers;
                return Sync::Updated;
            }
            dirty_.clear();
        }
        atlas_.reset();
        field_ = std::make_unique<PaintField>(mesh, base, layers, texel_);
        atlas_ = std::make_unique<TextureAtlas>(*field_, options_);
    } catch (...) {
        field_.reset();
        atlas_.reset();
        layers_.clear();
        dirty_.clear();
        throw;
    }
    layers_ = layers;
    base_ = base;
    return Sync::Rebaked;
}

}  // namespace easytoy
