// GUI tests of painting and sewing: the paint tools draw on the model with the mouse and the
// window shows the paint (read back from the framebuffer); a width change re-bakes the curve just
// drawn (the stripe measured in the frame); the eraser removes a layer; the
// eyedropper picks a colour; the Seam tool and Outline seam add seams, and the Patterns dock
// builds the pieces on its worker thread without blocking the window.
#include <QAction>
#include <QCheckBox>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "gui_test_support.h"
#include "patterns_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"

using namespace easytoy;

namespace {

void drag(QWidget* w, const std::vector<QPoint>& points, Qt::KeyboardModifiers release_mods = {}) {
    QTest::mousePress(w, Qt::LeftButton, {}, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(w, points[i]);
    QTest::mouseRelease(w, Qt::LeftButton, release_mods, points.back());
}

std::vector<QPoint> line(QPointF a, QPointF b, int n = 30) {
    std::vector<QPoint> p;
    for (int i = 0; i <= n; ++i) p.push_back((a + (b - a) * (double(i) / n)).toPoint());
    return p;
}

// How tall the red stripe is in the frame the window shows, in mm, on the column through view
// point (u, 0): from its first red pixel to its last.
double stripe_mm(Viewport& v, double u) {
    const QImage frame = v.grabFramebuffer();
    const double dpr = frame.devicePixelRatio();
    const int x = int(std::lround(v.to_pixel({u, 0}).x() * dpr));
    int top = -1, bottom = -1;
    for (int y = 0; y < frame.height(); ++y) {
        const QColor c = frame.pixelColor(x, y);
        if (c.red() > c.green() + 60 && c.red() > c.blue() + 60) {
            if (top < 0) top = y;
            bottom = y;
        }
    }
    return top < 0 ? 0 : (bottom - top + 1) / dpr * v.mm_per_pixel();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

class PaintGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }

    void paint_a_curve_see_it_and_erase_it() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 900));
        w.action("add_sphere")->trigger();
        w.action("paint_red")->trigger();
        Viewport& v = w.viewport();
        w.action("tool_paint_curve")->trigger();
        QVERIFY(w.action("tool_paint_curve")->isChecked());
        // A horizontal stroke 30 mm long across the 40 mm sphere's front, 5 mm wide.
        for (int i = 0; i < 4; ++i) QTest::keyClick(&v, Qt::Key_Up);  // 3 mm × 1.25⁴ ≈ 7.3 mm
        drag(&v, line(v.to_pixel({-15, 0}), v.to_pixel({15, 0})));
        const SceneObject& o = w.editor().doc().object("Sphere");
        QCOMPARE(o.paint.size(), std::size_t{1});
        QCOMPARE(o.paint[0].kind, PaintKind::Curve);
        QVERIFY(o.paint[0].color == parse_color("#d94f4f"));
        // 3 mm × 1.25⁴ ≈ 7.3 mm; the width box keeps a tenth of a millimetre at each step.
        QVERIFY2(std::abs(o.paint[0].width_mm - 7.3) < 0.25, qPrintable(QString::number(o.paint[0].width_mm)));
        // What the window shows: red on the stroke, not on the sphere above it.
        QImage frame = v.grabFramebuffer();
        const double dpr = frame.devicePixelRatio();
        auto at = [&](Vec2 uv) { return frame.pixelColor((v.to_pixel(uv) * dpr).toPoint()); };
        // (0, 2): on the stroke, beside the curve's control polygon that the tool draws over it.
        const QColor on = at({0, 2}), off = at({0, 12});
        QVERIFY2(on.red() > on.green() + 60, qPrintable(on.name()));
        QVERIFY2(!(off.red() > off.green() + 60), qPrintable(off.name()));
        QVERIFY(v.renderer().paint_bakes() >= 1);
        // The eyedropper on the stroke takes red; on the bare sphere, its base colour.
        w.action("paint_black")->trigger();
        w.action("tool_eyedropper")->trigger();
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel({0, 0}).toPoint());
        QVERIFY(w.editor().doc().object("Sphere").paint.size() == 1);
        // The eraser removes the layer under the click; undo brings it back.
        w.action("tool_eraser")->trigger();
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel({0, 0}).toPoint());
        QCOMPARE(w.editor().doc().object("Sphere").paint.size(), std::size_t{0});
        w.action("undo")->trigger();
        QCOMPARE(w.editor().doc().object("Sphere").paint.size(), std::size_t{1});
    }

    // Issue 26: Up/Down and the width box re-bake the curve just drawn at once, the stripe the
    // window shows takes the new width, a burst of changes is one undo step, and on a 50k-triangle
    // part the step plus the re-bake fit in a 16 ms frame.
    void width_change_rebakes_the_edited_curve_at_once() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 900));
        Editor& e = w.editor();
        // A sphere of 80 mm with 1.05 mm edges: about 50k triangles.
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {80, 80, 80}}, {"edge_mm", 1.05}}));
        const std::size_t faces = e.doc().object("ball").mesh->num_faces();
        QVERIFY2(faces > 45'000 && faces < 60'000, qPrintable(QString::number(faces)));
        Viewport& v = w.viewport();
        Camera c = e.doc().camera();
        c.zoom = 3;  // 100 mm high: about 0.13 mm a pixel
        e.doc().set_camera(c);
        w.action("paint_red")->trigger();
        w.action("tool_paint_curve")->trigger();
        drag(&v, line(v.to_pixel({-25, 0}), v.to_pixel({25, 0})));
        QCOMPARE(e.doc().object("ball").paint.size(), std::size_t{1});
        const std::string layer = e.doc().object("ball").paint[0].id;
        auto width = [&] { return e.doc().object("ball").paint[0].width_mm; };
        QCOMPARE(width(), 3.0);
        // Measured with the select tool, so the curve's control points are not drawn over it.
        auto seen = [&] {
            w.action("tool_select")->trigger();
            const double mm = stripe_mm(v, 3);
            w.action("tool_paint_curve")->trigger();
            return mm;
        };
        const double seen3 = seen();
        QVERIFY2(std::abs(seen3 - 3) < 0.4, qPrintable(QString::number(seen3)));
        const std::size_t undo_before = e.doc().history().undo_count();
        const std::size_t bakes = v.renderer().paint_bakes(), updates = v.renderer().paint_updates();

        // Up ×5: 3 → 3.8 → 4.8 → 6 → 7.5 → 9.4 mm (the box keeps a tenth), each re-baked at once.
        std::vector<double> step_ms, bake_ms;
        for (int i = 0; i < 5; ++i) {
            QElapsedTimer clock;
            clock.start();
            QTest::keyClick(&v, Qt::Key_Up);
            step_ms.push_back(double(clock.nsecsElapsed()) / 1e6);
            v.grabFramebuffer();  // the frame that shows it
            bake_ms.push_back(v.renderer().last_paint_ms());
        }
        QCOMPARE(width(), 9.4);
        auto* box = w.findChild<QDoubleSpinBox*>("paint_width");
        QVERIFY(box);
        QCOMPARE(box->value(), 9.4);
        QCOMPARE(e.doc().history().undo_count(), undo_before + 1);  // one undo step for the burst
        QCOMPARE(v.renderer().paint_bakes(), bakes);                // re-baked in part, never all
        QVERIFY(v.renderer().paint_updates() >= updates + 5);
        const double seen9 = seen();
        QVERIFY2(std::abs(seen9 - 9.4) < 0.4, qPrintable(QString::number(seen9)));

        // Typing 6 in the box: the same curve, the same undo step.
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, "6");
        QTest::keyClick(box, Qt::Key_Return);
        QCOMPARE(width(), 6.0);
        QCOMPARE(e.doc().history().undo_count(), undo_before + 1);
        const double seen6 = seen();
        QVERIFY2(std::abs(seen6 - 6) < 0.4, qPrintable(QString::number(seen6)));
        const nlohmann::json recorded = e.doc().history().next_undo()->to_json();
        QCOMPARE(recorded, (nlohmann::json{{"op", "paint_layer"}, {"object", "ball"}, {"layer", layer}, {"width", 6.0}}));

        // One undo: the stripe is 3 mm again.
        w.action("undo")->trigger();
        QCOMPARE(width(), 3.0);
        QCOMPARE(box->value(), 3.0);  // the box shows the curve's width again
        const double seen_undone = seen();
        QVERIFY2(std::abs(seen_undone - 3) < 0.4, qPrintable(QString::number(seen_undone)));

        // Another tool's width (a freehand stroke's) leaves the curve alone.
        w.action("tool_paint_stroke")->trigger();
        QTest::keyClick(&v, Qt::Key_Up);
        QCOMPARE(width(), 3.0);

        qInfo("stripe seen: %.2f mm at 3, %.2f mm at 9.4, %.2f mm at 6, %.2f mm after undo", seen3, seen9, seen6, seen_undone);
        const double step = median(step_ms), bake = median(bake_ms);
        qInfo("paint width on %zu triangles: step %.2f ms, re-bake %.2f ms (medians of 5; max %.2f + %.2f)", faces,
              step, bake, *std::max_element(step_ms.begin(), step_ms.end()),
              *std::max_element(bake_ms.begin(), bake_ms.end()));
        QVERIFY2(step + bake <= 16, qPrintable(QString("%1 + %2 ms").arg(step).arg(bake)));
    }

    void fill_and_layers_panel() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 900));
        w.action("add_sphere")->trigger();
        Viewport& v = w.viewport();
        w.action("paint_yellow")->trigger();
        w.action("tool_fill")->trigger();
        std::vector<QPoint> loop;
        for (int i = 0; i <= 32; ++i)
            loop.push_back(v.to_pixel({8 * std::cos(i * M_PI / 16), 8 * std::sin(i * M_PI / 16)}).toPoint());
        drag(&v, loop);
        w.action("tool_paint_stroke")->trigger();
        drag(&v, line(v.to_pixel({-15, -12}), v.to_pixel({15, -12})));
        const SceneObject& o = w.editor().doc().object("Sphere");
        QCOMPARE(o.paint.size(), std::size_t{2});
        QCOMPARE(o.paint[0].kind, PaintKind::Fill);
        QCOMPARE(o.paint[1].kind, PaintKind::Stroke);
        // Hide the fill through the panel's check box, as a user would.
        w.editor().select("Sphere");
        auto* list = w.findChild<QListWidget*>("paint_layers_list");
        QVERIFY(list);
        QCOMPARE(list->count(), 2);
        list->item(1)->setCheckState(Qt::Unchecked);  // top first: row 1 is the fill
        QVERIFY(!w.editor().doc().object("Sphere").paint[0].visible);
        list->item(1)->setCheckState(Qt::Checked);
        // The Kit box (issue 24): the fill becomes a felt appliqué, the stroke an embroidery line;
        // each click is one undoable paint_layer step.
        auto* kit = w.findChild<QCheckBox*>("paint_layer_kit");
        QVERIFY(kit);
        list->setCurrentRow(1);
        QCOMPARE(kit->text(), QString("Appliqué piece (felt)"));
        QVERIFY(kit->isEnabled() && !kit->isChecked());
        kit->click();
        QCOMPARE(w.editor().doc().object("Sphere").paint[0].kit, KitUse::AppliqueFelt);
        QVERIFY(kit->isChecked());
        QVERIFY(list->item(1)->text().contains("appliqué"));
        list->setCurrentRow(0);
        QCOMPARE(kit->text(), QString("Embroidery line"));
        QVERIFY(!kit->isChecked());
        kit->click();
        QCOMPARE(w.editor().doc().object("Sphere").paint[1].kit, KitUse::Embroidery);
        if (const QByteArray dir = qgetenv("EASYTOY_SHOT_DIR"); !dir.isEmpty()) {
            auto* dock = w.findChild<QDockWidget*>("paint_layers_dock");
            QVERIFY(dock);
            QVERIFY(dock->grab().toImage().save(QString::fromLocal8Bit(dir) + "/paint-layers-kit.png"));
        }
        QVERIFY(w.editor().undo());
        QCOMPARE(w.editor().doc().object("Sphere").paint[1].kit, KitUse::Print);
        QVERIFY(!kit->isChecked());
        QCOMPARE(w.editor().doc().object("Sphere").paint[0].kit, KitUse::AppliqueFelt);
    }

    void seams_make_pieces_in_the_patterns_dock() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("Sphere");
        w.action("seam_outline")->trigger();
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{1});
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        // The dock is one of the right-hand tabs: its action toggles it (shown from the start).
        QVERIFY(w.action("patterns_view")->isCheckable());
        if (!dock->isVisible()) w.action("patterns_view")->trigger();
        dock->raise();
        QTRY_VERIFY(dock->isVisible());
        auto* status = dock->findChild<QLabel*>("pattern_status");
        QVERIFY(status);
        QTRY_VERIFY2_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), qPrintable(status->text()), 20000);
        QCOMPARE(dock->patterns()->pieces.size(), std::size_t{2});
        // A seam drawn with the mouse: a slit into the front piece. The pieces follow.
        Viewport& v = w.viewport();
        w.action("tool_seam")->trigger();
        drag(&v, line(v.to_pixel({-25, 0}), v.to_pixel({0, 0})));
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{2});
        QTRY_VERIFY_WITH_TIMEOUT(!dock->busy(), 20000);
        QVERIFY(dock->patterns() != nullptr);
        QCOMPARE(dock->patterns()->objects.front().cut.patches.size(), std::size_t{2});
        // Right-click on the new seam removes it.
        QTest::mouseClick(&v, Qt::RightButton, {}, v.to_pixel({-10, 0}).toPoint());
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{1});
    }

    // Suggest cut in the Patterns dock: no piece selected, it proposes a dart into the worst
    // piece, shown on the model; Reject clears it; Accept adds it as a seam (one undo step).
    void suggest_cut_proposes_accepts_and_rejects_a_dart() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        auto* dock = gui_test::sphere_with_patterns(w);
        QVERIFY(dock);
        auto* suggest = dock->findChild<QPushButton*>("suggest_cut");
        auto* accept = dock->findChild<QPushButton*>("suggest_cut_accept");
        auto* reject = dock->findChild<QPushButton*>("suggest_cut_reject");
        QVERIFY(suggest && accept && reject);
        QVERIFY(!accept->isEnabled());
        suggest->click();
        QVERIFY(w.viewport().proposal().size() >= 2);
        QVERIFY(accept->isEnabled());
        reject->click();
        QVERIFY(w.viewport().proposal().empty());
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{1});
        suggest->click();
        accept->click();
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{2});
        QVERIFY(!w.editor().doc().object("Sphere").seams[1].closed);
        QVERIFY(w.viewport().proposal().empty());
        QTRY_VERIFY_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), 20000);
        QCOMPARE(dock->patterns()->objects.front().cut.patches.size(), std::size_t{2});  // a dart splits nothing
        w.action("undo")->trigger();
        QCOMPARE(w.editor().doc().object("Sphere").seams.size(), std::size_t{1});
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    PaintGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "paint_test.moc"
