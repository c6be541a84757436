#include "app/color_chip.h"

#include <QPainter>

namespace easytoy {

QPixmap color_chip(QColor color, QSize size, double border, double radius, const QString& caption) {
    QPixmap pixmap(size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(0x33, 0x41, 0x5c), border));
    p.setBrush(color);
    const double inset = 1.5 * border;
    const QRectF box(inset, inset, size.width() - 2 * inset, size.height() - 2 * inset);
    p.drawRoundedRect(box, radius, radius);
    if (!caption.isEmpty()) {
        p.setPen(color.lightnessF() > 0.55 ? QColor(30, 30, 30) : QColor(255, 255, 255));
        p.drawText(box, Qt::AlignCenter, caption);
    }
    return pixmap;
}

}  // namespace easytoy
