#include "app/color_legend.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QLinearGradient>
#include <QPainterPath>

#include <algorithm>

namespace easytoy {

QColor heat_color(double value, double target) {
    const double t = std::clamp(value / (2 * target), 0.0, 1.0);
    return t < 0.5 ? QColor::fromRgbF(float(2 * t), 0.75f, 0.2f) : QColor::fromRgbF(1.f, float(0.75 * (2 - 2 * t)), 0.2f);
}

QString percent_text(double fraction) { return QString::number(100 * fraction, 'g', 3) + " %"; }

ColorLegend strain_legend(double target) {
    return {QCoreApplication::translate("ColorLegend", "Fabric stretch"), percent_text(0), percent_text(target),
            QCoreApplication::translate("ColorLegend", "%1 or more").arg(percent_text(2 * target))};
}

void draw_color_legend(QPainter& p, const QRect& area, const ColorLegend& legend, bool right) {
    if (legend.empty()) return;
    p.save();
    p.resetTransform();
    p.setFont(QGuiApplication::font());  // not whatever the overlays before it left set
    const QFontMetrics fm = p.fontMetrics();
    const int bar_w = 150, bar_h = 10, pad = 6, line = fm.height();
    const int label_w = fm.horizontalAdvance(legend.low) / 2 + fm.horizontalAdvance(legend.high) / 2;
    const int w = std::max({bar_w + label_w, fm.horizontalAdvance(legend.title)}) + 2 * pad;
    const int h = line + bar_h + line + 2 * pad + 2;
    const QRect box(right ? area.right() - w - 8 : area.left() + 8, area.bottom() - h - 8, w, h);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QColor(150, 150, 150));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRoundedRect(box, 5, 5);
    // Text as filled paths: the OpenGL paint engine's glyph cache garbles small text on Mesa's
    // llvmpipe (as seam_overlay.cpp found); a path draws the same on a widget and on the view.
    const QFont font = p.font();
    auto text = [&](double x, double center_y, const QString& s, bool centred) {
        QPainterPath path;
        path.addText(0, 0, font, s);
        const QRectF b = path.boundingRect();
        const double left = centred ? x - b.width() / 2 : x;
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(30, 30, 30));
        p.drawPath(path.translated(left - b.left(), center_y - b.center().y()));
    };
    text(box.left() + pad, box.top() + pad + line / 2.0, legend.title, false);
    const int x0 = box.left() + pad + fm.horizontalAdvance(legend.low) / 2;
    const QRect bar(x0, box.top() + pad + line + 1, bar_w, bar_h);
    QLinearGradient g(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 8; ++i) g.setColorAt(i / 8.0, heat_color(i / 8.0 * 2.0, 1.0));
    p.setPen(QColor(90, 90, 90));
    p.setBrush(g);
    p.drawRect(bar);
    const double ty = bar.bottom() + 2 + line / 2.0;
    auto label = [&](int x, const QString& s) { text(x, ty, s, true); };
    label(bar.left(), legend.low);
    label(bar.center().x(), legend.mid);
    label(bar.right(), legend.high);
    p.restore();
}

}  // namespace easytoy
