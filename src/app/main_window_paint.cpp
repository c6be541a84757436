// The painting toolbar (bottom): the palette that sets the current colour, the line width, the
// base colour of the selected object, the paint tools (curve, stroke, fill, eyedropper, eraser:
// registered with the other tools, main_window_actions.cpp) and the paint layers panel.
#include <QAction>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPainter>
#include <QStatusBar>
#include <QToolBar>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/color_chip.h"
#include "app/paint_layers_panel.h"
#include "app/paint_state.h"
#include "app/tools/tool_manager.h"
#include "app/viewport.h"

namespace easytoy {

namespace {

QIcon swatch_icon(QColor color) { return QIcon(color_chip(color, QSize(64, 64), 4, 12)); }

struct Swatch {
    const char* name;
    const char* text;
    const char* hex;
};
// Plush fabric colours: the teddy's browns and cream, then the usual felt colours.
constexpr Swatch kSwatches[] = {
    {"brown", "Brown", "#b07840"},  {"dark_brown", "Dark brown", "#8a5a2b"}, {"cream", "Cream", "#e8c89a"},
    {"white", "White", "#f4f1ea"},  {"pink", "Pink", "#f2a7b8"},             {"red", "Red", "#d94f4f"},
    {"yellow", "Yellow", "#f2c14e"}, {"green", "Green", "#5fb36b"},          {"blue", "Blue", "#4f9bd9"},
    {"grey", "Grey", "#8c8c8c"},     {"black", "Black", "#2b2b2b"},
};

QColor qcolor(Color c) { return QColor(c.r, c.g, c.b); }
Color from_qcolor(const QColor& c) { return Color{std::uint8_t(c.red()), std::uint8_t(c.green()), std::uint8_t(c.blue())}; }

}  // namespace

void MainWindow::build_paint_actions() {
    for (const Swatch& s : kSwatches) {
        QAction* a = make_action(QString("paint_") + s.name, tr("Colour: %1").arg(tr(s.text)), "", {},
                                 tr("Paint with %1 (and Base colour gives the selected object this fabric)")
                                     .arg(QString(s.text).toLower()));
        a->setIcon(swatch_icon(QColor(s.hex)));
        connect(a, &QAction::triggered, this, [this, hex = std::string(s.hex)] { paint_state_->set_color(parse_color(hex)); });
    }
    // The colour dialog is opened on purpose, from its own button with its own icon: the current
    // colour used to be this button, drawn like one more swatch, and a click on it opened a modal
    // dialog the user did not expect.
    current_color_action_ = make_action("paint_color", tr("Any colour…"), "color_any", {QKeySequence(Qt::CTRL | Qt::Key_K)},
                                        tr("Choose any colour to paint with, in the colour dialog"));
    connect(current_color_action_, &QAction::triggered, this, [this] {
        const QColor c = QColorDialog::getColor(qcolor(paint_state_->color()), this, tr("Paint colour"));
        if (c.isValid()) paint_state_->set_color(from_qcolor(c));
    });
    connect(make_action("paint_base", tr("Base colour"), "paint_base", {QKeySequence(Qt::SHIFT | Qt::Key_K)},
                        tr("Give the selected object the current colour as its fabric (base) colour")),
            &QAction::triggered, this, [this] { paint_selected(paint_state_->color()); });
    connect(make_action("paint_custom", tr("Base colour…"), "palette", {Qt::Key_K},
                        tr("Choose any fabric colour for the selected object")),
            &QAction::triggered, this, [this] {
                const SceneObject* o = editor_->require_selection();
                if (!o) return;
                const QColor c = QColorDialog::getColor(qcolor(o->base_color), this, tr("Base colour"));
                if (c.isValid()) paint_selected(from_qcolor(c));
            });

    layers_panel_ = new PaintLayersPanel(*editor_, *paint_state_, this);
    addDockWidget(Qt::RightDockWidgetArea, layers_panel_);
    make_dock_action(layers_panel_, "paint_layers", tr("Paint layers"), "paint_layers", QKeySequence(Qt::CTRL | Qt::Key_L),
                     tr("Show or hide the list of paint layers: reorder, hide, delete"));
    connect(layers_panel_, &PaintLayersPanel::edit_curve_requested, this, [this] {
        tools_->activate(paint_curve_tool_);
        viewport_->update();
    });
    connect(paint_state_, &PaintState::changed, this, &MainWindow::sync_paint_widgets);
}

void MainWindow::build_paint_toolbar() {
    QToolBar* paint = make_toolbar("painting_toolbar", tr("Painting"), Qt::BottomToolBarArea);
    paint->setIconSize(QSize(22, 22));
    for (const char* n : {"tool_paint_curve", "tool_paint_stroke", "tool_fill", "tool_eyedropper", "tool_eraser"})
        paint->addAction(action(n));
    paint_width_spin_ = new QDoubleSpinBox(paint);
    paint_width_spin_->setObjectName("paint_width");
    paint_width_spin_->setRange(0.5, 50);
    paint_width_spin_->setDecimals(1);
    paint_width_spin_->setSingleStep(0.5);
    paint_width_spin_->setSuffix(" mm");
    paint_width_spin_->setToolTip(tr("Width of paint curves and strokes (Up/Down while painting)"));
    paint_width_spin_->setValue(paint_state_->width_mm());
    connect(paint_width_spin_, &QDoubleSpinBox::valueChanged, this, [this](double w) {
        if (std::abs(w - paint_state_->width_mm()) > 1e-9) paint_state_->set_width_mm(w);
    });
    paint->addWidget(paint_width_spin_);
    paint->addSeparator();
    // The current colour, apart from the swatches: a framed chip with a caption, not a button.
    current_color_chip_ = new QLabel(paint);
    current_color_chip_->setObjectName("paint_current");
    current_color_chip_->setFrameShape(QFrame::StyledPanel);
    current_color_chip_->setMargin(2);
    paint->addWidget(current_color_chip_);
    paint->addSeparator();
    for (const Swatch& s : kSwatches) paint->addAction(action(QString("paint_") + s.name));
    paint->addAction(current_color_action_);
    paint->addSeparator();
    paint->addAction(action("paint_base"));
    paint->addAction(action("paint_custom"));
    paint->addAction(action("paint_layers"));
    sync_paint_widgets();
}

void MainWindow::sync_paint_widgets() {
    if (current_color_chip_) {
        current_color_chip_->setPixmap(color_chip(qcolor(paint_state_->color()), QSize(56, 24), 1.5, 4, tr("now")));
        current_color_chip_->setToolTip(tr("The colour you paint with now, %1: pick a swatch, the eyedropper (I), or "
                                           "Any colour… (Ctrl+K) to change it")
                                            .arg(QString::fromStdString(to_string(paint_state_->color()))));
    }
    if (paint_width_spin_ && std::abs(paint_width_spin_->value() - paint_state_->width_mm()) > 1e-9)
        paint_width_spin_->setValue(paint_state_->width_mm());
}

}  // namespace easytoy
