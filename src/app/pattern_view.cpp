// The Patterns dock's sheet (PatternView, declared in pattern_panel.h): the pieces as laid out
// on the fabric, drawn as the exports draw them, with the strain heat map, zoom, pan, a click
// selecting a piece and a drag moving an opening.
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/color_legend.h"
#include "app/pattern_panel.h"
#include "core/pattern/opening_drag.h"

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
                   tr("Draw seams on the model (Seam tool, Outline seam, or Seams where parts join) and the pattern "
                      "pieces appear here"));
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

}  // namespace easytoy
