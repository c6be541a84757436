// GUI test of Suggest seams (issue 9): the action proposes seams for the selected sphere on a
// worker thread, the Patterns dock shows them (nothing is added to the document yet), Accept all
// adds them as one undoable step, Reject forgets them.
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"

using namespace easytoy;

class SuggestSeamsGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }

    void suggest_accept_undo_and_reject() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("Sphere");
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        auto* status = dock->findChild<QLabel*>("pattern_status");
        auto* accept = dock->findChild<QPushButton*>("suggest_accept");
        auto* reject = dock->findChild<QPushButton*>("suggest_reject");
        QVERIFY(status && accept && reject);
        QVERIFY(!accept->isEnabled());
        w.action("seam_suggest")->trigger();
        QVERIFY(dock->isVisible());
        QTRY_VERIFY2_WITH_TIMEOUT(dock->suggestion() != nullptr && !dock->suggesting(), qPrintable(status->text()), 90000);
        const std::size_t proposed = dock->suggestion()->seams.size();
        QVERIFY(proposed >= 1);
        QVERIFY(dock->suggestion()->reached);
        // Shown, not added.
        QVERIFY(w.editor().doc().object("Sphere").seams.empty());
        QVERIFY(accept->isEnabled());
        QTest::mouseClick(accept, Qt::LeftButton);
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), proposed);
        QVERIFY(dock->suggestion() == nullptr);
        QVERIFY(!accept->isEnabled());
        // One step: one undo takes them all back.
        QVERIFY(w.editor().undo());
        QVERIFY(w.editor().doc().object("Sphere").seams.empty());
        // Again, and reject: the document stays as it is.
        w.action("seam_suggest")->trigger();
        QTRY_VERIFY2_WITH_TIMEOUT(dock->suggestion() != nullptr && !dock->suggesting(), qPrintable(status->text()), 90000);
        QTest::mouseClick(reject, Qt::LeftButton);
        QVERIFY(dock->suggestion() == nullptr);
        QVERIFY(w.editor().doc().object("Sphere").seams.empty());
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    SuggestSeamsGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "suggest_seams_test.moc"
