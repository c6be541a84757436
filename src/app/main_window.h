// src/app/main_window.h — the EasyToy window (the paper's Figure 2): the viewport in the centre,
// four dockable toolbars (navigation top, primitives and modeling left, painting bottom), menus,
// and the status bar with the active tool's hint.
//
// The class is split over seven files, each building one part of the window:
//   main_window.cpp           construction, the dock layout (saved, reset, fitted to the
//                             screen), files (new, open, save, import, export), drops,
//                             reference images, errors, the title and the undo/redo actions
//   main_window_actions.cpp   every tool (registered with the ToolManager, tools/tool_manager.h),
//                             the view and object actions, and the toolbars
//   main_window_ops.cpp       Clear region and the smoothness actions (Simplify, Smooth, Refine)
//   main_window_paint.cpp     the palette, the painting toolbar and the paint layers dock
//   main_window_patterns.cpp  seams, the Patterns and Parts docks, Suggest seams, pattern export
//   main_window_recovery.cpp  autosave and crash recovery
//   main_window_menus.cpp     the menus, recent files and the help guide
// The private members below are grouped by the file that defines them.
#pragma once
#include <QByteArray>
#include <QHash>
#include <QKeySequence>
#include <QList>
#include <QMainWindow>
#include <QString>

#include <memory>
#include <string>

#include "core/model/primitive.h"
#include "core/util/geometry.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QSlider;
class QTimer;
class QToolBar;

namespace easytoy {

template <class T>
class BackgroundJob;
class CursorMessage;
class RecoveryWriter;
class Editor;
class RegionSelection;
class SketchTool;
class Tool;
class ToolManager;
class Viewport;
class PaintState;
class PaintLayersPanel;
class PatternPanel;
class PlaceTool;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // main_window.cpp
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Editor& editor() { return *editor_; }
    Viewport& viewport() { return *viewport_; }
    //! Shrinks and moves the window so that all of it, frame included, is on its screen (done on
    //! start, after the saved geometry is restored).
    void fit_to_screen();
    //! The action with this objectName ("add_sphere", "view_front"…), nullptr if none.
    QAction* action(const QString& name) const { return actions_.value(name, nullptr); }

    //! Opens a .etoy project, imports a mesh, or sets an image as the reference, by extension.
    bool open_path(const QString& path);
    bool open_project(const QString& path);
    bool save_project_to(const QString& path);
    //! After a successful open or save: the window title, recent files, a status message.
    void remember_project_path(const QString& path, const QString& message);
    //! Writes the toolbar layout and window geometry to QSettings (also done on close).
    void save_layout() const;
    //! Puts the toolbars back where they are on a first start.
    void reset_layout();

    // main_window_recovery.cpp
    //! At start: if an earlier EasyToy ended without closing (crash, kill), offers to recover its
    //! design. True when a design was recovered.
    bool offer_recovery();
    //! Where recovery files go: $EASYTOY_RECOVERY_DIR, else the per-user data folder.
    static QString recovery_dir();

protected:
    // main_window.cpp, but resizeEvent (main_window_actions.cpp: it fits the toolbars' icons)
    void closeEvent(QCloseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // main_window_actions.cpp: making actions, docks' View actions and toolbars; every tool, the
    // view (zoom, presets, render modes, reference image) and the object actions.
    QAction* make_action(const QString& name, const QString& text, const QString& icon,
                         const QList<QKeySequence>& shortcuts, const QString& what);
    //! The View action of a dock: shows it and brings its tab to the front, and hides it only when
    //! it is the tab shown (QDockWidget's toggleViewAction closed a dock whose tab was behind
    //! another one, so Ctrl+Shift+L made the Parts tab vanish). Checked while the dock is seen.
    QAction* make_dock_action(QDockWidget* dock, const QString& name, const QString& text, const QString& icon,
                              const QKeySequence& shortcut, const QString& what);
    void build_actions();
    //! Every tool, registered once with tools_: the one list of tools, their actions and shortcuts.
    void build_tools();
    //! Edit curve and Symmetrize left to right, beside the Sketch and Symmetrize tools.
    void build_modeling_actions();
    void build_view_actions();
    void build_object_actions();
    void build_toolbars();
    //! The toolbars' icons sized to the window's height (resizeEvent).
    void fit_toolbar_icons();
    QToolBar* make_toolbar(const QString& name, const QString& title, Qt::ToolBarArea area);
    void add_primitive(PrimitiveShape shape);
    void add_primitive_at(PrimitiveShape shape, Vec3 centre);
    void edit_selected_curve();
    void transform_selected(double rotate_deg, double scale);
    void copy_selected();
    void delete_selected();
    void paint_selected(Color color);
    void sync_background_actions();
    // main_window_ops.cpp: Clear region and the smoothness actions.
    void build_ops_actions();
    void run_smoothness_op(const std::string& op);
    // main_window_paint.cpp: palette, painting toolbar, layers panel.
    void build_paint_actions();
    void build_paint_toolbar();
    void sync_paint_widgets();
    // main_window_patterns.cpp: outline seam, the Patterns and Parts docks, Suggest seams, export.
    void build_pattern_actions();

    // main_window_menus.cpp
    void build_menus();
    void rebuild_recent_menu();
    void add_recent(const QString& path);
    void show_help();

    // main_window_recovery.cpp
    void start_autosave();
    void schedule_autosave();
    void write_autosave();
    void autosave_finished(const QString& error);

    // main_window.cpp
    bool maybe_save();
    void file_new();
    void file_open();
    bool file_save();
    bool file_save_as();
    void import_mesh();
    bool import_mesh_path(const QString& path);
    void export_scene();
    void open_reference();
    bool open_reference_path(const QString& path);
    void show_error(const QString& message);
    void update_title();
    void update_undo_actions();

    Editor* editor_ = nullptr;
    Viewport* viewport_ = nullptr;
    CursorMessage* message_ = nullptr;
    QLabel* hint_label_ = nullptr;
    QHash<QString, QAction*> actions_;
    QActionGroup* render_group_ = nullptr;
    ToolManager* tools_ = nullptr;  //!< every tool and its action (build_tools)
    PlaceTool* place_tool_ = nullptr;
    SketchTool* sketch_tool_ = nullptr;
    RegionSelection* region_ = nullptr;
    QDoubleSpinBox* size_spin_ = nullptr;
    PaintState* paint_state_ = nullptr;
    PaintLayersPanel* layers_panel_ = nullptr;
    PatternPanel* patterns_panel_ = nullptr;
    Tool* paint_curve_tool_ = nullptr;
    QDoubleSpinBox* paint_width_spin_ = nullptr;
    QAction* current_color_action_ = nullptr;
    QLabel* current_color_chip_ = nullptr;  //!< the colour painted with now (not a button)
    QSlider* opacity_slider_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QString path_;                 //!< the project file, empty until saved or opened
    QByteArray default_layout_;    //!< saveState() before the user's layout is restored
    std::unique_ptr<RecoveryWriter> recovery_;  //!< null when the recovery folder is unusable
    QTimer* autosave_timer_ = nullptr;
    qint64 last_autosave_ms_ = -1;  //!< QDateTime::currentMSecsSinceEpoch() of the last write
    std::unique_ptr<BackgroundJob<QString>> autosave_job_;  //!< the recovery write, on a worker thread
    bool autosave_again_ = false;     //!< an edit came while a write was in progress
};

}  // namespace easytoy

//! Registers the icons and the guide's pictures of the static app library (Q_INIT_RESOURCE must run outside a namespace).
void easytoy_init_resources();
//! OpenGL 3.3 core, depth buffer, 4× multisampling: call before the QApplication exists.
void easytoy_set_surface_format();
