#include "app/viewport.h"

#include <QGuiApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/curve_overlay.h"
#include "app/region_selection.h"
#include "app/seam_overlay.h"
#include "app/editor.h"
#include "app/tools/tool.h"

namespace easytoy {

Viewport::Viewport(Editor& editor, QWidget* parent) : QOpenGLWidget(parent), editor_(editor) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    // The right button edits (the Sketch tool deletes control points with it): no context menu.
    setContextMenuPolicy(Qt::PreventContextMenu);
    setMinimumSize(320, 240);
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (e.kind == ChangeKind::BackgroundChanged || e.kind == ChangeKind::Reset) renderer_.background_changed();
        if (e.kind != ChangeKind::History) update();
    });
    connect(&editor_, &Editor::selection_changed, this, [this] { update(); });
}

Viewport::~Viewport() {
    // The context outlives this part of the object (QOpenGLWidget's destructor destroys it): its
    // aboutToBeDestroyed must not call cleanup_gl on a Viewport that is already gone (UBSan).
    if (context()) disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::cleanup_gl);
    cleanup_gl();
}

void Viewport::cleanup_gl() {
    if (!context()) return;
    makeCurrent();
    renderer_.release();
    doneCurrent();
}

void Viewport::initializeGL() {
    const QSurfaceFormat f = context()->format();
    if (f.majorVersion() < 3 || (f.majorVersion() == 3 && f.minorVersion() < 3)) {
        gl_error_ = tr("EasyToy needs OpenGL 3.3; this display offers %1.%2")
                        .arg(f.majorVersion())
                        .arg(f.minorVersion());
        emit gl_failed(gl_error_);
        return;
    }
    try {
        renderer_.initialize();
    } catch (const std::exception& e) {
        gl_error_ = tr("OpenGL could not start: %1").arg(e.what());
        emit gl_failed(gl_error_);
        return;
    }
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::cleanup_gl, Qt::UniqueConnection);
}

void Viewport::paintGL() {
    if (!gl_error_.isEmpty()) {
        QPainter p(this);
        p.fillRect(rect(), QColor(60, 60, 60));
        p.setPen(Qt::white);
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, gl_error_);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    double interval_ms = -1;
    if (overlay_) {
        if (frame_clock_.isValid()) interval_ms = double(frame_clock_.nsecsElapsed()) / 1e6;
        frame_clock_.start();
    }
    state_.camera = editor_.doc().camera();
    state_.selected = editor_.selected();
    state_.width_px = std::max(1, int(std::lround(width() * devicePixelRatioF())));
    state_.height_px = std::max(1, int(std::lround(height() * devicePixelRatioF())));
    renderer_.render(editor_.doc(), state_);
    state_.preview_moved.clear();  // drawn: the next frame's moves start from here
    {
        QPainter p(this);
        p.setRenderHint(QPainter::Antialiasing);
        if (!tool_ || !tool_->shows_curves()) draw_free_curves(p, *this, editor_.doc());
        if (region_) region_->paint(p, *this);
        if (seams_visible_) draw_seams(p, *this, editor_.doc());
        if (!proposed_seams_.empty()) draw_proposed_seams(p, *this, editor_.doc(), proposed_object_, proposed_seams_);
        if (!highlight_.empty()) {
            const QPen front(QColor(245, 140, 30), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
            const QPen back(QColor(245, 140, 30, 170), 2.5, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin);
            const Camera& cam = editor_.doc().camera();
            for (const auto& loop : highlight_) {
                bool facing = true;
                if (highlight_rings_ && loop.size() >= 3) {
                    Vec3 n{};  // Newell's normal: along the outward normal for a ring wound around it
                    for (std::size_t k = 0; k < loop.size(); ++k) n = n + cross(loop[k], loop[(k + 1) % loop.size()]);
                    facing = dot(n, cam.w_axis()) >= 0;
                }
                p.setPen(facing ? front : back);
                QPolygonF poly;
                for (Vec3 w : loop) poly << to_pixel(cam.to_view(w));
                p.drawPolygon(poly);
            }
        }
        if (proposal_.size() >= 2) draw_proposal(p);
        if (tool_) tool_->paint_overlay(p);
        draw_color_legend(p, rect(), legend_, true);
        draw_start_hint(p);
    }
    if (overlay_) {
        // Wait for the GPU so the overlay shows the real cost of the frame, not just submission.
        context()->functions()->glFinish();
        record_frame(double(timer.nsecsElapsed()) / 1e6, renderer_.last_upload_ms(), interval_ms);
        QPainter p(this);
        draw_overlay(p);
    }
}

namespace {
// Appends `value` to a window of at most `size` samples; gives its mean and max.
void push_sample(std::vector<double>& window, double value, std::size_t size, double& mean, double& max) {
    if (window.size() == size) window.erase(window.begin());
    window.push_back(value);
    double sum = 0;
    max = 0;
    for (double x : window) {
        sum += x;
        max = std::max(max, x);
    }
    mean = sum / double(window.size());
}
}  // namespace

void Viewport::record_frame(double frame_ms, double upload_ms, double interval_ms) {
    FrameTimes& t = frame_times_;
    const auto n = std::size_t(kFrameWindow);
    t.frame_ms = frame_ms;
    push_sample(frame_samples_, frame_ms, n, t.frame_mean_ms, t.frame_max_ms);
    t.upload_ms = upload_ms;
    push_sample(upload_samples_, upload_ms, n, t.upload_mean_ms, t.upload_max_ms);
    t.frames = int(frame_samples_.size());
    // Over a second since the last frame: the view was idle, not drawing slowly.
    if (interval_ms >= 0 && interval_ms <= 1000) {
        t.interval_ms = interval_ms;
        push_sample(interval_samples_, interval_ms, n, t.interval_mean_ms, t.interval_max_ms);
        t.intervals = int(interval_samples_.size());
    }
}

QString Viewport::start_hint() const {
    const Document& doc = editor_.doc();
    if (!doc.objects().empty() || !doc.curves().empty() || QGuiApplication::mouseButtons() != Qt::NoButton) return {};
    return tr("Start here: press S and drag a closed shape for the body, then Enter to make it round.\n"
              "Or add a sphere with Alt+1.   F1: the guide, with a first toy step by step.");
}

// A new user saw an empty view and no hint at all; the only text was about seams, the last step.
void Viewport::draw_start_hint(QPainter& p) const {
    const QString text = start_hint();
    if (text.isEmpty()) return;
    QFont font = p.font();
    font.setPointSizeF(font.pointSizeF() * 1.15);
    p.setFont(font);
    const QRect area = rect().adjusted(24, 24, -24, -24);
    QRect box = p.fontMetrics().boundingRect(area, Qt::AlignCenter | Qt::TextWordWrap, text).adjusted(-16, -12, 16, 12);
    box.moveCenter(QPoint(rect().center().x(), rect().top() + rect().height() / 3));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 8, 8);
    p.setPen(QColor(40, 60, 90));
    p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, text);
}

// The proposed dart: a dashed magenta line over a white halo (it must stand out on the orange
// piece outline and on the blue seams), a dot at its tip.
void Viewport::draw_proposal(QPainter& p) const {
    const Camera& cam = editor_.doc().camera();
    QPolygonF line;
    for (Vec3 w : proposal_) line << to_pixel(cam.to_view(w));
    p.setPen(QPen(QColor(255, 255, 255, 220), 6, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(QColor(200, 20, 160), 3, Qt::DashLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(200, 20, 160));
    p.drawEllipse(line.back(), 5, 5);
}

// Small and in the corner away from the tools' labels: three lines of figures, the counters and
// the OpenGL renderer (llvmpipe or a GPU: the figures mean little without it).
void Viewport::draw_overlay(QPainter& p) const {
    const FrameTimes& t = frame_times_;
    const auto ms = [](double x) { return QString::number(x, 'f', x < 10 ? 2 : 1); };
    const auto row = [&](const char* name, double last, double mean, double max) {
        return QStringLiteral("%1 %2 ms  mean %3  max %4").arg(QLatin1String(name), -8).arg(ms(last), ms(mean), ms(max));
    };
    auto* gl = context()->functions();
    const QString gl_name = QString::fromLatin1(reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER)));
    QStringList lines{row("frame", t.frame_ms, t.frame_mean_ms, t.frame_max_ms),
                      row("upload", t.upload_ms, t.upload_mean_ms, t.upload_max_ms),
                      t.intervals ? row("interval", t.interval_ms, t.interval_mean_ms, t.interval_max_ms)
                                  : QStringLiteral("interval -"),
                      tr("%1 frames, %2 triangles, %3 uploads, %4 MB")
                          .arg(t.frames)
                          .arg(renderer_.triangles_drawn())
                          .arg(renderer_.uploads())
                          .arg(double(renderer_.upload_bytes()) / 1e6, 0, 'f', 1),
                      gl_name.left(40)};
    QFont font("monospace");
    font.setStyleHint(QFont::Monospace);
    font.setPointSizeF(std::max(6.0, p.font().pointSizeF() * 0.85));
    p.setFont(font);
    const QString text = lines.join('\n');
    QRect box = p.boundingRect(QRect(0, 0, 2000, 400), Qt::AlignLeft | Qt::AlignTop, text).adjusted(-6, -4, 6, 4);
    box.moveTopRight(QPoint(width() - 8, 8));
    p.fillRect(box, QColor(0, 0, 0, 140));
    p.setPen(QColor(235, 235, 235));
    p.drawText(box.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop, text);
}

void Viewport::set_tool(Tool* tool) {
    if (tool == tool_) return;
    if (tool_) tool_->deactivate();
    tool_ = tool;
    if (tool_) {
        tool_->activate();
        setCursor(tool_->cursor());
    }
}

void Viewport::set_render_mode(RenderMode mode) {
    state_.mode = mode;
    update();
}

void Viewport::set_opacity(double opacity) {
    state_.opacity = float(std::clamp(opacity, 0.05, 1.0));
    update();
}

void Viewport::set_overlay_visible(bool on) {
    overlay_ = on;
    // A fresh window each time it is shown: the figures are of the frames since.
    frame_samples_.clear();
    upload_samples_.clear();
    interval_samples_.clear();
    frame_times_ = {};
    frame_clock_.invalidate();
    update();
}

double Viewport::mm_per_pixel() const { return editor_.doc().camera().view_height_mm() / std::max(1, height()); }

Vec2 Viewport::to_view_plane(QPointF px) const {
    const double s = mm_per_pixel();
    return {(px.x() - width() / 2.0) * s, (height() / 2.0 - px.y()) * s};
}

QPointF Viewport::to_pixel(Vec2 uv) const {
    const double s = mm_per_pixel();
    return {width() / 2.0 + uv.x / s, height() / 2.0 - uv.y / s};
}

void Viewport::orbit(QPointF d) {
    Camera c = editor_.doc().camera();
    // The surface under the cursor follows it: dragging right turns the model to the right.
    c.yaw_deg = std::remainder(c.yaw_deg - 0.4 * d.x(), 360.0);
    c.pitch_deg = std::clamp(c.pitch_deg + 0.4 * d.y(), -90.0, 90.0);
    editor_.doc().set_camera(c);
}

void Viewport::pan(QPointF d) {
    Camera c = editor_.doc().camera();
    const double s = mm_per_pixel();
    c.target = c.target - (d.x() * s) * c.u_axis() + (d.y() * s) * c.v_axis();
    editor_.doc().set_camera(c);
}

void Viewport::zoom_by(double factor, std::optional<QPointF> about) {
    Camera c = editor_.doc().camera();
    const QPointF p = about.value_or(QPointF(width() / 2.0, height() / 2.0));
    const Vec2 before = to_view_plane(p);
    c.zoom = std::clamp(c.zoom * factor, 0.01, 1000.0);
    const double s = c.view_height_mm() / std::max(1, height());
    const Vec2 after{(p.x() - width() / 2.0) * s, (height() / 2.0 - p.y()) * s};
    // Keep the point under the cursor where it is.
    c.target = c.target + (before.x - after.x) * c.u_axis() + (before.y - after.y) * c.v_axis();
    editor_.doc().set_camera(c);
}

void Viewport::set_preset(ViewPreset preset) {
    Camera c = editor_.doc().camera();
    c.preset = preset;
    c.yaw_deg = 0;
    c.pitch_deg = 0;
    editor_.doc().set_camera(c);
}

void Viewport::fit_all() {
    Camera c = editor_.doc().camera();
    double lo_u = std::numeric_limits<double>::infinity(), lo_v = lo_u, hi_u = -lo_u, hi_v = -lo_u;
    for (const SceneObject& o : editor_.doc().objects()) {
        if (!o.visible || !o.mesh) continue;
        for (VertexId v : o.mesh->surface().vertices()) {
            const Vec2 uv = c.to_view(o.transform.apply(o.mesh->position(v)));
            lo_u = std::min(lo_u, uv.x), hi_u = std::max(hi_u, uv.x);
            lo_v = std::min(lo_v, uv.y), hi_v = std::max(hi_v, uv.y);
        }
    }
    if (!(lo_u <= hi_u)) {
        c.target = {};
        c.zoom = 1;
    } else {
        const double aspect = double(std::max(1, width())) / std::max(1, height());
        const double needed = std::max({hi_v - lo_v, (hi_u - lo_u) / aspect, 1.0}) * 1.15;
        c.target = c.target + (0.5 * (lo_u + hi_u)) * c.u_axis() + (0.5 * (lo_v + hi_v)) * c.v_axis();
        c.zoom = std::clamp(Camera::kDefaultViewHeightMm / needed, 0.01, 1000.0);
    }
    editor_.doc().set_camera(c);
}

const MeshPicker& Viewport::picker_for(const SceneObject& o) {
    PickEntry& e = pickers_[o.id];
    // The AABB tree is built once per mesh and placement, not per click or mouse move.
    if (!e.picker || e.mesh != o.mesh || !(e.transform == o.transform)) {
        e.picker = std::make_unique<MeshPicker>(*o.mesh, o.transform);
        e.mesh = o.mesh;
        e.transform = o.transform;
    }
    return *e.picker;
}

std::string Viewport::pick(QPointF px) {
    const Ray ray = editor_.doc().camera().ray(to_view_plane(px));
    std::string best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (auto it = pickers_.begin(); it != pickers_.end();)
        it = editor_.doc().find_object(it->first) ? std::next(it) : pickers_.erase(it);
    for (const SceneObject& o : editor_.doc().objects()) {
        if (!o.visible || !o.mesh) continue;
        if (auto hit = picker_for(o).first_hit(ray); hit && hit->distance < best_distance) {
            best_distance = hit->distance;
            best = o.id;
        }
    }
    return best;
}

void Viewport::set_preview(const std::string& id, Vec3 offset) {
    state_.preview_id = id;
    state_.preview_offset = offset;
    state_.preview_transform.reset();
    update();
}

void Viewport::set_preview_transform(const std::string& id, const Affine& transform) {
    state_.preview_id = id;
    state_.preview_offset = {};
    state_.preview_transform = transform;
    update();
}

void Viewport::set_preview_meshes(std::map<std::string, MeshPtr> meshes) {
    state_.preview_meshes = std::move(meshes);
    state_.preview_moved.clear();
    update();
}

void Viewport::update_preview_mesh(const std::string& id, MeshPtr mesh, const std::vector<VertexId>& moved) {
    const auto it = state_.preview_meshes.find(id);
    if (state_.preview_meshes.size() == 1 && it != state_.preview_meshes.end() && it->second == mesh) {
        // Moves between two frames add up; the renderer takes each vertex once.
        std::vector<VertexId>& all = state_.preview_moved[id];
        all.insert(all.end(), moved.begin(), moved.end());
    } else {
        state_.preview_meshes = {{id, std::move(mesh)}};
        state_.preview_moved.clear();
    }
    update();
}

void Viewport::set_preview_paint(const std::string& id, std::vector<PaintLayer> layers) {
    state_.preview_paint.clear();
    if (!id.empty()) state_.preview_paint[id] = std::move(layers);
    update();
}

void Viewport::set_background_preview(Vec2 offset, double scale) {
    state_.background_offset = offset;
    state_.background_scale = scale;
    update();
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    const bool alt = event->modifiers() & Qt::AltModifier, shift = event->modifiers() & Qt::ShiftModifier;
    if (nav_ == Drag::None && (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && alt))) {
        nav_ = shift ? Drag::Pan : Drag::Orbit;
        nav_last_ = event->position();
        return;
    }
    setFocus();
    if (tool_) tool_->mouse_press(event);
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    if (nav_ != Drag::None) {
        const QPointF d = event->position() - nav_last_;
        nav_last_ = event->position();
        if (nav_ == Drag::Orbit) orbit(d);
        else pan(d);
        return;
    }
    if (tool_) tool_->mouse_move(event);
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (nav_ != Drag::None) {
        if (!(event->buttons() & (Qt::MiddleButton | Qt::LeftButton))) nav_ = Drag::None;
        return;
    }
    if (tool_) tool_->mouse_release(event);
}

void Viewport::mouseDoubleClickEvent(QMouseEvent* event) {
    if (nav_ != Drag::None || event->button() == Qt::MiddleButton || (event->modifiers() & Qt::AltModifier)) {
        mousePressEvent(event);  // navigation treats it as the press it is
        return;
    }
    if (tool_) tool_->mouse_double_click(event);
}

void Viewport::wheelEvent(QWheelEvent* event) {
    if (tool_ && tool_->wheel(event)) return;
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0) zoom_by(std::pow(1.15, steps), event->position());
}

void Viewport::keyPressEvent(QKeyEvent* event) {
    if (tool_ && tool_->key_press(event)) return;
    QOpenGLWidget::keyPressEvent(event);
}

}  // namespace easytoy
