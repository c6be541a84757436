// GUI test of the stuffed-toy preview (issue 11): a sphere sewn from its front and back halves is
// stuffed from the Patterns dock on a worker thread; the summary figures match the Mylar-balloon
// reasoning; a fabric change and a new seam re-stuff it automatically (the shown toy stale until).
#include <QApplication>
#include <QComboBox>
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

namespace {

void drag(QWidget* w, const std::vector<QPoint>& points) {
    QTest::mousePress(w, Qt::LeftButton, {}, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(w, points[i]);
    QTest::mouseRelease(w, Qt::LeftButton, {}, points.back());
}

std::vector<QPoint> line(QPointF a, QPointF b, int n = 30) {
    std::vector<QPoint> p;
    for (int i = 0; i <= n; ++i) p.push_back((a + (b - a) * (double(i) / n)).toPoint());
    return p;
}

}  // namespace

class PreviewGuiTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }

    void stuff_the_sphere_and_follow_the_edits() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        // A coarse 40 mm sphere (3 mm edges, ~1.7k triangles): the window's default 1 mm edges make
        // ~11k triangles, a felt stuffing of which takes a minute on a loaded 2-core machine; the
        // 10k-triangle solve time has its own benchmark (bench/simulate_bench).
        const double R = 20;
        QVERIFY(w.editor().run_step({{"op", "primitive"}, {"id", "sphere"}, {"shape", "sphere"},
                                     {"size", {2 * R, 2 * R, 2 * R}}, {"edge_mm", 3.0}}));
        w.editor().select("sphere");
        w.action("seam_outline")->trigger();
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        if (!dock->isVisible()) w.action("patterns_view")->trigger();
        dock->raise();
        auto* status = dock->findChild<QLabel*>("pattern_status");
        QTRY_VERIFY2_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), qPrintable(status->text()), 30000);
        auto* stuff = dock->findChild<QPushButton*>("preview_stuff");
        auto* fabric = dock->findChild<QComboBox*>("preview_fabric");
        QVERIFY(stuff && fabric);
        QCOMPARE(fabric->currentText(), QString("felt"));
        stuff->click();
        QVERIFY(dock->stuffing());  // on the worker: the window keeps running
        QTRY_VERIFY2_WITH_TIMEOUT(dock->stuffed() != nullptr && !dock->stuffing(), qPrintable(status->text()), 60000);
        QVERIFY(!dock->stuffed_stale());
        QVERIFY(dock->showing_stuffed());
        const ObjectPreview felt = dock->stuffed()->objects.front();  // a copy: the next run replaces it
        // Two hemispheres laid flat are two near-discs whose rim, the seam, flatten_patches holds
        // within +30 % of the equator 2πR (radius a ≤ 1.3 R, area ≤ 0.85·2πR²); sewn at the rim and
        // stuffed they make the Mylar lens, 2a/K ≤ 1.98 R wide and 2aJ/K ≤ 1.19 R thick, not the
        // ball: a few millimetres off at the poles and the rim, and as an oblate spheroid at most
        // (0.99)²·0.59 ≈ 0.58 of the ball's volume (a little more: felt stretches a little), at
        // least 0.27 (discs of radius R).
        qInfo("felt: hausdorff %.2f mm, volume ratio %.3f", felt.result.deviation.hausdorff_mm,
              felt.result.deviation.volume_ratio);
        QVERIFY(felt.result.converged);
        QVERIFY(felt.result.deviation.hausdorff_mm > 0.05 * R);
        QVERIFY(felt.result.deviation.hausdorff_mm < 0.5 * R);
        QVERIFY(felt.result.deviation.volume_ratio > 0.27);
        QVERIFY(felt.result.deviation.volume_ratio < 0.7);
        // The summary names the place and what to do there.
        const QString text = status->text();
        QVERIFY2(text.contains("mm at the") && (text.contains("dart") || text.contains("seam")), qPrintable(text));
        QVERIFY2(!text.contains(" mm)") && !text.contains("near ("), qPrintable(text));  // words, not coordinates
        QVERIFY2(text.contains(QString::number(felt.result.deviation.hausdorff_mm, 'f', 1)), qPrintable(text));

        // Fleece instead of felt: stale at once, then stuffed again by itself. The same pieces in a
        // fabric 50× softer under the same pressure stretch and hold more.
        fabric->setCurrentText("fleece");
        QVERIFY(dock->stuffed_stale());
        QVERIFY(!dock->showing_stuffed());  // hidden at once: never an out-of-date toy drawn as current
        QTRY_VERIFY2_WITH_TIMEOUT(!dock->stuffing() && !dock->stuffed_stale(), qPrintable(status->text()), 60000);
        QVERIFY(dock->stuffed()->objects.front().result.deviation.volume_ratio > felt.result.deviation.volume_ratio);
        QCOMPARE(dock->stuffed()->fabric, std::string("fleece"));

        // A new seam (a slit into the front piece): the pieces change, the preview follows.
        Viewport& v = w.viewport();
        w.action("tool_seam")->trigger();
        drag(&v, line(v.to_pixel({-25, 0}), v.to_pixel({0, 0})));
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{2});
        QVERIFY(dock->stuffed_stale());
        QTRY_VERIFY2_WITH_TIMEOUT(!dock->busy() && !dock->stuffing() && !dock->stuffed_stale(), qPrintable(status->text()), 60000);
        QVERIFY(dock->stuffed()->objects.front().result.converged);
        QVERIFY(dock->showing_stuffed());

        // Undo the slit: the stuffed toy of the slit pieces is hidden at once, the design shown,
        // and the toy of the pieces without it comes back when stuffed again.
        w.editor().undo();
        QCOMPARE(w.editor().doc().object("sphere").seams.size(), std::size_t{1});
        QVERIFY(dock->stuffed_stale());
        QVERIFY(!dock->showing_stuffed());
        QTRY_VERIFY2_WITH_TIMEOUT(!dock->busy() && !dock->stuffing() && !dock->stuffed_stale(), qPrintable(status->text()), 60000);
        QVERIFY(dock->showing_stuffed());
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    PreviewGuiTest t;
    return QTest::qExec(&t, argc, argv);
}

#include "preview_test.moc"
