// src/core/paint/paint_field.h — the colour of every surface point given the base colour and the
// paint layers (paper: "3D Painting"), evaluated per face so that baking (atlas.h) can ask for a
// triangle's colours and whether one colour covers it.
//
// For each face the field keeps the visible layers that can touch it, bottom to top:
//   curve/stroke: the faces within width/2 + texel of the path (uniform grid, not all pairs),
//     with the path segments near each face; faces whose normal opposes the path's (the far side
//     of a thin part) are left out, so paint does not bleed through;
//   fill: the faces the closed path crosses (within a texel) and the faces inside it, found by a
//     flood fill from the inside neighbours of the crossed faces, bounded by them (an outside
//     front runs at the same time, so a loop with a gap does not leak over everything).
// A stroke's segment much longer than the others (8 × the median: where it ran off the silhouette
// and came back) is not painted.
// Edges are anti-aliased over one texel: coverage = clamp(signed distance / texel + 1/2, 0, 1),
// where the distance is to the path (curve: width/2 − distance; fill: positive on the left of the
// path seen from outside).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/paint/face_table.h"
#include "core/paint/paint_layer.h"
#include "core/paint/segment_index.h"

namespace easytoy {

class PaintField {
public:
    //! A face's partial layer with more segments than this searches them with a SegmentIndex.
    static constexpr std::uint32_t kIndexedSegments = 16;

    //! O(F) for the face table plus, per layer, O(path · faces near it) (+ O(inside) for fills).
    //! The layers are worked out on the cores at once (util/parallel.h parallel_for, one job a
    //! layer), then put in the per-face lists in stack order on the calling thread: the field is
    //! the same whatever the thread count (~19 ms on one core for 13 layers on 28k faces).
    //! `indexed_segments` only changes the cost, never a colour (the tests compare 0, every
    //! partial face and every fill loop indexed, with none indexed): a fill loop longer than it
    //! finds its flood seeds' side with a SegmentIndex too.
    //! \throw InvalidInput if texel_mm is not positive or a layer has a non-positive width
    PaintField(const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers, double texel_mm,
               std::uint32_t indexed_segments = kIndexedSegments);

    //! Colour at a point of a face (barycentric weights in Mesh::corners order). O(layers on it ·
    //! segments near it), or O(layers on it · log segments) where a face holds more than
    //! kIndexedSegments segments of a layer (segment_index.h: the same colour as measuring them all).
    Color color_at(std::uint32_t face, Vec3 barycentric) const;
    //! True if one colour covers the whole face (then `color` is set).
    bool uniform(std::uint32_t face, Color& color) const;
    //! The faces layer i colours at least partly (ascending).
    const std::vector<std::uint32_t>& faces_touched(std::size_t layer) const { return layers_.at(layer).touched; }

    //! Replaces layer i (e.g. a curve whose control point moved, its path rebuilt) and returns the
    //! faces whose colour may have changed: those it touched before or touches now (ascending).
    std::vector<std::uint32_t> set_layer(std::size_t i, const PaintLayer& layer);
    //! Puts `layer` on top of the stack (a new fill or stroke) and returns the faces it colours
    //! (ascending): O(path · faces near it) (+ O(inside) for a fill), the other layers untouched.
    std::vector<std::uint32_t> add_layer(const PaintLayer& layer);
    //! Takes layer i out of the stack (the ones above move down one) and returns the faces it
    //! coloured (ascending). O(faces it touched + paint entries above it).
    std::vector<std::uint32_t> remove_layer(std::size_t i);
    //! Faces within `radius` of a path (closed: with the segment back to the start), ascending.
    //! Not thread-safe (the face table's grid query keeps a visit stamp).
    std::vector<std::uint32_t> faces_near(std::span<const SurfaceAnchor> path, bool closed, double radius) const;

    const FaceTable& faces() const { return table_; }
    std::size_t layer_count() const { return layers_.size(); }
    double texel_mm() const { return texel_; }
    Color base() const { return base_; }

private:
    struct Segment {
        Vec3 a, b, normal;
    };
    enum class Cover : std::uint8_t { Partial, Full };
    static constexpr std::uint32_t kNoIndex = 0xffffffffu;
    struct Entry {
        std::uint32_t layer;
        Cover cover;
        std::uint32_t first, count;  // into LayerData::face_segments
        std::uint32_t index = kNoIndex;  // into LayerData::indexes: a partial face with many segments
    };
    struct LayerData {
        PaintKind kind = PaintKind::Stroke;
        Color color;
        double half_width = 0;
        std::vector<Segment> segments;
        std::vector<std::uint32_t> touched;
        std::vector<std::uint32_t> face_segments;  // segment indices, grouped per touched face
        std::vector<SegmentIndex> indexes;         // the nearest of a face's segments, when many
        SegmentIndex loop_index;                   // a long fill loop's segments (fill_side), else empty
    };

    //! A layer worked out (work_out_layer) but not yet in per_face_ (publish_layer).
    struct Worked {
        LayerData d;
        std::vector<Entry> entries;              //!< the crossed faces', in face order
        std::vector<std::uint32_t> entry_face;   //!< their faces, ascending
        std::vector<std::uint32_t> inside;       //!< a fill's faces inside the loop, ascending
    };
    //! \throw InvalidInput if a stroke's or curve's width is not positive
    static void check_layer(const PaintLayer& layer);
    //! check_layer, work_out_layer, publish_layer.
    void build_layer(std::size_t i, const PaintLayer& layer);
    //! Everything about layer i that needs no other layer: its segments, the faces within reach,
    //! their cover, a fill's flood. Reads only the face table: thread-safe given distinct
    //! `visits` (null: the table's own stamps, one thread at a time).
    Worked work_out_layer(std::size_t i, const PaintLayer& layer, FaceTable::Visits* visits) const;
    //! Puts a worked-out layer into per_face_ and layers_[i]. O(its faces · layers on them).
    void publish_layer(std::size_t i, Worked&& w);
    void remove_entries(std::size_t i);
    //! Gives a partial entry with many segments a SegmentIndex, so that its texels need not
    //! measure the distance to every one (a huge face crossed by a long path).
    void index_segments(LayerData& d, Entry& e) const;
    //! n: the entry's face's normal (a curve's segments facing away from it were left out).
    double signed_distance(const LayerData& d, const Entry& e, Vec3 p, Vec3 n) const;
    //! Fill: +1 when p is inside the whole loop, −1 outside (seeds of the flood).
    int fill_side(const LayerData& d, Vec3 p) const;

    FaceTable table_;
    Color base_;
    double texel_;
    std::uint32_t indexed_segments_;
    std::vector<LayerData> layers_;
    std::vector<std::vector<Entry>> per_face_;  // ascending layer
};

//! Whether a path is a loop: fills, and curves whose spline is closed.
bool path_is_closed(const PaintLayer& layer);

}  // namespace easytoy
