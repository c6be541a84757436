#include "app/pattern_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSlider>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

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

namespace {

QPolygonF placed(const std::vector<Vec2>& pts, const Placement& pl) {
    QPolygonF poly;
    for (Vec2 p : pts) {
        const Vec2 q = pl.apply(p);
        poly << QPointF(q.x, q.y);
    }
    return poly;
}

}  // namespace

PatternView::PatternView(QWidget* parent) : QWidget(parent) {
    setObjectName("pattern_view");
    setMinimumSize(240, 200);
    setAutoFillBackground(true);
    setFocusPolicy(Qt::ClickFocus);
    setToolTip(tr("Wheel: zoom; right or middle drag: pan; double click or Home: fit"));
}

void PatternView::set_patterns(std::shared_ptr<const PatternSet> set) {
    set_ = std::move(set);
    sheets_ = set_ ? make_sheets(set_->pieces, set_->layout) : std::vector<Sheet>{};
    if (!set_ || selected_ >= int(set_->pieces.size())) selected_ = -1;
    update();
}

void PatternView::set_heat_map(bool on) {
    heat_ = on;
    update();
}

void PatternView::set_strain_target(double target) {
    strain_target_ = target;
    update();
}

void PatternView::select(int piece) {
    selected_ = piece;
    update();
}

QTransform PatternView::sheet_transform() const {
    // The user's zoom about the widget's centre, then the pan, over the fitted view.
    const QPointF centre(width() / 2.0, height() / 2.0);
    QTransform user;
    user.translate(centre.x() + pan_.x(), centre.y() + pan_.y());
    user.scale(zoom_, zoom_);
    user.translate(-centre.x(), -centre.y());
    return fitted_transform() * user;
}

void PatternView::zoom_by(double factor, QPointF about) {
    const double next = std::clamp(zoom_ * factor, 1.0 / 4, 64.0);
    // Keep the sheet point under `about` where it is.
    const QPointF centre(width() / 2.0, height() / 2.0);
    const QPointF rel = about - centre - pan_;
    pan_ += rel - rel * (next / zoom_);
    zoom_ = next;
    update();
}

void PatternView::fit() {
    zoom_ = 1;
    pan_ = {};
    update();
}

void PatternView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0) zoom_by(std::pow(1.2, steps), event->position());
    event->accept();
}

void PatternView::keyPressEvent(QKeyEvent* event) {
    const QPointF centre(width() / 2.0, height() / 2.0);
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoom_by(1.25, centre); break;
    case Qt::Key_Minus: zoom_by(1 / 1.25, centre); break;
    case Qt::Key_Home: fit(); break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void PatternView::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

QPointF PatternView::to_widget(Vec2 sheet_mm) const { return sheet_transform().map(QPointF(sheet_mm.x, sheet_mm.y)); }

void PatternView::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_opening_ >= 0) {
        drag_to_ = event->position();
        update();
        return;
    }
    if (!panning_) return;
    pan_ += event->position() - drag_from_;
    drag_from_ = event->position();
    update();
}

void PatternView::mouseReleaseEvent(QMouseEvent* event) {
    panning_ = false;
    if (dragging_opening_ < 0 || !set_) return;
    const int piece = dragging_opening_;
    dragging_opening_ = -1;
    update();
    // The release point in the piece's coordinates: the placement undone (p = R⁻¹(s − offset)).
    for (const Placement& pl : set_->layout.placements) {
        if (pl.piece != piece) continue;
        bool ok = false;
        const QPointF s = sheet_transform().inverted(&ok).map(event->position());
        if (!ok) return;
        const double a = -pl.rotation_deg * std::numbers::pi / 180;
        const Vec2 d{s.x() - pl.offset.x, s.y() - pl.offset.y};
        emit opening_dragged(piece, {std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y});
        return;
    }
}

QTransform PatternView::fitted_transform() const {
    if (!set_ || set_->layout.width_mm <= 0) return {};
    // The used part of the fabric (its bounding box), fitted into the widget, y up.
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Placement& pl : set_->layout.placements)
        for (Vec2 p : set_->pieces[std::size_t(pl.piece)].allowance) {
            const Vec2 q = pl.apply(p);
            x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
        }
    if (x1 <= x0 || y1 <= y0) return {};
    const double margin = 12;
    const double s = std::min((width() - 2 * margin) / (x1 - x0), (height() - 2 * margin) / (y1 - y0));
    QTransform t;
    t.translate(margin - x0 * s + (width() - 2 * margin - (x1 - x0) * s) / 2, height() - margin + y0 * s);
    t.scale(s, -s);
    return t;
}

void PatternView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(250, 249, 245));
    p.setRenderHint(QPainter::Antialiasing);
    if (!set_ || set_->layout.placements.empty()) {
        p.setPen(QColor(90, 90, 90));
        p.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("Draw seams on the model (Seam tool, or Outline seam) and the pattern pieces appear here"));
        return;
    }
    const QTransform t = sheet_transform();
    const double px_per_mm = t.m11();
    for (const Placement& pl : set_->layout.placements) {
        const PatternPiece& piece = set_->pieces[std::size_t(pl.piece)];
        const QPolygonF cut = t.map(placed(piece.allowance, pl));
        const QPolygonF sew = t.map(placed(piece.outline, pl));
        const QColor fabric(piece.color.r, piece.color.g, piece.color.b);
        p.setPen(QPen(QColor(40, 40, 40), pl.piece == selected_ ? 2.5 : 1.3));
        p.setBrush(QColor(fabric.red(), fabric.green(), fabric.blue(), 70));
        p.drawPolygon(cut);
        if (heat_) {
            // Each flat triangle in the colour of its strain.
            const auto [oi, patch] = set_->piece_source[std::size_t(pl.piece)];
            const ObjectPattern& op = set_->objects[std::size_t(oi)];
            const Patch& pa = op.cut.patches[std::size_t(patch)];
            const FlatPatch& fl = op.flats[std::size_t(patch)];
            const double target = strain_target_;
            p.setPen(Qt::NoPen);
            for (std::size_t k = 0; k < pa.triangles.size(); ++k) {
                QPolygonF tri;
                for (std::uint32_t v : pa.triangles[k]) {
                    const Vec2 q = pl.apply(piece.from_flat(fl.uv[v]));
                    tri << t.map(QPointF(q.x, q.y));
                }
                p.setBrush(heat_color(k < fl.face_strain.size() ? fl.face_strain[k] : 0, target));
                p.drawPolygon(tri);
            }
        } else if (!piece.texture.empty()) {
            // The painted texture that the exports print inside the piece (flat per triangle).
            p.setPen(Qt::NoPen);
            for (std::size_t k = 0; k < piece.texture.size(); ++k) {
                QPolygonF tri;
                for (Vec2 uv : piece.texture[k]) {
                    const Vec2 q = pl.apply(uv);
                    tri << t.map(QPointF(q.x, q.y));
                }
                const auto& c = piece.texture_colors[k];
                const QColor mean((c[0].r + c[1].r + c[2].r) / 3, (c[0].g + c[1].g + c[2].g) / 3, (c[0].b + c[1].b + c[2].b) / 3);
                p.setPen(QPen(mean, 0));  // a hairline in the fill colour closes the gaps between triangles
                p.setBrush(mean);
                p.drawPolygon(tri);
            }
        }
        p.setPen(QPen(QColor(30, 30, 30), 1, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        // The sewing line, with a gap and two bars where the toy is left open (as the exports).
        const SheetPiece* drawn = nullptr;
        for (const Sheet& sheet : sheets_)
            for (const SheetPiece& sp : sheet.pieces)
                if (sp.piece == pl.piece) drawn = &sp;
        if (drawn && !drawn->sewing_runs.empty()) {
            for (const auto& run : drawn->sewing_runs) {
                QPolygonF line;
                for (Vec2 q : run) line << t.map(QPointF(q.x, q.y));
                p.drawPolyline(line);
            }
            p.setPen(QPen(QColor(30, 30, 30), 1.6));
            for (const auto& [a, b] : drawn->opening_marks) p.drawLine(t.map(QPointF(a.x, a.y)), t.map(QPointF(b.x, b.y)));
        } else {
            p.drawPolygon(sew);
        }
        // Appliqué placements (dashed) and embroidery lines (dotted), in their colours.
        if (drawn)
            for (const PieceGuide& g : drawn->guides) {
                QPolygonF line;
                for (Vec2 q : g.points) line << t.map(QPointF(q.x, q.y));
                const bool stitch = g.kind == PieceGuide::Kind::Stitch;
                p.setPen(QPen(QColor(g.color.r, g.color.g, g.color.b), stitch ? 1.6 : 1.2, stitch ? Qt::DotLine : Qt::DashLine));
                if (g.closed) p.drawPolygon(line);
                else p.drawPolyline(line);
            }
        p.setPen(QPen(QColor(180, 40, 40), 1.2));
        for (const Notch& n : piece.notches) {
            const Vec2 a = pl.apply(n.position), b = pl.apply(n.position + 4.0 * n.normal);
            p.drawLine(t.map(QPointF(a.x, a.y)), t.map(QPointF(b.x, b.y)));
        }
    }
    // The texts the exports print, at their size: the name and count, the grain line's word, the
    // seam letters along every seam and the notches' numbers; a text under 5 px is left out.
    p.setPen(QColor(20, 20, 20));
    for (const Sheet& sheet : sheets_)
        for (const SheetPiece& sp : sheet.pieces)
            for (const SheetText& text : sp.texts) {
                const double px = text.size_mm * px_per_mm * 1.4;  // cap height -> font size
                if (px < 5) continue;
                QFont font = p.font();
                font.setPixelSize(std::max(1, int(std::lround(std::min(px, 48.0)))));
                p.setFont(font);
                const QPointF at = t.map(QPointF(text.at.x, text.at.y));
                p.save();
                p.translate(at);
                p.rotate(-text.angle * 180 / std::numbers::pi);  // y is flipped on the widget
                const QString s = QString::fromStdString(text.text);
                double w = QFontMetricsF(font).horizontalAdvance(s);
                p.drawText(QPointF(-w / 2, 0), s);
                p.restore();
            }
    if (dragging_opening_ >= 0) {  // where the opening's centre will go (its seam's nearest point)
        p.setPen(QPen(QColor(200, 40, 40), 2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(drag_to_, 6, 6);
    }
    p.setPen(QColor(90, 90, 90));
    p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignRight,
               tr("fabric %1 mm wide, %2 mm used").arg(set_->layout.width_mm, 0, 'f', 0).arg(set_->layout.length_mm, 0, 'f', 0));
    if (heat_) {
        p.setFont(font());
        draw_color_legend(p, rect(), strain_legend(strain_target_), false);
    }
}

void PatternView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        panning_ = true;
        drag_from_ = event->position();
        return;
    }
    if (!set_) return;
    const QTransform t = sheet_transform();
    // A press on an opening's gap (within 8 px) starts dragging it along its seam.
    for (const Placement& pl : set_->layout.placements)
        for (const auto& line : set_->pieces[std::size_t(pl.piece)].opening) {
            const QPolygonF gap = t.map(placed(line, pl));
            for (int i = 0; i + 1 < gap.size(); ++i) {
                const QPointF a = gap[i], d = gap[i + 1] - a, q = event->position() - a;
                const double dd = QPointF::dotProduct(d, d);
                const double u = dd > 0 ? std::clamp(QPointF::dotProduct(q, d) / dd, 0.0, 1.0) : 0.0;
                const QPointF off = q - u * d;
                if (std::hypot(off.x(), off.y()) <= 8) {
                    dragging_opening_ = pl.piece;
                    drag_to_ = event->position();
                    update();
                    return;
                }
            }
        }
    for (const Placement& pl : set_->layout.placements) {
        const QPolygonF cut = t.map(placed(set_->pieces[std::size_t(pl.piece)].allowance, pl));
        if (cut.containsPoint(event->position(), Qt::OddEvenFill)) {
            selected_ = pl.piece;
            update();
            emit piece_clicked(pl.piece);
            return;
        }
    }
    selected_ = -1;
    // A left drag off the pieces pans too.
    panning_ = true;
    drag_from_ = event->position();
    update();
    emit piece_clicked(-1);
}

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

void PatternPanel::stuff() {
    if (stuffing_->running()) {  // running: this click cancels
        stuffing_->cancel();
        restuff_ = false;
        restuff_timer_->stop();
        return;
    }
    start_stuffing();
}

void PatternPanel::request_restuff() {
    if (!stuffed_ || !show_stuffed_->isChecked()) return;
    restuff_ = true;
    stuffing_->cancel();  // out of date already
    if (!stuffed_stale_) {
        stuffed_stale_ = true;
        // Hidden at once, the design shown, until the new one arrives: an out-of-date stuffed toy
        // drawn in place of the design made an undo look as if it had lost the eyes.
        show_stuffed(true);
    }
    status_->setText(tr("The stuffed toy is out of date: hidden until it is stuffed again, when the edits pause…"));
    restuff_timer_->start();
}

void PatternPanel::restuff_when_ready() {
    if (!restuff_) return;
    // The pieces first (their build is debounced too), and the cancelled run must have returned.
    if (busy() || stuffing_->running()) {
        restuff_timer_->start();
        return;
    }
    restuff_ = false;
    if (!set_) {
        status_->setText(tr("The stuffed toy is out of date: the seams make no pieces now"));
        return;
    }
    start_stuffing();
}

void PatternPanel::start_stuffing() {
    if (!set_) {
        editor_.report_error(tr("There are no pattern pieces to stuff yet: draw seams first"));
        return;
    }
    auto set = set_;
    const std::string fabric = fabric_->currentText().toStdString();
    const double firmness = firmness_->value() / 100.0;
    stuff_->setText(tr("Cancel"));
    status_->setText(tr("Stuffing…"));
    rough_ = std::make_shared<RoughPreview>();
    auto rough = rough_;
    // A rough toy first (about 400 triangles an object, shown while the rest is solved), then the
    // preview's own resolution; the progress is 0-10 % for the first, 10-100 % for the second.
    stuffing_->start([set, fabric, firmness, rough](const Progress& progress) {
        double best = 0;
        auto stage = [&progress, &best](double from, double to) {
            return [&progress, &best, from, to](double f) {
                // Shown as the most reached so far: a solve's own estimate can dip when the line
                // search backs off, and a bar that goes back reads as lost work.
                best = std::max(best, from + (to - from) * f);
                return progress(best);
            };
        };
        auto first = std::make_shared<StuffedPreview>(build_preview(*set, fabric, firmness, stage(0, 0.1), kRoughPreviewTriangles));
        {
            const std::lock_guard<std::mutex> lock(rough->mutex);
            rough->preview = std::move(first);
        }
        return std::make_shared<StuffedPreview>(build_preview(*set, fabric, firmness, stage(0.1, 1)));
    });
}

void PatternPanel::show_stuffing_progress() {
    std::shared_ptr<StuffedPreview> first;
    if (rough_) {
        const std::lock_guard<std::mutex> lock(rough_->mutex);
        if (rough_->preview && !rough_->shown) first = rough_->preview, rough_->shown = true;
    }
    if (first && !restuff_) present(std::move(first));
    if (rough_ && rough_->shown && !restuff_)
        status_->setText(tr("A rough stuffed toy is shown; refining… %1 %").arg(stuffing_->percent()));
    else
        status_->setText(tr("Stuffing… %1 %").arg(stuffing_->percent()));
}

void PatternPanel::present(std::shared_ptr<StuffedPreview> preview) {
    stuffed_ = std::move(preview);
    // The stuffed shapes as meshes in each object's frame, coloured by the distance per face.
    stuffed_meshes_.clear();
    stuffed_colors_.clear();
    QString summary;
    for (const ObjectPreview& pv : stuffed_->objects) {
        TriangleSoup soup;
        soup.vertices = pv.result.positions;
        soup.triangles = pv.shell.triangles;
        try {
            stuffed_meshes_[pv.object] = std::make_shared<const Mesh>(Mesh::from_soup(soup));
        } catch (const Error&) {
            continue;
        }
        auto [lo, hi] = stuffed_meshes_[pv.object]->bounds();
        const double scale = std::max(1e-9, 0.1 * norm(hi - lo));
        std::vector<Color>& c = stuffed_colors_[pv.object];
        for (const auto& t : pv.shell.triangles) {
            const double d = (pv.result.deviation.vertex_mm[t[0]] + pv.result.deviation.vertex_mm[t[1]] +
                              pv.result.deviation.vertex_mm[t[2]]) / 3;
            const QColor q = heat_color(d, scale / 2);
            c.push_back(Color{std::uint8_t(q.red()), std::uint8_t(q.green()), std::uint8_t(q.blue())});
        }
        summary += tr("%1: %2 mm off at most, volume %3 %%4; %5 (the place is ringed). ")
                       .arg(QString::fromStdString(pv.object))
                       .arg(pv.result.deviation.hausdorff_mm, 0, 'f', 1)
                       .arg(pv.result.deviation.volume_ratio * 100, 0, 'f', 0)
                       .arg(pv.result.converged ? QString() : " (" + QString::fromStdString(convergence_note(pv.result)) + ")")
                       .arg(QString::fromStdString(deviation_suggestion(pv)));
    }
    status_->setText(summary);
    stuffed_stale_ = restuff_;
    if (restuff_) return;  // a newer edit is waiting: its run follows
    show_stuffed_->setEnabled(true);
    if (show_stuffed_->isChecked()) show_stuffed(true);
    else show_stuffed_->setChecked(true);
}

void PatternPanel::show_worst_marker() {
    // A ring around the largest deviation of each object, on the stuffed toy, facing out.
    std::vector<std::vector<Vec3>> rings;
    for (const ObjectPreview& pv : stuffed_->objects)
        if (std::vector<Vec3> ring = deviation_ring(pv); !ring.empty()) rings.push_back(std::move(ring));
    viewport_.set_highlight(std::move(rings), true);  // dashed where the place is on the far side
}

void PatternPanel::show_stuffed(bool on) {
    showing_stuffed_ = on && stuffed_ && !stuffed_stale_;
    if (showing_stuffed_) {
        viewport_.set_preview_meshes(stuffed_meshes_);
        // Short labels: three under a 150-pixel bar ("5 % of its size" ran into "10 % or more").
        viewport_.set_face_colors(stuffed_colors_, ColorLegend{tr("Stuffed toy: distance from the design, of its size"),
                                                               tr("on it"), tr("5 %"), tr("10 %+")});
        show_worst_marker();
    } else {
        viewport_.set_highlight({});
        viewport_.set_preview_meshes({});
        show_strain_on_model();
    }
}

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
        status_->setText(tr("No seams yet: draw them with the Seam tool (N) or Outline seam (Shift+N)"));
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
