// GUI tests of the reference drawings (issue 26): a drawing belongs to the view it was opened in
// and is drawn only there (read back from the framebuffer: its colour or the bare background);
// each view can have its own; the View menu's entries follow the drawing of the view shown; undo
// takes a drawing away; a saved project opens with every drawing in its view.
#include <QAction>
#include <QApplication>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/viewport.h"

using namespace easytoy;

namespace {

// A plain image of one colour, 400 × 300 pixels, saved as PNG.
QString solid_png(const QTemporaryDir& dir, const QString& name, QColor color) {
    QImage image(400, 300, QImage::Format_RGB32);
    image.fill(color);
    const QString path = dir.filePath(name);
    return image.save(path, "PNG") ? path : QString();
}

// The colour the window shows at the centre of the view (the scene is empty: only a drawing or
// the clear colour can be there).
QColor centre(Viewport& v) {
    const QImage frame = v.grabFramebuffer();
    return frame.pixelColor(frame.width() / 2, frame.height() / 2);
}

bool near(QColor a, QColor b) {
    return std::abs(a.red() - b.red()) < 12 && std::abs(a.green() - b.green()) < 12 && std::abs(a.blue() - b.blue()) < 12;
}

const QColor kMagenta(220, 30, 200), kCyan(30, 200, 220);

}  // namespace

class ReferenceTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
        QVERIFY(files_.isValid());
    }

    void a_drawing_shows_only_in_its_view() {
        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1000, 750));
        Viewport& v = w.viewport();
        const QColor clear = centre(v);
        QVERIFY2(!near(clear, kMagenta) && !near(clear, kCyan), qPrintable(clear.name()));
        QVERIFY(!w.action("reference_show")->isEnabled());

        // Front: the magenta drawing is behind the (empty) scene.
        const QString front = solid_png(files_, "front.png", kMagenta), side = solid_png(files_, "side.png", kCyan);
        QVERIFY(!front.isEmpty() && !side.isEmpty());
        QVERIFY(w.open_path(front));
        QVERIFY2(near(centre(v), kMagenta), qPrintable(centre(v).name()));
        QVERIFY(w.action("reference_show")->isEnabled() && w.action("reference_show")->isChecked());
        // Zoomed and panned it is still there; in every other view it is not.
        w.action("zoom_in")->trigger();
        QVERIFY2(near(centre(v), kMagenta), qPrintable(centre(v).name()));
        for (const char* view : {"view_right", "view_back", "view_left", "view_top", "view_bottom"}) {
            w.action(view)->trigger();
            QVERIFY2(near(centre(v), clear), qPrintable(QString(view) + " " + centre(v).name()));
            QVERIFY2(!w.action("reference_show")->isEnabled(), view);
            QVERIFY2(!w.action("reference_remove")->isEnabled(), view);
        }

        // The right view gets its own, cyan; the front keeps magenta, the back shows none.
        w.action("view_right")->trigger();
        QVERIFY(w.open_path(side));
        QVERIFY2(near(centre(v), kCyan), qPrintable(centre(v).name()));
        QCOMPARE(w.editor().doc().backgrounds().size(), std::size_t{2});
        w.action("view_front")->trigger();
        QVERIFY2(near(centre(v), kMagenta), qPrintable(centre(v).name()));
        w.action("view_back")->trigger();
        QVERIFY2(near(centre(v), clear), qPrintable(centre(v).name()));

        // Hiding is the view's own: the front hides, the right still shows.
        w.action("view_front")->trigger();
        w.action("reference_show")->trigger();
        QVERIFY(!w.action("reference_show")->isChecked());
        QVERIFY2(near(centre(v), clear), qPrintable(centre(v).name()));
        w.action("view_right")->trigger();
        QVERIFY(w.action("reference_show")->isChecked());
        QVERIFY2(near(centre(v), kCyan), qPrintable(centre(v).name()));

        // Undo (twice: the hiding, then the cyan drawing) leaves the front drawing only.
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QVERIFY2(near(centre(v), clear), qPrintable(centre(v).name()));
        w.action("view_front")->trigger();
        QVERIFY2(near(centre(v), kMagenta), qPrintable(centre(v).name()));
        w.action("redo")->trigger();  // the cyan drawing again
        QCOMPARE(w.editor().doc().backgrounds().size(), std::size_t{2});

        // Saved and opened again: each drawing in its view.
        const QString project = files_.filePath("views.etoy");
        QVERIFY(w.save_project_to(project));
        MainWindow other;
        QVERIFY(gui_test::show_window(other, 1000, 750));
        QVERIFY(other.open_project(project));
        Viewport& ov = other.viewport();
        other.action("view_front")->trigger();
        QVERIFY2(near(centre(ov), kMagenta), qPrintable(centre(ov).name()));
        other.action("view_right")->trigger();
        QVERIFY2(near(centre(ov), kCyan), qPrintable(centre(ov).name()));
        other.action("view_back")->trigger();
        QVERIFY2(near(centre(ov), clear), qPrintable(centre(ov).name()));
    }

private:
    QTemporaryDir settings_dir_, files_;
};

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    ReferenceTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "reference_test.moc"
