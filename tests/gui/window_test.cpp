// GUI tests of the EasyToy window: toolbars and their actions, primitives through actions, view
// presets, undo, an offscreen render, and the toolbar layout surviving a restart. Run under Xvfb
// with Mesa's software OpenGL (./test does this). Logic is tested in the core tests, not here.
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QScrollBar>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTimer>
#include <QApplication>
#include <QImage>
#include <QTextBlock>
#include <QTextDocument>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>

#include <memory>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/viewport.h"

using namespace easytoy;

class WindowTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
    }

    void toolbars_have_their_actions() {
        MainWindow w;
        const struct {
            const char* toolbar;
            Qt::ToolBarArea area;
            QStringList actions;
        } expected[] = {
            {"navigation_toolbar", Qt::TopToolBarArea,
             {"undo", "redo", "tool_select", "tool_orbit", "tool_pan", "zoom_in", "zoom_out", "fit_all", "view_front",
              "view_back", "view_left", "view_right", "view_top", "view_bottom", "render_shaded", "render_wireframe",
              "render_wire_shaded", "render_translucent", "reference_open", "reference_show", "tool_reference"}},
            {"primitives_toolbar", Qt::LeftToolBarArea,
             {"add_sphere", "add_cylinder", "add_cube", "add_cone", "copy", "delete", "rotate_ccw", "rotate_cw", "grow", "shrink"}},
            {"modeling_toolbar", Qt::LeftToolBarArea,
             {"tool_sketch", "edit_curve", "tool_region", "simplify", "smooth", "refine", "tool_deform_disk", "tool_merge",
              "tool_cut", "tool_symmetrize"}},
            {"seams_toolbar", Qt::LeftToolBarArea,
             {"tool_seam", "seam_outline", "seam_joins", "seam_suggest", "seams_show", "patterns_view", "pattern_export"}},
            {"painting_toolbar", Qt::BottomToolBarArea,
             {"tool_paint_curve", "tool_paint_stroke", "tool_fill", "tool_eyedropper", "tool_eraser", "paint_brown",
              "paint_red", "paint_base", "paint_custom", "paint_layers"}},
        };
        for (const auto& e : expected) {
            auto* tb = w.findChild<QToolBar*>(e.toolbar);
            QVERIFY2(tb, e.toolbar);
            QCOMPARE(w.toolBarArea(tb), e.area);
            QVERIFY(tb->isMovable() && tb->isFloatable());
            QStringList names;
            for (QAction* a : tb->actions()) {
                if (a->isSeparator() || a->objectName().isEmpty()) continue;
                names << a->objectName();
                QVERIFY2(!a->icon().pixmap(24, 24).isNull(), qPrintable(a->objectName()));  // the SVG parses
                QVERIFY2(!a->toolTip().isEmpty(), qPrintable(a->objectName()));
            }
            for (const QString& n : e.actions) QVERIFY2(names.contains(n), qPrintable(e.toolbar + (": " + n)));
        }
        // Exactly one tool is active at a time.
        QVERIFY(w.action("tool_select")->isChecked());
        w.action("tool_orbit")->trigger();
        QVERIFY(w.action("tool_orbit")->isChecked() && !w.action("tool_select")->isChecked());
    }

    void primitive_action_adds_and_undo_removes() {
        MainWindow w;
        Document& doc = w.editor().doc();
        w.action("add_sphere")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{1});
        QVERIFY(doc.objects()[0].id == "Sphere");
        QVERIFY(w.editor().selected() == "Sphere");
        QCOMPARE(w.action("undo")->text(), QString("Undo Add sphere"));
        w.action("add_cone")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{2});
        w.action("undo")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{1});
        w.action("undo")->trigger();
        QVERIFY(doc.objects().empty());
        QVERIFY(w.editor().selected().empty());
        QCOMPARE(w.action("redo")->text(), QString("Redo Add sphere"));
        w.action("redo")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{1});
        // A swatch picks the paint colour; Base colour gives it to the selected object (paint_base).
        w.editor().select("Sphere");
        w.action("paint_red")->trigger();
        QVERIFY(!(doc.objects()[0].base_color == parse_color("#d94f4f")));
        w.action("paint_base")->trigger();
        QVERIFY(doc.objects()[0].base_color == parse_color("#d94f4f"));
        QCOMPARE(w.action("undo")->text(), QString("Undo Paint Sphere"));
        w.action("undo")->trigger();
        QVERIFY(!(doc.objects()[0].base_color == parse_color("#d94f4f")));
        // An operation that fails leaves the scene alone (nothing selected: nothing to delete).
        w.editor().select({});
        w.action("delete")->trigger();
        QCOMPARE(doc.objects().size(), std::size_t{1});
    }

    void view_presets_change_the_camera() {
        MainWindow w;
        const Camera& c = w.editor().doc().camera();
        w.action("view_top")->trigger();
        QVERIFY(c.preset == ViewPreset::Top);
        QCOMPARE(c.w_axis().y, 1.0);
        w.action("view_right")->trigger();
        QVERIFY(c.preset == ViewPreset::Right);
        w.action("view_back")->trigger();
        QVERIFY(c.preset == ViewPreset::Back);
        // Ctrl+number pad 1 is the back view, as in Blender.
        QVERIFY(w.action("view_back")->shortcuts().contains(QKeySequence(Qt::KeypadModifier | Qt::ControlModifier | Qt::Key_1)));
        w.action("view_front")->trigger();
        QVERIFY(c.preset == ViewPreset::Front);
        const double zoom = c.zoom;
        w.action("zoom_in")->trigger();
        QVERIFY(c.zoom > zoom);
    }

    void render_shows_the_object_where_expected() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 900, 700));
        Editor& e = w.editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"center", {60, 0, 0}},
                            {"size", {40, 40, 40}}, {"color", "#d02020"}}));
        Viewport& v = w.viewport();
        const QImage image = v.grabFramebuffer();
        QVERIFY(!image.isNull());
        QVERIFY2(v.gl_error().isEmpty(), qPrintable(v.gl_error()));
        const double px_per_mm = image.height() / e.doc().camera().view_height_mm();
        const int cx = int(image.width() / 2 + 60 * px_per_mm), cy = image.height() / 2;
        const QColor centre = image.pixelColor(cx, cy), mirror = image.pixelColor(image.width() - cx, cy);
        // Lit red where the sphere is, the light grey background on the other side.
        QVERIFY2(centre.red() > 120 && centre.green() < 90 && centre.blue() < 90, qPrintable(centre.name()));
        QVERIFY2(std::abs(mirror.red() - mirror.green()) < 20, qPrintable(mirror.name()));
        const int r = int(20 * px_per_mm);
        QVERIFY(image.pixelColor(cx + r + 4, cy).red() < 240 && image.pixelColor(cx + r + 4, cy).green() > 150);

        // Moving the object changes uniforms only: no new mesh upload.
        const std::size_t uploads = v.renderer().uploads();
        QVERIFY(e.run_step({{"op", "transform"}, {"object", "ball"}, {"translate", {-120, 0, 0}}}));
        const QImage moved = v.grabFramebuffer();
        QCOMPARE(v.renderer().uploads(), uploads);
        QVERIFY(moved.pixelColor(image.width() - cx, cy).red() > 120);
    }

    // F12 (issue 25): the frame times drawn in the view's top-right corner, measured while shown,
    // and gone again with a second F12.
    void f12_shows_the_frame_times_in_a_corner() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1200, 800));
        Editor& e = w.editor();
        QVERIFY(e.run_step({{"op", "primitive"}, {"id", "ball"}, {"shape", "sphere"}, {"size", {60, 60, 60}}}));
        Viewport& v = w.viewport();
        // F12 is a window shortcut: the window must be the active one for the key to reach it.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        v.setFocus();
        QVERIFY(!v.overlay_visible());
        QCOMPARE(v.frame_times().frames, 0);
        QTest::keyClick(&v, Qt::Key_F12);
        QVERIFY(v.overlay_visible());
        QImage shown;
        for (int i = 0; i < 3; ++i) shown = v.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const Viewport::FrameTimes t = v.frame_times();
        QTest::keyClick(&v, Qt::Key_F12);
        QVERIFY(!v.overlay_visible());
        QImage plain;
        for (int i = 0; i < 2; ++i) plain = v.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        // Only the top-right corner changed: a dark box of text there, the rest as it was.
        const double dpr = v.devicePixelRatioF();
        const QRect corner(int((v.width() - 480) * dpr), 0, int(480 * dpr), int(120 * dpr));
        int changed_in = 0, changed_out = 0;
        QRect out;
        for (int y = 0; y < plain.height(); ++y) {
            for (int x = 0; x < plain.width(); ++x) {
                if (plain.pixel(x, y) == shown.pixel(x, y)) continue;
                if (corner.contains(x, y)) {
                    ++changed_in;
                } else {
                    ++changed_out;
                    out |= QRect(x, y, 1, 1);
                }
            }
        }
        QVERIFY2(changed_in > 2000, qPrintable(QString::number(changed_in)));
        QVERIFY2(changed_out == 0, qPrintable(QString("%1 pixels in %2,%3 %4x%5 of %6x%7")
                                                  .arg(changed_out).arg(out.x()).arg(out.y()).arg(out.width())
                                                  .arg(out.height()).arg(plain.width()).arg(plain.height())));
        const QColor dark = shown.pixelColor(corner.right() - int(12 * dpr), corner.top() + int(10 * dpr));
        QVERIFY2(dark.lightness() < 140, qPrintable(dark.name()));
        // Three frames measured (more if Qt drew one on its own): each took some time, the mean
        // lies between 0 and the max, and the frames after the first have intervals.
        QVERIFY2(t.frames >= 3 && t.frames <= Viewport::kFrameWindow, qPrintable(QString::number(t.frames)));
        QVERIFY(t.frame_ms > 0 && t.frame_mean_ms > 0 && t.frame_mean_ms <= t.frame_max_ms);
        QVERIFY(t.upload_ms >= 0 && t.upload_max_ms <= t.frame_max_ms);
        QVERIFY(t.intervals >= 2 && t.interval_mean_ms <= t.interval_max_ms);
        QVERIFY(w.action("debug_overlay")->shortcuts().contains(QKeySequence(Qt::Key_F12)));
    }

    void toolbar_layout_persists() {
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* tb = w.findChild<QToolBar*>("painting_toolbar");
            w.addToolBar(Qt::RightToolBarArea, tb);
            QCOMPARE(w.toolBarArea(tb), Qt::RightToolBarArea);
            QVERIFY(w.close());  // unmodified: no question, the layout is saved
        }
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* tb = w.findChild<QToolBar*>("painting_toolbar");
            QCOMPARE(w.toolBarArea(tb), Qt::RightToolBarArea);
            w.reset_layout();
            QCOMPARE(w.toolBarArea(tb), Qt::BottomToolBarArea);
        }
    }

    // Issue 21: the window opened 1280×860 on an 800-pixel screen, the painting toolbar and the
    // status bar off it.
    void window_fits_its_screen() {
        MainWindow w;
        const QRect avail = w.screen()->availableGeometry();
        QVERIFY(avail.contains(QRect(w.pos(), w.size())));
        w.resize(avail.width() + 900, avail.height() + 700);
        w.move(avail.left() + 300, avail.top() + 200);
        w.fit_to_screen();
        QVERIFY(w.width() <= avail.width() && w.height() <= avail.height() - 40);  // room for a title bar
        QVERIFY(avail.contains(QRect(w.pos(), w.size())));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(avail.contains(w.frameGeometry()));
        // The status bar and the bottom toolbar are inside the window, and so on the screen.
        auto* paint = w.findChild<QToolBar*>("painting_toolbar");
        QVERIFY(paint && paint->isVisible());
        QVERIFY(w.rect().contains(QRect(paint->mapTo(&w, QPoint(0, 0)), paint->size())));
        QVERIFY(w.statusBar()->isVisible() && w.statusBar()->geometry().bottom() <= w.rect().bottom());
    }

    // Issue 21, "the window fits": on a 1280×800 screen no tool hides behind a toolbar's overflow
    // arrow (the modeling column's seam and pattern buttons did).
    void every_tool_button_shows_at_1280_by_800() {
        QSettings().clear();  // the default layout, not one an earlier test saved
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1280, 760));  // 800 less a title bar
        QTest::qWait(100);  // the toolbars' layout settles
        for (QToolBar* tb : w.findChildren<QToolBar*>()) {
            if (!tb->isVisible()) continue;
            for (QAction* a : tb->actions()) {
                if (a->isSeparator() || !a->isVisible()) continue;
                QWidget* button = tb->widgetForAction(a);
                QVERIFY2(button && button->isVisible(),
                         qPrintable(tb->objectName() + ": " + (a->objectName().isEmpty() ? a->text() : a->objectName())));
                QVERIFY2(tb->rect().contains(button->geometry()), qPrintable(a->objectName()));
            }
        }
    }

    // Issue 21: nothing said where to start. The empty view says it, until there is a part or a
    // curve; undoing back to empty shows it again.
    void empty_view_says_where_to_start() {
        MainWindow w;
        const QString hint = w.viewport().start_hint();
        QVERIFY(hint.contains("press S") && hint.contains("Enter") && hint.contains("F1"));
        w.action("add_sphere")->trigger();
        QVERIFY(w.viewport().start_hint().isEmpty());
        w.action("undo")->trigger();
        QVERIFY(w.editor().doc().objects().empty());
        QVERIFY(!w.viewport().start_hint().isEmpty());
    }

    // Issue 21: the guide was a message box 2,135 px tall with its OK button off-screen, and a
    // reference table only. Now: it fits the screen, scrolls, starts with a first toy step by step.
    void guide_fits_scrolls_and_walks_through_a_first_toy() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        bool checked = false;
        QTimer::singleShot(300, [&] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (!dialog || dialog->objectName() != "guide_dialog") return;
            const QRect avail = dialog->screen()->availableGeometry();
            auto* text = dialog->findChild<QTextBrowser*>("guide_text");
            auto* buttons = dialog->findChild<QDialogButtonBox*>();
            checked = avail.contains(dialog->frameGeometry()) && text && buttons &&
                      text->verticalScrollBar()->maximum() > 0 &&
                      text->toPlainText().contains("Your first toy, step by step") &&
                      text->toPlainText().contains("Outline seam") && buttons->isVisible();
            // Each of the six steps has its picture from the program, and it loads.
            int pictures = 0;
            for (QTextBlock b = text->document()->begin(); b.isValid(); b = b.next())
                for (auto it = b.begin(); !it.atEnd(); ++it) {
                    const QTextCharFormat f = it.fragment().charFormat();
                    if (!f.isImageFormat()) continue;
                    const QString name = f.toImageFormat().name();
                    if (name.startsWith(":/guide/") && !QImage(name).isNull()) ++pictures;
                }
            checked = checked && pictures == 6;
            if (buttons) buttons->button(QDialogButtonBox::Close)->click();
            else dialog->reject();
        });
        w.action("help_guide")->trigger();
        QVERIFY(checked);
        // Issue 21: keys go to the view after a dialog, without a click first.
        QTRY_VERIFY_WITH_TIMEOUT(w.viewport().hasFocus(), 3000);
    }

    // Issue 21: the current colour looked like a swatch, and clicking it opened a modal dialog.
    // It is a chip apart from the swatches now, not a button; the dialog has its own button.
    void current_colour_is_a_chip_not_a_button() {
        MainWindow w;
        auto* chip = w.findChild<QLabel*>("paint_current");
        QVERIFY(chip);
        auto* bar = w.findChild<QToolBar*>("painting_toolbar");
        QVERIFY(bar && bar->isAncestorOf(chip));
        w.action("paint_red")->trigger();
        QCOMPARE(chip->pixmap().toImage().pixelColor(6, 12), QColor("#d94f4f"));
        QVERIFY(chip->toolTip().contains("paint with now"));
        w.action("paint_blue")->trigger();
        QCOMPARE(chip->pixmap().toImage().pixelColor(6, 12), QColor("#4f9bd9"));
        QCOMPARE(w.action("paint_color")->text(), QString("Any colour…"));
        QVERIFY(!w.action("paint_color")->icon().pixmap(24, 24).isNull());
    }

private:
    QTemporaryDir settings_dir_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    WindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "window_test.moc"
