// Menus, recent files and the help guide. Menus repeat the toolbar actions (one level deep, no
// nested panels needed) and add the file operations.
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

#include "app/color_legend.h"
#include "app/editor.h"
#include "app/main_window.h"

namespace easytoy {

namespace {
constexpr int kMaxRecent = 8;
}

void MainWindow::build_menus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    connect(make_action("file_new", tr("New"), "", {QKeySequence::New}, tr("Start an empty design")), &QAction::triggered,
            this, &MainWindow::file_new);
    connect(make_action("file_open", tr("Open…"), "", {QKeySequence::Open}, tr("Open a .etoy project")),
            &QAction::triggered, this, &MainWindow::file_open);
    connect(make_action("file_save", tr("Save"), "", {QKeySequence::Save}, tr("Save the project")), &QAction::triggered,
            this, &MainWindow::file_save);
    connect(make_action("file_save_as", tr("Save As…"), "", {QKeySequence::SaveAs}, tr("Save the project under a new name")),
            &QAction::triggered, this, &MainWindow::file_save_as);
    connect(make_action("file_import", tr("Import mesh…"), "", {QKeySequence(Qt::CTRL | Qt::Key_I)},
                        tr("Add an OBJ, PLY, STL, OFF or GLB mesh as a new object")),
            &QAction::triggered, this, &MainWindow::import_mesh);
    connect(make_action("file_export", tr("Export…"), "", {QKeySequence(Qt::CTRL | Qt::Key_E)},
                        tr("Write the visible objects as GLB, OBJ, STL or PLY")),
            &QAction::triggered, this, &MainWindow::export_scene);
    connect(make_action("file_quit", tr("Quit"), "", {QKeySequence::Quit}, tr("Close EasyToy")), &QAction::triggered, this,
            &QWidget::close);
    file->addActions({action("file_new"), action("file_open")});
    recent_menu_ = file->addMenu(tr("Open recent"));
    connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::rebuild_recent_menu);
    file->addActions({action("file_save"), action("file_save_as")});
    file->addSeparator();
    file->addActions({action("file_import"), action("file_export")});
    file->addSeparator();
    file->addAction(action("file_quit"));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions({action("undo"), action("redo")});
    edit->addSeparator();
    edit->addActions({action("copy"), action("delete"), action("rotate_ccw"), action("rotate_cw"), action("grow"),
                      action("shrink"), action("paint_custom")});

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addActions({action("zoom_in"), action("zoom_out"), action("fit_all")});
    view->addSeparator();
    for (const char* n : {"view_front", "view_back", "view_left", "view_right", "view_top", "view_bottom"})
        view->addAction(action(n));
    view->addSeparator();
    for (const char* n : {"render_shaded", "render_wireframe", "render_wire_shaded", "render_translucent",
                          "opacity_more", "opacity_less"})
        view->addAction(action(n));
    view->addSeparator();
    view->addActions({action("reference_open"), action("reference_show"), action("reference_width"),
                      action("reference_remove")});
    view->addSeparator();
    view->addActions({action("parts_view"), action("patterns_view"), action("paint_layers")});
    view->addSeparator();
    for (QToolBar* tb : findChildren<QToolBar*>()) view->addAction(tb->toggleViewAction());
    connect(make_action("reset_layout", tr("Reset layout"), "", {}, tr("Put the toolbars back where they started")),
            &QAction::triggered, this, &MainWindow::reset_layout);
    view->addAction(action("reset_layout"));
    view->addAction(action("debug_overlay"));

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    for (const char* n : {"tool_select", "tool_orbit", "tool_pan", "tool_reference", "tool_sketch", "edit_curve",
                          "tool_deform_disk", "tool_deform_articulate", "tool_deform_box"})
        tools->addAction(action(n));
    tools->addSeparator();
    for (const char* n : {"tool_merge", "tool_cut", "tool_symmetrize", "symmetrize_lr"}) tools->addAction(action(n));
    tools->addSeparator();
    for (const char* n : {"add_sphere", "add_cylinder", "add_cube", "add_cone"}) tools->addAction(action(n));
    tools->addSeparator();
    for (const char* n : {"tool_region", "region_clear", "simplify", "smooth", "refine"}) tools->addAction(action(n));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    connect(make_action("help_guide", tr("Guide to tools and shortcuts"), "", {QKeySequence::HelpContents},
                        tr("How to use EasyToy")),
            &QAction::triggered, this, &MainWindow::show_help);
    help->addAction(action("help_guide"));
}

void MainWindow::rebuild_recent_menu() {
    recent_menu_->clear();
    const QStringList files = QSettings().value("recent_files").toStringList();
    for (const QString& f : files) {
        QAction* a = recent_menu_->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybe_save()) open_project(f);
        });
    }
    if (files.isEmpty()) recent_menu_->addAction(tr("(none yet)"))->setEnabled(false);
}

void MainWindow::add_recent(const QString& path) {
    QSettings settings;
    QStringList files = settings.value("recent_files").toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > kMaxRecent) files.removeLast();
    settings.setValue("recent_files", files);
}

// The guide: a first toy step by step, then every tool and shortcut. A scrolling, resizable
// dialog no taller than the screen (a message box grew to the text's 2,135 px, its OK button
// off-screen); Esc or Close shuts it.
void MainWindow::show_help() {
    QDialog box(this);
    box.setObjectName("guide_dialog");
    box.setWindowTitle(tr("EasyToy guide"));
    auto* text = new QTextBrowser(&box);
    text->setObjectName("guide_text");
    text->setOpenExternalLinks(false);
    text->setHtml(tr(
        "<h3>EasyToy</h3>"
        "<p>Design a plush toy from simple round parts. World units are millimetres.</p>"
        "<b>Your first toy, step by step</b><ol>"
        "<li><b>Draw the body.</b> Press <i>S</i> (Sketch curve) and drag a closed shape in the front view; end "
        "near where you started."
        "<br><img src=':/guide/step-body.png' width='180'></li>"
        "<li><b>Inflate it.</b> Press <i>Enter</i>: the curve becomes a round part. Up/Down make it thicker or "
        "flatter."
        "<br><img src=':/guide/step-inflate.png' width='180'></li>"
        "<li><b>Add the head, ears, arms.</b> Sketch and inflate more parts, or add a sphere with <i>Alt+1</i>; "
        "move them with Select <i>V</i> so they overlap the body."
        "<br><img src=':/guide/step-parts.png'></li>"
        "<li><b>Join them.</b> Press <i>M</i> (Merge) and draw a stroke from the body into each part."
        "<br><img src=':/guide/step-merge.png' width='220'></li>"
        "<li><b>Paint the face.</b> Pick a swatch, press <i>P</i> and draw the eyes and mouth on the surface."
        "<br><img src=':/guide/step-paint.png'></li>"
        "<li><b>Sew it.</b> Select the toy and press <i>Shift+N</i> (Outline seam): front and back pieces. Open the "
        "Patterns view <i>Ctrl+P</i> to see them and <i>Ctrl+Shift+E</i> to print the pattern at 1:1."
        "<br><img src=':/guide/step-sew.png'></li></ol>"
        "<p>Every step can be undone with Ctrl+Z. Save with Ctrl+S.</p>"
        "<b>Navigation toolbar (top)</b><table>"
        "<tr><td>Select/Move <i>V</i></td><td>click selects, drag moves in the screen plane; the round handle "
        "above the selection turns it (Shift: 15° steps), the square one at its corner scales it</td></tr>"
        "<tr><td>Orbit <i>O</i>, Pan <i>H</i></td><td>left drag turns / slides the view</td></tr>"
        "<tr><td>Any tool</td><td>Alt+drag orbits, Alt+Shift+drag pans (no middle button needed); "
        "middle drag orbits, Shift+middle pans; the wheel zooms at the cursor</td></tr>"
        "<tr><td>Zoom <i>+ / −</i>, Fit all <i>Home</i> or <i>F</i></td><td></td></tr>"
        "<tr><td>Views</td><td>1 front, 3 right, 7 top (number pad or digits); Ctrl+1 back, Ctrl+3 left, "
        "Ctrl+7 bottom</td></tr>"
        "<tr><td>Render</td><td>F5 shaded, F6 wireframe, F7 wireframe over shaded, F8 translucent; "
        "Shift+F8 / Ctrl+F8 opacity</td></tr>"
        "<tr><td>Reference image</td><td>Ctrl+Shift+B open, B show/hide, Shift+B move (drag) and scale (wheel), "
        "Alt+B type its width in mm, Ctrl+Alt+B remove it. Each view has its own drawing, shown only in that "
        "view</td></tr>"
        "</table><b>Primitives toolbar (left)</b><p>Sphere Alt+1, cylinder Alt+2, cube Alt+3, cone Alt+4, added at "
        "the view centre with the size in the box below them (hold Shift on the button, then click where it goes: on "
        "a surface or on the view plane); then drag it where it belongs.</p>"
        "<b>Modeling toolbar (left)</b><table>"
        "<tr><td>Sketch curve <i>S</i></td><td>drag draws a curve on the screen plane; end near the start to close "
        "it. Click a curve to add a control point, right-click a control point to delete it, drag one to move it "
        "(an inflated part follows). Curves drawn in another view show dashed and are edited in their own view</td></tr>"
        "<tr><td>Inflate <i>Enter</i></td><td>(or double-click inside a closed curve) makes a round part with the "
        "curve as its outline; Shift+click curves inside it first to make holes</td></tr>"
        "<tr><td>Thickness <i>Up / Down</i></td><td>(Shift: finer) or right drag: the thickness r of the selected "
        "part, shown by the gauge's ellipse (1, r); r = 1 is round</td></tr>"
        "<tr><td>Edit curve <i>E</i></td><td>gets the selected part's curve back in the Sketch tool, in the view it "
        "was drawn in</td></tr>"
        "<tr><td>Local disk <i>D</i></td><td>click a part: the arrow is the normal at the disk's centre, the coloured "
        "disk what moves; Up/Down change its radius; drag along the arrow to extrude, against it to intrude</td></tr>"
        "<tr><td>Articulate <i>J</i></td><td>click a joint, then the bone's end; drag the end to turn the part beyond "
        "the joint (Up/Down: the width of the smooth bend)</td></tr>"
        "<tr><td>Bounding box <i>G</i></td><td>click the part and a second point for the axis; drag the box's control "
        "points; click a side to add one, right-click one to delete it</td></tr>"
        "<tr><td>Lasso region <i>L</i></td><td>draw a loop over an object: the faces inside are selected (Shift "
        "at release: through to the back) and stay highlighted until Esc or Clear region <i>Shift+L</i></td></tr>"
        "<tr><td>Simplify <i>Shift+S</i>, Smooth <i>Shift+M</i>, Refine <i>Shift+D</i></td><td>act on the region if "
        "there is one, else on the selected object: halve the triangles, smooth (umbrella operator), split each "
        "triangle in four</td></tr>"
        "<tr><td>Merge <i>M</i></td><td>draw a stroke from one part to another, ending near where they meet: they "
        "become one part (its name is the first one's), joined with a small smooth fillet</td></tr>"
        "<tr><td>Cut <i>X</i></td><td>draw a stroke across a part's outline: it is cut along the stroke, straight "
        "into the screen, and the smaller side is removed (Shift: keep both sides, Ctrl: the left side, "
        "Ctrl+Shift: the right side, walking along the stroke)</td></tr>"
        "<tr><td>Symmetrize <i>Y</i></td><td>turn the view so the mirror plane is edge-on, click two points on it "
        "and a third on the side to keep: that side is mirrored onto the other. Shift+Y mirrors the selected "
        "part's left half onto its right about its centre plane in the front view</td></tr>"
        "</table><p>A deformation that makes the surface cross itself is reported in the status bar: undo it. "
        "Copy Ctrl+D, Delete Del, rotate R / Shift+R (15° in the screen plane), "
        "scale ] / [ (10%). They act on the selected object.</p>"
        "<b>Painting toolbar (bottom)</b><table cellpadding='2'>"
        "<tr><td>Swatches, Ctrl+K</td><td>choose the colour to paint with</td></tr>"
        "<tr><td>Base colour <i>Shift+K</i></td><td>the selected object's fabric takes the current colour "
        "(K: choose any)</td></tr>"
        "<tr><td>Paint curve <i>P</i></td><td>draw a line on the surface; then drag its control points (the paint "
        "follows), click on it to add one, right-click one to delete it. Up/Down or the width box: the width of the curve just drawn, at once</td></tr>"
        "<tr><td>Freehand stroke <i>Shift+P</i></td><td>paint as with a brush</td></tr>"
        "<tr><td>Fill <i>Shift+F</i></td><td>draw a closed loop on the surface: the inside takes the colour</td></tr>"
        "<tr><td>Eyedropper <i>I</i></td><td>click the model or the drawing (Shift: the drawing) to take its "
        "colour</td></tr>"
        "<tr><td>Eraser <i>Shift+E</i></td><td>click a paint layer to remove it</td></tr>"
        "<tr><td>Paint layers <i>Ctrl+L</i></td><td>the list of layers: tick to hide, Raise/Lower, Delete, "
        "double-click a curve to edit it</td></tr></table>"
        "<p>Paint stays on the surface through smoothing, refining, deforming, merging and mirroring.</p>"
        "<b>Sewing (modeling toolbar)</b><table cellpadding='2'>"
        "<tr><td>Seam <i>N</i></td><td>draw a sewing line on the surface from any view; Shift when letting go "
        "closes it; start or end on a seam's end to join it; right-click a seam to remove it</td></tr>"
        "<tr><td>Outline seam <i>Shift+N</i></td><td>sew the selected part along its outline as seen now "
        "(front and back pieces)</td></tr>"
        "<tr><td>Seams where parts join <i>Shift+J</i></td><td>sew the selected part round every place where "
        "a part was merged into it: each ear, leg or head its own piece</td></tr>"
        "<tr><td>Suggest seams <i>Ctrl+Shift+N</i></td><td>propose seams for the selected part so every piece "
        "stretches less than the strain target (%1), with few pieces; shown in magenta until you Accept all or "
        "Reject them in the Patterns view</td></tr>"
        "<tr><td>Patterns view <i>Ctrl+P</i></td><td>the flat pieces beside the model (click one to see its "
        "patch; Strain colours them)</td></tr>"
        "<tr><td>Export pattern <i>Ctrl+Shift+E</i></td><td>PDF at 1:1 on A4/Letter with a 50 mm test square, "
        "SVG, DXF, PNG, or the JSON report</td></tr></table>"
        "<b>Edit</b><p>Undo Ctrl+Z, Redo Ctrl+Shift+Z or Ctrl+Y: every edit can be undone.</p>"
        "<b>Files</b><p>Ctrl+N new, Ctrl+O open, Ctrl+S save (.etoy), Ctrl+I import mesh, Ctrl+E export "
        "(GLB, OBJ, STL, PLY). Drop a project, mesh or image on the window to open or import it.</p>"
        "<p>F12 shows the frame times in the view's top-right corner: the last frame, and the mean and max of "
        "the last 30 (drawing, uploading meshes, and the time between two frames), with the triangles "
        "drawn.</p>")
                     .arg(percent_text(editor_->doc().pattern_settings().max_strain)));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &box);
    connect(buttons, &QDialogButtonBox::rejected, &box, &QDialog::reject);
    auto* layout = new QVBoxLayout(&box);
    layout->addWidget(text);
    layout->addWidget(buttons);
    const QRect screen = box.screen() ? box.screen()->availableGeometry() : QRect(0, 0, 1280, 800);
    box.resize(std::min(760, screen.width() * 9 / 10), std::min(900, screen.height() * 8 / 10));
    box.exec();
}

}  // namespace easytoy
