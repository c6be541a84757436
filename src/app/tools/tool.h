// src/app/tools/tool.h — a tool owns what the left mouse button does in the viewport while it is
// active (one tool at a time: their actions sit in one QActionGroup). Navigation that works in
// every tool (Alt+drag, middle drag, wheel) is handled by the Viewport before the tool sees it.
// A tool that edits ends by running a recipe step through the Editor.
#pragma once
#include <QKeyEvent>
#include <QMouseEvent>
#include <QObject>
#include <QString>
#include <QWheelEvent>

class QPainter;

namespace easytoy {

class Editor;
class Viewport;

class Tool : public QObject {
    Q_OBJECT
public:
    Tool(Editor& editor, Viewport& viewport, QObject* parent = nullptr)
        : QObject(parent), editor_(editor), viewport_(viewport) {}
    //! What to do with the mouse, for the status bar.
    virtual QString hint() const = 0;
    virtual Qt::CursorShape cursor() const { return Qt::ArrowCursor; }
    virtual void activate() {}
    //! Called when another tool takes over: a drag in progress is cancelled, nothing is left half-done.
    virtual void deactivate() {}
    virtual void mouse_press(QMouseEvent* event) { (void)event; }
    virtual void mouse_move(QMouseEvent* event) { (void)event; }
    virtual void mouse_release(QMouseEvent* event) { (void)event; }
    //! Qt's default: a double click is a second press.
    virtual void mouse_double_click(QMouseEvent* event) { mouse_press(event); }
    //! True when the tool used the wheel (else the viewport zooms).
    virtual bool wheel(QWheelEvent* event) {
        (void)event;
        return false;
    }
    //! True when the tool used the key (Escape cancels a drag).
    virtual bool key_press(QKeyEvent* event) {
        (void)event;
        return false;
    }

    //! Runs an edit the tool is still holding back (a burst of key presses waiting to become one
    //! step), so undo, save and the like see it.
    virtual void commit_pending() {}
    //! Draws what the tool shows over the 3D view (strokes, handles, gauges) in widget pixels.
    virtual void paint_overlay(QPainter& painter) { (void)painter; }
    //! True when paint_overlay() draws the sketched curves itself (else the viewport draws them).
    virtual bool shows_curves() const { return false; }

signals:
    //! A short note for the status bar (what just happened, what the next step is).
    void status(const QString& text);

protected:
    Editor& editor_;
    Viewport& viewport_;
};

}  // namespace easytoy
