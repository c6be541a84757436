// The actions, tools and four toolbars of the window. Every action has an icon, a tooltip naming
// it with its shortcut, and does something now: operations of later issues add their actions
// here when they land. Every tool is registered here, in build_tools(), with the ToolManager.
#include <QAction>
#include <QGuiApplication>
#include <QActionGroup>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QIcon>
#include <QInputDialog>
#include <QLabel>
#include <QResizeEvent>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>

#include <algorithm>
#include <cctype>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/paint_state.h"
#include "app/region_selection.h"
#include "app/tools/boolean_tool.h"
#include "app/tools/deform_tools.h"
#include "app/tools/navigate_tool.h"
#include "app/tools/paint_pick_tools.h"
#include "app/tools/paint_tool.h"
#include "app/tools/place_tool.h"
#include "app/tools/reference_tool.h"
#include "app/tools/region_tool.h"
#include "app/tools/seam_tool.h"
#include "app/tools/select_tool.h"
#include "app/tools/sketch_tool.h"
#include "app/tools/tool_manager.h"
#include "app/view_math.h"
#include "app/viewport.h"
#include "core/doc/part_names.h"
#include "core/doc/step_args.h"

namespace easytoy {

QAction* MainWindow::make_action(const QString& name, const QString& text, const QString& icon,
                                 const QList<QKeySequence>& shortcuts, const QString& what) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!icon.isEmpty()) a->setIcon(QIcon(":/icons/" + icon + ".svg"));
    a->setShortcuts(shortcuts);
    a->setShortcutContext(Qt::WindowShortcut);
    QString tip = text;
    tip.remove("…");
    if (!shortcuts.isEmpty()) tip += " (" + shortcuts.front().toString(QKeySequence::NativeText) + ")";
    a->setToolTip(tip);
    a->setStatusTip(what);
    addAction(a);  // shortcuts work even when the action's toolbar is hidden
    actions_.insert(name, a);
    return a;
}

QAction* MainWindow::make_dock_action(QDockWidget* dock, const QString& name, const QString& text, const QString& icon,
                                      const QKeySequence& shortcut, const QString& what) {
    QAction* a = make_action(name, text, icon, {shortcut}, what);
    a->setCheckable(true);
    // A dock whose tab is behind another one is not hidden, only covered (isVisible() is true):
    // what is seen of it says whether it is shown.
    auto seen = [dock] { return !dock->isHidden() && !dock->visibleRegion().isEmpty(); };
    connect(dock, &QDockWidget::visibilityChanged, a, [a](bool on) { a->setChecked(on); });
    connect(a, &QAction::triggered, dock, [dock, a, seen] {
        const bool hide = seen();
        if (hide) {
            dock->close();
        } else {
            dock->show();
            dock->raise();  // a tabbed dock's tab comes to the front
        }
        a->setChecked(!hide);
    });
    return a;
}

void MainWindow::build_actions() {
    // What the tools and the actions share: the lassoed region and the paint colour and width.
    region_ = new RegionSelection(*editor_, this);
    viewport_->set_region(region_);
    connect(region_, &RegionSelection::changed, viewport_, qOverload<>(&Viewport::update));
    paint_state_ = new PaintState(this);
    build_tools();
    build_modeling_actions();
    build_view_actions();
    build_object_actions();
    build_ops_actions();
    build_paint_actions();
    build_pattern_actions();
}

void MainWindow::build_tools() {
    tools_ = new ToolManager(
        *viewport_,
        [this](const QString& name, const QString& text, const QString& icon, const QList<QKeySequence>& shortcuts,
               const QString& what) { return make_action(name, text, icon, shortcuts, what); },
        this);
    connect(tools_, &ToolManager::activated, this, [this](Tool* tool) { hint_label_->setText(tool->hint()); });
    // The note shows for a while; the hint under it (shown again when the note times out)
    // follows the tool's stage, so it never asks again for what was already done.
    connect(tools_, &ToolManager::status, this, [this](Tool* tool, const QString& note) {
        statusBar()->showMessage(note, 8000);
        if (viewport_->tool() == tool) hint_label_->setText(tool->hint());
    });
    // Shift+Add primitive arms it for one click: no action of its own (ToolManager::activate).
    place_tool_ = new PlaceTool(*editor_, *viewport_, this);
    auto* select = new SelectTool(*editor_, *viewport_, this);
    Editor& e = *editor_;
    Viewport& v = *viewport_;
    // Every tool with its action: objectName (the menus, the toolbars and the tests find it by
    // that), text, icon and shortcut; the action's status tip is the tool's hint. The toolbars
    // (build_toolbars, build_paint_toolbar) place the actions by name.
    const struct {
        const char* name;
        QString text;
        const char* icon;
        QKeySequence key;
        Tool* tool;
    } tools[] = {
        {"tool_select", tr("Select/Move"), "select", Qt::Key_V, select},
        {"tool_orbit", tr("Orbit"), "orbit", Qt::Key_O, new NavigateTool(NavigateTool::Mode::Orbit, e, v, this)},
        {"tool_pan", tr("Pan"), "pan", Qt::Key_H, new NavigateTool(NavigateTool::Mode::Pan, e, v, this)},
        {"tool_reference", tr("Move reference image"), "reference_move", QKeySequence(Qt::SHIFT | Qt::Key_B),
         new ReferenceTool(e, v, this)},
        {"tool_sketch", tr("Sketch curve"), "sketch", Qt::Key_S, sketch_tool_ = new SketchTool(e, v, this)},
        {"tool_deform_disk", tr("Local disk deform"), "deform_disk", Qt::Key_D, new DiskDeformTool(e, v, this)},
        {"tool_deform_articulate", tr("Articulate"), "deform_articulate", Qt::Key_J, new ArticulateTool(e, v, this)},
        {"tool_deform_box", tr("Bounding-box deform"), "deform_box", Qt::Key_G, new BoxDeformTool(e, v, this)},
        {"tool_merge", tr("Merge"), "merge", Qt::Key_M, new BooleanTool(BooleanTool::Mode::Merge, e, v, this)},
        {"tool_cut", tr("Cut"), "cut", Qt::Key_X, new BooleanTool(BooleanTool::Mode::Cut, e, v, this)},
        {"tool_symmetrize", tr("Symmetrize"), "symmetrize", Qt::Key_Y,
         new BooleanTool(BooleanTool::Mode::Symmetrize, e, v, this)},
        {"tool_region", tr("Lasso region"), "lasso", Qt::Key_L, new RegionTool(e, v, *region_, this)},
        {"tool_paint_curve", tr("Paint curve"), "paint_curve", Qt::Key_P,
         paint_curve_tool_ = new PaintTool(PaintTool::Mode::Curve, *paint_state_, e, v, this)},
        {"tool_paint_stroke", tr("Freehand stroke"), "paint_stroke", QKeySequence(Qt::SHIFT | Qt::Key_P),
         new PaintTool(PaintTool::Mode::Stroke, *paint_state_, e, v, this)},
        {"tool_fill", tr("Fill region"), "paint_fill", QKeySequence(Qt::SHIFT | Qt::Key_F),
         new PaintTool(PaintTool::Mode::Fill, *paint_state_, e, v, this)},
        {"tool_eyedropper", tr("Eyedropper"), "eyedropper", Qt::Key_I, new EyedropperTool(*paint_state_, e, v, this)},
        {"tool_eraser", tr("Eraser"), "eraser", QKeySequence(Qt::SHIFT | Qt::Key_E), new EraserTool(e, v, this)},
        {"tool_seam", tr("Seam"), "seam", Qt::Key_N, new SeamTool(e, v, this)},
    };
    for (const auto& t : tools) tools_->add(t.name, t.text, t.icon, t.key, t.tool);
    tools_->activate(select);
}

void MainWindow::build_modeling_actions() {
    connect(make_action("edit_curve", tr("Edit curve"), "edit_curve", {Qt::Key_E},
                        tr("Get the curve of the selected inflated part back in the Sketch tool, in the view it was "
                           "drawn in")),
            &QAction::triggered, this, &MainWindow::edit_selected_curve);
    connect(make_action("symmetrize_lr", tr("Symmetrize left to right"), "symmetrize_lr",
                        {QKeySequence(Qt::SHIFT | Qt::Key_Y)},
                        tr("Mirror the left half of the selected part onto its right half, about its centre plane in "
                           "the front view")),
            &QAction::triggered, this, [this] {
                if (const SceneObject* o = editor_->require_selection())
                    editor_->run_step({{"op", "symmetrize"}, {"object", o->id}, {"keep", "left"}});
            });
}

void MainWindow::build_view_actions() {
    connect(make_action("zoom_in", tr("Zoom in"), "zoom_in", {Qt::Key_Plus, Qt::Key_Equal}, tr("Magnify the view")),
            &QAction::triggered, this, [this] { viewport_->zoom_by(1.25); });
    connect(make_action("zoom_out", tr("Zoom out"), "zoom_out", {Qt::Key_Minus}, tr("Show more of the scene")),
            &QAction::triggered, this, [this] { viewport_->zoom_by(0.8); });
    connect(make_action("fit_all", tr("Fit all"), "fit_all", {Qt::Key_Home, Qt::Key_F}, tr("Frame every object")),
            &QAction::triggered, this, [this] { viewport_->fit_all(); });

    // Blender's number-pad keys: 1 front, 3 right, 7 top, Ctrl for the opposite side. The plain
    // digits do the same, for laptops without a number pad.
    struct View {
        const char* name;
        QString text;
        ViewPreset preset;
        Qt::Key key;
        bool ctrl;
    };
    const View views[] = {{"front", tr("Front view"), ViewPreset::Front, Qt::Key_1, false},
                          {"back", tr("Back view"), ViewPreset::Back, Qt::Key_1, true},
                          {"right", tr("Right view"), ViewPreset::Right, Qt::Key_3, false},
                          {"left", tr("Left view"), ViewPreset::Left, Qt::Key_3, true},
                          {"top", tr("Top view"), ViewPreset::Top, Qt::Key_7, false},
                          {"bottom", tr("Bottom view"), ViewPreset::Bottom, Qt::Key_7, true}};
    for (const View& v : views) {
        const Qt::KeyboardModifiers mod = v.ctrl ? Qt::ControlModifier : Qt::NoModifier;
        const QString name = QString("view_") + v.name;
        QAction* a = make_action(name, v.text, name,
                                 {QKeySequence(Qt::KeypadModifier | mod | v.key), QKeySequence(mod | v.key)},
                                 tr("Look at the model from the %1").arg(v.name));
        connect(a, &QAction::triggered, this, [this, p = v.preset] { viewport_->set_preset(p); });
    }

    render_group_ = new QActionGroup(this);
    struct Mode {
        const char* name;
        QString text;
        RenderMode mode;
        Qt::Key key;
    };
    const Mode modes[] = {{"render_shaded", tr("Shaded"), RenderMode::Shaded, Qt::Key_F5},
                          {"render_wireframe", tr("Wireframe"), RenderMode::Wireframe, Qt::Key_F6},
                          {"render_wire_shaded", tr("Wireframe over shaded"), RenderMode::WireframeOverShaded, Qt::Key_F7},
                          {"render_translucent", tr("Translucent"), RenderMode::Translucent, Qt::Key_F8}};
    for (const Mode& m : modes) {
        QAction* a = make_action(m.name, m.text, m.name, {m.key}, tr("Render mode: %1").arg(m.text));
        a->setCheckable(true);
        render_group_->addAction(a);
        connect(a, &QAction::triggered, this, [this, mode = m.mode] {
            viewport_->set_render_mode(mode);
            opacity_slider_->setEnabled(mode == RenderMode::Translucent);
        });
    }
    action("render_shaded")->setChecked(true);

    opacity_slider_ = new QSlider(Qt::Horizontal, this);
    opacity_slider_->setObjectName("opacity_slider");
    opacity_slider_->setRange(5, 100);
    opacity_slider_->setValue(int(viewport_->opacity() * 100));
    opacity_slider_->setFixedWidth(90);
    opacity_slider_->setEnabled(false);
    opacity_slider_->setToolTip(tr("Opacity of objects in translucent mode (Shift+F8 more, Ctrl+F8 less)"));
    connect(opacity_slider_, &QSlider::valueChanged, this, [this](int v) { viewport_->set_opacity(v / 100.0); });
    auto* more = make_action("opacity_more", tr("More opaque"), "", {QKeySequence(Qt::SHIFT | Qt::Key_F8)},
                             tr("Translucent objects hide more of the drawing"));
    connect(more, &QAction::triggered, this, [this] { opacity_slider_->setValue(opacity_slider_->value() + 10); });
    auto* less = make_action("opacity_less", tr("More transparent"), "", {QKeySequence(Qt::CTRL | Qt::Key_F8)},
                             tr("Translucent objects show more of the drawing"));
    connect(less, &QAction::triggered, this, [this] { opacity_slider_->setValue(opacity_slider_->value() - 10); });

    connect(make_action("reference_open", tr("Open reference image…"), "reference_open",
                        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B)},
                        tr("Put a PNG or JPEG drawing behind the model in this view (front, side, back…: each view "
                           "has its own, shown only there)")),
            &QAction::triggered, this, &MainWindow::open_reference);
    QAction* show = make_action("reference_show", tr("Show reference image"), "reference_show", {Qt::Key_B},
                                tr("Show or hide this view's reference drawing"));
    show->setCheckable(true);
    connect(show, &QAction::triggered, this, [this](bool on) {
        if (!editor_->run_step({{"op", "background"}, {"visible", on}})) sync_background_actions();
    });

    connect(make_action("reference_width", tr("Reference image width…"), "", {QKeySequence(Qt::ALT | Qt::Key_B)},
                        tr("Type the drawing's width in millimetres, so the toy comes out at the drawn size")),
            &QAction::triggered, this, [this] {
                const Background* bg = editor_->doc().background();
                if (!bg) return;
                bool ok = false;
                const double w = QInputDialog::getDouble(this, tr("Reference image width"),
                                                         tr("Width of the drawing on the view plane (mm):"), bg->width_mm,
                                                         1.0, 10000.0, 1, &ok);
                if (ok) editor_->run_step({{"op", "background"}, {"width_mm", w}});
            });
    connect(make_action("reference_remove", tr("Remove reference image"), "", {QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_B)},
                        tr("Take this view's drawing away (undo brings it back)")),
            &QAction::triggered, this, [this] { editor_->run_step({{"op", "background"}, {"remove", true}}); });

    QAction* overlay = make_action("debug_overlay", tr("Frame times"), "", {Qt::Key_F12},
                                   tr("The last frame's time, the mean and max of the last 30, and the time between "
                                      "frames, in the view's corner"));
    overlay->setCheckable(true);
    connect(overlay, &QAction::toggled, viewport_, &Viewport::set_overlay_visible);
}

void MainWindow::build_object_actions() {
    const struct {
        PrimitiveShape shape;
        const char* name;
        QString text;
        Qt::Key key;
    } prims[] = {{PrimitiveShape::Sphere, "sphere", tr("Sphere"), Qt::Key_1},
                 {PrimitiveShape::Cylinder, "cylinder", tr("Cylinder"), Qt::Key_2},
                 {PrimitiveShape::Cube, "cube", tr("Cube"), Qt::Key_3},
                 {PrimitiveShape::Cone, "cone", tr("Cone"), Qt::Key_4}};
    for (const auto& p : prims) {
        QAction* a = make_action(QString("add_") + p.name, tr("Add %1").arg(p.text.toLower()), p.name,
                                 {QKeySequence(Qt::ALT | p.key)},
                                 tr("Add a %1 at the view centre (hold Shift to click where it goes); drag it with "
                                    "Select/Move")
                                     .arg(p.text.toLower()));
        connect(a, &QAction::triggered, this, [this, s = p.shape] { add_primitive(s); });
    }
    size_spin_ = new QDoubleSpinBox(this);
    size_spin_->setObjectName("primitive_size");
    size_spin_->setRange(2, 1000);
    size_spin_->setValue(40);
    size_spin_->setDecimals(0);
    size_spin_->setSuffix(" mm");
    size_spin_->setToolTip(tr("Size of new primitives (largest extent, mm)"));

    connect(make_action("copy", tr("Copy"), "copy", {QKeySequence(Qt::CTRL | Qt::Key_D)},
                        tr("Duplicate the selected object beside it")),
            &QAction::triggered, this, &MainWindow::copy_selected);
    connect(make_action("delete", tr("Delete"), "delete", {Qt::Key_Delete, Qt::Key_Backspace},
                        tr("Remove the selected object")),
            &QAction::triggered, this, &MainWindow::delete_selected);
    connect(make_action("rotate_ccw", tr("Rotate left 15°"), "rotate_ccw", {Qt::Key_R},
                        tr("Turn the selected object counter-clockwise in the screen plane")),
            &QAction::triggered, this, [this] { transform_selected(15, 1); });
    connect(make_action("rotate_cw", tr("Rotate right 15°"), "rotate_cw", {QKeySequence(Qt::SHIFT | Qt::Key_R)},
                        tr("Turn the selected object clockwise in the screen plane")),
            &QAction::triggered, this, [this] { transform_selected(-15, 1); });
    connect(make_action("grow", tr("Scale up 10%"), "grow", {Qt::Key_BracketRight}, tr("Make the selected object larger")),
            &QAction::triggered, this, [this] { transform_selected(0, 1.1); });
    connect(make_action("shrink", tr("Scale down 10%"), "shrink", {Qt::Key_BracketLeft},
                        tr("Make the selected object smaller")),
            &QAction::triggered, this, [this] { transform_selected(0, 1 / 1.1); });
}

QToolBar* MainWindow::make_toolbar(const QString& name, const QString& title, Qt::ToolBarArea area) {
    auto* tb = new QToolBar(title, this);
    tb->setObjectName(name);
    tb->setMovable(true);
    tb->setFloatable(true);
    tb->setIconSize(QSize(28, 28));  // fit_toolbar_icons makes them smaller in a low window
    addToolBar(area, tb);
    return tb;
}

void MainWindow::fit_toolbar_icons() {
    // 28 px icons, 24 in a window under 850 px tall (a 1280×800 laptop), where the left columns
    // of 28 px buttons ran past the window's height and hid their last tools behind an arrow.
    const int icon = height() < 850 ? 24 : 28;
    for (const char* name : {"primitives_toolbar", "seams_toolbar", "modeling_toolbar"})
        if (auto* tb = findChild<QToolBar*>(name); tb && tb->iconSize().height() != icon) tb->setIconSize(QSize(icon, icon));
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    fit_toolbar_icons();
}

void MainWindow::build_toolbars() {
    QToolBar* nav = make_toolbar("navigation_toolbar", tr("Navigation"), Qt::TopToolBarArea);
    nav->addAction(action("undo"));
    nav->addAction(action("redo"));
    nav->addSeparator();
    for (const char* n : {"tool_select", "tool_orbit", "tool_pan", "zoom_in", "zoom_out", "fit_all"}) nav->addAction(action(n));
    nav->addSeparator();
    for (const char* n : {"view_front", "view_back", "view_left", "view_right", "view_top", "view_bottom"})
        nav->addAction(action(n));
    nav->addSeparator();
    for (const char* n : {"render_shaded", "render_wireframe", "render_wire_shaded", "render_translucent"})
        nav->addAction(action(n));
    nav->addWidget(opacity_slider_);
    nav->addSeparator();
    for (const char* n : {"reference_open", "reference_show", "tool_reference"}) nav->addAction(action(n));

    QToolBar* prim = make_toolbar("primitives_toolbar", tr("Primitives"), Qt::LeftToolBarArea);
    for (const char* n : {"add_sphere", "add_cylinder", "add_cube", "add_cone"}) prim->addAction(action(n));
    prim->addWidget(size_spin_);
    // What is done to whole parts sits with the parts (the modeling column is full).
    prim->addSeparator();
    for (const char* n : {"copy", "delete", "rotate_ccw", "rotate_cw", "grow", "shrink"}) prim->addAction(action(n));

    // The seams and patterns, the last step of a toy, under the parts (the modeling column ran
    // past a 1280×800 screen with them: its last three hid behind an overflow arrow).
    QToolBar* seams = make_toolbar("seams_toolbar", tr("Seams and patterns"), Qt::LeftToolBarArea);
    for (const char* n : {"tool_seam", "seam_outline", "seam_joins", "seam_suggest", "seams_show", "patterns_view", "pattern_export"})
        seams->addAction(action(n));

    // The modeling tools outgrow one column under the primitives: they get a column of their own.
    addToolBarBreak(Qt::LeftToolBarArea);
    QToolBar* model = make_toolbar("modeling_toolbar", tr("Modeling"), Qt::LeftToolBarArea);
    model->addAction(action("tool_sketch"));
    model->addAction(action("edit_curve"));
    model->addSeparator();
    for (const char* n : {"tool_region", "region_clear", "simplify", "smooth", "refine"}) model->addAction(action(n));
    model->addSeparator();
    for (const char* n : {"tool_deform_disk", "tool_deform_articulate", "tool_deform_box"}) model->addAction(action(n));
    model->addSeparator();
    for (const char* n : {"tool_merge", "tool_cut", "tool_symmetrize", "symmetrize_lr"}) model->addAction(action(n));

    build_paint_toolbar();
}

void MainWindow::edit_selected_curve() {
    const SceneObject* o = editor_->require_selection();
    if (!o) return;
    const SceneCurve* c = o->source_curve.empty() ? nullptr : editor_->doc().find_curve(o->source_curve);
    if (!c) {
        show_error(tr("%1 was not made from a curve (or has been merged, cut or deformed since): there is no curve to "
                      "edit")
                       .arg(QString::fromStdString(o->id)));
        return;
    }
    std::vector<std::string> ids = o->hole_curves;
    ids.push_back(o->source_curve);
    const std::string object = o->id;
    tools_->activate(sketch_tool_);
    // The curve's own view: its control points are edited on the plane they were drawn on.
    editor_->doc().set_camera(c->view);
    sketch_tool_->select_curves(std::move(ids));
    editor_->select(object);
    statusBar()->showMessage(tr("Editing the curve of %1: drag, click or right-click its control points; Up/Down "
                                "change the thickness")
                                 .arg(QString::fromStdString(object)),
                             8000);
}

void MainWindow::add_primitive(PrimitiveShape shape) {
    if (QGuiApplication::keyboardModifiers() & Qt::ShiftModifier) {
        // Shift: the next click in the view says where it goes.
        place_tool_->arm(QString::fromStdString(to_string(shape)),
                         [this, shape](Vec3 centre) { add_primitive_at(shape, centre); },
                         [this] { action("tool_select")->trigger(); });
        tools_->activate(place_tool_);  // no tool button stays checked
        return;
    }
    add_primitive_at(shape, editor_->doc().camera().target);
}

void MainWindow::add_primitive_at(PrimitiveShape shape, Vec3 centre) {
    const std::string name = to_string(shape);
    std::string stem = name;  // "Sphere", "Cube": a readable name for the Parts dock
    if (!stem.empty()) stem[0] = char(std::toupper(static_cast<unsigned char>(stem[0])));
    const std::string id = readable_unique_name(editor_->doc(), stem);
    const double s = size_spin_->value();
    if (editor_->run_step({{"op", "primitive"},
                           {"id", id},
                           {"shape", name},
                           {"center", to_json(centre)},
                           {"size", {s, s, s}}})) {
        editor_->select(id);
        // The new object is ready to be dragged into place.
        action("tool_select")->trigger();
    }
}

void MainWindow::transform_selected(double rotate_deg, double scale) {
    const SceneObject* o = editor_->require_selection();
    if (!o) return;
    nlohmann::json step = {{"op", "transform"}, {"object", o->id}};
    // Rotations turn about the view direction, so "left" is left as seen on screen.
    if (rotate_deg != 0) step["rotate_deg"] = to_json(euler_deg_about_axis(editor_->doc().camera().w_axis(), rotate_deg));
    if (scale != 1) step["scale"] = scale;
    editor_->run_step(step);
}

void MainWindow::copy_selected() {
    const SceneObject* o = editor_->require_selection();
    if (!o) return;
    // Put the copy just right of the original on screen, so both are visible and the copy can be
    // dragged at once.
    const Camera& c = editor_->doc().camera();
    auto [lo, hi] = o->mesh->bounds();
    double lo_u = 1e300, hi_u = -1e300;
    for (int k = 0; k < 8; ++k) {
        const Vec3 p{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
        const double u = c.to_view(o->transform.apply(p)).x;
        lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u);
    }
    const std::string source = o->id, id = copy_name(editor_->doc(), o->id);
    if (editor_->run_step({{"op", "copy"}, {"object", source}, {"id", id}, {"translate", to_json((hi_u - lo_u) * 1.1 * c.u_axis())}}))
        editor_->select(id);
}

void MainWindow::delete_selected() {
    if (const SceneObject* o = editor_->require_selection()) editor_->run_step({{"op", "delete"}, {"object", o->id}});
}

void MainWindow::paint_selected(Color color) {
    if (const SceneObject* o = editor_->require_selection())
        editor_->run_step({{"op", "paint_base"}, {"object", o->id}, {"color", to_string(color)}});
}

void MainWindow::sync_background_actions() {
    // The current view's drawing (each view has its own): no dead menu entries without one.
    const Background* bg = editor_->doc().background();
    action("reference_show")->setChecked(bg && bg->visible);
    action("reference_show")->setEnabled(bg != nullptr);
    action("reference_width")->setEnabled(bg != nullptr);
    action("reference_remove")->setEnabled(bg != nullptr);
}

}  // namespace easytoy
