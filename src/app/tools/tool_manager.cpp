#include "app/tools/tool_manager.h"

#include <QAction>
#include <QActionGroup>

#include "app/tools/tool.h"
#include "app/viewport.h"

namespace easytoy {

ToolManager::ToolManager(Viewport& viewport, MakeAction make_action, QObject* parent)
    : QObject(parent), viewport_(viewport), make_action_(std::move(make_action)), group_(new QActionGroup(this)) {
    group_->setExclusive(true);
}

QAction* ToolManager::add(const QString& name, const QString& text, const QString& icon, const QKeySequence& key,
                          Tool* tool) {
    QAction* a = make_action_(name, text, icon, {key}, tool->hint());
    a->setCheckable(true);
    group_->addAction(a);
    actions_.insert(tool, a);
    connect(a, &QAction::triggered, this, [this, tool] { activate(tool); });
    connect(tool, &Tool::status, this, [this, tool](const QString& note) { emit status(tool, note); });
    return a;
}

void ToolManager::activate(Tool* tool) {
    if (QAction* a = action_of(tool)) {
        a->setChecked(true);
    } else {
        group_->setExclusive(false);
        for (QAction* other : group_->actions()) other->setChecked(false);
        group_->setExclusive(true);
    }
    viewport_.set_tool(tool);
    emit activated(tool);
}

}  // namespace easytoy
