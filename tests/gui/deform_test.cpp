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

    // Issue 25: a drag's preview is one copy of the mesh moved in place, and each move uploads
    // only the vertices whose position or normal changed; what it draws is what a full upload of
    // the same mesh draws, pixel for pixel.
    void disk_drag_uploads_only_what_moved() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 2}}));
        window_->action("tool_deform_disk")->trigger();
        Viewport& v = window_->viewport();
        const Renderer& r = v.renderer();
        const MeshPtr own = e.doc().object("ball").mesh;
        const std::size_t nv = own->surface().num_vertices();
        const QImage rest = v.grabFramebuffer();
        const QPoint o = v.to_pixel({15, 10}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, o);
        auto* disk = qobject_cast<DiskDeformTool*>(v.tool());
        QVERIFY(disk && disk->selection());
        for (int i = 0; i < 20; ++i) QTest::keyClick(&v, Qt::Key_Down);  // about 11 mm of the 50 mm radius
        const std::size_t ring = disk->selection()->normal_vertices().size();  // the disk and its one-ring
        QVERIFY2(ring * 10 < nv, qPrintable(QString("%1 of %2").arg(ring).arg(nv)));
        QTest::mousePress(&v, Qt::LeftButton, {}, o);
        QTest::mouseMove(&v, o + QPoint(0, -20));
        v.grabFramebuffer();  // the drag's first frame: its copy is uploaded whole, once
        const MeshPtr copy = v.preview_meshes().at("ball");
        QVERIFY(copy && copy != own);
        const std::size_t uploads = r.uploads(), partial = r.partial_uploads(), bytes = r.upload_bytes();
        for (int step = 1; step <= 3; ++step) {
            QTest::mouseMove(&v, o + QPoint(0, -20 - 10 * step));
            const QImage frame = v.grabFramebuffer();
            QCOMPARE(v.preview_meshes().at("ball").get(), copy.get());  // the same copy, moved in place
            QCOMPARE(r.uploads(), uploads);
            QCOMPARE(r.partial_uploads(), partial + std::size_t(step));
            QVERIFY(frame != rest);
        }
        // Three moves, each writing the disk's vertices and their one-ring (6 floats, 24 bytes,
        // a vertex), in spans that take along at most 4 unchanged vertices after a changed one.
        const std::size_t sent = r.upload_bytes() - bytes;
        QVERIFY2(sent >= 3 * 24 * ring && sent <= 3 * 24 * 5 * ring,
                 qPrintable(QString("%1 bytes for 3 x %2 vertices").arg(sent).arg(ring)));
        QVERIFY2(sent < 3 * 24 * nv / 5, qPrintable(QString("%1 bytes, the whole buffer %2").arg(sent).arg(24 * nv)));
        const QImage partial_frame = v.grabFramebuffer();
        // An equal copy under a new pointer is uploaded whole: the same pixels.
        v.set_preview_meshes({{"ball", std::make_shared<Mesh>(*copy)}});
        const QImage full_frame = v.grabFramebuffer();
        QCOMPARE(r.uploads(), uploads + 1);
        QVERIFY(full_frame == partial_frame);
        QTest::mouseRelease(&v, Qt::LeftButton, {}, o + QPoint(0, -50));
        QCOMPARE(e.doc().history().next_undo()->op(), std::string("deform_disk"));
        QVERIFY(v.preview_meshes().empty());
    }

    // A bigger disk sends proportionally more: bytes per changed vertex stay within the same
    // bounds (24 to 5 x 24) whatever the disk's size.
    void disk_drag_upload_grows_with_the_disk() {
        Editor& e = window_->editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {100, 100, 100}}, {"edge_mm", 2}}));
        window_->action("tool_deform_disk")->trigger();
        Viewport& v = window_->viewport();
        const Renderer& r = v.renderer();
        const QPoint o = v.to_pixel({15, 10}).toPoint();
        QTest::mouseClick(&v, Qt::LeftButton, {}, o);
        auto* disk = qobject_cast<DiskDeformTool*>(v.tool());
        QVERIFY(disk && disk->selection());
        for (int i = 0; i < 25; ++i) QTest::keyClick(&v, Qt::Key_Down);
        std::vector<std::pair<std::size_t, std::size_t>> ring_bytes;
        for (int size = 0; size < 2; ++size) {
            if (size == 1) {
                for (int i = 0; i < 25; ++i) QTest::keyClick(&v, Qt::Key_Up);
            }
            const std::size_t ring = disk->selection()->normal_vertices().size();
            QTest::mousePress(&v, Qt::LeftButton, {}, o);
            QTest::mouseMove(&v, o + QPoint(0, -10));
            v.grabFramebuffer();
            const std::size_t bytes = r.upload_bytes();
            QTest::mouseMove(&v, o + QPoint(0, -14));
            v.grabFramebuffer();
            ring_bytes.emplace_back(ring, r.upload_bytes() - bytes);
            QTest::keyClick(&v, Qt::Key_Escape);  // cancel: no edit, the next drag starts afresh
            QTest::mouseRelease(&v, Qt::LeftButton, {}, o + QPoint(0, -14));
            QVERIFY(v.preview_meshes().empty());
            QTest::qWait(600);  // not a double click with the next press
        }
        const auto [small_ring, small_bytes] = ring_bytes[0];
        const auto [big_ring, big_bytes] = ring_bytes[1];
        QVERIFY2(big_ring > 2 * small_ring, qPrintable(QString("%1 -> %2 vertices").arg(small_ring).arg(big_ring)));
        for (const auto& [ring, sent] : ring_bytes)
            QVERIFY2(sent >= 24 * ring && sent <= 5 * 24 * ring, qPrintable(QString("%1 bytes for %2").arg(sent).arg(ring)));
        QVERIFY(big_bytes > 2 * small_bytes);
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
