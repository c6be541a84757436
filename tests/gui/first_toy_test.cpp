// GUI test of issue 21's first-time user: from an empty window to a printed pattern with the mouse
// and the keys only, as a new user would go, and counting what they do. Outline, inflate, head,
// merge, two ears, merge, two painted eyes, an outline seam and the pattern as a PDF; the guide
// is read first. Every press of a key, click and drag is one action (typing a file name and
// Enter are two); each step has a budget a user would expect, and the whole toy takes at most 40.
//
// Nothing here calls the Editor or the core to do the work: the keys go where the keyboard focus
// is, the clicks go to the buttons and rows a user sees. The document is only read, to check what
// the window shows. With EASYTOY_SCREENSHOT_DIR set, the test saves start-hint.png (the empty window),
// parts-dock.png (the Parts dock listing the parts) and guide-first-toy.png (the guide's first toy)
// there: README.md shows them from docs/screenshots/.
// Run under Xvfb (./test does this).
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainter>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"

using namespace easytoy;

namespace {

// What the user did, step by step: each step has the budget a user would expect for it.
struct ActionCount {
    struct Step {
        QString name;
        int budget = 0;
        int used = 0;
    };
    std::vector<Step> steps;
    void begin(const QString& name, int budget) { steps.push_back({name, budget, 0}); }
    void add(int n = 1) { steps.back().used += n; }
    int total() const {
        int t = 0;
        for (const Step& s : steps) t += s.used;
        return t;
    }
};

// A closed loop drawn by hand: an ellipse back to its start, a little wobbly.
std::vector<QPoint> loop(QPointF c, double rx, double ry, int n = 72) {
    std::vector<QPoint> p;
    for (int i = 0; i <= n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        const double wobble = 1 + 0.02 * std::sin(5 * t);
        p.push_back(QPointF(c.x() + rx * wobble * std::cos(t), c.y() - ry * wobble * std::sin(t)).toPoint());
    }
    return p;
}

std::vector<QPoint> line(QPointF a, QPointF b, int n = 30) {
    std::vector<QPoint> p;
    for (int i = 0; i <= n; ++i) p.push_back((a + (b - a) * (double(i) / n)).toPoint());
    return p;
}

bool dark(QColor c) { return c.red() < 90 && c.green() < 90 && c.blue() < 90; }

}  // namespace

class FirstToyTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QVERIFY(gui_test::isolate_settings(settings_dir_));
        QVERIFY(out_dir_.isValid());
        shots_ = qEnvironmentVariable("EASYTOY_SCREENSHOT_DIR");
        if (!shots_.isEmpty()) QVERIFY(QDir().mkpath(shots_));
    }

    void empty_window_to_printed_pattern();

private:
    // --- what the user does: each counts ---

    //! A key press where the keyboard focus is (a user's keys go nowhere else). After a progress
    //! dialog the window is active again a moment later (X11 hands the focus back on its own time):
    //! the press waits for that, as a user does, up to 3 s.
    bool key(int k, Qt::KeyboardModifiers mods = {}) {
        QElapsedTimer waited;
        waited.start();
        (void)QTest::qWaitFor([] { return QApplication::focusWidget() != nullptr; }, 3000);
        QWidget* target = QApplication::focusWidget();
        if (waited.elapsed() > 100 && target)
            qInfo("the key %s waited %lld ms for the window to have the focus again",
                  qPrintable(QKeySequence(QKeyCombination(mods, Qt::Key(k))).toString()), waited.elapsed());
        if (!target) {
            qWarning("no widget has the keyboard focus: the key %s would go nowhere",
                     qPrintable(QKeySequence(QKeyCombination(mods, Qt::Key(k))).toString()));
            return false;
        }
        QTest::keyClick(target, Qt::Key(k), mods);
        count_.add();
        return true;
    }
    //! A drag with the left button on the 3D view: press, moves, release.
    void drag(const std::vector<QPoint>& points) {
        QWidget* v = &window_->viewport();
        QTest::mousePress(v, Qt::LeftButton, {}, points.front());
        for (std::size_t i = 1; i < points.size(); ++i) QTest::mouseMove(v, points[i]);
        QTest::mouseRelease(v, Qt::LeftButton, {}, points.back());
        count_.add();
    }
    //! A click on the button of a toolbar action, if the user can see it.
    bool click_button(const char* action) {
        QAction* a = window_->action(action);
        if (!a) return false;
        for (QToolBar* tb : window_->findChildren<QToolBar*>()) {
            QWidget* button = tb->isVisible() ? tb->widgetForAction(a) : nullptr;
            if (!button || !button->isVisible()) continue;
            const QRect on_window(button->mapTo(window_.get(), QPoint(0, 0)), button->size());
            if (!window_->rect().contains(on_window)) continue;
            QTest::mouseClick(button, Qt::LeftButton, {}, button->rect().center());
            count_.add();
            return true;
        }
        qWarning("the button of %s is not on screen", action);
        return false;
    }
    //! A click on the tab of a docked panel ("Parts", "Patterns").
    bool click_tab(const QString& text) {
        for (QTabBar* bar : window_->findChildren<QTabBar*>()) {
            if (!bar->isVisible()) continue;
            for (int i = 0; i < bar->count(); ++i)
                if (bar->tabText(i) == text) {
                    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
                    count_.add();
                    return true;
                }
        }
        qWarning("no tab called %s", qPrintable(text));
        return false;
    }

    // --- looking, not counted ---

    //! Runs `f` on the modal dialog once it is up (the next key or click opens it and waits in it;
    //! a progress dialog is not it). A dialog `f` leaves open is closed, so the test never hangs.
    void when_modal(std::function<void(QWidget*)> f) {
        auto* timer = new QTimer(this);
        auto tries = std::make_shared<int>(0);
        connect(timer, &QTimer::timeout, this, [timer, tries, f] {
            QWidget* modal = QApplication::activeModalWidget();
            if (qobject_cast<QProgressDialog*>(modal)) modal = nullptr;
            if (!modal && ++*tries < 200) return;
            timer->stop();
            timer->deleteLater();
            if (!modal) return;
            QTest::qWait(150);  // as a user looks at it before typing
            f(modal);
            auto* still = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            if (still && still == modal) still->reject();
        });
        timer->start(50);
    }

    //! The window as the screen shows it. The 3D view is an OpenGL widget: if a grab of the window
    //! leaves it out, its own frame is drawn in.
    QImage window_image() {
        Viewport& v = window_->viewport();
        QImage image = window_->grab().toImage().convertToFormat(QImage::Format_RGB32);
        const QImage frame = v.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const QPoint at = v.mapTo(window_.get(), QPoint(0, 0));
        int differ = 0, n = 0;
        for (int y = 5; y < v.height(); y += 37)
            for (int x = 5; x < v.width(); x += 41, ++n) {
                const QColor a = image.pixelColor(at + QPoint(x, y));
                const QColor b = frame.pixelColor(x * frame.width() / v.width(), y * frame.height() / v.height());
                differ += std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) > 40;
            }
        // Under Xvfb the window's grab keeps an older frame of the view (the start hint was missing).
        if (differ > 0) {
            QPainter p(&image);
            p.drawImage(QRect(at, v.size()), frame);
            qInfo("the window's grab showed an older frame of the 3D view (%d of %d samples differ): its framebuffer "
                  "is drawn in", differ, n);
        }
        return image;
    }
    void save_shot(const QImage& image, const QString& name) {
        if (shots_.isEmpty()) return;
        const QString path = QDir(shots_).filePath(name);
        QVERIFY2(image.save(path), qPrintable(path));
        qInfo("screenshot %s (%dx%d)", qPrintable(path), image.width(), image.height());
    }
    QStringList part_names() const {
        QStringList names;
        auto* list = window_->findChild<QListWidget*>("parts_list");
        for (int i = 0; list && i < list->count(); ++i) names << list->item(i)->text();
        return names;
    }
    QString said() const { return window_->statusBar()->currentMessage(); }

    QTemporaryDir settings_dir_, out_dir_;
    QString shots_;
    std::unique_ptr<MainWindow> window_;
    ActionCount count_;
};

void FirstToyTest::empty_window_to_printed_pattern() {
    QElapsedTimer clock;
    clock.start();
    window_ = std::make_unique<MainWindow>();
    MainWindow& w = *window_;
    QVERIFY(gui_test::show_window(w, 1280, 800));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    Viewport& v = w.viewport();
    const Document& doc = w.editor().doc();
    QVERIFY(doc.objects().empty() && doc.curves().empty());

    // The start: an empty view that says where to begin, and the keys already go to it.
    QVERIFY(v.start_hint().contains("press S"));
    QTRY_VERIFY_WITH_TIMEOUT(v.hasFocus(), 3000);
    save_shot(window_image(), "start-hint.png");

    // Where a part is drawn, in the view's pixels: a body with a head on top, ears on the head.
    const double s = std::min(v.width(), v.height());
    const QPointF c(v.width() / 2.0, v.height() / 2.0);
    const QPointF body_c = c + QPointF(0, 0.12 * s), head_c = c - QPointF(0, 0.19 * s);
    const double body_rx = 0.17 * s, body_ry = 0.2 * s, head_r = 0.15 * s, ear_r = 0.06 * s;
    const QPointF ear_c[2] = {c + QPointF(-0.13 * s, -0.31 * s), c + QPointF(0.13 * s, -0.31 * s)};
    const QPointF eye_c[2] = {c + QPointF(-0.05 * s, -0.21 * s), c + QPointF(0.05 * s, -0.21 * s)};

    // 0. The guide (F1): its first toy, read and closed with Esc.
    count_.begin("guide", 2);
    bool guide_seen = false;
    when_modal([&](QWidget* modal) {
        auto* text = modal->findChild<QTextBrowser*>("guide_text");
        guide_seen = modal->objectName() == "guide_dialog" && text &&
                     text->toPlainText().contains("Your first toy, step by step") &&
                     text->toPlainText().contains("Outline seam") &&
                     modal->screen()->availableGeometry().contains(modal->frameGeometry());
        save_shot(modal->grab().toImage(), "guide-first-toy.png");
        key(Qt::Key_Escape);
    });
    QVERIFY(key(Qt::Key_F1));
    QVERIFY(guide_seen);
    QVERIFY(!QApplication::activeModalWidget());
    QTRY_VERIFY_WITH_TIMEOUT(v.hasFocus(), 3000);  // the keys go to the view again

    // 1. The body: S, a closed stroke, Enter.
    count_.begin("body outline, inflated", 3);
    QVERIFY(key(Qt::Key_S));
    QVERIFY(w.action("tool_sketch")->isChecked());
    drag(loop(body_c, body_rx, body_ry));
    QCOMPARE(doc.curves().size(), std::size_t{1});
    QVERIFY(doc.curves().front().curve.is_closed());
    QVERIFY2(said().contains("Enter inflates"), qPrintable(said()));
    QVERIFY(key(Qt::Key_Return));
    QCOMPARE(doc.objects().size(), std::size_t{1});
    QCOMPARE(doc.objects().front().id, std::string("Body"));
    QVERIFY(v.start_hint().isEmpty());

    // 2. The head: the Sketch tool is still on; a stroke above the body, Enter.
    count_.begin("head, inflated", 2);
    drag(loop(head_c, head_r, head_r));
    QVERIFY(key(Qt::Key_Return));
    QCOMPARE(doc.objects().size(), std::size_t{2});
    QCOMPARE(doc.objects()[1].id, std::string("Head"));

    // 3. Merge: M, a stroke from the body into the head.
    count_.begin("merge head into body", 2);
    QVERIFY(key(Qt::Key_M));
    QVERIFY(w.action("tool_merge")->isChecked());
    drag(line(c, c - QPointF(0, 0.14 * s)));
    QCOMPARE(doc.objects().size(), std::size_t{1});
    QCOMPARE(doc.objects().front().id, std::string("Body"));
    QVERIFY2(said().contains("Merged “Head” into “Body”"), qPrintable(said()));

    // 4. Two ears: S, two strokes with Enter after each; then a look at the Parts tab.
    count_.begin("two ears, inflated", 6);
    QTRY_VERIFY_WITH_TIMEOUT(v.hasFocus(), 3000);  // after a merge's progress dialog too
    QVERIFY(key(Qt::Key_S));
    for (const QPointF& e : ear_c) {
        drag(loop(e, ear_r, ear_r, 48));
        QVERIFY(key(Qt::Key_Return));
    }
    QCOMPARE(doc.objects().size(), std::size_t{3});
    QVERIFY(click_tab("Parts"));
    auto* parts = w.findChild<QDockWidget*>("parts_dock");
    QVERIFY(parts);
    QTRY_VERIFY(parts->isVisible());
    // The third and fourth parts made: the ears are not taken for a second head.
    QCOMPARE(part_names(), (QStringList{"Body", "Part 3", "Part 4"}));
    save_shot(window_image(), "parts-dock.png");

    // 5. Merge both ears: M, a stroke from the head into each ear.
    count_.begin("merge the ears", 3);
    QVERIFY(key(Qt::Key_M));
    for (const QPointF& e : ear_c) {
        const QPointF from = head_c + (e - head_c) * 0.45;
        drag(line(from, e));
    }
    QCOMPARE(doc.objects().size(), std::size_t{1});
    QCOMPARE(part_names(), QStringList{"Body"});

    // 6. Two eyes: the black swatch, the Fill tool (Shift+F), a small loop for each eye.
    count_.begin("two eyes", 4);
    QTRY_VERIFY_WITH_TIMEOUT(v.hasFocus(), 3000);
    QVERIFY(click_button("paint_black"));
    QVERIFY(key(Qt::Key_F, Qt::ShiftModifier));
    QVERIFY(w.action("tool_fill")->isChecked());
    for (const QPointF& e : eye_c) drag(loop(e, 0.018 * s, 0.018 * s, 36));
    const SceneObject& toy = doc.objects().front();
    QCOMPARE(toy.paint.size(), std::size_t{2});
    for (const PaintLayer& l : toy.paint)
        QVERIFY(l.kind == PaintKind::Fill && l.color == parse_color("#2b2b2b"));  // the Black swatch
    {
        // What the window shows: black at both eyes, the fabric between them.
        const QImage frame = v.grabFramebuffer();
        const double dpr = frame.devicePixelRatio();
        for (const QPointF& e : eye_c) {
            const QColor eye = frame.pixelColor((e * dpr).toPoint());
            QVERIFY2(dark(eye), qPrintable(eye.name()));
        }
        QVERIFY(!dark(frame.pixelColor(((eye_c[0] + eye_c[1]) / 2 * dpr).toPoint())));
    }

    // 7. The seam: the body's row in the Parts list, Outline seam (Shift+N).
    count_.begin("outline seam", 2);
    auto* list = w.findChild<QListWidget*>("parts_list");
    QVERIFY(list && list->isVisible() && list->count() == 1);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(0)).center());
    count_.add();
    QCOMPARE(w.editor().selected(), std::string("Body"));
    QVERIFY(key(Qt::Key_N, Qt::ShiftModifier));
    QCOMPARE(doc.objects().front().seams.size(), std::size_t{1});
    QVERIFY(doc.objects().front().seams.front().closed);
    QVERIFY2(said().contains("sewn along its outline"), qPrintable(said()));

    // 8. The pattern: the Patterns view (Ctrl+P, as the status bar says) shows the pieces; its
    // Export… button, a file name, Enter.
    count_.begin("pattern PDF", 4);
    QVERIFY2(said().contains("Ctrl+P"), qPrintable(said()));
    QVERIFY(key(Qt::Key_P, Qt::ControlModifier));
    auto* patterns = w.findChild<PatternPanel*>("patterns_dock");
    auto* pattern_status = w.findChild<QLabel*>("pattern_status");
    QVERIFY(patterns && pattern_status);
    QTRY_VERIFY(patterns->isVisible());
    // The user waits until the dock says how many pieces there are.
    QTRY_VERIFY2_WITH_TIMEOUT(!patterns->busy() && pattern_status->text().contains("pieces"),
                              qPrintable(pattern_status->text()), 30000);
    QVERIFY(patterns->patterns());
    // An outline seam cuts the closed toy into a front and a back.
    QCOMPARE(patterns->patterns()->pieces.size(), std::size_t{2});
    QVERIFY2(pattern_status->text().startsWith("2 pieces"), qPrintable(pattern_status->text()));
    const QString pdf = out_dir_.filePath("bear.pdf");
    bool typed = false;
    when_modal([&](QWidget* modal) {
        auto* dialog = qobject_cast<QFileDialog*>(modal);
        if (!dialog) {
            qWarning("a %s opened, not a file dialog", modal->metaObject()->className());
            return;
        }
        auto* edit = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        if (!edit || !dialog->isAncestorOf(edit)) {
            qWarning("the file dialog's name box does not have the focus");
            return;
        }
        // The suggested name is selected, so typing replaces it; if not, Ctrl+A first.
        if (edit->selectedText() != edit->text() && !key(Qt::Key_A, Qt::ControlModifier)) return;
        QTest::keyClicks(edit, pdf);
        count_.add();
        typed = key(Qt::Key_Return);
    });
    auto* export_button = patterns->findChild<QPushButton*>("pattern_export");
    QVERIFY(export_button && export_button->isVisible() && export_button->isEnabled());
    QTest::mouseClick(export_button, Qt::LeftButton, {}, export_button->rect().center());
    count_.add();
    QVERIFY(typed);
    QVERIFY(!QApplication::activeModalWidget());
    QVERIFY2(QFileInfo::exists(pdf), qPrintable(pattern_status->text()));
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.read(5), QByteArray("%PDF-"));
    QVERIFY(file.size() > 1000);
    QVERIFY2(pattern_status->text().contains("bear.pdf"), qPrintable(pattern_status->text()));
    QTRY_VERIFY_WITH_TIMEOUT(v.hasFocus(), 3000);

    // The PDF's pages, as pdfinfo counts them.
    int pages = -1;
    const QString pdfinfo = QStandardPaths::findExecutable("pdfinfo");
    if (!pdfinfo.isEmpty()) {
        QProcess p;
        p.start(pdfinfo, {pdf});
        QVERIFY(p.waitForFinished(20000));
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        const QRegularExpressionMatch m = QRegularExpression(R"(Pages:\s+(\d+))").match(out);
        QVERIFY2(p.exitCode() == 0 && m.hasMatch(), qPrintable(out + p.readAllStandardError()));
        pages = m.captured(1).toInt();
        QVERIFY(pages >= 1);
        // Issue 21: "for the small bear that is 2 A4 pages, not 6" (the pieces nested on A4).
        QVERIFY2(pages <= 2, qPrintable(QString("the bear's PDF has %1 pages").arg(pages)));
    }

    for (const ActionCount::Step& step : count_.steps)
        qInfo("%-24s %2d action(s) (budget %d)", qPrintable(step.name), step.used, step.budget);
    qInfo("total: %d user actions (at most 40); the PDF has %s page(s); %.1f s", count_.total(),
          pages < 0 ? "? (no pdfinfo)" : qPrintable(QString::number(pages)), clock.elapsed() / 1000.0);
    for (const ActionCount::Step& step : count_.steps)
        QVERIFY2(step.used <= step.budget, qPrintable(QString("%1: %2 actions").arg(step.name).arg(step.used)));
    QVERIFY(count_.total() <= 40);
    window_.reset();
}

int main(int argc, char** argv) {
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    FirstToyTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "first_toy_test.moc"
