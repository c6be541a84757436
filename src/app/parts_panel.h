// src/app/parts_panel.h — the list of parts (issue 21): every object of the toy with its fabric
// colour, a tick to show or hide it, its name editable in place (double-click or F2), and a
// Colour… button for the base colour. Clicking a row selects the part; selecting it in the view
// selects its row. Every change is one undoable step (part, paint_base).
#pragma once
#include <QDockWidget>

class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace easytoy {

class Editor;

class PartsPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit PartsPanel(Editor& editor, QWidget* parent = nullptr);
    //! Fills the list from the document (called on every change and selection).
    void refresh();

private:
    void edited(QListWidgetItem* item);
    void choose_color();

    Editor& editor_;
    QListWidget* list_ = nullptr;
    QPushButton* color_ = nullptr;
    bool filling_ = false;
};

}  // namespace easytoy
