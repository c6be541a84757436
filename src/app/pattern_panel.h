// src/app/pattern_panel.h — the Patterns dock beside the 3D view: the flat pieces as they will be
// cut, laid out on the fabric, rebuilt on a worker thread a moment after every change to the seams
// or the model (the window never waits; a newer change cancels an older build). Click a piece to
// see its patch outlined on the model; "Strain" colours the pieces by how much the fabric must
// stretch; Export writes PDF (1:1, tiled), SVG, DXF, PNG or the JSON report.
#pragma once
#include <QDockWidget>
#include <QWidget>

#include <atomic>
#include <future>
#include <map>
#include <memory>

#include "core/doc/pattern_build.h"
#include "core/doc/preview_build.h"

class QLabel;
class QCheckBox;
class QComboBox;
class QPushButton;
class QSlider;
class QTimer;

namespace easytoy {

class Editor;
class Viewport;

class PatternView : public QWidget {
    Q_OBJECT
public:
    explicit PatternView(QWidget* parent = nullptr);
    void set_patterns(std::shared_ptr<const PatternSet> set);
    void set_heat_map(bool on);
    int selected() const { return selected_; }
    void select(int piece);

signals:
    void piece_clicked(int piece);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    //! Sheet mm → widget px.
    QTransform sheet_transform() const;
    std::shared_ptr<const PatternSet> set_;
    bool heat_ = false;
    int selected_ = -1;
};

class PatternPanel : public QDockWidget {
    Q_OBJECT
public:
    PatternPanel(Editor& editor, Viewport& viewport, QWidget* parent = nullptr);
    ~PatternPanel() override;
    //! The last complete build (null before the first or when the seams cannot make pieces).
    std::shared_ptr<const PatternSet> patterns() const { return set_; }
    //! True while a build runs or waits to start.
    bool busy() const { return job_.valid() || pending_; }
    //! Starts a build now (the window calls it when the dock is shown).
    void rebuild();
    void export_to_file();

private:
    void schedule();
    void poll();
    void highlight(int piece);
    //! Shows (or clears) the strain heat map on the sewn objects in the 3D view.
    void show_strain_on_model();
    //! Stuffed preview: sews and stuffs the current pieces on a worker thread (again: cancel).
    void stuff();
    void poll_stuffing();
    void show_stuffed(bool on);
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
    QTimer* debounce_ = nullptr;
    QTimer* poll_timer_ = nullptr;
    std::shared_ptr<const PatternSet> set_;
    std::future<std::shared_ptr<PatternSet>> job_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::string job_error_;
    bool pending_ = false;
    // The stuffed-toy preview (issue 11).
    QComboBox* fabric_ = nullptr;
    QSlider* firmness_ = nullptr;
    QPushButton* stuff_ = nullptr;
    QCheckBox* show_stuffed_ = nullptr;
    std::future<std::shared_ptr<StuffedPreview>> stuff_job_;
    std::shared_ptr<std::atomic<bool>> stuff_cancel_;
    std::shared_ptr<std::atomic<int>> stuff_percent_;
    QTimer* stuff_timer_ = nullptr;
    std::shared_ptr<const StuffedPreview> stuffed_;
    std::map<std::string, MeshPtr> stuffed_meshes_;
    std::map<std::string, std::vector<Color>> stuffed_colors_;
    // Suggest cut: the proposal shown, as the object and its 0-based patch the op will dart.
    QPushButton* suggest_cut_ = nullptr;
    QPushButton* accept_cut_ = nullptr;
    QPushButton* reject_cut_ = nullptr;
    std::string proposal_object_;
    int proposal_patch_ = -1;
};

}  // namespace easytoy
