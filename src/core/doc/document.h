// src/core/doc/document.h — the scene a user designs: named objects, the camera, the reference
// drawing, and the undo history. No Qt: the window observes it through change events.
//
// Only Commands mutate the scene (through the low-level mutators below), and only through
// Document::execute / undo / redo, so every edit is undoable and replayable.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/curve/bspline.h"
#include "core/doc/command.h"
#include "core/doc/undo_stack.h"
#include "core/mesh/mesh.h"
#include "core/paint/paint_layer.h"
#include "core/pattern/opening.h"
#include "core/pattern/pattern_settings.h"
#include "core/pattern/seam.h"
#include "core/view/camera.h"

namespace easytoy {

struct StuffedPreview;  // core/doc/preview_build.h
struct PatternCache;    // core/doc/pattern_cache.h

struct SceneObject {
    std::string id;
    MeshPtr mesh;      //!< in the object's local coordinates; shared, never edited in place
    Affine transform;  //!< local → world
    Color base_color{236, 200, 150};
    std::string source_curve;              //!< id of the outline it was inflated from; empty if none
    std::vector<std::string> hole_curves;  //!< ids of the holes' curves
    double thickness = 1.0;                //!< the inflation's r when source_curve is set
    //! The curves it was inflated from before an edit baked it (bake_curves): no longer followed
    //! by the shape, and not drawn as free curves either (they are inside the part now).
    std::vector<std::string> drawn_from;
    double edge_mm = 0;                    //!< the inflation's edge length (0: automatic)
    bool visible = true;
    //! Paint layers, bottom first, anchored on `mesh` (object-local).
    std::vector<PaintLayer> paint;
    //! Sewing lines on the surface, anchored on `mesh` (object-local).
    std::vector<Seam> seams;
    //! Where parts were merged into this one: each merge's intersection curve loops (closed, ids
    //! "join 1", "join 2"…), anchored and carried through edits as seams are. They are not sewn:
    //! the `seam` op with "joins" makes seams of them, as a plush maker sews each limb on as its
    //! own piece. A loop an edit breaks (a later merge over it, a cut) is dropped.
    std::vector<Seam> joins;
    //! Where the sewn object is left open to turn and stuff it (the `opening` op,
    //! pattern/opening.h); an empty seam id: the default rule.
    SeamOpening opening;

    //! The mesh with the transform applied (a copy).
    Mesh world_mesh() const;
};

//! An edit that the shape no longer follows its curves through (merge, cut, smooth, deform…):
//! source_curve and hole_curves move to drawn_from, so a later curve edit leaves it alone.
void bake_curves(SceneObject& object);

//! A sketched curve: an editable cubic B-spline on the view plane of `view`, the camera it was
//! drawn with (its (u, v) are that view's plane coordinates).
struct SceneCurve {
    std::string id;
    BSplineCurve curve;
    Camera view;
};

//! A reference drawing on the view plane of the view it was set in (the paper's Figure 2): the
//! encoded image file as it was opened. It shows only while the camera looks that way, so a front
//! drawing does not stand behind the model in the side view; each view can have its own.
struct Background {
    std::string file_name;             //!< original name, for messages and the project file
    std::vector<std::uint8_t> bytes;   //!< PNG or JPEG, as read
    int width_px = 0, height_px = 0;
    double width_mm = 200;  //!< shown this wide on the view plane
    Vec2 center{};          //!< view-plane position of the image centre (mm), from the world origin's
    bool visible = true;
    //! The view it belongs to: only its orientation counts (orientation_of(): zoom 1, target 0).
    Camera view;
    friend bool operator==(const Background&, const Background&) = default;
};

enum class ChangeKind {
    ObjectAdded,
    ObjectRemoved,
    ObjectChanged,
    CurveAdded,
    CurveRemoved,
    CurveChanged,
    CameraChanged,
    BackgroundChanged,
    PatternSettingsChanged,
    Reset,
    History
};

struct ChangeEvent {
    ChangeKind kind;
    std::string id;  //!< the object concerned, when there is one
};

class Document {
public:
    Document() = default;
    Document(const Document&) = delete;
    Document& operator=(const Document&) = delete;

    // --- reading the scene ---
    const std::vector<SceneObject>& objects() const { return objects_; }
    const SceneObject* find_object(std::string_view id) const;
    //! \throw InvalidInput "there is no object named …" listing the names there are
    const SceneObject& object(std::string_view id) const;
    std::size_t index_of(std::string_view id) const;
    //! `stem` if free, else stem_2, stem_3, …
    std::string unique_id(std::string_view stem) const;
    //! The first seam label (A, B, …) that no seam of the scene has, nor a seam of `object` (the
    //! edited copy of one of its objects, whose seams may not be in the scene yet): outline seams
    //! of the ears, the muzzle and the body get letters of their own, so the letters on the
    //! pieces say which edges go together. The seams of `pending` (edited objects of the same
    //! step, not in the scene yet) count as taken too.
    std::string free_seam_label(const SceneObject& object, const std::vector<SceneObject>& pending = {}) const;
    const std::vector<SceneCurve>& curves() const { return curves_; }
    const SceneCurve* find_curve(std::string_view id) const;
    //! \throw InvalidInput "there is no curve named …"
    const SceneCurve& curve(std::string_view id) const;
    //! True when `id` names an object or a curve (they share one name space).
    bool name_taken(std::string_view id) const { return find_object(id) || find_curve(id); }
    const Camera& camera() const { return camera_; }
    //! The reference drawings, at most one per view orientation, in the order of their views
    //! (preset, yaw, pitch), so the same drawings are always stored alike.
    const std::vector<Background>& backgrounds() const { return backgrounds_; }
    //! The drawing of the view that looks like `view` (same_orientation), nullptr if none.
    const Background* background_in(const Camera& view) const;
    //! The drawing of the current view (the one the window shows), nullptr if none.
    const Background* background() const { return background_in(camera_); }
    //! How patterns are made and printed (seam allowance, paper…); edited by the patterns op.
    const PatternSettings& pattern_settings() const { return pattern_settings_; }

    // --- editing through commands ---
    //! Applies the command and records it for undo. If apply() throws, nothing is recorded and
    //! the scene is unchanged (the command's strong guarantee); the exception propagates.
    void execute(std::unique_ptr<Command> command);
    //! execute(), then the command joins the newest undo step when that step takes it
    //! (UndoStack::push_merged): the caller knows both are one gesture. True when merged.
    bool execute_merged(std::unique_ptr<Command> command);
    bool can_undo() const { return history_.can_undo(); }
    bool can_redo() const { return history_.can_redo(); }
    //! Undoes the newest command; false when there is none.
    bool undo();
    bool redo();
    const UndoStack& history() const { return history_; }
    void set_history_budget(std::size_t bytes) { history_.set_budget(bytes); }
    //! Bytes held by the undo history beyond what the scene shows.
    std::size_t history_bytes() const;

    //! The colour the eyedropper picked last (pick_color); paint steps may say "color": "picked".
    //! Like the camera, not an edit.
    const std::optional<Color>& picked_color() const { return picked_color_; }
    void set_picked_color(std::optional<Color> c) { picked_color_ = c; }
    //! The last stuffed-toy preview (the preview op), for exporting; null when none. Derived, not
    //! an edit: any later edit makes it stale, and it is not saved.
    const std::shared_ptr<const StuffedPreview>& preview() const { return preview_; }
    void set_preview(std::shared_ptr<const StuffedPreview> p) { preview_ = std::move(p); }
    //! The patterns built last and what they were built from (pattern_cache.h decides whether
    //! they still hold). Derived, not an edit, not saved; filled while reading, hence const.
    const std::shared_ptr<const PatternCache>& pattern_cache() const { return pattern_cache_; }
    void set_pattern_cache(std::shared_ptr<const PatternCache> c) const { pattern_cache_ = std::move(c); }

    //! Camera changes are not edits (not undoable), as in every modelling program.
    void set_camera(const Camera& camera);

    //! Everything removed: empty scene, default camera, no reference drawing, empty history.
    void reset();
    //! True when the scene differs from the last mark_saved() (or from the empty start).
    bool modified() const { return history_.state() != saved_state_; }
    void mark_saved() { saved_state_ = history_.state(); notify({ChangeKind::History, {}}); }
    //! The scene counts as modified until the next mark_saved() (a recovered design).
    void mark_unsaved() { saved_state_ = ~std::uint64_t{0}; notify({ChangeKind::History, {}}); }

    // --- change notification ---
    using Listener = std::function<void(const ChangeEvent&)>;
    int subscribe(Listener listener);
    void unsubscribe(int token);

    // --- low-level mutators, for Commands and the project reader only ---
    void insert_object(SceneObject object, std::size_t index);
    SceneObject take_object(std::string_view id);
    //! Replaces the object with the same id (mesh, transform, colour…).
    void replace_object(SceneObject object);
    //! Sets the drawing of `view`'s orientation (replacing the one there), or removes it with
    //! nullopt; the other views' drawings stay. The drawing's own `view` is set from `view` unless
    //! it already looks that way.
    void set_background(const Camera& view, std::optional<Background> background);
    //! Replaces every drawing (the project reader); two for one view: the last one stays.
    void set_backgrounds(std::vector<Background> backgrounds);
    void set_pattern_settings(const PatternSettings& settings);
    void insert_curve(SceneCurve curve, std::size_t index);
    SceneCurve take_curve(std::string_view id);
    void replace_curve(SceneCurve curve);
    void notify(const ChangeEvent& event);

private:
    std::vector<const Mesh*> current_meshes() const;

    std::vector<SceneObject> objects_;
    std::vector<SceneCurve> curves_;
    Camera camera_;
    std::vector<Background> backgrounds_;
    PatternSettings pattern_settings_;
    std::optional<Color> picked_color_;
    std::shared_ptr<const StuffedPreview> preview_;
    mutable std::shared_ptr<const PatternCache> pattern_cache_;
    UndoStack history_;
    std::uint64_t saved_state_ = 0;
    std::vector<std::pair<int, Listener>> listeners_;
    int next_token_ = 1;
};

}  // namespace easytoy
