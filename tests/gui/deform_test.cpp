// GUI tests of the deformation tools: each mouse gesture ends in its recipe step (one undo step),
// Up/Down change the disk's radius in fine steps, its label stays clear of its arrow, the box's
// sides take new control points and the status bar says what comes next, a self-crossing
// result is flagged in the status bar. The deformation maths is tested in tests/core/deform_test.
#include <QAction>
#include <QApplication>
#include <QLabel>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cmath>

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

    // Issue 26: Up changes the disk's radius by 5 % (it went 27.8 → 64.2 mm in 6 presses), Shift
    // by 1 %, Down undoes an Up.
    void disk_radius_steps_are_fine() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 4}}));
        window_->action("tool_deform_disk")->trigger();
        Viewport& v = window_->viewport();
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel({20, 10}).toPoint());
        auto* disk = qobject_cast<DiskDeformTool*>(v.tool());
        QVERIFY(disk && disk->selection());
        const double r0 = disk->radius();
        for (int i = 0; i < 6; ++i) QTest::keyClick(&v, Qt::Key_Up);
        const double r6 = disk->radius();
        QVERIFY2(std::abs(r6 / r0 - std::pow(1.05, 6)) < 1e-9, qPrintable(QString("%1 → %2").arg(r0).arg(r6)));
        QVERIFY(r6 < 1.35 * r0);  // was 2.3 ×
        QTest::keyClick(&v, Qt::Key_Up, Qt::ShiftModifier);
        QVERIFY(std::abs(disk->radius() / r6 - 1.01) < 1e-9);
        QTest::keyClick(&v, Qt::Key_Down, Qt::ShiftModifier);
        for (int i = 0; i < 6; ++i) QTest::keyClick(&v, Qt::Key_Down);
        QVERIFY(std::abs(disk->radius() - r0) < 1e-9);
        qInfo("disk radius: %.1f mm, 6 × Up %.1f mm", r0, r6);
    }

    // Issue 26: the radius label never covers the normal's arrow, whichever way it points on the
    // screen (to the right, up, down-left, straight at the viewer), nor O's ring.
    void disk_label_stays_clear_of_the_arrow() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 4}}));
        window_->action("tool_deform_disk")->trigger();
        Viewport& v = window_->viewport();
        for (const Vec2 at : {Vec2{45, 0}, Vec2{0, 45}, Vec2{-30, -30}, Vec2{0, 0}, Vec2{20, 10}, Vec2{-44, 5}}) {
            QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(at).toPoint());
            auto* disk = qobject_cast<DiskDeformTool*>(v.tool());
            QVERIFY(disk && disk->selection());
            const QLineF arrow = disk->arrow_px();
            const QRectF label = disk->radius_label_px();
            QVERIFY(label.width() > 20 && label.height() > 8);  // the text fits in it
            // The shaft (2.5 px pen), its head (8 px back, 5 px aside) and O's ring (9 px).
            const QRectF guard = label.adjusted(-2, -2, 2, 2);
            const QString where = QString("at (%1, %2): arrow %3,%4 → %5,%6, label %7,%8 %9×%10")
                                      .arg(at.x).arg(at.y).arg(arrow.x1()).arg(arrow.y1()).arg(arrow.x2()).arg(arrow.y2())
                                      .arg(label.x()).arg(label.y()).arg(label.width()).arg(label.height());
            for (int k = 0; k <= 100; ++k) QVERIFY2(!guard.contains(arrow.pointAt(k / 100.0)), qPrintable(where));
            if (arrow.length() > 3) {
                const QPointF u = (arrow.p2() - arrow.p1()) / arrow.length(), side(-u.y(), u.x());
                for (const QPointF q : {arrow.p2() + 4 * u, arrow.p2() - 8 * u + 5 * side, arrow.p2() - 8 * u - 5 * side})
                    QVERIFY2(!guard.contains(q), qPrintable(where));
            }
            for (int k = 0; k < 36; ++k) {
                const double a = k * M_PI / 18;
                QVERIFY2(!guard.contains(arrow.p1() + 9 * QPointF(std::cos(a), std::sin(a))), qPrintable(where));
            }
        }
    }

    // Issue 26: after a drag of the box's control point, the status bar says what can come next
    // (another drag, Esc), not the axis' first point again; so does the hint under it.
    void box_status_after_a_drag_says_what_next() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {80, 60, 60}}, {"edge_mm", 4}}));
        window_->action("tool_deform_box")->trigger();
        Viewport& v = window_->viewport();
        auto* hint = window_->findChild<QLabel*>("tool_hint");
        QVERIFY(hint);
        QVERIFY(hint->text().contains("first point"));
        const Vec2 a{0, 0}, b{30, 0};
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(a).toPoint());
        QVERIFY2(hint->text().contains("second point"), qPrintable(hint->text()));
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel(b).toPoint());
        for (int round = 0; round < 2; ++round) {
            // The box fits the shape again after each drag: its corner is where the tool has it.
            const BoxLattice l = object_box_lattice(e.doc().object("ball"), e.doc().camera(),
                                                    v.to_view_plane(v.to_pixel(a).toPoint()),
                                                    v.to_view_plane(v.to_pixel(b).toPoint()));
            const QPoint corner = v.to_pixel(l.rest(3, 1)).toPoint();
            const std::size_t before = e.doc().history().undo_count();
            drag(&v, corner, corner + QPoint(20, -20));
            QCOMPARE(e.doc().history().undo_count(), before + 1);
            const QString status = window_->statusBar()->currentMessage();
            QVERIFY2(!status.contains("first point") && status.contains("drag another control point") &&
                         status.contains("Esc"),
                     qPrintable(status));
            QVERIFY2(!hint->text().contains("first point") && hint->text().contains("drag a control point"),
                     qPrintable(hint->text()));
            // The message times out; the hint under it is what stays.
            window_->statusBar()->clearMessage();
            QVERIFY(hint->isVisible());
        }
        QTest::keyClick(&v, Qt::Key_Escape);
        QVERIFY2(hint->text().contains("first point"), qPrintable(hint->text()));
    }

private:
    QTemporaryDir settings_dir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(DeformTest)
#include "deform_test.moc"
