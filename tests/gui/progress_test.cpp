// GUI test of the progress dialog every long step gets in the window (issue 10: "a 500k-triangle
// object stays workable: every operation either finishes or shows progress and can be
// cancelled"): a merge of two fine spheres shows "Merging…" with Cancel after half a second;
// Cancel leaves the scene and the undo history as they were; a second step asked for meanwhile
// is refused; a quick step never leaves a dialog behind. Run under Xvfb (./test does this).
#include <QApplication>
#include <QProgressDialog>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "core/mesh/validate.h"

using namespace easytoy;

namespace {

nlohmann::json sphere(const std::string& id, Vec3 c, double d, double edge) {
    return {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"center", {c.x, c.y, c.z}}, {"size", {d, d, d}},
            {"edge_mm", edge}};
}

QProgressDialog* visible_progress() {
    for (QWidget* w : QApplication::allWidgets())
        if (auto* d = qobject_cast<QProgressDialog*>(w); d && d->isVisible()) return d;
    return nullptr;
}

}  // namespace

class ProgressTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }
    void init() {
        window_ = std::make_unique<MainWindow>();
        QVERIFY(gui_test::show_window(*window_, 1000, 750));
    }
    void cleanup() { window_.reset(); }

    void cancelled_merge_changes_nothing() {
        Editor& e = window_->editor();
        // Two 80 mm spheres at 0.6 mm edges: about 100k triangles each, a merge of seconds.
        QVERIFY(e.run_step(sphere("body", {0, 0, 0}, 80, 0.6)));
        QVERIFY(e.run_step(sphere("head", {0, 60, 0}, 80, 0.6)));
        const std::size_t faces = e.doc().object("body").mesh->num_faces();
        QVERIFY2(faces > 50'000, qPrintable(QString::number(faces)));
        const std::size_t undo = e.doc().history().undo_count();

        QString label;
        bool second_refused = false;
        QSignalSpy errors(&e, &Editor::error);
        QSignalSpy warnings(&e, &Editor::warning);
        auto* watch = new QTimer(window_.get());
        watch->setInterval(50);
        connect(watch, &QTimer::timeout, this, [&] {
            QProgressDialog* d = visible_progress();
            if (!d) return;
            watch->stop();
            label = d->labelText();
            // The window cannot start another edit while this one runs.
            second_refused = !e.run_step({{"op", "delete"}, {"object", "head"}});
            d->cancel();
        });
        watch->start();
        const bool ok = e.run_step({{"op", "merge"}, {"stroke", {{0, 50}, {0, 10}}}});
        watch->stop();
        QVERIFY(!ok);
        QCOMPARE(label, QString("Merging…"));
        QVERIFY(second_refused);
        QCOMPARE(errors.count(), 1);
        QVERIFY(errors.front().front().toString().contains("still running"));
        QVERIFY(!warnings.isEmpty());
        QVERIFY(warnings.back().front().toString().contains("Cancelled"));
        QCOMPARE(e.doc().objects().size(), std::size_t{2});
        QCOMPARE(e.doc().object("body").mesh->num_faces(), faces);
        QCOMPARE(e.doc().history().undo_count(), undo);
        QVERIFY(validate(e.doc().object("body").world_mesh()).ok);
        QVERIFY(!e.busy());
        QTRY_VERIFY(visible_progress() == nullptr);
        // And the window works on: the same merge on coarse spheres finishes.
        QVERIFY(e.run_step({{"op", "delete"}, {"object", "head"}}));
        QVERIFY(e.run_step({{"op", "delete"}, {"object", "body"}}));
        QVERIFY(e.run_step(sphere("body", {0, 0, 0}, 80, 4)));
        QVERIFY(e.run_step(sphere("head", {0, 60, 0}, 80, 4)));
        QVERIFY(e.run_step({{"op", "merge"}, {"stroke", {{0, 50}, {0, 10}}}}));
        QCOMPARE(e.doc().objects().size(), std::size_t{1});
    }

    void quick_step_leaves_no_dialog() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step(sphere("ball", {0, 0, 0}, 40, 3)));
        QVERIFY(visible_progress() == nullptr);
        QTest::qWait(700);  // past the half second a dialog would wait before showing
        QVERIFY(visible_progress() == nullptr);
        QVERIFY(!e.busy());
    }

private:
    QTemporaryDir settings_dir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(ProgressTest)
#include "progress_test.moc"
