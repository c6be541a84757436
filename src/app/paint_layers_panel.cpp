#include "app/paint_layers_panel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include "app/editor.h"
#include "app/paint_state.h"

namespace easytoy {

namespace {

QIcon color_icon(Color c) {
    QPixmap pm(16, 16);
    pm.fill(QColor(c.r, c.g, c.b));
    return QIcon(pm);
}

QString kind_text(PaintKind k) {
    switch (k) {
        case PaintKind::Curve: return QObject::tr("curve");
        case PaintKind::Stroke: return QObject::tr("stroke");
        case PaintKind::Fill: return QObject::tr("fill");
    }
    return {};
}

}  // namespace

PaintLayersPanel::PaintLayersPanel(Editor& editor, PaintState& state, QWidget* parent)
    : QDockWidget(tr("Paint layers"), parent), editor_(editor), state_(state) {
    setObjectName("paint_layers_dock");
    auto* body = new QWidget(this);
    auto* v = new QVBoxLayout(body);
    v->setContentsMargins(4, 4, 4, 4);
    list_ = new QListWidget(body);
    list_->setObjectName("paint_layers_list");
    list_->setToolTip(tr("Top layer first. Tick to show, double-click a curve to edit its control points"));
    v->addWidget(list_);
    auto* row = new QHBoxLayout;
    raise_ = new QPushButton(tr("Raise"), body);
    lower_ = new QPushButton(tr("Lower"), body);
    remove_ = new QPushButton(tr("Delete"), body);
    raise_->setToolTip(tr("Move the layer up the stack (drawn over the ones below)"));
    lower_->setToolTip(tr("Move the layer down the stack"));
    remove_->setToolTip(tr("Remove the layer (undo brings it back)"));
    for (QPushButton* b : {raise_, lower_, remove_}) row->addWidget(b);
    v->addLayout(row);
    kit_ = new QCheckBox(tr("Appliqué piece (felt)"), body);
    kit_->setObjectName("paint_layer_kit");
    v->addWidget(kit_);
    setWidget(body);
    connect(kit_, &QCheckBox::clicked, this, [this](bool on) {
        const SceneObject* o = editor_.selected_object();
        const std::string id = current_layer();
        if (!o || id.empty()) return;
        for (const PaintLayer& l : o->paint)
            if (l.id == id)
                editor_.run_step({{"op", "paint_layer"},
                                  {"object", o->id},
                                  {"layer", id},
                                  {l.kind == PaintKind::Fill ? "applique" : "embroidery", on}});
        update_kit_box();  // a refused step leaves the box as the layer is
    });

    connect(raise_, &QPushButton::clicked, this, [this] { step("move_to", +1); });
    connect(lower_, &QPushButton::clicked, this, [this] { step("move_to", -1); });
    connect(remove_, &QPushButton::clicked, this, [this] { step("remove", 0); });
    connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (filling_) return;
        const SceneObject* o = editor_.selected_object();
        if (!o) return;
        editor_.run_step({{"op", "paint_layer"},
                          {"object", o->id},
                          {"layer", item->data(Qt::UserRole).toString().toStdString()},
                          {"visible", item->checkState() == Qt::Checked}});
    });
    connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
        const SceneObject* o = editor_.selected_object();
        if (!o) return;
        const std::string id = item->data(Qt::UserRole).toString().toStdString();
        for (const PaintLayer& l : o->paint)
            if (l.id == id && l.kind == PaintKind::Curve && !l.curve.empty()) {
                // The width box shows the curve's width, so Up/Down go on from it (set with no
                // curve edited, so that setting it edits nothing).
                state_.edit_object.clear();
                state_.edit_layer.clear();
                state_.set_width_mm(l.width_mm);
                state_.edit_object = o->id;
                state_.edit_layer = id;
                editor_.doc().set_camera(l.view);
                emit edit_curve_requested();
            }
    });
    connect(list_, &QListWidget::currentRowChanged, this, [this] {
        const bool any = list_->currentRow() >= 0;
        raise_->setEnabled(any && list_->currentRow() > 0);
        lower_->setEnabled(any && list_->currentRow() + 1 < list_->count());
        remove_->setEnabled(any);
        update_kit_box();
    });
    connect(&editor_, &Editor::selection_changed, this, &PaintLayersPanel::refresh);
    connect(&editor_, &Editor::changed, this, [this](const ChangeEvent&) { refresh(); });
    refresh();
}

std::string PaintLayersPanel::current_layer() const {
    const QListWidgetItem* item = list_->currentItem();
    return item ? item->data(Qt::UserRole).toString().toStdString() : std::string();
}

void PaintLayersPanel::step(const char* field, int delta) {
    const SceneObject* o = editor_.selected_object();
    const std::string id = current_layer();
    if (!o || id.empty()) return;
    nlohmann::json s = {{"op", "paint_layer"}, {"object", o->id}, {"layer", id}};
    if (std::string(field) == "remove") {
        s["remove"] = true;
    } else {
        // The list shows the top first; the stack's index 0 is the bottom.
        int index = 0;
        for (std::size_t i = 0; i < o->paint.size(); ++i)
            if (o->paint[i].id == id) index = int(i);
        const int to = index + delta;
        if (to < 0 || to >= int(o->paint.size())) return;
        s["move_to"] = to;
    }
    editor_.run_step(s);
}

void PaintLayersPanel::refresh() {
    const std::string keep = current_layer();
    filling_ = true;
    list_->clear();
    const SceneObject* o = editor_.selected_object();
    if (o) {
        for (auto it = o->paint.rbegin(); it != o->paint.rend(); ++it) {
            QString kind = kind_text(it->kind);
            if (is_applique(it->kit)) kind += tr(", appliqué");
            else if (it->kit == KitUse::Embroidery) kind += tr(", embroidery");
            auto* item = new QListWidgetItem(color_icon(it->color), QString("%1 (%2)").arg(QString::fromStdString(it->id), kind));
            item->setData(Qt::UserRole, QString::fromStdString(it->id));
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(it->visible ? Qt::Checked : Qt::Unchecked);
            list_->addItem(item);
            if (it->id == keep) list_->setCurrentItem(item);
        }
    }
    filling_ = false;
    const bool any = list_->currentRow() >= 0;
    raise_->setEnabled(any && list_->currentRow() > 0);
    lower_->setEnabled(any && list_->currentRow() + 1 < list_->count());
    remove_->setEnabled(any);
    update_kit_box();
    setWindowTitle(o ? tr("Paint layers: %1").arg(QString::fromStdString(o->id)) : tr("Paint layers"));
}

void PaintLayersPanel::update_kit_box() {
    const SceneObject* o = editor_.selected_object();
    const std::string id = current_layer();
    const PaintLayer* layer = nullptr;
    if (o)
        for (const PaintLayer& l : o->paint)
            if (l.id == id) layer = &l;
    kit_->setEnabled(layer != nullptr);
    const bool fill = !layer || layer->kind == PaintKind::Fill;
    kit_->setText(fill ? tr("Appliqué piece (felt)") : tr("Embroidery line"));
    kit_->setToolTip(fill ? tr("Cut this fill from felt in its colour and sew it on: printed as a piece of its own, "
                               "its outline dashed on the piece it lies on")
                          : tr("Stitch this line: printed as a stitch guide on the pieces it crosses"));
    kit_->setChecked(layer && (fill ? is_applique(layer->kit) : layer->kit == KitUse::Embroidery));
}

}  // namespace easytoy
