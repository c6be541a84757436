#include "app/parts_panel.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "app/color_chip.h"
#include "app/editor.h"

namespace easytoy {

namespace {

constexpr int kIdRole = Qt::UserRole;

QColor qcolor_of(Color c) { return QColor(c.r, c.g, c.b); }

}  // namespace

PartsPanel::PartsPanel(Editor& editor, QWidget* parent) : QDockWidget(tr("Parts"), parent), editor_(editor) {
    setObjectName("parts_dock");
    auto* body = new QWidget(this);
    auto* v = new QVBoxLayout(body);
    v->setContentsMargins(4, 4, 4, 4);
    list_ = new QListWidget(body);
    list_->setObjectName("parts_list");
    list_->setIconSize(QSize(28, 18));
    list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    list_->setToolTip(tr("The parts of the toy. Click to select, tick to show or hide, double-click (or F2) to rename"));
    v->addWidget(list_);
    auto* row = new QHBoxLayout;
    color_ = new QPushButton(tr("Colour…"), body);
    color_->setObjectName("parts_color");
    color_->setToolTip(tr("The selected part's fabric colour"));
    row->addWidget(color_);
    row->addStretch(1);
    v->addLayout(row);
    auto* hint = new QLabel(tr("Each part is sewn and stuffed on its own; parts merged together are one part."), body);
    hint->setWordWrap(true);
    hint->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    v->addWidget(hint);
    setWidget(body);

    connect(list_, &QListWidget::itemChanged, this, &PartsPanel::edited);
    connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (filling_ || !item) return;
        const std::string id = item->data(kIdRole).toString().toStdString();
        if (id != editor_.selected()) editor_.select(id);
    });
    connect(color_, &QPushButton::clicked, this, &PartsPanel::choose_color);
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (e.kind != ChangeKind::CameraChanged && e.kind != ChangeKind::BackgroundChanged) refresh();
    });
    connect(&editor_, &Editor::selection_changed, this, &PartsPanel::refresh);
    refresh();
}

void PartsPanel::refresh() {
    filling_ = true;
    list_->clear();
    QListWidgetItem* current = nullptr;
    for (const SceneObject& o : editor_.doc().objects()) {
        auto* item = new QListWidgetItem(color_chip(qcolor_of(o.base_color), QSize(28, 18), 1, 3, {}),
                                         QString::fromStdString(o.id), list_);
        item->setData(kIdRole, QString::fromStdString(o.id));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
        item->setCheckState(o.visible ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(tr("%1: %2 triangles, %3 seam(s)%4")
                             .arg(QString::fromStdString(o.id))
                             .arg(o.mesh ? qulonglong(o.mesh->num_faces()) : 0)
                             .arg(o.seams.size())
                             .arg(o.visible ? QString() : tr(", hidden")));
        if (o.id == editor_.selected()) current = item;
    }
    if (current) list_->setCurrentItem(current);
    color_->setEnabled(editor_.selected_object() != nullptr);
    filling_ = false;
}

void PartsPanel::edited(QListWidgetItem* item) {
    if (filling_ || !item) return;
    const std::string id = item->data(kIdRole).toString().toStdString();
    const SceneObject* o = editor_.doc().find_object(id);
    if (!o) return;
    const std::string name = item->text().trimmed().toStdString();
    const bool visible = item->checkState() == Qt::Checked;
    if (visible != o->visible) {
        editor_.run_step({{"op", "part"}, {"object", id}, {"visible", visible}});
        return;
    }
    if (name != id) {
        // The selection follows the part to its new name; a refused name puts the old one back.
        const bool selected = editor_.selected() == id;
        if (editor_.run_step({{"op", "part"}, {"object", id}, {"name", name}}) && selected) editor_.select(name);
        else refresh();
    }
}

void PartsPanel::choose_color() {
    const SceneObject* o = editor_.selected_object();
    if (!o) return;
    const std::string id = o->id;
    const QColor c = QColorDialog::getColor(qcolor_of(o->base_color), this, tr("Fabric colour of “%1”").arg(QString::fromStdString(id)));
    if (!c.isValid()) return;
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c.red(), c.green(), c.blue());
    editor_.run_step({{"op", "paint_base"}, {"object", id}, {"color", hex}});
}

}  // namespace easytoy
