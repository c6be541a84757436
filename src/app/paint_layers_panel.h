// src/app/paint_layers_panel.h — the paint layers of the selected object, top first: tick to show
// or hide, Raise/Lower to reorder, Delete to remove, double-click a paint curve to edit its
// control points (the view turns to the one it was drawn in); the Kit box makes a fill an appliqué
// piece (felt) or a curve or stroke an embroidery line (issue 24). Every change is a paint_layer
// step.
#pragma once
#include <QDockWidget>

class QCheckBox;
class QListWidget;
class QPushButton;

namespace easytoy {

class Editor;
class PaintState;

class PaintLayersPanel : public QDockWidget {
    Q_OBJECT
public:
    PaintLayersPanel(Editor& editor, PaintState& state, QWidget* parent = nullptr);
    //! Fills the list from the selected object (called on selection and document changes).
    void refresh();

signals:
    //! The user asked to edit this paint curve (the window activates the curve tool).
    void edit_curve_requested();

private:
    std::string current_layer() const;
    void step(const char* field, int value_or_flag);
    //! The Kit box for the current layer: its label by the layer's kind, ticked by its KitUse.
    void update_kit_box();

    Editor& editor_;
    PaintState& state_;
    QListWidget* list_ = nullptr;
    QPushButton *raise_ = nullptr, *lower_ = nullptr, *remove_ = nullptr;
    QCheckBox* kit_ = nullptr;
    bool filling_ = false;
};

}  // namespace easytoy
