// src/app/cursor_message.h — a short message shown next to the mouse cursor for a few seconds
// (the paper shows "Wrong placement" this way), so an error is seen where the user is looking.
#pragma once
#include <QLabel>
#include <QTimer>

namespace easytoy {

class CursorMessage : public QLabel {
    Q_OBJECT
public:
    explicit CursorMessage(QWidget* parent);
    //! Shows `text` near the global cursor position, clamped inside the parent window.
    void show_message(const QString& text);

private:
    QTimer timer_;
};

}  // namespace easytoy
