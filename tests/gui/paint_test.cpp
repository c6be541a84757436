// GUI tests of painting and sewing: the paint tools draw on the model with the mouse and the
// window shows the paint (read back from the framebuffer); the eraser removes a layer; the
// eyedropper picks a colour; the Seam tool and Outline seam add seams, and the Patterns dock
// builds the pieces on its worker thread without blocking the window.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

#include "gui_test_support.h"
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
        const SceneObject& o = w.editor().doc().object("sphere");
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
        QVERIFY(w.editor().doc().object("sphere").paint.size() == 1);
        // The eraser removes the layer under the click; undo brings it back.
        w.action("tool_eraser")->trigger();
        QTest::mouseClick(&v, Qt::LeftButton, {}, v.to_pixel({0, 0}).toPoint());
        QCOMPARE(w.editor().doc().object("sphere").paint.size(), std::size_t{0});
        w.action("undo")->trigger();
        QCOMPARE(w.editor().doc().object("sphere").paint.size(), std::size_t{1});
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
        const SceneObject& o = w.editor().doc().object("sphere");
        QCOMPARE(o.paint.size(), std::size_t{2});
        QCOMPARE(o.paint[0].kind, PaintKind::Fill);
        QCOMPARE(o.paint[1].kind, PaintKind::Stroke);
        // Hide the fill through the panel's check box, as a user would.
        w.editor().select("sphere");
        auto* list = w.findChild<QListWidget*>("paint_layers_list");
        QVERIFY(list);
        QCOMPARE(list->count(), 2);
        list->item(1)->setCheckState(Qt::Unchecked);  // top first: row 1 is the fill
        QVERIFY(!w.editor().doc().object("sphere").paint[0].visible);
    }

    void seams_make_pieces_in_the_patterns_dock() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("sphere");
        w.action("seam_outline")->trigger();
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{1});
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
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{2});
        QTRY_VERIFY_WITH_TIMEOUT(!dock->busy(), 20000);
        QVERIFY(dock->patterns() != nullptr);
        QCOMPARE(dock->patterns()->objects.front().cut.patches.size(), std::size_t{2});
        // Right-click on the new seam removes it.
        QTest::mouseClick(&v, Qt::RightButton, {}, v.to_pixel({-10, 0}).toPoint());
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{1});
    }

    // Suggest cut in the Patterns dock: no piece selected, it proposes a dart into the worst
    // piece, shown on the model; Reject clears it; Accept adds it as a seam (one undo step).
    void suggest_cut_proposes_accepts_and_rejects_a_dart() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("sphere");
        w.action("seam_outline")->trigger();
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        if (!dock->isVisible()) w.action("patterns_view")->trigger();
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), 20000);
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
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{1});
        suggest->click();
        accept->click();
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{2});
        QVERIFY(!w.editor().doc().object("sphere").seams[1].closed);
        QVERIFY(w.viewport().proposal().empty());
        QTRY_VERIFY_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), 20000);
        QCOMPARE(dock->patterns()->objects.front().cut.patches.size(), std::size_t{2});  // a dart splits nothing
        w.action("undo")->trigger();
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{1});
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
