#include "core/paint/atlas.h"

#define STB_RECT_PACK_IMPLEMENTATION
#include <stb_rect_pack.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

namespace {
// Below these a range is not worth a thread (util/parallel.h: 20–60 µs to start one): a face
// costs ~10 ns to classify (28k faces: 0.32 ms on one thread, 0.42 on two, so they stay on one
// below 2 × 16384), a fragment ~10 µs to bake (its ~100 texels' colours).
constexpr std::size_t kMinFaces = 16384, kMinFragments = 16;
}  // namespace

// The skyline packer keeps its state so that update() can add fragments above the packed ones.
struct TextureAtlas::Packer {
    stbrp_context context{};
    std::vector<stbrp_node> nodes;
};

TextureAtlas::TextureAtlas(const PaintField& field, const AtlasOptions& options) : options_(options) {
    if (!(options.texels_per_mm > 0) || !std::isfinite(options.texels_per_mm))
        throw InvalidInput("paint atlas: texels_per_mm must be a positive number");
    build(field);
}

TextureAtlas::~TextureAtlas() = default;
TextureAtlas::TextureAtlas(TextureAtlas&&) noexcept = default;
TextureAtlas& TextureAtlas::operator=(TextureAtlas&&) noexcept = default;

int TextureAtlas::fragment_side(const PaintField& field, std::uint32_t f) const {
    const double n = std::ceil(options_.texels_per_mm * std::sqrt(2 * field.faces().area(f)));
    return std::clamp(static_cast<int>(n), 2, options_.max_size / 4);
}

std::array<Vec2, 3> TextureAtlas::uv(std::uint32_t face) const {
    std::array<Vec2, 3> out = slots_.at(face).uv;
    for (Vec2& p : out) p = {p.x / width_, p.y / height_};
    return out;
}

std::size_t TextureAtlas::fragment_count() const {
    return static_cast<std::size_t>(std::count_if(fragments_.begin(), fragments_.end(), [](const Fragment& f) { return !f.free; }));
}

void TextureAtlas::build(const PaintField& field) {
    const FaceTable& t = field.faces();
    const std::size_t F = t.size();
    slots_.assign(F, Slot{});
    fragments_.clear();
    colours_.clear();
    last_baked_.clear();
    std::vector<char> painted(F, 0), paired(F, 0);
    std::vector<int> side(F, 0);
    std::vector<Color> flat;
    std::vector<Color> face_colour(F);
    // Phase 1, faces split over the cores: one colour or painted, and a painted face's side.
    parallel_ranges(F, kMinFaces, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const auto f = static_cast<std::uint32_t>(i);
            if (!t.valid(f)) continue;
            Color c;
            if (field.uniform(f, c)) {
                face_colour[f] = c;
            } else {
                painted[f] = 1;
                side[f] = fragment_side(field, f);
            }
        }
    });
    // The distinct colours in face order (so the packing is the same whatever the thread count).
    for (std::uint32_t f = 0; f < F; ++f)
        if (t.valid(f) && !painted[f] && std::find(flat.begin(), flat.end(), face_colour[f]) == flat.end())
            flat.push_back(face_colour[f]);
    // Pair painted neighbours (greedy, closest sizes first) into squares split along their edge.
    for (std::uint32_t f = 0; f < F; ++f) {
        if (!painted[f] || paired[f]) continue;
        int best = -1, best_diff = 1 << 30;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t g = t.adjacent(f, k);
            if (g == FaceTable::kNone || !painted[g] || paired[g] || g == f) continue;
            const int diff = std::abs(side[f] - side[g]);
            if (diff < best_diff) best = k, best_diff = diff;
        }
        Fragment fr;
        fr.face[0] = f;
        slots_[f].side = 0;
        slots_[f].edge = best >= 0 ? best : 0;
        fr.n = side[f];
        paired[f] = 1;
        if (best >= 0) {
            const std::uint32_t g = t.adjacent(f, best);
            int kg = 0;
            for (int k = 0; k < 3; ++k)
                if (t.adjacent(g, k) == f) kg = k;
            fr.face[1] = g;
            slots_[g].side = 1;
            slots_[g].edge = kg;
            fr.n = std::max(fr.n, side[g]);
            paired[g] = 1;
        }
        fragments_.push_back(fr);
    }
    // Pack fragments and one-colour texels (3 × 3: the texel and its gutter) in one go.
    std::vector<stbrp_rect> rects(fragments_.size() + flat.size());
    double area = 0;
    int widest = 3;
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const int s = i < fragments_.size() ? fragments_[i].n + 2 : 3;
        rects[i].id = static_cast<int>(i);
        rects[i].w = rects[i].h = s;
        area += double(s) * s;
        widest = std::max(widest, s);
    }
    width_ = std::max(widest, static_cast<int>(std::ceil(std::sqrt(area))));
    if (width_ > options_.max_size)
        throw InvalidInput("paint atlas: " + std::to_string(fragments_.size()) + " fragments need more than " +
                           std::to_string(options_.max_size) + " texels across; lower texels_per_mm");
    packer_ = std::make_unique<Packer>();
    packer_->nodes.resize(static_cast<std::size_t>(width_));
    stbrp_init_target(&packer_->context, width_, options_.max_size, packer_->nodes.data(), width_);
    if (!rects.empty() && !stbrp_pack_rects(&packer_->context, rects.data(), static_cast<int>(rects.size())))
        throw InvalidInput("paint atlas: the fragments do not fit in " + std::to_string(options_.max_size) +
                           " texels; lower texels_per_mm");
    used_height_ = 1;
    for (const stbrp_rect& r : rects) used_height_ = std::max(used_height_, r.y + r.h);
    height_ = std::min(options_.max_size, used_height_ + static_cast<int>(std::ceil(options_.headroom * used_height_)) + 8);
    packer_->context.height = height_;  // later fragments must land inside the image
    rgba_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4, 255);
    for (std::size_t i = 0; i < fragments_.size(); ++i) fragments_[i].r = {rects[i].x, rects[i].y, rects[i].w, rects[i].h};
    for (std::size_t i = 0; i < flat.size(); ++i) {
        const stbrp_rect& r = rects[fragments_.size() + i];
        colours_.push_back({flat[i], {r.x, r.y, r.w, r.h}});
    }
    for (auto& [c, r] : colours_)
        for (int y = r.y; y < r.y + 3; ++y)
            for (int x = r.x; x < r.x + 3; ++x) {
                std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4];
                p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
            }
    for (std::size_t i = 0; i < fragments_.size(); ++i) {
        const std::uint32_t f0 = fragments_[i].face[0], f1 = fragments_[i].face[1];
        slots_[f0].rect = static_cast<int>(i);
        if (f1 != kNoFace) slots_[f1].rect = static_cast<int>(i);
        set_fragment_uvs(static_cast<int>(i));
    }
    // Phase 2, fragments split over the cores: their texels (gutters included) are disjoint.
    std::vector<int> all(fragments_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    bake_fragments(field, all);
    for (std::uint32_t f = 0; f < F; ++f) {
        if (!t.valid(f) || painted[f]) continue;
        Vec2 c;
        colour_texel(face_colour[f], c);
        slots_[f].uv = {c, c, c};
    }
}

// Makes the image taller (rows are appended, so no texel moves); false at max_size.
bool TextureAtlas::grow() {
    if (height_ >= options_.max_size) return false;
    height_ = std::min(options_.max_size, height_ + std::max(16, height_ / 2));
    packer_->context.height = height_;
    rgba_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4, 255);
    grown_ = true;
    return true;
}

bool TextureAtlas::allocate(int w, int h, AtlasRect& out) {
    stbrp_rect r{};
    r.w = w, r.h = h;
    for (;;) {
        if (stbrp_pack_rects(&packer_->context, &r, 1) && r.was_packed) break;
        if (!grow()) return false;
    }
    out = {r.x, r.y, r.w, r.h};
    used_height_ = std::max(used_height_, r.y + r.h);
    return true;
}

bool TextureAtlas::colour_texel(Color c, Vec2& centre) {
    for (const auto& [k, r] : colours_)
        if (k == c) {
            centre = {r.x + 1.5, r.y + 1.5};
            return true;
        }
    AtlasRect r;
    if (!allocate(3, 3, r)) return false;
    colours_.push_back({c, r});
    for (int y = r.y; y < r.y + 3; ++y)
        for (int x = r.x; x < r.x + 3; ++x) {
            std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
        }
    centre = {r.x + 1.5, r.y + 1.5};
    return true;
}

// Square layout (interior n × n at the rectangle's corner + 1): the lower triangle maps its edge
// corners (edge, edge+1) to (n, 0), (0, n) and its opposite corner to (0, 0); the upper one its
// edge corners (edge, edge+1) — the same edge run the other way — to (0, n), (n, 0) and its
// opposite corner to (n, n). So both put the shared edge on the same diagonal.
void TextureAtlas::set_fragment_uvs(int i) {
    const Fragment& fr = fragments_[static_cast<std::size_t>(i)];
    const double x0 = fr.r.x + 1, y0 = fr.r.y + 1, n = fr.n;
    for (int s = 0; s < 2; ++s) {
        const std::uint32_t f = fr.face[static_cast<std::size_t>(s)];
        if (f == kNoFace) continue;
        Slot& slot = slots_[f];
        const std::size_t a = static_cast<std::size_t>(slot.edge), b = (a + 1) % 3, o = (a + 2) % 3;
        if (s == 0) {
            slot.uv[o] = {x0, y0};
            slot.uv[a] = {x0 + n, y0};
            slot.uv[b] = {x0, y0 + n};
        } else {
            slot.uv[a] = {x0, y0 + n};
            slot.uv[b] = {x0 + n, y0};
            slot.uv[o] = {x0 + n, y0 + n};
        }
    }
}

namespace {

// Weights (opposite, edge start, edge end) of the point (x, y) of an n-square, for each side;
// outside the triangle they are clamped onto it (the gutter shows the colour at the edge).
Vec3 square_weights(int side, double x, double y, double n, bool clamp) {
    Vec3 w = side == 0 ? Vec3{1 - (x + y) / n, x / n, y / n} : Vec3{(x + y) / n - 1, 1 - x / n, 1 - y / n};
    // side 0: edge start at (n,0) → weight x/n, edge end at (0,n) → y/n.
    // side 1: edge start at (0,n) → weight 1 − x/n, edge end at (n,0) → 1 − y/n.
    if (clamp) {
        for (int k = 0; k < 3; ++k) w[k] = std::max(0.0, w[k]);
        const double s = w.x + w.y + w.z;
        w = (1.0 / s) * w;
    }
    return w;
}

Vec3 to_corner_order(Vec3 w, int edge) {
    Vec3 out;
    const int a = edge, b = (edge + 1) % 3, o = (edge + 2) % 3;
    out[o] = w.x;
    out[a] = w.y;
    out[b] = w.z;
    return out;
}

}  // namespace

void TextureAtlas::bake(const PaintField& field, int i) {
    const Fragment& fr = fragments_[static_cast<std::size_t>(i)];
    if (fr.free) return;
    const int n = fr.n;
    const bool lower = fr.face[0] != kNoFace, upper = fr.face[1] != kNoFace;
    for (int j = -1; j <= n; ++j)
        for (int k = -1; k <= n; ++k) {
            const double x = k + 0.5, y = j + 0.5;
            int s = (upper && (!lower || x + y > n)) ? 1 : 0;
            // Texels more than a texel past the diagonal of a lone triangle are never sampled.
            if (s == 0 && !upper && x + y > n + 1.5) continue;
            if (s == 1 && !lower && x + y < n - 1.5) continue;
            const std::uint32_t f = fr.face[static_cast<std::size_t>(s)];
            const Vec3 w = to_corner_order(square_weights(s, x, y, n, true), slots_[f].edge);
            const Color c = field.color_at(f, w);
            std::uint8_t* p = &rgba_[(static_cast<std::size_t>(fr.r.y + 1 + j) * static_cast<std::size_t>(width_) +
                                      static_cast<std::size_t>(fr.r.x + 1 + k)) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
        }
}

void TextureAtlas::bake_fragments(const PaintField& field, const std::vector<int>& fragments) {
    parallel_ranges(fragments.size(), kMinFragments, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) bake(field, fragments[k]);
    });
    for (int i : fragments) {
        const Fragment& fr = fragments_[static_cast<std::size_t>(i)];
        if (fr.free) continue;
        for (std::uint32_t f : fr.face)
            if (f != kNoFace) last_baked_.push_back(f);
    }
}

void TextureAtlas::release(std::uint32_t face) {
    Slot& s = slots_[face];
    if (s.rect < 0) return;
    Fragment& fr = fragments_[static_cast<std::size_t>(s.rect)];
    for (std::uint32_t& f : fr.face)
        if (f == face) f = kNoFace;
    if (fr.face[0] == kNoFace && fr.face[1] == kNoFace) fr.free = true;
    s.rect = -1;
}

TextureAtlas::Update TextureAtlas::update(const PaintField& field, std::span<const std::uint32_t> dirty) {
    if (field.faces().size() != slots_.size()) {
        build(field);
        return Update::Repacked;
    }
    last_baked_.clear();
    grown_ = false;
    std::vector<int> touched;
    for (std::uint32_t f : dirty) {
        if (!field.faces().valid(f)) continue;
        Slot& s = slots_[f];
        Color c;
        if (field.uniform(f, c)) {
            if (s.rect >= 0) {
                touched.push_back(s.rect);
                release(f);
            }
            Vec2 centre;
            if (!colour_texel(c, centre)) {
                build(field);
                return Update::Repacked;
            }
            s.uv = {centre, centre, centre};
            last_baked_.push_back(f);
            continue;
        }
        const int n = fragment_side(field, f);
        if (s.rect >= 0 && fragments_[static_cast<std::size_t>(s.rect)].n >= n) {
            touched.push_back(s.rect);
            continue;
        }
        if (s.rect >= 0) {
            touched.push_back(s.rect);
            release(f);
        }
        // A free fragment of a fitting size, else new space above the packing.
        int chosen = -1;
        for (std::size_t i = 0; i < fragments_.size(); ++i)
            if (fragments_[i].free && fragments_[i].n >= n && fragments_[i].n <= 2 * n &&
                (chosen < 0 || fragments_[i].n < fragments_[static_cast<std::size_t>(chosen)].n))
                chosen = static_cast<int>(i);
        if (chosen < 0) {
            Fragment fr;
            fr.n = n;
            if (!allocate(n + 2, n + 2, fr.r)) {
                build(field);
                return Update::Repacked;
            }
            fragments_.push_back(fr);
            chosen = static_cast<int>(fragments_.size() - 1);
        }
        Fragment& fr = fragments_[static_cast<std::size_t>(chosen)];
        fr.free = false;
        fr.face = {f, kNoFace};
        s.rect = chosen;
        s.side = 0;
        s.edge = 0;
        set_fragment_uvs(chosen);
        touched.push_back(chosen);
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    bake_fragments(field, touched);
    return grown_ ? Update::Grown : Update::InPlace;
}

std::optional<TextureAtlas::TexelSource> TextureAtlas::texel_source(int x, int y) const {
    for (const Fragment& fr : fragments_) {
        if (fr.free) continue;
        const int k = x - fr.r.x - 1, j = y - fr.r.y - 1;
        if (k < 0 || j < 0 || k >= fr.n || j >= fr.n) continue;
        const double px = k + 0.5, py = j + 0.5;
        const int s = px + py > fr.n ? 1 : 0;
        const std::uint32_t f = fr.face[static_cast<std::size_t>(s)];
        if (f == kNoFace) return std::nullopt;
        const Vec3 w = square_weights(s, px, py, fr.n, false);
        if (w.x < -1e-12 || w.y < -1e-12 || w.z < -1e-12) return std::nullopt;
        return TexelSource{f, to_corner_order(w, slots_[f].edge)};
    }
    return std::nullopt;
}

std::vector<AtlasRect> TextureAtlas::rects() const {
    std::vector<AtlasRect> out;
    for (const Fragment& fr : fragments_)
        if (!fr.free) out.push_back(fr.r);
    for (const auto& c : colours_) out.push_back(c.second);
    return out;
}

double TextureAtlas::density() const {
    double a = 0;
    for (const AtlasRect& r : rects()) a += double(r.w) * r.h;
    return a / (double(width_) * used_height_);
}

}  // namespace easytoy
