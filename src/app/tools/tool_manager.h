// src/app/tools/tool_manager.h — every tool of the window registered in one place (after Tiled's
// ToolManager, src/tiled/toolmanager.cpp). Each tool gets one checkable action in one exclusive
// group: triggering it makes the tool the viewport's (Tool::activate/deactivate, tool.h). The
// window hears through two signals which tool became active (its hint goes to the status bar)
// and what any registered tool says (Tool::status).
//
// Contract: add() a tool once, before it is activated; the manager does not own the tools (their
// parent does) and must outlive none of them. activate() of a tool with no action (the Place tool,
// armed by Shift+Add) unchecks every action, so no button claims to be the tool in use.
#pragma once
#include <QHash>
#include <QKeySequence>
#include <QList>
#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QActionGroup;

namespace easytoy {

class Tool;
class Viewport;

class ToolManager : public QObject {
    Q_OBJECT
public:
    //! How the window makes an action: objectName `name` (the GUI tests find actions by it),
    //! `icon` from :/icons, the shortcuts, a tooltip naming the first one, and `what` as status tip.
    using MakeAction = std::function<QAction*(const QString& name, const QString& text, const QString& icon,
                                              const QList<QKeySequence>& shortcuts, const QString& what)>;

    ToolManager(Viewport& viewport, MakeAction make_action, QObject* parent = nullptr);

    //! Registers `tool` under the action `name` (checkable, in the group, status tip: the tool's
    //! hint) and returns that action.
    QAction* add(const QString& name, const QString& text, const QString& icon, const QKeySequence& key, Tool* tool);
    //! Makes `tool` the viewport's tool and checks its action (every action unchecked for a tool
    //! that has none); emits activated().
    void activate(Tool* tool);
    //! The action add() made for `tool`, nullptr for a tool it does not know.
    QAction* action_of(Tool* tool) const { return actions_.value(tool, nullptr); }

signals:
    void activated(Tool* tool);
    //! A note from a registered tool (what just happened, what to do next).
    void status(Tool* tool, const QString& note);

private:
    Viewport& viewport_;
    MakeAction make_action_;
    QActionGroup* group_;
    QHash<Tool*, QAction*> actions_;
};

}  // namespace easytoy
