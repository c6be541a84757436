#include "app/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QToolBar>
#include <QDialog>
#include <QTimer>

#include <algorithm>

#include "app/background_job.h"
#include "app/cursor_message.h"
#include "app/editor.h"
#include "app/tools/tool.h"
#include "app/viewport.h"
#include "core/doc/part_names.h"
#include "core/doc/project_file.h"
#include "core/doc/recovery.h"
#include "core/doc/scene_export.h"
#include "core/doc/step_args.h"
#include "core/mesh/io.h"
#include "core/util/errors.h"

void easytoy_init_resources() {
    Q_INIT_RESOURCE(icons);
    Q_INIT_RESOURCE(guide);  // the pictures of the guide's first toy
}

void easytoy_set_surface_format() {
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setSamples(4);
    QSurfaceFormat::setDefaultFormat(f);
}

namespace easytoy {

namespace {

const QStringList kMeshSuffixes = {"obj", "ply", "stl", "off", "glb"};
const QStringList kImageSuffixes = {"png", "jpg", "jpeg"};

std::string utf8_path(const QString& path) { return QFileInfo(path).absoluteFilePath().toStdString(); }

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    easytoy_init_resources();
    setWindowIcon(QIcon(":/icons/easytoy.svg"));
    setAcceptDrops(true);
    editor_ = new Editor(this);
    editor_->set_progress_parent(this);  // long steps show progress with Cancel
    viewport_ = new Viewport(*editor_, this);
    setCentralWidget(viewport_);
    message_ = new CursorMessage(this);
    hint_label_ = new QLabel(this);
    hint_label_->setObjectName("tool_hint");
    statusBar()->addWidget(hint_label_, 1);

    connect(editor_, &Editor::error, this, &MainWindow::show_error);
    connect(editor_, &Editor::warning, this, [this](const QString& w) { statusBar()->showMessage(w, 8000); });
    connect(editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (e.kind == ChangeKind::History || e.kind == ChangeKind::Reset) {
            update_undo_actions();
            update_title();
        }
        if (e.kind == ChangeKind::BackgroundChanged || e.kind == ChangeKind::CameraChanged || e.kind == ChangeKind::Reset)
            sync_background_actions();  // the drawing of the view now shown
    });
    connect(viewport_, &Viewport::gl_failed, this, &MainWindow::show_error);

    // Undo/redo come first: the navigation toolbar starts with them.
    QAction* undo = make_action("undo", tr("Undo"), "undo", {QKeySequence(Qt::CTRL | Qt::Key_Z)}, tr("Undo the last edit"));
    // A tool holding back an edit (a burst of Up/Down presses) lands it first, so undo undoes it.
    connect(undo, &QAction::triggered, this, [this] {
        if (viewport_->tool()) viewport_->tool()->commit_pending();
        editor_->undo();
    });
    QAction* redo = make_action("redo", tr("Redo"), "redo",
                                {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)},
                                tr("Redo the edit undone last"));
    connect(redo, &QAction::triggered, this, [this] {
        if (viewport_->tool()) viewport_->tool()->commit_pending();
        editor_->redo();
    });
    build_actions();
    build_toolbars();
    build_menus();
    update_undo_actions();
    update_title();
    sync_background_actions();
    start_autosave();

    resize(1280, 860);
    default_layout_ = saveState();
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    fit_to_screen();
    // Keys go to the view from the start, and again after every dialog (eventFilter): they went
    // nowhere until a click.
    viewport_->setFocus(Qt::OtherFocusReason);
    qApp->installEventFilter(this);
}

// 1280×860 does not fit a 1280×800 laptop screen: the painting toolbar and the status bar were
// off it. The title bar and borders are not in geometry() before the window is shown, so room
// is left for them.
void MainWindow::fit_to_screen() {
    const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
    if (!s) return;
    const QRect avail = s->availableGeometry();
    constexpr int kFrameW = 16, kFrameH = 48;
    const int frame_w = std::max(kFrameW, frameGeometry().width() - geometry().width());
    const int frame_h = std::max(kFrameH, frameGeometry().height() - geometry().height());
    const QSize fit(std::max(320, std::min(width(), avail.width() - frame_w)),
                    std::max(240, std::min(height(), avail.height() - frame_h)));
    if (fit != size()) resize(fit);
    QPoint at = pos();
    at.setX(std::clamp(at.x(), avail.left(), std::max(avail.left(), avail.right() - fit.width() - frame_w + 1)));
    at.setY(std::clamp(at.y(), avail.top(), std::max(avail.top(), avail.bottom() - fit.height() - frame_h + 1)));
    if (at != pos()) move(at);
}

// A modal dialog of this window closing (a file dialog, the colour dialog, a question, the
// guide): the window is activated again and the view takes the keys, unless another dialog is
// still open.
bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Hide) {
        const auto* dialog = qobject_cast<QDialog*>(watched);
        if (dialog && dialog->isModal() && dialog->parentWidget() && dialog->parentWidget()->window() == this)
            QTimer::singleShot(0, this, [this] {
                if (QApplication::activeModalWidget()) return;
                activateWindow();
                viewport_->setFocus(Qt::ActiveWindowFocusReason);
            });
    }
    return QMainWindow::eventFilter(watched, event);
}

MainWindow::~MainWindow() {
    // The autosave worker uses the recovery writer: let it finish first.
    autosave_job_.reset();
}

void MainWindow::save_layout() const {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
}

void MainWindow::reset_layout() {
    restoreState(default_layout_);
    for (QToolBar* tb : findChildren<QToolBar*>()) tb->show();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybe_save()) {
        event->ignore();
        return;
    }
    save_layout();
    event->accept();
}

bool MainWindow::maybe_save() {
    if (!editor_->doc().modified()) return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                              tr("The design has changes that are not saved. Save them first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                              QMessageBox::Save);
    if (answer == QMessageBox::Save) return file_save();
    return answer == QMessageBox::Discard;
}

void MainWindow::file_new() {
    if (!maybe_save()) return;
    editor_->doc().reset();
    path_.clear();
    update_title();
}

void MainWindow::file_open() {
    if (!maybe_save()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QFileInfo(path_).absolutePath(),
                                                      tr("EasyToy projects (*.etoy)"));
    if (!path.isEmpty()) open_project(path);
}

bool MainWindow::open_path(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == "etoy") return maybe_save() && open_project(path);
    if (kMeshSuffixes.contains(suffix)) return import_mesh_path(path);
    if (kImageSuffixes.contains(suffix)) return open_reference_path(path);
    show_error(tr("%1: not a project (.etoy), a mesh (%2) or an image (PNG, JPEG)")
                   .arg(QFileInfo(path).fileName(), kMeshSuffixes.join(", ")));
    return false;
}

bool MainWindow::open_project(const QString& path) {
    try {
        load_project(editor_->doc(), utf8_path(path));
    } catch (const Error& e) {
        show_error(QString::fromStdString(e.what()));
        return false;
    }
    remember_project_path(path, tr("Opened %1"));
    return true;
}

bool MainWindow::save_project_to(const QString& path) {
    try {
        save_project(editor_->doc(), utf8_path(path));
    } catch (const Error& e) {
        show_error(QString::fromStdString(e.what()));
        return false;
    }
    remember_project_path(path, tr("Saved %1"));
    return true;
}

void MainWindow::remember_project_path(const QString& path, const QString& message) {
    path_ = QFileInfo(path).absoluteFilePath();
    add_recent(path_);
    update_title();
    statusBar()->showMessage(message.arg(QFileInfo(path).fileName()), 4000);
}

bool MainWindow::file_save() { return path_.isEmpty() ? file_save_as() : save_project_to(path_); }

bool MainWindow::file_save_as() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save project"), path_.isEmpty() ? "toy.etoy" : path_,
                                                tr("EasyToy projects (*.etoy)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().toLower() != "etoy") path += ".etoy";
    return save_project_to(path);
}

void MainWindow::import_mesh() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import mesh"), QString(),
                                                      tr("Meshes (*.obj *.ply *.stl *.off *.glb)"));
    if (!path.isEmpty()) import_mesh_path(path);
}

bool MainWindow::import_mesh_path(const QString& path) {
    QString stem = QFileInfo(path).completeBaseName().left(100);
    if (stem.isEmpty()) stem = "mesh";
    const std::string id = readable_unique_name(editor_->doc(), stem.toStdString());
    if (!editor_->run_step({{"op", "import"}, {"id", id}, {"path", utf8_path(path)}})) return false;
    editor_->select(id);
    viewport_->fit_all();
    return true;
}

void MainWindow::export_scene() {
    std::vector<const SceneObject*> objects;
    for (const SceneObject& o : editor_->doc().objects())
        if (o.visible && o.mesh) objects.push_back(&o);
    if (objects.empty()) {
        show_error(tr("There is nothing to export: add an object first"));
        return;
    }
    QString filter;
    const QString base = path_.isEmpty() ? QString("toy") : QFileInfo(path_).absolutePath() + "/" + QFileInfo(path_).completeBaseName();
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export"), base + ".glb",
        tr("glTF binary (*.glb);;Wavefront OBJ (*.obj);;STL (*.stl);;PLY (*.ply)"), &filter);
    if (path.isEmpty()) return;
    if (!QStringList{"glb", "obj", "stl", "ply"}.contains(QFileInfo(path).suffix().toLower())) {
        const int open = filter.indexOf("*."), close = filter.indexOf(')', open);
        path += filter.mid(open + 1, close - open - 1);
    }
    try {
        export_scene_objects(objects, utf8_path(path));
    } catch (const Error& e) {
        show_error(QString::fromStdString(e.what()));
        return;
    }
    statusBar()->showMessage(tr("Exported %1 objects to %2").arg(objects.size()).arg(QFileInfo(path).fileName()), 5000);
}

void MainWindow::open_reference() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open reference image"), QString(),
                                                      tr("Images (*.png *.jpg *.jpeg)"));
    if (!path.isEmpty()) open_reference_path(path);
}

bool MainWindow::open_reference_path(const QString& path) {
    // Centred on the current view, four fifths of its height wide: the drawing appears where the
    // user is looking, whatever the zoom.
    const Camera& c = editor_->doc().camera();
    const Vec2 center = c.to_view(c.target) - c.to_view({0, 0, 0});
    return editor_->run_step({{"op", "background"},
                              {"image", utf8_path(path)},
                              {"width_mm", c.view_height_mm() * 0.8},
                              {"center", to_json(center)}});
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) open_path(url.toLocalFile());
    event->acceptProposedAction();
}

void MainWindow::show_error(const QString& message) {
    message_->show_message(message);
    statusBar()->showMessage(message, 8000);
}

void MainWindow::update_title() {
    const QString name = path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).fileName();
    setWindowTitle(name + "[*] — EasyToy");
    setWindowModified(editor_->doc().modified());
}

void MainWindow::update_undo_actions() {
    const UndoStack& h = editor_->doc().history();
    QAction* undo = action("undo");
    QAction* redo = action("redo");
    undo->setEnabled(h.next_undo() != nullptr);
    redo->setEnabled(h.next_redo() != nullptr);
    undo->setText(h.next_undo() ? tr("Undo %1").arg(QString::fromStdString(h.next_undo()->label())) : tr("Undo"));
    redo->setText(h.next_redo() ? tr("Redo %1").arg(QString::fromStdString(h.next_redo()->label())) : tr("Redo"));
    undo->setToolTip(undo->text() + " (Ctrl+Z)");
    redo->setToolTip(redo->text() + " (Ctrl+Shift+Z)");
}

}  // namespace easytoy
