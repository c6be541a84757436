// GUI tests of the deformation tools: each mouse gesture ends in its recipe step (one undo step),
// Up/Down change the disk's radius, the box's sides take new control points, a self-crossing
// result is flagged in the status bar. The deformation maths is tested in tests/core/deform_test.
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
#include "app/tools/deform_tools.h"
#include "app/viewport.h"
#include "core/doc/commands/deform_commands.h"

using namespace easytoy;

namespace {
void drag(QWidget* w, QPoint from, QPoint to, int steps = 8) {
    QTest::mousePress(w, Qt::LeftButton, {}, from);
    for (int i = 1; i <= steps; ++i) QTest::mouseMove(w, from + (to - from) * i / steps);
    QTest::mouseRelease(w, Qt::LeftButton, {}, to);
}
}  // namespace

class DeformTest : public QObject {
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

    void disk_click_radius_drag_undo() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 4}}));
        QAction* tool = window_->action("tool_deform_disk");
        QVERIFY(tool && tool->toolTip() == "Local disk deform (D)");
        tool->trigger();
        Viewport& v = window_->viewport();
        const MeshPtr before = e.doc().object("ball").mesh;
        const QPoint o = v.to_pixel({40, 0}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, o);
        auto* disk = qobject_cast<DiskDeformTool*>(v.tool());
        QVERIFY(disk && disk->selection());
        const double r0 = disk->radius();
        const std::size_t k0 = disk->selection()->vertices().size();
        QTest::keyClick(&v, Qt::Key_Up);
        QVERIFY(disk->radius() > r0);
        QVERIFY(disk->selection()->vertices().size() > k0);
        QCOMPARE(e.doc().object("ball").mesh.get(), before.get());  // choosing the disk is not an edit
        drag(&v, o, o + QPoint(40, 0));
        QCOMPARE(e.doc().history().next_undo()->op(), std::string("deform_disk"));
        QVERIFY(e.doc().object("ball").mesh.get() != before.get());
        QVERIFY(e.undo());
        QCOMPARE(e.doc().object("ball").mesh.get(), before.get());
    }

    void disk_self_intersection_is_flagged() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}, {"edge_mm", 4}}));
        window_->action("tool_deform_disk")->trigger();
        Viewport& v = window_->viewport();
        const QPoint o = v.to_pixel({0, 0}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, o);
        // The normal points at the viewer: down intrudes; 300 px is far through the ball.
        drag(&v, o, o + QPoint(0, 300), 12);
        QCOMPARE(e.doc().history().next_undo()->op(), std::string("deform_disk"));
        QVERIFY2(window_->statusBar()->currentMessage().contains("intersects itself"),
                 qPrintable(window_->statusBar()->currentMessage()));
    }

    void articulate_joint_bone_drag() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "arm"}, {"shape", "cylinder"}, {"size", {20, 100, 20}}, {"edge_mm", 3}}));
        window_->action("tool_deform_articulate")->trigger();
        Viewport& v = window_->viewport();
        const MeshPtr before = e.doc().object("arm").mesh;
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel({0, 0}).toPoint());
        const QPoint end = v.to_pixel({0, 35}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, end);
        QCOMPARE(e.doc().history().undo_count(), std::size_t{1});
        drag(&v, end, v.to_pixel({20, 30}).toPoint());
        const Command* c = e.doc().history().next_undo();
        QCOMPARE(c->op(), std::string("deform_articulate"));
        const nlohmann::json step = c->to_json();
        QVERIFY(std::abs(step["joint"][1].get<double>()) < 1.0);
        QVERIFY(e.doc().object("arm").mesh.get() != before.get());
        QVERIFY(e.undo());
        QCOMPARE(e.doc().object("arm").mesh.get(), before.get());
    }

    void box_axis_drag_and_add_a_point() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {80, 60, 60}}, {"edge_mm", 4}}));
        window_->action("tool_deform_box")->trigger();
        Viewport& v = window_->viewport();
        const Vec2 a{0, 0}, b{30, 0};
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(a).toPoint());
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(b).toPoint());
        // The tool's box is the command's: the same function makes both.
        const Vec2 a_px = v.to_view_plane(v.to_pixel(a).toPoint()), b_px = v.to_view_plane(v.to_pixel(b).toPoint());
        const BoxLattice l = object_box_lattice(e.doc().object("ball"), e.doc().camera(), a_px, b_px);
        QCOMPARE(l.nu(), 4);
        QCOMPARE(l.nv(), 2);
        // A click on the top side between two control points adds one there: 5 along the axis.
        const Vec2 mid = 0.5 * (l.rest(1, 1) + l.rest(2, 1));
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(mid).toPoint());
        const QPoint corner = v.to_pixel(l.rest(3, 1)).toPoint();
        drag(&v, corner, corner + QPoint(30, -30));
        const Command* c = e.doc().history().next_undo();
        QCOMPARE(c->op(), std::string("deform_box"));
        QCOMPARE(c->to_json()["grid"], nlohmann::json({5, 2}));
        QVERIFY(e.undo());
    }

private:
    QTemporaryDir settings_dir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(DeformTest)
#include "deform_test.moc"
