// The Patterns dock (PatternPanel, pattern_panel.h): its layout and workers, the build of the
// pieces after every change, the strain on the model, the opening control and the export. The
// sheet, the stuffed preview and the two Suggest rows are in the files pattern_panel.h names.
#include "app/pattern_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSlider>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <map>
#include <cmath>
#include <numbers>

#include "app/background_job.h"
#include "app/color_legend.h"
#include "app/editor.h"
#include "app/viewport.h"
#include "core/doc/kit_pdf.h"
#include "core/doc/pattern_overlay.h"
#include "core/pattern/opening_drag.h"
#include "core/pattern/pattern_settings.h"
#include "core/util/progress.h"
#include "core/util/errors.h"

namespace easytoy {
PatternPanel::PatternPanel(Editor& editor, Viewport& viewport, QWidget* parent)
    : QDockWidget(tr("Patterns"), parent), editor_(editor), viewport_(viewport) {
    setObjectName("patterns_dock");
    make_workers();  // first: the rows below may ask whether one is running
    auto* body = new QWidget(this);
    auto* v = new QVBoxLayout(body);
    v->setContentsMargins(4, 4, 4, 4);
    // The pieces and, in a tab beside them, the sewing kit's instructions (issue 24).
    auto* tabs = new QTabWidget(body);
    tabs->setObjectName("pattern_tabs");
    view_ = new PatternView(tabs);
    tabs->addTab(view_, tr("Pieces"));
    instructions_ = new QTextBrowser(tabs);
    instructions_->setObjectName("instructions");
    tabs->addTab(instructions_, tr("Instructions"));
    v->addWidget(tabs, 1);
    auto* row = new QHBoxLayout;
    status_ = new QLabel(body);
    status_->setObjectName("pattern_status");
    status_->setWordWrap(true);
    // Its text never widens the dock (that shifted the model sideways): it wraps in the width the
    // dock has.
    status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    status_->setMinimumWidth(0);
    heat_ = new QCheckBox(tr("Strain"), body);
    heat_->setObjectName("pattern_strain");
    // Said in full (a box labelled only "Paint" left the eyes out of the printed pattern unseen),
    // on a row of its own so that the dock keeps its width.
    texture_ = new QCheckBox(tr("Print the paint on the pieces"), body);
    texture_->setObjectName("pattern_print_texture");
    texture_->setToolTip(tr("Print the painted texture inside each piece (PDF, SVG, PNG exports)"));
    texture_->setChecked(prints_paint());
    auto* export_button = new QPushButton(tr("Export…"), body);
    export_button->setObjectName("pattern_export");
    export_button->setToolTip(tr("Write the pattern: PDF at 1:1 tiled on paper, SVG, DXF, PNG or the JSON report"));
    row->addWidget(status_, 1);
    row->addWidget(heat_);
    row->addWidget(export_button);
    v->addLayout(row);
    // The opening's length (dragging its gap in the pieces moves it along the seam).
    auto* opening_row = new QHBoxLayout;
    opening_label_ = new QLabel(tr("Opening:"), body);
    opening_length_ = new QDoubleSpinBox(body);
    opening_length_->setObjectName("opening_length");
    opening_length_->setSuffix(tr(" mm"));
    opening_length_->setDecimals(0);
    opening_length_->setSingleStep(5);
    opening_length_->setRange(5, 2000);
    opening_length_->setKeyboardTracking(false);  // one step when the number is entered, not per digit
    opening_length_->setToolTip(tr("How much of the seam is left open to turn the toy and stuff it "
                                   "(drag the gap in the pieces to move it along the seam)"));
    opening_label_->setBuddy(opening_length_);
    opening_row->addWidget(opening_label_);
    opening_row->addWidget(opening_length_);
    opening_row->addStretch(1);
    v->addLayout(opening_row);
    v->addWidget(texture_);
    sync_opening_control();
    // The stuffed-toy preview: fabric, firmness, and the simulated toy over the model.
    auto* stuffing = new QHBoxLayout;
    fabric_ = new QComboBox(body);
    fabric_->setObjectName("preview_fabric");
    fabric_->addItems({"felt", "fleece", "minky"});
    fabric_->setToolTip(tr("Fabric: felt hardly stretches, fleece stretches most"));
    firmness_ = new QSlider(Qt::Horizontal, body);
    firmness_->setObjectName("preview_firmness");
    firmness_->setRange(0, 100);
    firmness_->setValue(80);
    firmness_->setToolTip(tr("Stuffing firmness (0 slack … 100 firm)"));
    stuff_ = new QPushButton(tr("Stuff it"), body);
    stuff_->setObjectName("preview_stuff");
    stuff_->setToolTip(tr("Sew the pieces together and stuff them: see how far the toy comes out from the design "
                          "(runs in the background; click again to cancel)"));
    show_stuffed_ = new QCheckBox(tr("Show stuffed"), body);
    show_stuffed_->setObjectName("preview_show");
    show_stuffed_->setEnabled(false);
    show_stuffed_->setToolTip(tr("Show the stuffed toy instead of the design, coloured by its distance from it "
                                 "(green: on the design, red: 10 % of its size or more)"));
    stuffing->addWidget(new QLabel(tr("Preview:"), body));
    stuffing->addWidget(fabric_);
    stuffing->addWidget(firmness_, 1);
    stuffing->addWidget(stuff_);
    stuffing->addWidget(show_stuffed_);
    v->addLayout(stuffing);
    build_suggest_row(v);
    build_cut_row(v, body);
    connect(stuff_, &QPushButton::clicked, this, &PatternPanel::stuff);
    connect(show_stuffed_, &QCheckBox::toggled, this, &PatternPanel::show_stuffed);
    // A shown preview follows the edits: 0.5 s after the last one it is stuffed again.
    restuff_timer_ = new QTimer(this);
    restuff_timer_->setSingleShot(true);
    restuff_timer_->setInterval(500);
    connect(restuff_timer_, &QTimer::timeout, this, &PatternPanel::restuff_when_ready);
    connect(fabric_, &QComboBox::currentIndexChanged, this, [this] { request_restuff(); });
    connect(firmness_, &QSlider::valueChanged, this, [this] { request_restuff(); });
    setWidget(body);

    debounce_ = new QTimer(this);
    debounce_->setSingleShot(true);
    debounce_->setInterval(400);
    connect(debounce_, &QTimer::timeout, this, &PatternPanel::rebuild);
    connect(heat_, &QCheckBox::toggled, view_, &PatternView::set_heat_map);
    connect(heat_, &QCheckBox::toggled, this, &PatternPanel::show_strain_on_model);
    connect(export_button, &QPushButton::clicked, this, &PatternPanel::export_to_file);
    // Through the patterns op, so that the choice is undoable and saved with the project.
    // Ticked by itself once the toy is painted (PrintPaint::WhenPainted), until it is set by hand.
    connect(texture_, &QCheckBox::toggled, this, [this](bool on) {
        if (on == prints_paint()) return;
        if (!editor_.run_step({{"op", "patterns"}, {"print_texture", on}})) {
            const QSignalBlocker block(texture_);
            texture_->setChecked(prints_paint());
        }
    });
    connect(view_, &PatternView::piece_clicked, this, &PatternPanel::highlight);
    connect(opening_length_, &QDoubleSpinBox::valueChanged, this, [this](double length) {
        const int oi = opening_object();
        if (oi < 0) return;
        const PlacedOpening& o = set_->objects[std::size_t(oi)].opening;
        if (std::abs(length - o.length_mm) < 0.5) return;
        if (!editor_.run_step({{"op", "opening"},
                               {"object", o.object},
                               {"seam", o.seam_id},
                               {"at", o.at},
                               {"length_mm", length}}))
            sync_opening_control();  // refused (longer than its seam): the message is shown, the value goes back
    });
    // The opening dragged along its seam: an `opening` step at the seam's nearest vertex, its
    // length kept (undoable; refused with the op's message where it does not fit).
    connect(view_, &PatternView::opening_dragged, this, [this](int piece, Vec2 at) {
        if (!set_ || piece < 0 || std::size_t(piece) >= set_->piece_source.size()) return;
        const auto [oi, patch] = set_->piece_source[std::size_t(piece)];
        const ObjectPattern& op = set_->objects[std::size_t(oi)];
        const SceneObject* o = editor_.doc().find_object(op.object);
        if (!o || op.opening.seam < 0 || std::size_t(op.opening.seam) >= o->seams.size()) return;
        const double fraction = seam_fraction_at(op.cut, op.flats, op.pieces, op.opening.seam,
                                                 o->seams[std::size_t(op.opening.seam)].closed, patch, at);
        if (fraction < 0) return;
        editor_.run_step({{"op", "opening"},
                          {"object", op.object},
                          {"seam", op.opening.seam_id},
                          {"at", fraction},
                          {"length_mm", op.opening.length_mm}});
    });
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        sync_strain_target_texts();
        if (texture_->isChecked() != prints_paint()) {  // undo, open, the first paint
            const QSignalBlocker block(texture_);
            texture_->setChecked(prints_paint());
        }
        if (e.kind != ChangeKind::CameraChanged && e.kind != ChangeKind::BackgroundChanged && e.kind != ChangeKind::History) {
            schedule();
            clear_cut_proposal();  // proposed on pieces that are now out of date
            // The stuffed toy belongs to the pieces it was sewn from: an edit makes it stale. Shown,
            // it is greyed and stuffed again; hidden, it is dropped.
            if (show_stuffed_ && show_stuffed_->isChecked()) request_restuff();
            else if (show_stuffed_) show_stuffed_->setEnabled(false);
        }
    });
    sync_strain_target_texts();
    status_->setText(tr("No seams yet"));
}

void PatternPanel::make_workers() {
    // Each is polled from here: every 40 ms for the pieces, which the view waits for, 100 ms for
    // the rest. Suggest seams' handlers are set with its row (build_suggest_row).
    build_ = std::make_unique<BackgroundJob<std::shared_ptr<PatternSet>>>(this, 40);
    // A newer change waiting (cancelled or not, this build is out of date): its build starts from
    // the debounce timer.
    build_->on_finished = [this] {
        if (pending_) debounce_->start();
    };
    build_->on_done = [this](std::shared_ptr<PatternSet> set) { show_pieces(std::move(set)); };
    build_->on_failed = [this](const std::exception& e) { show_build_error(QString::fromStdString(e.what())); };
    stuffing_ = std::make_unique<BackgroundJob<std::shared_ptr<StuffedPreview>>>(this, 100);
    stuffing_->on_progress = [this] { show_stuffing_progress(); };
    stuffing_->on_finished = [this] { stuff_->setText(tr("Stuff it")); };
    stuffing_->on_done = [this](std::shared_ptr<StuffedPreview> done) { present(std::move(done)); };
    stuffing_->on_cancelled = [this] {
        if (!restuff_) status_->setText(tr("Stuffing cancelled"));
    };
    stuffing_->on_failed = [this](const std::exception& e) { status_->setText(QString::fromStdString(e.what())); };
    suggesting_ = std::make_unique<BackgroundJob<SuggestSeamsResult>>(this, 100);
}

PatternPanel::~PatternPanel() {
    // All three told to stop before the first is waited for (the jobs' destructors wait).
    build_->cancel();
    stuffing_->cancel();
    suggesting_->cancel();
}

bool PatternPanel::busy() const { return build_->running() || pending_; }
bool PatternPanel::suggesting() const { return suggesting_->running(); }
bool PatternPanel::stuffing() const { return stuffing_->running() || restuff_; }

bool PatternPanel::prints_paint() const {
    const auto& objects = editor_.doc().objects();
    const bool painted = std::any_of(objects.begin(), objects.end(), [](const SceneObject& o) { return o.visible && !o.paint.empty(); });
    return editor_.doc().pattern_settings().prints_paint(painted);
}

void PatternPanel::schedule() {
    pending_ = true;
    build_->cancel();  // an older build is out of date
    debounce_->start();
}

void PatternPanel::rebuild() {
    pending_ = true;
    if (build_->running()) {
        // Wait for the cancelled one to return before starting again.
        debounce_->start();
        return;
    }
    pending_ = false;
    const bool any_seams = std::any_of(editor_.doc().objects().begin(), editor_.doc().objects().end(),
                                       [](const SceneObject& o) { return o.visible && !o.seams.empty(); });
    if (!any_seams) {
        set_.reset();
        view_->set_patterns(nullptr);
        instructions_->clear();
        // A part made of merged parts can be sewn where they join: say so when one is there.
        const bool joins = std::any_of(editor_.doc().objects().begin(), editor_.doc().objects().end(),
                                       [](const SceneObject& o) { return o.visible && !o.joins.empty(); });
        status_->setText(joins ? tr("No seams yet: draw them with the Seam tool (N), Outline seam (Shift+N), or sew "
                                    "where parts were merged with Seams where parts join (Shift+J)")
                               : tr("No seams yet: draw them with the Seam tool (N) or Outline seam (Shift+N)"));
        viewport_.set_highlight({});
        show_strain_on_model();
        return;
    }
    std::vector<SceneObject> objects = editor_.doc().objects();  // meshes shared, not copied
    PatternSettings settings = editor_.doc().pattern_settings();
    status_->setText(tr("Making the pieces…"));
    build_->start([objects = std::move(objects), settings](const Progress& progress) {
        return std::make_shared<PatternSet>(build_patterns(objects, settings, progress));
    });
}

void PatternPanel::show_pieces(std::shared_ptr<const PatternSet> set) {
    set_ = std::move(set);
    double worst = 0;
    int printed = 0;
    for (const PatternPiece& p : set_->pieces) printed += p.duplicate_of < 0;
    for (const ObjectPattern& op : set_->objects)
        for (const FlatPatch& f : op.flats) worst = std::max(worst, f.mean_edge_strain);
    status_->setText(tr("%1 pieces (%2 to print), worst mean strain %3 %")
                         .arg(set_->pieces.size())
                         .arg(printed)
                         .arg(worst * 100, 0, 'f', 2));
    view_->set_patterns(set_);
    sync_opening_control();
    instructions_->setHtml(QString::fromStdString(kit_instructions_html(*set_, editor_.doc().pattern_settings())));
    highlight(view_->selected());
    show_strain_on_model();
    if (export_waiting_ && !pending_) {
        export_waiting_ = false;
        QTimer::singleShot(0, this, &PatternPanel::export_to_file);
    }
}

int PatternPanel::opening_object() const {
    if (!set_) return -1;
    const int piece = view_ ? view_->selected() : -1;
    if (piece >= 0 && std::size_t(piece) < set_->piece_source.size()) {
        const int oi = set_->piece_source[std::size_t(piece)].first;
        if (set_->objects[std::size_t(oi)].opening.seam >= 0) return oi;
    }
    for (std::size_t i = 0; i < set_->objects.size(); ++i)
        if (set_->objects[i].opening.seam >= 0) return int(i);
    return -1;
}

void PatternPanel::sync_opening_control() {
    if (!opening_length_) return;
    const int oi = opening_object();
    const QSignalBlocker block(opening_length_);
    opening_length_->setEnabled(oi >= 0);
    if (oi < 0) {
        opening_label_->setText(tr("Opening:"));
        return;
    }
    const PlacedOpening& o = set_->objects[std::size_t(oi)].opening;
    opening_label_->setText(set_->objects.size() > 1 ? tr("Opening of %1, seam %2:").arg(QString::fromStdString(o.object), QString::fromStdString(o.seam_id))
                                                     : tr("Opening, seam %1:").arg(QString::fromStdString(o.seam_id)));
    opening_length_->setMaximum(std::max(5.0, std::floor(o.seam_length_mm)));
    opening_length_->setValue(o.length_mm);
}

void PatternPanel::show_build_error(const QString& error) {
    set_.reset();
    view_->set_patterns(nullptr);
    instructions_->clear();
    sync_opening_control();
    status_->setText(error);
    show_strain_on_model();
    if (export_waiting_ && !pending_) {  // nothing to export: said where the user looks
        export_waiting_ = false;
        editor_.report_error(tr("The pattern cannot be exported: %1").arg(error));
    }
}

void PatternPanel::show_strain_on_model() {
    const double target = editor_.doc().pattern_settings().max_strain;
    view_->set_strain_target(target);
    std::map<std::string, std::vector<Color>> colors;
    if (set_ && heat_->isChecked()) {
        for (const ObjectPattern& op : set_->objects) {
            const SceneObject* o = editor_.doc().find_object(op.object);
            if (!o || !o->mesh) continue;
            // Per face of the object's mesh: the largest strain of the flat triangles cut from it.
            std::vector<Color>& c = colors[op.object];
            for (double strain : strain_per_face(op, *o->mesh)) {
                const QColor q = heat_color(strain, target);
                c.push_back(Color{std::uint8_t(q.red()), std::uint8_t(q.green()), std::uint8_t(q.blue())});
            }
        }
    }
    const bool shown = !colors.empty();
    viewport_.set_face_colors(std::move(colors), shown ? strain_legend(target) : ColorLegend{});
}

void PatternPanel::sync_strain_target_texts() {
    const double target = editor_.doc().pattern_settings().max_strain;
    heat_->setToolTip(tr("Colour the pieces and the model by how much the fabric stretches (green: under %1, red: "
                         "%2 or more)")
                          .arg(percent_text(target / 2), percent_text(2 * target)));
    suggest_->setToolTip(tr("Propose seams for the selected part so that every piece stretches less than the strain "
                            "target (%1 now), with few pieces (runs in the background; click again to cancel)")
                             .arg(percent_text(target)));
}

void PatternPanel::highlight(int piece) {
    sync_opening_control();
    std::vector<std::vector<Vec3>> loops;
    if (set_ && piece >= 0 && piece < int(set_->pieces.size())) {
        const auto [oi, patch] = set_->piece_source[std::size_t(piece)];
        const ObjectPattern& op = set_->objects[std::size_t(oi)];
        const SceneObject* o = editor_.doc().find_object(op.object);
        const Patch& pa = op.cut.patches[std::size_t(patch)];
        if (o)
            for (const auto& loop : pa.boundary_loops) {
                std::vector<Vec3> world;
                for (std::uint32_t v : loop) world.push_back(o->transform.apply(pa.positions[v]));
                loops.push_back(std::move(world));
            }
    }
    viewport_.set_highlight(std::move(loops));
}

void PatternPanel::export_to_file() {
    if (busy() || !set_) {
        const auto& objects = editor_.doc().objects();
        const bool any_seams =
            std::any_of(objects.begin(), objects.end(), [](const SceneObject& o) { return o.visible && !o.seams.empty(); });
        if (!any_seams) {
            editor_.report_error(tr("There are no pattern pieces to export yet: draw seams first (Seam tool N, or "
                                    "Outline seam Shift+N)"));
            return;
        }
        export_waiting_ = true;
        if (!build_->running()) rebuild();
        status_->setText(tr("Making the pieces… the export opens when they are ready"));
        return;
    }
    // Qt's own dialog (not the desktop's), so that it can say under the file list what will be
    // written before anything is: pages, paper, scale, with or without the paint.
    QFileDialog dialog(this, tr("Export pattern"), "pattern.pdf",
                       tr("PDF, 1:1 on paper (*.pdf);;SVG in millimetres (*.svg);;DXF R12 (*.dxf);;PNG preview (*.png);;"
                          "Pattern report (*.json)"));
    dialog.setObjectName("pattern_export_dialog");
    dialog.setOption(QFileDialog::DontUseNativeDialog);
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix("pdf");
    auto* summary = new QLabel(&dialog);
    summary->setObjectName("pattern_export_summary");
    summary->setWordWrap(true);
    if (auto* grid = qobject_cast<QGridLayout*>(dialog.layout())) grid->addWidget(summary, grid->rowCount(), 0, 1, -1);
    else dialog.layout()->addWidget(summary);
    const std::shared_ptr<const PatternSet> set = set_;
    const PatternSettings settings = editor_.doc().pattern_settings();
    auto describe = [&, summary](const QString& filter) {
        // The extension of the chosen filter, "(*.pdf)" -> ".pdf".
        const int star = filter.indexOf("*."), close = filter.indexOf(')', star);
        const QString ext = star >= 0 && close > star ? filter.mid(star + 1, close - star - 1) : QString(".pdf");
        try {
            summary->setText(QString::fromStdString(describe_pattern_file(*set, settings, ext.toStdString())));
        } catch (const Error& e) {  // said, not thrown out of the dialog: writing will say it again
            summary->setText(QString::fromStdString(e.what()));
        }
    };
    connect(&dialog, &QFileDialog::filterSelected, summary, describe);
    describe(dialog.selectedNameFilter());
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
    const QString path = dialog.selectedFiles().front();
    try {
        write_pattern_file(*set_, editor_.doc().pattern_settings(), path.toStdString());
        status_->setText(tr("Wrote %1").arg(path));
    } catch (const Error& e) {
        editor_.report_error(QString::fromStdString(e.what()));
    }
}

}  // namespace easytoy
