// GUI tests of the smoothness actions: they sit on the modeling toolbar with icons and tooltips,
// act on the selected object through one undoable command, and the lasso tool selects a region
// with the mouse that the actions then act on locally, until Esc clears it, without moving the
// camera.
#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/region_selection.h"
#include "app/renderer.h"
#include "app/viewport.h"
#include "core/view/view_orientation.h"

using namespace easytoy;

namespace {

void drag(QWidget* w, const std::vector<QPoint>& points, Qt::KeyboardModifiers release_mods = {}) {
    QTest::mousePress(w, Qt::LeftButton, {}, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(w, points[i]);
    QTest::mouseRelease(w, Qt::LeftButton, release_mods, points.back());
}

std::vector<QPoint> circle(QPoint c, double r) {
    std::vector<QPoint> p;
    for (int i = 0; i <= 40; ++i) {
        const double a = 2 * std::numbers::pi * i / 40;
        p.emplace_back(c.x() + int(std::lround(r * std::cos(a))), c.y() + int(std::lround(r * std::sin(a))));
    }
    return p;
}

std::size_t faces(MainWindow& w, const std::string& id) { return w.editor().doc().object(id).mesh->num_faces(); }

}  // namespace

class OpsGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
    }

    void actions_are_on_the_modeling_toolbar() {
        MainWindow w;
        auto* tb = w.findChild<QToolBar*>("modeling_toolbar");
        QVERIFY(tb);
        QStringList names;
        for (QAction* a : tb->actions()) names << a->objectName();
        for (const char* n : {"tool_region", "region_clear", "simplify", "smooth", "refine"}) {
            QVERIFY2(names.contains(n), n);
            QAction* a = w.action(n);
            QVERIFY2(!a->icon().pixmap(24, 24).isNull(), n);
            QVERIFY2(a->toolTip().contains("("), n);  // the tooltip names the shortcut
            QVERIFY2(!a->statusTip().isEmpty(), n);
        }
        QVERIFY(!w.action("region_clear")->isEnabled());  // nothing to clear yet
    }

    void whole_object_ops_undo() {
        MainWindow w;
        w.action("add_sphere")->trigger();
        const std::size_t f0 = faces(w, "Sphere");
        w.action("refine")->trigger();
        QCOMPARE(faces(w, "Sphere"), 4 * f0);
        QCOMPARE(w.action("undo")->text(), QString("Undo Refine Sphere"));
        w.action("smooth")->trigger();
        QCOMPARE(faces(w, "Sphere"), 4 * f0);
        w.action("simplify")->trigger();
        QVERIFY(faces(w, "Sphere") <= 2 * f0 + 1);
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QCOMPARE(faces(w, "Sphere"), f0);
    }

    void lasso_selects_a_region_that_the_ops_use() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 900));
        w.action("add_sphere")->trigger();
        const std::size_t f0 = faces(w, "Sphere");
        Viewport& v = w.viewport();
        w.action("tool_region")->trigger();
        QVERIFY(w.action("tool_region")->isChecked());
        const QPointF centre = v.to_pixel({0, 0});
        const double r = 10 / v.mm_per_pixel();  // a 10 mm lasso on the 40 mm sphere
        drag(&v, circle(centre.toPoint(), r));
        auto* region = w.findChild<RegionSelection*>();
        QVERIFY(region);
        QVERIFY(region->active());
        QVERIFY(region->face_count() > 10 && region->face_count() < f0 / 2);
        QVERIFY(w.action("region_clear")->isEnabled());
        const std::size_t selected = region->face_count();
        w.action("refine")->trigger();
        // 1:4 inside, 1:2 around: more faces, far fewer than refining everything.
        QVERIFY(faces(w, "Sphere") >= f0 + 3 * selected);
        QVERIFY(faces(w, "Sphere") < 2 * f0);
        // The region follows the refined mesh: its faces were split too.
        QVERIFY(region->active());
        QVERIFY(region->face_count() >= 3 * selected);
        w.action("smooth")->trigger();
        QCOMPARE(w.action("undo")->text(), QString("Undo Smooth Sphere"));
        QTest::keyClick(&v, Qt::Key_Escape);
        QVERIFY(!region->active());
        // Without a region the whole object is refined again.
        const std::size_t f1 = faces(w, "Sphere");
        w.action("refine")->trigger();
        QCOMPARE(faces(w, "Sphere"), 4 * f1);
        // A lasso beside the object selects nothing and says so (no region, no change).
        drag(&v, circle((centre + QPointF(400, 0)).toPoint(), r));
        QVERIFY(!region->active());
    }

    // Issue 26: lasso, zoom and pan, then Simplify, Smooth, Refine: the view stays where it is
    // (the same camera, so the same view-projection matrix) and the ops act on the lassoed faces.
    // After a turn of the view too: the step runs in the lasso's view and the camera comes back.
    void region_edits_keep_the_camera() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 900));
        w.action("add_sphere")->trigger();
        const std::size_t f0 = faces(w, "Sphere");
        Viewport& v = w.viewport();
        Document& doc = w.editor().doc();
        w.action("tool_region")->trigger();
        drag(&v, circle(v.to_pixel({0, 0}).toPoint(), 10 / v.mm_per_pixel()));
        auto* region = w.findChild<RegionSelection*>();
        QVERIFY(region && region->active());
        const std::size_t selected = region->face_count();
        // Zoom in about a point off the centre (so the target moves too), and pan.
        v.zoom_by(2.5, v.to_pixel({6, 4}));
        v.pan(QPointF(40, -25));
        const Camera zoomed = doc.camera();
        QVERIFY(!(zoomed == region->view()));
        const double aspect = double(v.width()) / v.height();
        const QMatrix4x4 matrix = Renderer::view_projection(zoomed, aspect, 1000);
        int camera_moves = 0;
        QObject::connect(&w.editor(), &Editor::changed, &w, [&](const ChangeEvent& e) {
            if (e.kind == ChangeKind::CameraChanged) ++camera_moves;
        });
        for (const char* op : {"refine", "smooth", "simplify"}) {
            w.action(op)->trigger();
            QCOMPARE(w.editor().doc().history().next_undo()->op(), std::string(op));
            QVERIFY2(doc.camera() == zoomed, op);
            QCOMPARE(Renderer::view_projection(doc.camera(), aspect, 1000), matrix);
        }
        QCOMPARE(camera_moves, 0);
        // The ops used the lasso: refine split the region's faces, not the whole sphere's.
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QVERIFY(faces(w, "Sphere") >= f0 + 3 * selected);
        QVERIFY(faces(w, "Sphere") < 2 * f0);
        w.action("undo")->trigger();
        QCOMPARE(faces(w, "Sphere"), f0);

        // Turned 30° since the lasso: the region is still the lassoed faces, the view stays turned.
        v.orbit(QPointF(-75, 0));
        const Camera turned = doc.camera();
        QVERIFY(!same_orientation(turned, region->view()));
        w.action("refine")->trigger();
        QVERIFY(doc.camera() == turned);
        QVERIFY(faces(w, "Sphere") >= f0 + 3 * selected);
        QVERIFY(faces(w, "Sphere") < 2 * f0);
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    OpsGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ops_test.moc"
