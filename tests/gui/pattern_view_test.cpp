// GUI test of the Patterns dock's view: the wheel zooms about the cursor (the sheet point under it
// stays put), a right drag pans, a double click fits again; the seam letters the exports print
// are drawn on the pieces; the opening is drawn as a gap and can be dragged along its seam.
#include <QApplication>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QTimer>
#include <QLabel>
#include <QWheelEvent>
#include <QCheckBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QtTest>

#include <cmath>

#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"
#include "core/pattern/pattern_sheet.h"
#include "gui_test_support.h"
#include "patterns_support.h"

using namespace easytoy;

namespace {

// The share of the view's pixels that are not its background (the pieces).
double covered(QWidget* view) {
    const QImage img = view->grab().toImage();
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (img.pixelColor(x, y) != QColor(250, 249, 245)) ++n;
    return double(n) / (img.width() * img.height());
}

void wheel(QWidget* w, QPointF at, int steps) {
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120 * steps), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                  false);
    QApplication::sendEvent(w, &e);
}

}  // namespace

class PatternViewTest : public QObject {
    Q_OBJECT
private slots:
    void zooms_pans_and_fits() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("Sphere");
        w.action("seam_outline")->trigger();
        // Issue 21: the outline seam says what it did.
        QVERIFY2(w.statusBar()->currentMessage().contains("“Sphere” is sewn along its outline"),
                 qPrintable(w.statusBar()->currentMessage()));
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        if (!dock->isVisible()) w.action("patterns_view")->trigger();
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), 20000);
        auto* view = dock->findChild<PatternView*>("pattern_view");
        QVERIFY(view);
        // The seam letter is one of the texts drawn on the pieces, as in the exports.
        bool letter = false;
        for (const Sheet& s : make_sheets(dock->patterns()->pieces, dock->patterns()->layout))
            for (const SheetPiece& p : s.pieces)
                for (const SheetText& t : p.texts) letter = letter || t.text == w.editor().doc().object("Sphere").seams[0].id;
        QVERIFY(letter);
        const double fitted = covered(view);
        QVERIFY(fitted > 0.02);
        // Two wheel steps in at the centre: 1.2² larger, the pieces cover more of the view.
        const QPointF centre(view->width() / 2.0, view->height() / 2.0);
        wheel(view, centre, 2);
        QVERIFY(std::abs(view->zoom() - 1.44) < 1e-9);
        QTRY_VERIFY(covered(view) > 1.3 * fitted);
        // A right drag pans: the picture moves with the mouse.
        const QImage before = view->grab().toImage();
        QTest::mousePress(view, Qt::RightButton, {}, centre.toPoint());
        QMouseEvent move(QEvent::MouseMove, centre + QPointF(40, 0), view->mapToGlobal(centre + QPointF(40, 0)), Qt::NoButton,
                         Qt::RightButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
        QTest::mouseRelease(view, Qt::RightButton, {}, (centre + QPointF(40, 0)).toPoint());
        QVERIFY(view->grab().toImage() != before);
        QCOMPARE(view->zoom(), 1.44);
        // A double click fits again: the same picture as at first.
        QTest::mouseDClick(view, Qt::LeftButton, {}, QPoint(5, 5));
        QCOMPARE(view->zoom(), 1.0);
        QTRY_VERIFY(std::abs(covered(view) - fitted) < 1e-9);
        // Zooming out below a quarter is refused: the pieces never vanish.
        wheel(view, centre, -20);
        QCOMPARE(view->zoom(), 0.25);
    }

    // Issue 21: strain colours with no legend. Ticking Strain colours the model and the pieces and
    // shows a colour bar with its % scale in both; unticking removes it. The dock keeps its width
    // while its text changes.
    // Issue 21: Export pattern pressed right after the seam, while the pieces are still being
    // made, used to say "no pattern pieces to export yet" (and after an edit, wrote the pieces from
    // before it). Now the dialog opens once they are ready, and says what it will write.
    void export_waits_for_the_pieces() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("Sphere");
        w.action("seam_outline")->trigger();
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        QString summary;
        bool opened = false;
        QTimer watcher;
        connect(&watcher, &QTimer::timeout, [&] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (!dialog) return;
            opened = true;
            if (auto* label = dialog->findChild<QLabel*>("pattern_export_summary")) summary = label->text();
            dialog->reject();
        });
        watcher.start(50);
        w.action("pattern_export")->trigger();  // at once: the pieces are not made yet
        QTRY_VERIFY_WITH_TIMEOUT(opened, 20000);
        QVERIFY2(summary.contains("of A4 at 1:1") && summary.contains("2 pieces to cut"), qPrintable(summary));
        // No error was shown instead.
        QVERIFY2(!w.statusBar()->currentMessage().contains("no pattern pieces"), qPrintable(w.statusBar()->currentMessage()));
    }

    void strain_colours_have_a_legend() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        w.action("add_sphere")->trigger();
        w.editor().select("Sphere");
        auto* dock = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(dock);
        if (!dock->isVisible()) w.action("patterns_view")->trigger();
        dock->raise();
        QTest::qWait(100);
        const int width = dock->width();
        w.action("seam_outline")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(dock->patterns() != nullptr && !dock->busy(), 20000);
        QCOMPARE(dock->width(), width);
        auto* strain = dock->findChild<QCheckBox*>("pattern_strain");
        auto* view = dock->findChild<PatternView*>("pattern_view");
        QVERIFY(strain && view);
        QVERIFY(w.viewport().legend().empty());
        const QImage plain = view->grab().toImage();
        strain->setChecked(true);
        const ColorLegend& legend = w.viewport().legend();
        QCOMPARE(legend.title, QString("Fabric stretch"));
        QCOMPARE(legend.low, QString("0 %"));
        QCOMPARE(legend.mid, QString("3 %"));
        QVERIFY(legend.high.startsWith("6 %"));
        // The dock draws the same bar: its bottom-left corner now holds the bar's red end.
        const QImage heat = view->grab().toImage();
        QVERIFY(heat != plain);
        bool red = false;
        for (int y = heat.height() * 3 / 4; y < heat.height(); ++y)
            for (int x = 0; x < std::min(heat.width(), 260); ++x) {
                const QColor c = heat.pixelColor(x, y);
                red = red || (c.red() > 230 && c.green() < 60 && c.blue() < 80);
            }
        QVERIFY(red);
        strain->setChecked(false);
        QVERIFY(w.viewport().legend().empty());
        QCOMPARE(dock->width(), width);
    }
    // Issue 24: the Instructions tab beside the pieces shows the kit (the sphere's one seam,
    // its opening and the ladder-stitched close), and the opening is drawn as a gap in the view.
    void instructions_tab_and_the_opening() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        auto* dock = gui_test::sphere_with_patterns(w);
        QVERIFY(dock);
        auto* tabs = dock->findChild<QTabWidget*>("pattern_tabs");
        QVERIFY(tabs);
        QCOMPARE(tabs->count(), 2);
        QCOMPARE(tabs->tabText(1), QString("Instructions"));
        auto* text = dock->findChild<QTextBrowser*>("instructions");
        QVERIFY(text);
        const QString seam = QString::fromStdString(w.editor().doc().object("Sphere").seams[0].id);
        const QString plain = text->toPlainText();
        QVERIFY2(plain.contains("Sew seam " + seam), qPrintable(plain));
        QVERIFY2(plain.contains("ladder stitch"), qPrintable(plain));
        QVERIFY2(plain.contains("Stuffing"), qPrintable(plain));
        tabs->setCurrentIndex(1);
        QVERIFY(text->isVisible());
        tabs->setCurrentIndex(0);
        // Every printed piece of the sphere has the opening: its sheet piece is drawn in runs.
        bool gap = false;
        for (const Sheet& s : make_sheets(dock->patterns()->pieces, dock->patterns()->layout))
            for (const SheetPiece& p : s.pieces) gap = gap || (!p.sewing_runs.empty() && p.opening_marks.size() == 2);
        QVERIFY(gap);
    }
    // Issue 24: a left drag from the opening's gap along the piece's sewing line moves the opening
    // there (an `opening` step, undoable), its length kept.
    void dragging_the_opening_along_its_seam() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        auto* dock = gui_test::sphere_with_patterns(w);
        QVERIFY(dock);
        auto* view = dock->findChild<PatternView*>("pattern_view");
        QVERIFY(view);
        const auto set = dock->patterns();
        QVERIFY(w.editor().doc().object("Sphere").opening.seam.empty());  // the default
        const double length = set->objects[0].opening.length_mm;
        // The first placed piece with an opening: press on its gap's middle, release on the
        // sewing line's vertex farthest from it (across the piece: the other end of the seam).
        for (const Placement& pl : set->layout.placements) {
            const PatternPiece& piece = set->pieces[std::size_t(pl.piece)];
            if (piece.opening.empty()) continue;
            const auto& gap = piece.opening[0];
            const Vec2 mid = gap[gap.size() / 2];
            Vec2 far = piece.outline[0];
            for (Vec2 q : piece.outline)
                if (norm(q - mid) > norm(far - mid)) far = q;
            const QPoint from = view->to_widget(pl.apply(mid)).toPoint(), to = view->to_widget(pl.apply(far)).toPoint();
            QTest::mousePress(view, Qt::LeftButton, {}, from);
            QTest::mouseMove(view, (from + to) / 2);
            QTest::mouseMove(view, to);
            QTest::mouseRelease(view, Qt::LeftButton, {}, to);
            break;
        }
        const SeamOpening moved = w.editor().doc().object("Sphere").opening;
        QCOMPARE(QString::fromStdString(moved.seam), QString::fromStdString(set->objects[0].opening.seam_id));
        QCOMPARE(moved.length_mm, length);
        // Half way round the seam from where it was.
        const double was = set->objects[0].opening.at;
        const double shift = std::abs(std::remainder(moved.at - was, 1.0));
        QVERIFY2(shift > 0.35 && shift <= 0.5, qPrintable(QString("at %1 -> %2").arg(was).arg(moved.at)));
        QVERIFY(w.editor().undo());
        QVERIFY(w.editor().doc().object("Sphere").opening.seam.empty());
    }
    // Issue 24: the Opening box sets how much of the seam is left open (an `opening` step at the
    // same place, undoable); a length longer than the seam cannot be typed in.
    void the_opening_box_resizes_the_opening() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1400, 900));
        auto* dock = gui_test::sphere_with_patterns(w);
        QVERIFY(dock);
        auto* box = dock->findChild<QDoubleSpinBox*>("opening_length");
        QVERIFY(box);
        QVERIFY(box->isEnabled());
        const PlacedOpening placed = dock->patterns()->objects[0].opening;
        QCOMPARE(box->value(), std::round(placed.length_mm));
        // The sphere's seam is its equator: the box cannot go past it.
        QVERIFY(box->maximum() <= placed.seam_length_mm);
        box->setValue(placed.length_mm + 20);
        const SeamOpening set = w.editor().doc().object("Sphere").opening;
        QCOMPARE(QString::fromStdString(set.seam), QString::fromStdString(placed.seam_id));
        QVERIFY(std::abs(set.length_mm - (placed.length_mm + 20)) < 0.51);
        QVERIFY(std::abs(set.at - placed.at) < 1e-9);
        QTRY_VERIFY_WITH_TIMEOUT(!dock->busy() && dock->patterns() &&
                                     std::abs(dock->patterns()->objects[0].opening.length_mm - set.length_mm) < 1e-9,
                                 20000);
        QCOMPARE(box->value(), std::round(set.length_mm));
        QVERIFY(w.editor().undo());
        QVERIFY(w.editor().doc().object("Sphere").opening.seam.empty());
    }
};

QTEST_MAIN(PatternViewTest)
#include "pattern_view_test.moc"
