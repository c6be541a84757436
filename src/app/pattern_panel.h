// src/app/pattern_panel.h — the Patterns dock beside the 3D view: the flat pieces as they will be
// cut, laid out on the fabric, rebuilt on a worker thread a moment after every change to the seams
// or the model (the window never waits; a newer change cancels an older build). Click a piece to
// see its patch outlined on the model; "Strain" colours the pieces by how much the fabric must
// stretch; Export writes PDF (1:1, tiled), SVG, DXF, PNG or the JSON report.
// Its three workers (the pieces, the stuffed preview, Suggest seams) are BackgroundJobs
// (app/background_job.h): progress, cancel and the result handed back on the GUI thread.
//
// The two classes are defined in five files:
//   pattern_view.cpp           PatternView: the sheet, drawn as the exports draw it; zoom, pan,
//                              piece selection, dragging an opening
//   pattern_panel.cpp          PatternPanel: layout, workers, the build of the pieces, strain on
//                              the model, the opening control, export
//   pattern_panel_stuff.cpp    the stuffed-toy preview (stuff, re-stuff, present, the worst place)
//   pattern_panel_suggest.cpp  the Suggest seams row
//   pattern_panel_cut.cpp      the Suggest cut row
#pragma once
#include <QDockWidget>
#include <QWidget>

#include <mutex>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"
#include "core/pattern/pattern_sheet.h"
#include "core/pattern/suggest_seams.h"

class QLabel;
class QBoxLayout;
class QCheckBox;
class QComboBox;
class QPushButton;
class QSlider;
class QTimer;
class QTextBrowser;
class QDoubleSpinBox;

namespace easytoy {

class Editor;
class Viewport;
template <class T>
class BackgroundJob;

class PatternView : public QWidget {
    Q_OBJECT
public:
    explicit PatternView(QWidget* parent = nullptr);
    void set_patterns(std::shared_ptr<const PatternSet> set);
    void set_heat_map(bool on);
    //! The strain the heat colours are scaled to (PatternSettings::max_strain of the pieces shown).
    void set_strain_target(double target);
    int selected() const { return selected_; }
    void select(int piece);

    //! Sheet mm → widget px (where a point of the layout is drawn).
    QPointF to_widget(Vec2 sheet_mm) const;

signals:
    void piece_clicked(int piece);
    //! A left drag that started on a piece's opening (its gap, within 8 px) ended at `at`, a point
    //! in that piece's coordinates: the panel moves the opening there (pattern/opening_drag.h).
    void opening_dragged(int piece, Vec2 at);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

public:
    //! The wheel zooms about the cursor (+/− keys about the centre), a right or middle drag, or a
    //! left drag off the pieces, pans; a double click or Home fits the pieces again. A left drag
    //! from an opening's gap moves the opening along its seam (opening_dragged, on release).
    double zoom() const { return zoom_; }
    void zoom_by(double factor, QPointF about);
    void fit();

private:
    //! Sheet mm → widget px: the fitted view, then the user's zoom and pan.
    QTransform sheet_transform() const;
    QTransform fitted_transform() const;
    std::shared_ptr<const PatternSet> set_;
    std::vector<Sheet> sheets_;  //!< the pieces as the exports draw them (their texts: names, seam letters)
    bool heat_ = false;
    double strain_target_ = PatternSettings{}.max_strain;
    int selected_ = -1;
    double zoom_ = 1;
    QPointF pan_;
    QPointF drag_from_;
    bool panning_ = false;
    int dragging_opening_ = -1;  //!< the piece whose opening is being dragged, -1: none
    QPointF drag_to_;            //!< where the drag is now (widget px), drawn as a marker
};

class PatternPanel : public QDockWidget {
    Q_OBJECT
public:
    PatternPanel(Editor& editor, Viewport& viewport, QWidget* parent = nullptr);
    ~PatternPanel() override;
    //! The last complete build (null before the first or when the seams cannot make pieces).
    std::shared_ptr<const PatternSet> patterns() const { return set_; }
    //! True while a build runs or waits to start.
    bool busy() const;
    //! Starts a build now (the window calls it when the dock is shown).
    void rebuild();
    void export_to_file();
    //! "Suggest seams" for the selected object: proposes seams on a worker thread (progress in the
    //! status line; clicking again cancels), shows them on the model in their own colour, and
    //! offers Accept all (one undoable suggest_seams step) or Reject.
    void suggest_seams();
    void accept_suggestion();
    void reject_suggestion();
    //! The proposal shown, if any (for the tests).
    const SuggestSeamsResult* suggestion() const { return suggestion_ ? &*suggestion_ : nullptr; }
    bool suggesting() const;
    //! The last stuffed preview (null before the first); stale after an edit until re-stuffed.
    std::shared_ptr<const StuffedPreview> stuffed() const { return stuffed_; }
    bool stuffed_stale() const { return stuffed_stale_; }
    //! The stuffed toy is drawn in place of the design (never while it is stale).
    bool showing_stuffed() const { return showing_stuffed_; }
    //! True while a stuffing runs or an automatic re-stuffing waits to start.
    bool stuffing() const;

private:
    //! The three BackgroundJobs and their handlers (the constructor's first step).
    void make_workers();
    void schedule();
    //! The build's result, on the GUI thread: the pieces, or what keeps the seams from making them.
    void show_pieces(std::shared_ptr<const PatternSet> set);
    void show_build_error(const QString& error);
    void highlight(int piece);
    //! Shows (or clears) the strain heat map on the sewn objects in the 3D view (the strain per
    //! face: doc/pattern_overlay.h), and scales the dock's colours the same: yellow at the
    //! document's strain target, red at twice it.
    void show_strain_on_model();
    //! The document's strain target (PatternSettings::max_strain), in the tooltips that name it.
    void sync_strain_target_texts();
    //! Stuffed preview (this and every member about stuffing below: pattern_panel_stuff.cpp):
    //! sews and stuffs the current pieces on a worker thread (again: cancel).
    void stuff();
    //! While the stuffing runs: its percentage, and the rough first toy once the worker has it.
    void show_stuffing_progress();
    //! Shows a finished preview (the rough first one, or the full one): meshes, colours, summary.
    void present(std::shared_ptr<StuffedPreview> preview);
    void show_stuffed(bool on);
    //! The Suggest seams row (pattern_panel_suggest.cpp).
    void build_suggest_row(QBoxLayout* layout);
    void build_cut_row(QBoxLayout* layout, QWidget* body);  // pattern_panel_cut.cpp
    //! The finished proposal, on the GUI thread: shown on the model, or why there is none.
    void show_proposal(SuggestSeamsResult result);
    void show_suggestion(bool on);
    void start_stuffing();
    //! After an edit or a fabric/firmness change with the preview shown: grey the shown toy
    //! (stale) and stuff the new pieces again once the edits pause (the running one cancelled).
    void request_restuff();
    void restuff_when_ready();
    //! The largest-deviation place on the model: a ring around it (viewport highlight; the ring
    //! is doc/pattern_overlay.h's deviation_ring).
    void show_worst_marker();
    //! Suggest cut (issue 9): the dart pattern/suggest_cut proposes for the selected piece (or the
    //! worst one), shown on the model until Accept (the suggest_cut op, undoable) or Reject.
    void propose_cut();
    void accept_cut();
    void clear_cut_proposal();

    Editor& editor_;
    Viewport& viewport_;
    PatternView* view_ = nullptr;
    QLabel* status_ = nullptr;
    QCheckBox* heat_ = nullptr;
    QCheckBox* texture_ = nullptr;  //!< PatternSettings::print_texture, as prints_paint() says
    //! The Instructions tab: the kit's materials, openings and sewing order (doc/kit_pdf.h).
    QTextBrowser* instructions_ = nullptr;
    //! The length of the opening left for turning (issue 24), of the selected piece's object or
    //! else the first object that has one: an undoable `opening` step, the same seam and place.
    QLabel* opening_label_ = nullptr;
    QDoubleSpinBox* opening_length_ = nullptr;
    //! The object (index into set_->objects) the opening control shows, -1: none.
    int opening_object() const;
    void sync_opening_control();
    //! Whether the patterns print the paint of the visible painted objects (when_painted: if any).
    bool prints_paint() const;
    QTimer* debounce_ = nullptr;
    std::shared_ptr<const PatternSet> set_;
    std::unique_ptr<BackgroundJob<std::shared_ptr<PatternSet>>> build_;  //!< the pieces
    bool pending_ = false;
    //! Export was asked for while the pieces were being made or out of date: the dialog opens
    //! when they are ready (it used to say "no pieces yet", or write the pieces before the edit).
    bool export_waiting_ = false;
    // The stuffed-toy preview (issue 11).
    QComboBox* fabric_ = nullptr;
    QSlider* firmness_ = nullptr;
    QPushButton* stuff_ = nullptr;
    QCheckBox* show_stuffed_ = nullptr;
    std::unique_ptr<BackgroundJob<std::shared_ptr<StuffedPreview>>> stuffing_;
    //! The rough first preview, handed over by the worker while it solves the full one.
    struct RoughPreview {
        std::mutex mutex;
        std::shared_ptr<StuffedPreview> preview;
        bool shown = false;
    };
    std::shared_ptr<RoughPreview> rough_;
    std::shared_ptr<const StuffedPreview> stuffed_;
    std::map<std::string, MeshPtr> stuffed_meshes_;
    std::map<std::string, std::vector<Color>> stuffed_colors_;
    // Suggest seams (issue 9).
    QPushButton* suggest_ = nullptr;
    QPushButton* accept_ = nullptr;
    QPushButton* reject_ = nullptr;
    std::unique_ptr<BackgroundJob<SuggestSeamsResult>> suggesting_;
    std::string suggest_object_;
    double suggest_target_ = PatternSettings{}.max_strain;
    std::optional<SuggestSeamsResult> suggestion_;
    QTimer* restuff_timer_ = nullptr;
    bool restuff_ = false;
    bool stuffed_stale_ = false;
    bool showing_stuffed_ = false;
    // Suggest cut: the proposal shown, as the object and its 0-based patch the op will dart.
    QPushButton* suggest_cut_ = nullptr;
    QPushButton* accept_cut_ = nullptr;
    QPushButton* reject_cut_ = nullptr;
    std::string proposal_object_;
    int proposal_patch_ = -1;
};

}  // namespace easytoy
