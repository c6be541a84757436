// GUI tests of the Merge, Cut and Symmetrize tools and the one-click Symmetrize left to right:
// mouse strokes and clicks end in the same steps as recipes, refusals leave the scene alone, undo
// restores. Run under Xvfb (./test does this). The geometry is tested in the core tests.
#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/viewport.h"
#include "core/mesh/validate.h"

using namespace easytoy;

namespace {

void stroke(Viewport& v, Vec2 from, Vec2 to) {
    const int n = 12;
    QTest::mousePress(&v, Qt::LeftButton, {}, v.to_pixel(from).toPoint());
    for (int i = 1; i <= n; ++i) QTest::mouseMove(&v, v.to_pixel(from + (double(i) / n) * (to - from)).toPoint());
    QTest::mouseRelease(&v, Qt::LeftButton, {}, v.to_pixel(to).toPoint());
}

void click(Viewport& v, Vec2 uv) { QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(uv).toPoint()); }

nlohmann::json sphere(const std::string& id, Vec3 c, double d) {
    return {{"op", "primitive"}, {"id", id}, {"shape", "sphere"}, {"center", {c.x, c.y, c.z}}, {"size", {d, d, d}},
            {"edge_mm", 3}};
}

}  // namespace

class BooleanToolsTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
    }
    void init() {
        window_ = std::make_unique<MainWindow>();
        QVERIFY(gui_test::show_window(*window_, 1000, 750));
    }
    void cleanup() { window_.reset(); }

    void merge_stroke_keeps_the_first_part_and_undoes() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step(sphere("body", {0, 0, 0}, 60)));
        QVERIFY(e.run_step(sphere("head", {0, 45, 0}, 40)));
        window_->action("tool_merge")->trigger();
        QCOMPARE(window_->action("tool_merge")->toolTip(), QString("Merge (M)"));
        stroke(window_->viewport(), {0, 40}, {0, 10});
        Document& doc = e.doc();
        QCOMPARE(doc.objects().size(), std::size_t{1});
        QCOMPARE(doc.objects()[0].id, std::string("head"));
        QVERIFY(validate(doc.objects()[0].world_mesh()).ok);
        // Issue 21: success is not silent; the message names what went into what.
        const QString said = window_->statusBar()->currentMessage();
        QVERIFY2(said.contains("Merged “body” into “head”") && said.contains("1 part"), qPrintable(said));
        window_->action("undo")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{2});
    }

    void refused_merge_changes_nothing() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step(sphere("a", {-20, 0, 0}, 30)));
        QVERIFY(e.run_step(sphere("b", {30, 0, 0}, 30)));
        QSignalSpy errors(&e, &Editor::error);
        window_->action("tool_merge")->trigger();
        const std::size_t undo = e.doc().history().undo_count();
        stroke(window_->viewport(), {-20, 0}, {30, 0});
        QCOMPARE(errors.count(), 1);
        QVERIFY(errors.front().front().toString().contains("do not meet"));
        QCOMPARE(e.doc().objects().size(), std::size_t{2});
        QCOMPARE(e.doc().history().undo_count(), undo);
    }

    void cut_removes_the_smaller_side() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step(sphere("ball", {0, 0, 0}, 60)));
        window_->action("tool_cut")->trigger();
        stroke(window_->viewport(), {-50, 15}, {50, 15});
        const Mesh w = e.doc().object("ball").world_mesh();
        QVERIFY(validate(w).ok);
        // The cap above the stroke is gone (the stroke went through whole pixels).
        QVERIFY(std::abs(w.bounds().second.y - 15) < 2 * window_->viewport().mm_per_pixel());
    }

    void symmetrize_three_clicks_and_left_to_right() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step(sphere("body", {0, 0, 0}, 60)));
        QVERIFY(e.run_step(sphere("arm", {35, 10, 0}, 24)));
        QVERIFY(e.run_step({{"op", "merge"}, {"stroke", {{10, 10}, {35, 10}}}}));
        window_->action("tool_symmetrize")->trigger();
        Viewport& v = window_->viewport();
        click(v, {0, -50});
        click(v, {0, 50});
        click(v, {20, 0});
        auto [lo, hi] = e.doc().object("body").world_mesh().bounds();
        QVERIFY(std::abs(lo.x + hi.x) < 1e-6);  // an arm on each side now
        QVERIFY(hi.x > 45);
        window_->action("undo")->trigger();
        auto [lo1, hi1] = e.doc().object("body").world_mesh().bounds();
        e.select("body");
        window_->action("symmetrize_lr")->trigger();
        // The left half (no arm) mirrored about the box's centre plane onto the right.
        auto [lo2, hi2] = e.doc().object("body").world_mesh().bounds();
        QVERIFY(std::abs(lo2.x - lo1.x) < 1e-6 && std::abs(hi2.x - hi1.x) < 1e-6);
        QVERIFY(validate(e.doc().object("body").world_mesh()).ok);
    }

private:
    QTemporaryDir settings_dir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(BooleanToolsTest)
#include "boolean_test.moc"
