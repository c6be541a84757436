// src/core/paint/atlas.h — baking the paint into one texture (paper: "3D Painting", Figure 7b).
//
// Every painted (non-uniform) triangle gets an independent fragment: a right isosceles triangle
// of n × n texels, n = ceil(texels_per_mm · sqrt(2 · area)) (so its texel count matches its area).
// Two painted neighbours sharing an edge form one n × n square split along that edge (the
// diagonal), so the diagonal's vertices share UVs in the exports and filtering across it mixes
// colours that agree along the common edge; a painted triangle without a free painted neighbour
// gets a square alone. A triangle of one colour maps to one texel: one texel per distinct colour,
// shared by all such faces, padded with the same colour. Squares are packed with stb_rect_pack,
// each with a gutter of one texel filled with the colours just beyond its edges, so bilinear
// filtering (no mipmaps) never reaches another fragment. The atlas size depends only on the
// painted triangles.
//
// UVs follow glTF: (0, 0) is the image's top-left, u right, v down; the image is width() ×
// height() RGBA8 and includes some free rows for incremental updates (used_height() is where the
// packing ends; the exporters crop there).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/paint/paint_field.h"

namespace easytoy {

struct AtlasOptions {
    double texels_per_mm = 4;
    //! Free rows added below the packing, as a fraction of it, for fragments added by update().
    double headroom = 0.25;
    int max_size = 16384;  //!< largest width or height
};

//! A rectangle of the atlas in texels (gutter included).
struct AtlasRect {
    int x = 0, y = 0, w = 0, h = 0;
};

class TextureAtlas {
public:
    //! Bakes every face of the field. O(F + painted texels · layer cost). The faces' classing and
    //! the fragments' texels are split over the cores (util/parallel.h); the pairing, the packing
    //! and the one-colour texels stay on the calling thread, so the atlas is the same bytes
    //! whatever the thread count (~13 ms on one core, ~8 on two, for 1,143 fragments of a
    //! 28k-triangle toy). The field must not change meanwhile (it is only read).
    //! \throw InvalidInput if texels_per_mm is not positive, or the atlas would exceed max_size
    TextureAtlas(const PaintField& field, const AtlasOptions& options = {});
    ~TextureAtlas();
    TextureAtlas(TextureAtlas&&) noexcept;
    TextureAtlas& operator=(TextureAtlas&&) noexcept;

    //! What update() had to do.
    enum class Update {
        InPlace,  //!< only the dirty faces' fragments and UVs changed
        Grown,    //!< also the image grew taller: texel positions kept, normalised UVs (uv()) changed
        Repacked  //!< out of room (max_size): everything was packed and baked again
    };
    //! Re-bakes only the fragments of `dirty` faces (e.g. from PaintField::set_layer), giving a
    //! face that newly needs a fragment free space (a freed fragment, else new space above the
    //! packing, growing the image if needed) without moving the others. O(dirty texels), their
    //! fragments baked on the cores as in the constructor.
    //! \pre the field is over the same mesh as before (otherwise it repacks)
    Update update(const PaintField& field, std::span<const std::uint32_t> dirty);

    int width() const { return width_; }
    int height() const { return height_; }
    int used_height() const { return used_height_; }
    //! RGBA8, width() × height(), rows top to bottom.
    const std::vector<std::uint8_t>& rgba() const { return rgba_; }
    //! UVs of a face's corners (Mesh::corners order) in [0, 1] of width() × height().
    std::array<Vec2, 3> uv(std::uint32_t face) const;
    //! The same in texels (x right, y down).
    const std::array<Vec2, 3>& uv_texels(std::uint32_t face) const { return slots_.at(face).uv; }
    //! True if the face has its own fragment (is painted).
    bool has_fragment(std::uint32_t face) const { return slots_.at(face).rect >= 0; }

    //! The surface point a texel centre shows: the face and barycentric weights, if (x, y) lies
    //! inside a fragment's triangle (not a gutter or a shared one-colour texel). O(fragments).
    struct TexelSource {
        std::uint32_t face;
        Vec3 barycentric;
    };
    std::optional<TexelSource> texel_source(int x, int y) const;

    //! Every packed rectangle (fragments and colour texels), gutters included.
    std::vector<AtlasRect> rects() const;
    //! Sum of packed rectangle areas over width × used_height.
    double density() const;
    //! Faces whose fragments the last constructor/update call baked.
    const std::vector<std::uint32_t>& last_baked() const { return last_baked_; }
    std::size_t fragment_count() const;

private:
    struct Slot {
        int rect = -1;  // fragment index, -1: a one-colour face
        int side = 0;   // 0: lower-left triangle of the square, 1: upper-right
        int edge = 0;   // the face's edge on the square's diagonal (corner edge → edge+1)
        std::array<Vec2, 3> uv{};
    };
    struct Fragment {
        AtlasRect r;
        int n = 0;                                   // interior square side
        std::array<std::uint32_t, 2> face{kNoFace, kNoFace};
        bool free = false;
    };
    static constexpr std::uint32_t kNoFace = 0xffffffffu;
    struct Packer;

    void build(const PaintField& field);
    int fragment_side(const PaintField& field, std::uint32_t f) const;
    bool allocate(int w, int h, AtlasRect& r);
    bool grow();
    bool grown_ = false;
    void set_fragment_uvs(int fragment);
    //! One fragment's texels; thread-safe for distinct fragments (their rectangles are disjoint).
    void bake(const PaintField& field, int fragment);
    //! bake() on each, split over the cores, then their faces appended to last_baked_ in order.
    void bake_fragments(const PaintField& field, const std::vector<int>& fragments);
    bool colour_texel(Color c, Vec2& centre);
    void release(std::uint32_t face);

    AtlasOptions options_;
    int width_ = 0, height_ = 0, used_height_ = 0;
    std::vector<std::uint8_t> rgba_;
    std::vector<Slot> slots_;
    std::vector<Fragment> fragments_;
    std::vector<std::pair<Color, AtlasRect>> colours_;
    std::vector<std::uint32_t> last_baked_;
    std::unique_ptr<Packer> packer_;
};

}  // namespace easytoy
