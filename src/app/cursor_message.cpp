#include "app/cursor_message.h"

#include <QCursor>

#include <algorithm>

namespace easytoy {

CursorMessage::CursorMessage(QWidget* parent) : QLabel(parent) {
    setObjectName("cursor_message");
    setMaximumWidth(420);
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setStyleSheet("QLabel { background: #fff4e5; color: #5a2a00; border: 1px solid #d9822b;"
                  " border-radius: 4px; padding: 5px 8px; }");
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, &QWidget::hide);
    hide();
}

void CursorMessage::show_message(const QString& text) {
    setMinimumWidth(0);
    setMaximumWidth(420);
    setText(text);
    // One line for the usual short message; only a long one wraps, at the maximum width.
    setWordWrap(false);
    // The hint, not width(): adjustSize() already clamped the width to the maximum.
    if (sizeHint().width() > maximumWidth()) {
        setWordWrap(true);
        setFixedWidth(maximumWidth());
    }
    adjustSize();
    QWidget* p = parentWidget();
    QPoint at = p->mapFromGlobal(QCursor::pos()) + QPoint(16, 18);
    at.setX(std::clamp(at.x(), 0, std::max(0, p->width() - width())));
    at.setY(std::clamp(at.y(), 0, std::max(0, p->height() - height())));
    move(at);
    raise();
    show();
    // Long enough to read a sentence, short enough not to linger over the work.
    timer_.start(std::clamp(int(text.size()) * 60, 2500, 6000));
}

}  // namespace easytoy
