// src/app/viewport.h — the central 3D view: a QOpenGLWidget (OpenGL 3.3 core) that draws the
// Document through the Renderer, maps the mouse to view-plane millimetres with the core Camera,
// hands the left button to the active tool, and navigates (Alt+left orbits, Alt+Shift+left pans,
// middle drag orbits, Shift+middle pans, the wheel zooms about the cursor) in every tool.
#pragma once
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QPointF>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/color_legend.h"
#include "app/renderer.h"
#include "core/mesh/pick.h"

class QPainter;

namespace easytoy {

class Editor;
class RegionSelection;
class Tool;

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit Viewport(Editor& editor, QWidget* parent = nullptr);
    ~Viewport() override;

    void set_tool(Tool* tool);
    //! The lassoed region, drawn over the view in every tool (null: none).
    void set_region(const RegionSelection* region) { region_ = region; }
    Tool* tool() const { return tool_; }

    void set_render_mode(RenderMode mode);
    RenderMode render_mode() const { return state_.mode; }
    void set_opacity(double opacity);
    double opacity() const { return state_.opacity; }
    //! The frame-time overlay (F12): drawn in the top-right corner, and frame_times() measured,
    //! while on.
    void set_overlay_visible(bool on);
    //! What the overlay shows: the last frame and the mean and max over the last kFrameWindow
    //! frames. `frame` is paintGL's work, waited for with glFinish (the renderer's sync and
    //! draw, the painted overlays); `upload` its part spent bringing meshes up to date (CPU
    //! work, buffer uploads and paint re-bakes); `interval` the time between the starts of two
    //! frames (the event loop and the tools' work between them included; a gap over 1 s is idle
    //! time, not a frame, and is not counted). Only measured while the overlay is on.
    struct FrameTimes {
        double frame_ms = 0, frame_mean_ms = 0, frame_max_ms = 0;
        double upload_ms = 0, upload_mean_ms = 0, upload_max_ms = 0;
        double interval_ms = 0, interval_mean_ms = 0, interval_max_ms = 0;
        int frames = 0, intervals = 0;  //!< how many are in the window
    };
    static constexpr int kFrameWindow = 30;
    const FrameTimes& frame_times() const { return frame_times_; }
    //! Seams drawn over the model (on by default).
    void set_seams_visible(bool on) {
        seams_visible_ = on;
        update();
    }
    bool seams_visible() const { return seams_visible_; }
    //! Objects drawn in these per-face colours (a heat map) until called again (empty: none),
    //! with `legend` in the view's bottom-right corner saying what they mean.
    void set_face_colors(std::map<std::string, std::vector<Color>> colors, ColorLegend legend = {}) {
        state_.face_colors = std::move(colors);
        legend_ = state_.face_colors.empty() ? ColorLegend{} : std::move(legend);
        update();
    }
    const ColorLegend& legend() const { return legend_; }
    //! Where to start, shown while the design has no part and no curve and no button is held
    //! (empty otherwise).
    QString start_hint() const;
    //! World polylines drawn highlighted over the model (a pattern piece's patch outline). With
    //! `facing_rings`, each loop is a marker ring wound counter-clockwise around its outward
    //! normal: drawn solid where it faces the viewer, dashed and fainter on the far side.
    void set_highlight(std::vector<std::vector<Vec3>> loops, bool facing_rings = false) {
        highlight_ = std::move(loops);
        highlight_rings_ = facing_rings;
        update();
    }
    //! A proposed dart (Suggest cut): a world polyline from a piece's border to the tip, drawn
    //! over the model until the user accepts or rejects it (empty: none).
    void set_proposal(std::vector<Vec3> path) {
        proposal_ = std::move(path);
        update();
    }
    const std::vector<Vec3>& proposal() const { return proposal_; }
    bool overlay_visible() const { return overlay_; }
    //! Proposed seams (Suggest seams) drawn over `object` in their own colour until replaced
    //! (an empty object id: none).
    void set_proposed_seams(std::string object, std::vector<Seam> seams) {
        proposed_object_ = std::move(object);
        proposed_seams_ = std::move(seams);
        update();
    }

    // --- the one mapping between widget pixels (logical) and view-plane millimetres ---
    double mm_per_pixel() const;
    Vec2 to_view_plane(QPointF px) const;
    QPointF to_pixel(Vec2 uv) const;

    // --- camera moves (not edits: they do not enter the undo history) ---
    void orbit(QPointF delta_px);
    void pan(QPointF delta_px);
    //! factor > 1 magnifies; about a widget point (that point stays put) or the centre.
    void zoom_by(double factor, std::optional<QPointF> about = std::nullopt);
    void set_preset(ViewPreset preset);
    //! Frames every visible object (or the view centre's default when the scene is empty).
    void fit_all();

    //! The visible object under a widget point, empty if none.
    std::string pick(QPointF px);
    //! The picker (AABB tree) of an object with a mesh in its current placement, kept until the
    //! mesh or placement changes: tools that project many points per mouse move share it.
    const MeshPicker& picker_for(const SceneObject& object);

    // --- previews of gestures in progress, drawn but not in the Document ---
    void set_preview(const std::string& id, Vec3 offset);
    //! The object drawn with this local → world transform instead of its own (a thickness being
    //! set is a scale along the local z of an inflated object, so it previews without a new mesh).
    void set_preview_transform(const std::string& id, const Affine& transform);
    void clear_preview() { set_preview({}, {}); }
    //! Objects drawn with these meshes instead of their own until called again (empty: none).
    void set_preview_meshes(std::map<std::string, MeshPtr> meshes);
    //! The object drawn with `mesh`, a copy the caller edits in place through a drag: `moved`
    //! lists the vertices it changed since it last passed the same mesh, and only those (with the
    //! normals around them) are uploaded again. A first call, or another mesh, uploads it whole.
    //! The connectivity must not change; a new shape is a new mesh (set_preview_meshes).
    void update_preview_mesh(const std::string& id, MeshPtr mesh, const std::vector<VertexId>& moved);
    const std::map<std::string, MeshPtr>& preview_meshes() const { return state_.preview_meshes; }
    //! The object drawn with these paint layers until called again (empty id: none).
    void set_preview_paint(const std::string& id, std::vector<PaintLayer> layers);
    Vec3 preview_offset() const { return state_.preview_offset; }
    void set_background_preview(Vec2 offset, double scale);
    Vec2 background_preview_offset() const { return state_.background_offset; }

    const Renderer& renderer() const { return renderer_; }
    //! Set when OpenGL could not start (too old a driver); the message says what is missing.
    const QString& gl_error() const { return gl_error_; }

signals:
    void gl_failed(const QString& message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    void cleanup_gl();
    void record_frame(double frame_ms, double upload_ms, double interval_ms);
    void draw_overlay(QPainter& p) const;
    void draw_proposal(QPainter& p) const;
    //! On an empty design (no part, no curve, nothing being drawn): start_hint(), centred.
    void draw_start_hint(QPainter& p) const;

    struct PickEntry {
        MeshPtr mesh;
        Affine transform;
        std::unique_ptr<MeshPicker> picker;
    };

    Editor& editor_;
    Renderer renderer_;
    RenderState state_;
    Tool* tool_ = nullptr;
    const RegionSelection* region_ = nullptr;
    bool overlay_ = false;
    bool seams_visible_ = true;
    std::vector<std::vector<Vec3>> highlight_;
    bool highlight_rings_ = false;
    std::string proposed_object_;
    ColorLegend legend_;
    std::vector<Seam> proposed_seams_;
    std::vector<Vec3> proposal_;
    QString gl_error_;
    enum class Drag { None, Orbit, Pan } nav_ = Drag::None;
    QPointF nav_last_;
    std::map<std::string, PickEntry> pickers_;
    //! The rolling window of frame_times(): the last kFrameWindow samples of each, oldest first.
    std::vector<double> frame_samples_, upload_samples_, interval_samples_;
    FrameTimes frame_times_;
    QElapsedTimer frame_clock_;  //!< since the last frame's start (invalid before the first)
};

}  // namespace easytoy
