// GUI tests of the Sketch tool: mouse strokes become curves, control points are inserted, deleted
// and dragged with the mouse (one undo step each), Enter inflates, Up changes the thickness, E
// brings a part's curve back, and errors leave the scene alone. Run under Xvfb (./test does
// this). The curve and inflation maths are tested in the core tests.
#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "gui_test_support.h"
#include "core/mesh/validate.h"
#include "app/cursor_message.h"
#include "app/curve_overlay.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/tools/sketch_tool.h"
#include "app/viewport.h"

using namespace easytoy;

namespace {

// Drags the left button through the points, as a hand would: press, moves, release.
void stroke(QWidget* w, const std::vector<QPoint>& points) {
    QTest::mousePress(w, Qt::LeftButton, {}, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(w, points[i]);
    QTest::mouseRelease(w, Qt::LeftButton, {}, points.back());
}

// A wobbly circle, back to its start: a closed stroke.
std::vector<QPoint> circle(QPoint c, double r, int n = 60) {
    std::vector<QPoint> p;
    for (int i = 0; i <= n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        const double rr = r * (1 + 0.03 * std::sin(7 * t));
        p.emplace_back(c.x() + int(std::lround(rr * std::cos(t))), c.y() - int(std::lround(rr * std::sin(t))));
    }
    return p;
}

QPoint to_point(QPointF p) { return p.toPoint(); }

}  // namespace

class SketchTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
    }

    void init() {
        window_ = std::make_unique<MainWindow>();
        QVERIFY(gui_test::show_window(*window_, 1000, 750));
        window_->action("tool_sketch")->trigger();
        QVERIFY(window_->action("tool_sketch")->isChecked());
        QVERIFY(window_->action("tool_sketch")->toolTip() == "Sketch curve (S)");
    }
    void cleanup() { window_.reset(); }

    // Issue 21: the thickness gauge sat in the lower left and hid a part drawn there. It moves to
    // the corner that covers least of the part.
    void gauge_keeps_clear_of_the_part() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        const QPoint lower_left(110, v.height() - 100);
        stroke(&v, circle(lower_left, 80));
        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        auto* sketch = window_->findChild<SketchTool*>();
        QVERIFY(sketch);
        const QRectF gauge = sketch->gauge_box(doc.objects().front());
        const QRectF part(lower_left - QPointF(85, 85), QSizeF(170, 170));
        QVERIFY2(!gauge.intersects(part), qPrintable(QString("gauge at %1, %2").arg(gauge.left()).arg(gauge.top())));
        QVERIFY(QRectF(v.rect()).contains(gauge));
        // A part in the middle leaves the gauge where it always was, lower left.
        window_->action("undo")->trigger();
        window_->action("undo")->trigger();
        QVERIFY(doc.objects().empty() && doc.curves().empty());
        stroke(&v, circle(QPoint(v.width() / 2, v.height() / 2), 60));
        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        const QRectF middle = sketch->gauge_box(doc.objects().front());
        QVERIFY(middle.left() < v.width() / 4.0 && middle.top() > v.height() / 2.0);
    }

    void stroke_enter_up_undo() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        const QPoint c(v.width() / 2, v.height() / 2);
        stroke(&v, circle(c, 110));
        QCOMPARE(doc.curves().size(), std::size_t{1});
        const SceneCurve& curve = doc.curves().front();
        QVERIFY(curve.curve.is_closed());
        // Drawn where the mouse went: the circle's right end is ~110 px right of the centre.
        const double r_mm = 110 * v.mm_per_pixel();
        QVERIFY(std::abs(curve.curve.bounds().max.x - r_mm) < 0.08 * r_mm);

        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        const std::string id = doc.objects().front().id;
        QCOMPARE(id, std::string("Body"));  // issue 21: a readable name, not "part"
        QVERIFY(doc.objects().front().source_curve == curve.id);
        QVERIFY(window_->editor().selected() == id);
        // Issue 21: the hint says Enter confirms; a second Enter does that (it was the error
        // 'Curve curve is already inflated') and says what to do next.
        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        const QString said = window_->statusBar()->currentMessage();
        QVERIFY2(said.contains(QString::fromStdString("“" + id + "” is done")) && said.contains("Merge (M)") &&
                     !said.contains("already inflated"),
                 qPrintable(said));

        // Up previews at once and lands as one set_thickness after the pause.
        QTest::keyClick(&v, Qt::Key_Up);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(doc.object(id).thickness - 1.1) < 1e-9, 3000);
        QCOMPARE(window_->action("undo")->text(), QString::fromStdString("Undo Thickness of " + id));

        window_->action("undo")->trigger();
        QCOMPARE(doc.object(id).thickness, 1.0);
        window_->action("undo")->trigger();
        QVERIFY(doc.objects().empty());
        window_->action("undo")->trigger();
        QVERIFY(doc.curves().empty());
    }

    void control_points_insert_delete_drag() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        stroke(&v, circle({v.width() / 2, v.height() / 2}, 120));
        QCOMPARE(doc.curves().size(), std::size_t{1});
        const std::string id = doc.curves().front().id;
        const Camera& cam = doc.camera();
        auto curve = [&]() -> const SceneCurve& { return doc.curve(id); };
        const int n = curve().curve.control_point_count();

        // Click on the curve between two control points: one more control point, same shape.
        const std::vector<double> knots = curve().curve.breakpoints();
        const double u = 0.5 * (knots[1] + knots[2]);
        QTest::mouseClick(&v, Qt::LeftButton, {}, to_point(curve_to_pixel(v, cam, curve(), curve().curve.point(u))));
        QCOMPARE(curve().curve.control_point_count(), n + 1);

        // Right click on a control point deletes it; the deviation is reported.
        QTest::mouseClick(&v, Qt::RightButton, {}, to_point(curve_to_pixel(v, cam, curve(), curve().curve.control_point(3))));
        QCOMPARE(curve().curve.control_point_count(), n);

        // Dragging a control point moves it, in one undo step.
        const Vec2 before = curve().curve.control_point(2);
        const QPoint from = to_point(curve_to_pixel(v, cam, curve(), before));
        stroke(&v, {from, from + QPoint(10, 0), from + QPoint(25, 5), from + QPoint(40, 10)});
        const Vec2 after = curve().curve.control_point(2);
        QVERIFY(std::abs((after.x - before.x) / v.mm_per_pixel() - 40) < 1.5);
        QVERIFY(std::abs((before.y - after.y) / v.mm_per_pixel() - 10) < 1.5);
        QCOMPARE(doc.curves().size(), std::size_t{1});
        window_->action("undo")->trigger();
        QVERIFY(curve().curve.control_point(2) == before);
    }

    // Issue 25: while a control point of an inflated curve is dragged, the part follows as a
    // draft (InflateOptions::draft: the plane triangulation lifted, no remeshed silhouette band),
    // a valid closed solid; the release inflates it in full, in one undo step.
    void dragging_an_inflated_curve_shows_a_draft_then_the_full_part() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        stroke(&v, circle({v.width() / 2, v.height() / 2}, 120));
        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        const std::string id = doc.objects().front().id;
        const std::string curve_id = doc.objects().front().source_curve;
        const std::size_t full_before = doc.object(id).mesh->num_faces();
        const SceneCurve& curve = doc.curve(curve_id);
        const QPoint from = to_point(curve_to_pixel(v, doc.camera(), curve, curve.curve.control_point(2)));
        QTest::mousePress(&v, Qt::LeftButton, {}, from);
        for (int k = 1; k <= 4; ++k) {
            QTest::mouseMove(&v, from + QPoint(8 * k, 3 * k));
            QTest::qWait(60);  // past the live preview's throttle (twice its last cost)
        }
        const auto live = v.preview_meshes();
        QVERIFY(live.count(id) == 1);
        const Mesh& draft = *live.at(id);
        const MeshReport r = validate(draft);
        QVERIFY2(r.ok, r.to_json().dump().c_str());
        QCOMPARE(r.components, 1u);
        QCOMPARE(r.genus, 0);
        // Front and back of the plane triangulation only: fewer faces than the part with its
        // silhouette band remeshed, every vertex on the silhouette or off the plane.
        QVERIFY2(draft.num_faces() < full_before, qPrintable(QString("%1 vs %2").arg(draft.num_faces()).arg(full_before)));
        QTest::mouseRelease(&v, Qt::LeftButton, {}, from + QPoint(32, 12));
        QTRY_VERIFY_WITH_TIMEOUT(v.preview_meshes().empty(), 3000);
        // The release inflated it in full again: more faces than the draft (the band remeshed).
        QVERIFY(doc.object(id).mesh->num_faces() > draft.num_faces());
        QVERIFY(validate(*doc.object(id).mesh).ok);
        window_->action("undo")->trigger();
        QCOMPARE(doc.object(id).mesh->num_faces(), full_before);
    }

    void holes_double_click_and_edit_curve() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        const QPoint c(v.width() / 2, v.height() / 2);
        stroke(&v, circle(c, 150));
        stroke(&v, circle(c + QPoint(-40, 0), 35, 40));
        QCOMPARE(doc.curves().size(), std::size_t{2});
        // Shift+click inside the outline adds it to the selected hole; Enter inflates both.
        QTest::mouseClick(&v, Qt::LeftButton, Qt::ShiftModifier, c + QPoint(60, 0));
        auto* sketch = window_->findChild<SketchTool*>();
        QVERIFY(sketch);
        QCOMPARE(sketch->selection().size(), std::size_t{2});
        QTest::keyClick(&v, Qt::Key_Return);
        QCOMPARE(doc.objects().size(), std::size_t{1});
        QCOMPARE(doc.objects().front().hole_curves.size(), std::size_t{1});
        const std::string ring = doc.objects().front().id, outline = doc.objects().front().source_curve;

        // A third closed curve, inflated by a double click inside it.
        stroke(&v, circle(c + QPoint(250, 0), 60));
        QTest::mouseClick(&v, Qt::LeftButton, {}, c + QPoint(250, 0));
        QTest::mouseDClick(&v, Qt::LeftButton, {}, c + QPoint(250, 0));
        QCOMPARE(doc.objects().size(), std::size_t{2});

        // E on the ring from another view: back to the ring's view, its curves selected.
        window_->editor().select(ring);
        window_->action("tool_select")->trigger();
        window_->action("view_right")->trigger();
        window_->action("edit_curve")->trigger();
        QVERIFY(window_->action("tool_sketch")->isChecked());
        QVERIFY(doc.camera().preset == ViewPreset::Front);
        QVERIFY(sketch->selection().back() == outline);
        QVERIFY(window_->editor().selected() == ring);
    }

    void errors_leave_the_scene_alone() {
        Viewport& v = window_->viewport();
        Document& doc = window_->editor().doc();
        auto* message = window_->findChild<CursorMessage*>();
        QVERIFY(message);
        const QPoint c(v.width() / 2, v.height() / 2);
        // Too short a stroke: refused, said next to the cursor.
        stroke(&v, {c, c + QPoint(3, 2), c + QPoint(6, 3)});
        QVERIFY(doc.curves().empty());
        QVERIFY(message->isVisible() && message->text().contains("short"));
        // An open stroke is a curve but does not inflate.
        stroke(&v, {c, c + QPoint(60, 20), c + QPoint(120, 0), c + QPoint(180, 40)});
        QCOMPARE(doc.curves().size(), std::size_t{1});
        QVERIFY(!doc.curves().front().curve.is_closed());
        QTest::keyClick(&v, Qt::Key_Return);
        QVERIFY(doc.objects().empty());
        QVERIFY(message->text().contains("open"));
    }

private:
    QTemporaryDir settings_dir_;
    std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    SketchTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "sketch_test.moc"
