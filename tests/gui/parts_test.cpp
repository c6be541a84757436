// GUI test of the Parts dock (issue 21): every part is listed with its name and a show/hide
// tick; clicking a row selects the part, selecting it in the editor selects its row; a rename by
// editing the row keeps the part in place and keeps it selected; a refused name puts the old one
// back with an error; unticking hides the part; each change is one undo.
#include <QApplication>
#include <QDockWidget>
#include <QListWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"

using namespace easytoy;

class PartsGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }

    void list_select_rename_hide_and_undo() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1280, 800));
        for (const char* id : {"body", "head", "ear"})
            QVERIFY(w.editor().run_step({{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"size", {30, 30, 30}},
                                         {"edge_mm", 4.0}}));
        auto* dock = w.findChild<QDockWidget*>("parts_dock");
        QVERIFY(dock);
        w.action("parts_view")->trigger();
        if (!dock->isVisible()) w.action("parts_view")->trigger();
        dock->raise();
        QTRY_VERIFY(dock->isVisible());
        auto* list = dock->findChild<QListWidget*>("parts_list");
        QVERIFY(list);
        QCOMPARE(list->count(), 3);
        QCOMPARE(list->item(1)->text(), QString("head"));
        QCOMPARE(list->item(1)->checkState(), Qt::Checked);

        // Row -> selection, selection -> row.
        list->setCurrentRow(2);
        QCOMPARE(w.editor().selected(), std::string("ear"));
        w.editor().select("body");
        QCOMPARE(list->currentRow(), 0);

        // Rename the selected head in place: still second, still selected, one undo.
        w.editor().select("head");
        const std::size_t undo_before = w.editor().doc().history().undo_count();
        list->item(1)->setText("Head");
        QCOMPARE(w.editor().doc().objects()[1].id, std::string("Head"));
        QCOMPARE(w.editor().selected(), std::string("Head"));
        QCOMPARE(list->item(1)->text(), QString("Head"));
        QCOMPARE(w.editor().doc().history().undo_count(), undo_before + 1);

        // A taken name is refused with an error; the row shows the old name again.
        QSignalSpy errors(&w.editor(), &Editor::error);
        list->item(1)->setText("ear");
        QCOMPARE(errors.count(), 1);
        QVERIFY2(errors.front().front().toString().contains("taken"), qPrintable(errors.front().front().toString()));
        QCOMPARE(list->item(1)->text(), QString("Head"));
        QCOMPARE(w.editor().doc().history().undo_count(), undo_before + 1);

        // Untick: hidden; undo shows it again, and a second undo takes the name back.
        list->item(2)->setCheckState(Qt::Unchecked);
        QVERIFY(!w.editor().doc().object("ear").visible);
        QVERIFY(w.editor().undo());
        QVERIFY(w.editor().doc().object("ear").visible);
        QCOMPARE(list->item(2)->checkState(), Qt::Checked);
        QVERIFY(w.editor().undo());
        QCOMPARE(w.editor().doc().objects()[1].id, std::string("head"));
        QCOMPARE(list->item(1)->text(), QString("head"));
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    PartsGuiTest t;
    return QTest::qExec(&t, argc, argv);
}

#include "parts_test.moc"
