// GUI monkey test (issue 22, item 3): random clicks, strokes, wheel turns and keys over every
// toolbar, menu and dock of the window, on the sample teddy, for EASYTOY_MONKEY_SECONDS seconds
// (20 by default, so that ./test stays fast; ./test --bench plays 600). It passes when nothing
// crashes, the GUI thread never goes 5 s without processing an event (a watchdog thread), every
// mesh is valid at the end, and undo walks the history back to the teddy as it was opened.
//
//   EASYTOY_MONKEY_SEED=N          the seed of the actions (default 1; printed at the start)
//   EASYTOY_MONKEY_SECONDS=S       how long the monkey plays (default 20)
//   EASYTOY_MONKEY_LOG=FILE        every action, with the errors and warnings it drew, to FILE
//   EASYTOY_MONKEY_VERBOSE=1       ... and to stdout
//   EASYTOY_MONKEY_PROJECT=F.etoy  play on this project instead of the teddy of examples/teddy.json
//   EASYTOY_MONKEY_MAX_TRIANGLES=N refine and copy are skipped while the scene has more (600,000)
//   EASYTOY_MONKEY_HANG_MS=MS      the watchdog's limit (5,000; 25,000 under AddressSanitizer)
//   EASYTOY_MONKEY_SKIP=a,b        never touch these actions or widgets (object names), to look
//                                  past a defect already found while it is being fixed
//   EASYTOY_MONKEY_SNAPSHOT=F.etoy write the design to F (a project to retrace a failure from):
//                                  before action EASYTOY_MONKEY_SNAPSHOT_AT=N, or, without N, after
//                                  the first action that kept the GUI thread busy for 2.5 s
//                                  (EASYTOY_MONKEY_SNAPSHOT_MS; with EASYTOY_MONKEY_HANG_MS raised,
//                                  the run survives the slow action and keeps what made it slow)
//
// Each action is one of: an enabled action of a toolbar (its button clicked, or triggered) or of
// a menu; a click, double click, wheel turn or stroke (line, loop, arc, scribble; any button, with
// Shift, Ctrl or Alt) on the 3D view, mostly on the parts; a gesture (a tool and the stroke it
// asks for: sketch a loop and press Enter, a merge stroke from one part into another, a cut
// across a part, a seam, paint, the three deformations, symmetrize, a lasso and an op on it, a
// part selected and moved or operated on); a key (tool letters, Enter, Esc, Up/Down, Delete,
// Ctrl+Z, Ctrl+Shift+Z, the other Ctrl shortcuts) to the focus widget; a button, check box, combo
// box, slider, spin box, list row or the pattern view of a dock, a toolbar's widgets, a dock tab.
// A watcher closes every dialog: file dialogs are rejected, the colour and number dialogs now and
// then accepted, message boxes get Esc, a progress dialog is sometimes cancelled.
//
// A crash, a hang or a failed check prints the seed and the last 20 actions (a hang also the GUI
// thread's stack). The actions are drawn from the seed alone, but what each one meets (which
// actions are enabled, whether a worker has finished, when a progress dialog is cancelled)
// depends on timing, so a replay with the same seed follows the same path only approximately:
// EASYTOY_MONKEY_LOG keeps the whole path to retrace by hand.
//
// What the monkey never does: File > New and File > Quit (they would end the run, not test it),
// accept a file dialog (every one is rejected, so nothing is written outside the temporary folder:
// Save writes the project it opened, a copy in that folder; autosave goes to
// EASYTOY_RECOVERY_DIR, set to a temporary folder when the environment does not set it).
#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFileDialog>
#include <QInputDialog>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QRadioButton>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QWheelEvent>
#include <QWidgetAction>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <execinfo.h>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <pthread.h>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "gui_test_support.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"
#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/mesh/validate.h"

using namespace easytoy;

namespace {

qint64 now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

long long env_int(const char* name, long long fallback) {
    const QByteArray v = qgetenv(name);
    bool ok = false;
    const long long n = v.toLongLong(&ok);
    return ok ? n : fallback;
}

// The last actions, in fixed buffers, so that the watchdog thread and a fatal-signal handler can
// print them without allocating. Written by the GUI thread only.
class ActionRing {
public:
    static constexpr int kSize = 64, kLength = 480;
    void add(const std::string& line) {
        const std::uint64_t n = count_.load(std::memory_order_relaxed);
        std::snprintf(entries_[n % kSize], kLength, "%s", line.c_str());
        count_.store(n + 1, std::memory_order_release);
    }
    //! Appends a note (an error the last action drew) to the newest entry.
    void note(const std::string& text) {
        const std::uint64_t n = count_.load(std::memory_order_acquire);
        if (n == 0) return;
        char* e = entries_[(n - 1) % kSize];
        const std::size_t used = std::strlen(e);
        if (used + 8 < kLength) std::snprintf(e + used, kLength - used, "  [%s]", text.c_str());
    }
    //! Writes the last `last` entries to fd (async-signal-safe apart from a racing add()).
    void dump(int fd, int last) const {
        const std::uint64_t n = count_.load(std::memory_order_acquire);
        const std::uint64_t from = n > std::uint64_t(last) ? n - last : 0;
        for (std::uint64_t i = from; i < n; ++i) {
            const char* e = entries_[i % kSize];
            write_all(fd, "  ");
            write_all(fd, e);
            write_all(fd, "\n");
        }
    }
    //! A copy of the newest entry (for the watchdog's record of the longest stall).
    void newest(char* out, std::size_t size) const {
        const std::uint64_t n = count_.load(std::memory_order_acquire);
        std::snprintf(out, size, "%s", n == 0 ? "(before the first action)" : entries_[(n - 1) % kSize]);
    }
    static void write_all(int fd, const char* s) {
        std::size_t left = std::strlen(s);
        while (left > 0) {
            const ssize_t k = ::write(fd, s, left);
            if (k <= 0) return;
            s += k;
            left -= std::size_t(k);
        }
    }

private:
    char entries_[kSize][kLength] = {};
    std::atomic<std::uint64_t> count_{0};
};

ActionRing g_ring;
std::atomic<qint64> g_heartbeat{0};  //!< now_ms() of the GUI thread's last timer tick
std::atomic<bool> g_watch{false};    //!< the watchdog checks the heartbeat only while true
std::atomic<bool> g_dumped{false};
qint64 g_longest_gap = 0;  //!< the longest gap between two heartbeats since the monkey reset it
pthread_t g_gui_thread;
char g_replay[256] = "";  //!< "replay: EASYTOY_MONKEY_SEED=... EASYTOY_MONKEY_SECONDS=..."

void print_stack(const char* title) {
    ActionRing::write_all(2, title);
    void* frames[96];
    const int n = backtrace(frames, 96);
    backtrace_symbols_fd(frames, n, 2);
}

void dump_failure(const char* what) {
    if (g_dumped.exchange(true)) return;
    ActionRing::write_all(2, "\nmonkey: ");
    ActionRing::write_all(2, what);
    ActionRing::write_all(2, "\nmonkey: ");
    ActionRing::write_all(2, g_replay);
    ActionRing::write_all(2, "\nmonkey: the last 20 actions:\n");
    g_ring.dump(2, 20);
}

extern "C" void on_fatal_signal(int sig) {
    char what[64];
    std::snprintf(what, sizeof what, "fatal signal %d (%s)", sig, sig == SIGABRT ? "abort" : "crash");
    dump_failure(what);
    print_stack("monkey: stack of the failing thread:\n");
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// Asked for by the watchdog: the GUI thread prints where it is stuck.
extern "C" void on_stack_request(int) { print_stack("monkey: stack of the GUI thread:\n"); }

void install_signal_handlers() {
    void* warm[4];
    backtrace(warm, 4);  // loads libgcc now: backtrace() may allocate on its first call
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_NODEFER;
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &sa, nullptr);
    struct sigaction usr {};
    usr.sa_handler = on_stack_request;
    sigemptyset(&usr.sa_mask);
    sigaction(SIGUSR1, &usr, nullptr);
}

// The watchdog: if the GUI thread's 100 ms timer has not ticked for `limit_ms`, the GUI thread
// is stuck in one event (a hang): print the last actions and its stack, and abort.
class Watchdog {
public:
    explicit Watchdog(qint64 limit_ms) : limit_ms_(limit_ms), thread_([this] { run(); }) {}
    ~Watchdog() {
        stop_ = true;
        thread_.join();
    }
    //! The longest the GUI thread went without a tick while watched, and the action it was in.
    qint64 longest_stall_ms() const { return longest_.load(); }
    std::string longest_stall_action() const {
        const std::lock_guard<std::mutex> lock(mutex_);
        return longest_action_;
    }

private:
    void run() {
        while (!stop_) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (!g_watch) continue;
            const qint64 idle = now_ms() - g_heartbeat.load();
            if (idle > longest_.load()) {
                longest_ = idle;
                char line[ActionRing::kLength];
                g_ring.newest(line, sizeof line);
                const std::lock_guard<std::mutex> lock(mutex_);
                longest_action_ = line;
            }
            // A near miss (half the limit): the GUI thread's stack once per stall, at most five
            // times a run, to tell what is slow before it becomes a hang.
            if (idle > limit_ms_ / 2 && g_heartbeat.load() != reported_beat_ && near_misses_ < 5) {
                reported_beat_ = g_heartbeat.load();
                ++near_misses_;
                char line[ActionRing::kLength + 128];
                char action[ActionRing::kLength];
                g_ring.newest(action, sizeof action);
                std::snprintf(line, sizeof line, "\nmonkey: near miss: the GUI thread has been in one event for %.1f s, in %s\n",
                              double(idle) / 1000, action);
                ActionRing::write_all(2, line);
                pthread_kill(g_gui_thread, SIGUSR1);
            }
            if (idle <= limit_ms_) continue;
            char what[160];
            std::snprintf(what, sizeof what, "HANG: the GUI thread has processed no event for %.1f s (limit %.1f s)",
                          double(idle) / 1000, double(limit_ms_) / 1000);
            dump_failure(what);
            pthread_kill(g_gui_thread, SIGUSR1);
            std::this_thread::sleep_for(std::chrono::seconds(2));
            std::abort();
        }
    }
    qint64 limit_ms_;
    std::atomic<bool> stop_{false};
    std::atomic<qint64> longest_{0};
    qint64 reported_beat_ = -1;
    int near_misses_ = 0;
    mutable std::mutex mutex_;
    std::string longest_action_;
    std::thread thread_;
};

// What the document is, compared before and after the undo walk.
struct ObjectPrint {
    std::string id;
    std::size_t faces = 0, vertices = 0, paint = 0, seams = 0;
    bool visible = true;
    bool operator==(const ObjectPrint&) const = default;
};
struct DocPrint {
    std::vector<ObjectPrint> objects;
    std::size_t curves = 0, backgrounds = 0;
    bool operator==(const DocPrint&) const = default;
    std::string text() const {
        std::ostringstream s;
        s << objects.size() << " objects:";
        for (const ObjectPrint& o : objects)
            s << " " << o.id << "(" << o.faces << " faces, " << o.vertices << " vertices, " << o.paint << " paint, "
              << o.seams << " seams" << (o.visible ? "" : ", hidden") << ")";
        s << "; " << curves << " curves, " << backgrounds << " reference images";
        return s.str();
    }
};

DocPrint print_of(const Document& doc) {
    DocPrint p;
    for (const SceneObject& o : doc.objects())
        p.objects.push_back({o.id, o.mesh ? o.mesh->num_faces() : 0, o.mesh ? o.mesh->num_vertices() : 0, o.paint.size(),
                             o.seams.size(), o.visible});
    p.curves = doc.curves().size();
    p.backgrounds = doc.backgrounds().size();
    return p;
}

std::size_t scene_faces(const Document& doc) {
    std::size_t n = 0;
    for (const SceneObject& o : doc.objects())
        if (o.mesh) n += o.mesh->num_faces();
    return n;
}

// The sample teddy as ./run makes it: examples/teddy.json replayed (without its exports, which
// only write files) and saved as DIR/teddy.etoy.
QString make_teddy(const QString& dir) {
    const std::string source = EASYTOY_SOURCE_DIR "/examples/teddy.json";
    std::ifstream in(source);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json recipe = parse_recipe(text.str(), source);
    nlohmann::json kept = recipe;
    kept["steps"] = nlohmann::json::array();
    for (const nlohmann::json& step : recipe.at("steps"))
        if (step.value("op", "") != "export" && step.value("op", "") != "save") kept["steps"].push_back(step);
    Document doc;
    RecipeOptions options;
    options.input_dir = EASYTOY_SOURCE_DIR "/examples";
    options.out_dir = dir.toStdString();
    run_recipe(doc, kept, options);
    const QString path = dir + "/teddy.etoy";
    save_project(doc, path.toStdString());
    return path;
}

class Monkey {
public:
    Monkey(MainWindow& w, std::uint64_t seed, qint64 hang_ms)
        : w_(w), rng_(seed), dialog_rng_(seed ^ 0x9e3779b97f4a7c15ULL), start_ms_(now_ms()), hang_ms_(hang_ms) {
        max_faces_ = std::size_t(env_int("EASYTOY_MONKEY_MAX_TRIANGLES", 600000));
        verbose_ = env_int("EASYTOY_MONKEY_VERBOSE", 0) != 0;
        snapshot_at_ = int(env_int("EASYTOY_MONKEY_SNAPSHOT_AT", 0));
        snapshot_ = QString::fromLocal8Bit(qgetenv("EASYTOY_MONKEY_SNAPSHOT"));
        for (const QString& name : QString::fromLocal8Bit(qgetenv("EASYTOY_MONKEY_SKIP")).split(',', Qt::SkipEmptyParts))
            skip_ << name.trimmed();
        if (const QByteArray log = qgetenv("EASYTOY_MONKEY_LOG"); !log.isEmpty()) log_.open(log.constData());
        // Connected through context_, so that nothing calls this monkey once it is gone.
        QObject::connect(&w_.editor(), &Editor::error, &context_, [this](const QString& m) { noted("error", m); });
        QObject::connect(&w_.editor(), &Editor::warning, &context_, [this](const QString& m) {
            noted("warning", m);
            if (m.contains("intersects itself")) ++crossing_warnings_;
        });
        QObject::connect(&watcher_, &QTimer::timeout, &context_, [this] { watch_modals(); });
        watcher_.start(100);
    }
    Monkey(const Monkey&) = delete;
    Monkey& operator=(const Monkey&) = delete;

    //! One random action.
    void act() {
        // Something modal left open (not by an action of ours, which waits in it): the watcher
        // closes it; meanwhile, nothing else.
        if (QApplication::activeModalWidget()) {
            QTest::qWait(50);
            return;
        }
        if (snapshot_at_ > 0 && actions_ + 1 >= snapshot_at_) {
            write_snapshot(QString("before action %1").arg(actions_ + 1));
            snapshot_at_ = 0;
        }
        g_longest_gap = 0;
        play();
        const bool slow = g_longest_gap > env_int("EASYTOY_MONKEY_SNAPSHOT_MS", 2500);
        if (slow && !slow_snapshot_done_ && qEnvironmentVariableIsEmpty("EASYTOY_MONKEY_SNAPSHOT_AT")) {
            slow_snapshot_done_ = true;
            write_snapshot(QString("after action %1, which kept the GUI thread busy for %2 ms").arg(actions_).arg(g_longest_gap));
        }
    }

private:
    void write_snapshot(const QString& when) {
        if (snapshot_.isEmpty()) return;
        const std::vector<std::uint8_t> bytes = project_to_bytes(w_.editor().doc());
        QFile out(snapshot_);
        const bool ok = out.open(QIODevice::WriteOnly) &&
                        out.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size())) == qint64(bytes.size());
        const std::string line = QString("snapshot %1: %2 %3").arg(when, snapshot_, ok ? "written" : "NOT written").toStdString();
        write_line("    " + line);
        std::printf("monkey: %s\n", line.c_str());
        std::fflush(stdout);
    }

    void play() {
        const int r = uniform(0, 99);
        if (r < 20) toolbar_action();
        else if (r < 28) menu_action();
        else if (r < 55) viewport_action();
        else if (r < 67) gesture();
        else if (r < 86) key_action();
        else if (r < 98) dock_action();
        else {
            const int ms = uniform(300, 1500);
            log("wait", QString("%1 ms").arg(ms));
            QTest::qWait(ms);
        }
        // The user's pace: mostly quick, now and then a pause that lets timers fire (the
        // thickness burst landing, the patterns rebuilding).
        QTest::qWait(chance(0.06) ? uniform(200, 900) : uniform(0, 40));
    }

public:

    void stop_watching_modals_after_end() { ending_ = true; }
    const std::map<std::string, int>& counts() const { return counts_; }
    int actions() const { return actions_; }
    int crossing_warnings() const { return crossing_warnings_; }
    int errors() const { return errors_; }
    std::size_t max_faces_seen() const { return max_faces_seen_; }
    std::size_t max_objects_seen() const { return max_objects_seen_; }
    void log(const std::string& kind, const QString& detail) {
        ++counts_[kind];
        ++actions_;
        const Document& doc = w_.editor().doc();
        const std::size_t faces = scene_faces(doc);
        max_faces_seen_ = std::max(max_faces_seen_, faces);
        max_objects_seen_ = std::max(max_objects_seen_, doc.objects().size());
        char head[160];
        std::snprintf(head, sizeof head, "#%d %.2fs [%s sel=%s objs=%zu tris=%zu undo=%zu] ", actions_,
                      double(now_ms() - start_ms_) / 1000, qPrintable(active_tool()), w_.editor().selected().c_str(),
                      doc.objects().size(), faces, doc.history().undo_count());
        const std::string line = head + kind + ": " + detail.toStdString();
        g_ring.add(line);
        write_line(line);
    }

private:
    // --- randomness -------------------------------------------------------------------------
    int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    double uniform_real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
    template <class T>
    T& pick(std::vector<T>& v) {
        return v[std::size_t(uniform(0, int(v.size()) - 1))];
    }
    Qt::KeyboardModifiers modifiers() {
        const int r = uniform(0, 99);
        if (r < 70) return Qt::NoModifier;
        if (r < 82) return Qt::ShiftModifier;
        if (r < 90) return Qt::ControlModifier;
        if (r < 96) return Qt::AltModifier;
        if (r < 98) return Qt::AltModifier | Qt::ShiftModifier;
        return Qt::ControlModifier | Qt::ShiftModifier;
    }

    void write_line(const std::string& line) {
        if (log_.is_open()) log_ << line << "\n" << std::flush;
        if (verbose_) {
            std::printf("%s\n", line.c_str());
            std::fflush(stdout);
        }
    }
    void noted(const char* what, const QString& message) {
        if (std::strcmp(what, "error") == 0) ++errors_;
        const std::string text = std::string(what) + ": " + message.left(200).toStdString();
        g_ring.note(text);
        write_line("    " + text);
    }

    QString active_tool() const {
        for (QAction* a : w_.actions())
            if (a->objectName().startsWith("tool_") && a->isCheckable() && a->isChecked()) return a->objectName();
        return "none";
    }

    static QString describe(QAction* a) {
        QString text = a->text();
        text.remove('&');
        return (a->objectName().isEmpty() ? QString("-") : a->objectName()) + " \"" + text + "\"";
    }
    static QString keys_text(int key, Qt::KeyboardModifiers mods) {
        return QKeySequence(QKeyCombination(mods, Qt::Key(key))).toString();
    }

    // File > New and Quit end the run instead of testing it; Open recent is a submenu of files
    // outside the test (only the teddy's copy, which is open already).
    bool excluded(QAction* a) const {
        static const QStringList names = {"file_new", "file_quit"};
        return names.contains(a->objectName()) || skip_.contains(a->objectName()) || a->menu() != nullptr;
    }
    //! Refine multiplies the triangles by four and Copy adds a part: over the budget they are
    //! skipped, so that ten minutes do not end in a 4-million-triangle scene that no software
    //! renderer keeps interactive (the limit on purpose, not a finding).
    bool over_budget(const QString& name) {
        if (name != "refine" && name != "copy") return false;
        const std::size_t faces = scene_faces(w_.editor().doc());
        if (faces <= max_faces_) return false;
        log("skipped", QString("%1: the scene has %2 triangles (budget %3)").arg(name).arg(faces).arg(max_faces_));
        return true;
    }

    // --- toolbars and menus -----------------------------------------------------------------
    void toolbar_action() {
        std::vector<std::pair<QToolBar*, QAction*>> pool;
        for (QToolBar* tb : w_.findChildren<QToolBar*>())
            for (QAction* a : tb->actions())
                if (!a->isSeparator() && !qobject_cast<QWidgetAction*>(a) && a->isEnabled() && !excluded(a))
                    pool.emplace_back(tb, a);
        if (pool.empty()) return;
        auto [tb, a] = pick(pool);
        if (over_budget(a->objectName())) return;
        auto* button = qobject_cast<QToolButton*>(tb->widgetForAction(a));
        if (button && button->isVisible() && chance(0.6)) {
            const Qt::KeyboardModifiers mods = chance(0.12) ? Qt::ShiftModifier : Qt::NoModifier;
            log("toolbar", QString("click %1%2 on %3").arg(mods_text(mods), describe(a), tb->objectName()));
            QTest::mouseClick(button, Qt::LeftButton, mods, button->rect().center());
        } else {
            log("toolbar", QString("trigger %1 on %2").arg(describe(a), tb->objectName()));
            a->trigger();
        }
    }

    void menu_action() {
        std::vector<std::pair<QMenu*, QAction*>> pool;
        for (QAction* top : w_.menuBar()->actions())
            if (QMenu* menu = top->menu())
                for (QAction* a : menu->actions())
                    if (!a->isSeparator() && a->isEnabled() && !excluded(a)) pool.emplace_back(menu, a);
        if (pool.empty()) return;
        auto [menu, a] = pick(pool);
        if (over_budget(a->objectName())) return;
        QString title = menu->title();
        title.remove('&');
        log("menu", QString("%1 > %2").arg(title, describe(a)));
        a->trigger();
    }

    // --- the 3D view --------------------------------------------------------------------------
    //! Where the objects are on screen: their bounding boxes projected.
    std::vector<QRectF> object_boxes() const {
        std::vector<QRectF> boxes;
        const Viewport& v = w_.viewport();
        const Camera& c = w_.editor().doc().camera();
        const QRectF view(QPointF(2, 2), QSizeF(v.width() - 4, v.height() - 4));
        for (const SceneObject& o : w_.editor().doc().objects()) {
            if (!o.mesh || !o.visible || o.mesh->num_faces() == 0) continue;
            const auto [lo, hi] = o.mesh->bounds();
            double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
            for (int k = 0; k < 8; ++k) {
                const Vec3 p{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
                const QPointF px = v.to_pixel(c.to_view(o.transform.apply(p)));
                x0 = std::min(x0, px.x()), y0 = std::min(y0, px.y());
                x1 = std::max(x1, px.x()), y1 = std::max(y1, px.y());
            }
            if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) continue;
            const QRectF box = QRectF(QPointF(x0, y0), QPointF(x1, y1)).intersected(view);
            if (box.width() >= 1 && box.height() >= 1) boxes.push_back(box);
        }
        return boxes;
    }
    QPoint clamp_to_view(QPointF p) const {
        const Viewport& v = w_.viewport();
        return QPoint(std::clamp(int(std::lround(p.x())), 1, std::max(1, v.width() - 2)),
                      std::clamp(int(std::lround(p.y())), 1, std::max(1, v.height() - 2)));
    }
    //! A point of the view: on an object three times out of four, when one is in sight.
    QPoint view_point() {
        const Viewport& v = w_.viewport();
        std::vector<QRectF> boxes = object_boxes();
        if (!boxes.empty() && chance(0.75)) {
            const QRectF& b = pick(boxes);
            // Mostly the middle of the box, where the surface is.
            const double fx = 0.5 + 0.5 * (uniform_real(0, 1) + uniform_real(0, 1) - 1);
            const double fy = 0.5 + 0.5 * (uniform_real(0, 1) + uniform_real(0, 1) - 1);
            return clamp_to_view({b.left() + fx * b.width(), b.top() + fy * b.height()});
        }
        return clamp_to_view({uniform_real(0, v.width()), uniform_real(0, v.height())});
    }

    std::vector<QPoint> line_points(QPoint a, QPoint b) {
        std::vector<QPoint> p;
        const int n = uniform(6, 40);
        for (int i = 0; i <= n; ++i) p.push_back(clamp_to_view(QPointF(a) + QPointF(b - a) * (double(i) / n)));
        return p;
    }
    std::vector<QPoint> loop_points(QPoint c, bool closed) {
        std::vector<QPoint> p;
        const double rx = uniform_real(8, 220), ry = rx * uniform_real(0.5, 1.6);
        const double wobble = uniform_real(0, 0.15), phase = uniform_real(0, 2 * std::numbers::pi);
        const int n = uniform(16, 90);
        const double turn = closed ? 1.0 : uniform_real(0.3, 0.9);
        for (int i = 0; i <= n; ++i) {
            const double t = phase + 2 * std::numbers::pi * turn * i / n;
            const double k = 1 + wobble * std::sin(5 * t);
            p.push_back(clamp_to_view({c.x() + k * rx * std::cos(t), c.y() - k * ry * std::sin(t)}));
        }
        return p;
    }
    std::vector<QPoint> scribble_points(QPoint a) {
        std::vector<QPoint> p{a};
        QPointF at(a);
        double heading = uniform_real(0, 2 * std::numbers::pi);
        const int n = uniform(4, 60);
        for (int i = 0; i < n; ++i) {
            heading += uniform_real(-0.8, 0.8);
            const double step = uniform_real(2, 30);
            at += QPointF(step * std::cos(heading), step * std::sin(heading));
            p.push_back(clamp_to_view(at));
            at = QPointF(p.back());
        }
        return p;
    }

    void drag(QWidget* target, Qt::MouseButton button, Qt::KeyboardModifiers press_mods,
              Qt::KeyboardModifiers release_mods, const std::vector<QPoint>& points) {
        QTest::mousePress(target, button, press_mods, points.front());
        for (std::size_t i = 1; i < points.size(); ++i) {
            QTest::mouseMove(target, points[i]);
            if (i % 12 == 0) QCoreApplication::processEvents();  // a hand takes time: paint now and then
        }
        QTest::mouseRelease(target, button, release_mods, points.back());
    }

    void wheel(QWidget* target, QPoint at, int delta, Qt::KeyboardModifiers mods) {
        QWheelEvent e(QPointF(at), QPointF(target->mapToGlobal(at)), QPoint(), QPoint(0, delta), Qt::NoButton, mods,
                      Qt::NoScrollPhase, false);
        QApplication::sendEvent(target, &e);
    }

    static QString point_text(QPoint p) { return QString("(%1,%2)").arg(p.x()).arg(p.y()); }
    static QString button_text(Qt::MouseButton b) {
        return b == Qt::LeftButton ? "left" : b == Qt::RightButton ? "right" : "middle";
    }
    static QString mods_text(Qt::KeyboardModifiers m) {
        QString s;
        if (m & Qt::ControlModifier) s += "Ctrl+";
        if (m & Qt::AltModifier) s += "Alt+";
        if (m & Qt::ShiftModifier) s += "Shift+";
        return s;
    }

    void viewport_action() {
        Viewport& v = w_.viewport();
        const int r = uniform(0, 99);
        const Qt::KeyboardModifiers mods = modifiers();
        if (r < 22) {
            const Qt::MouseButton b = chance(0.8) ? Qt::LeftButton : chance(0.7) ? Qt::RightButton : Qt::MiddleButton;
            const QPoint p = view_point();
            log("view-click", QString("%1%2 at %3").arg(mods_text(mods), button_text(b), point_text(p)));
            QTest::mouseClick(&v, b, mods, p);
        } else if (r < 28) {
            const QPoint p = view_point();
            log("view-double-click", QString("%1at %2").arg(mods_text(mods), point_text(p)));
            QTest::mouseDClick(&v, Qt::LeftButton, mods, p);
        } else if (r < 36) {
            const QPoint p = view_point();
            const int delta = (chance(0.5) ? 1 : -1) * 120 * uniform(1, 3);
            log("view-wheel", QString("%1%2 at %3").arg(mods_text(mods)).arg(delta).arg(point_text(p)));
            wheel(&v, p, delta, mods);
        } else {
            // A stroke: a line (often from one object to another, as a merge or a cut), a loop
            // (a sketch, a fill, a lasso), an open arc, or a scribble.
            const int shape = uniform(0, 3);
            std::vector<QPoint> points;
            QString what;
            if (shape == 0) points = line_points(view_point(), view_point()), what = "line";
            else if (shape == 1) points = loop_points(view_point(), true), what = "loop";
            else if (shape == 2) points = loop_points(view_point(), false), what = "arc";
            else points = scribble_points(view_point()), what = "scribble";
            const int b = uniform(0, 99);
            const Qt::MouseButton button = b < 82 ? Qt::LeftButton : b < 92 ? Qt::RightButton : Qt::MiddleButton;
            Qt::KeyboardModifiers release = mods;
            if (chance(0.15)) release ^= Qt::ShiftModifier;  // Shift at the release: close a seam, lasso through
            const QString released = release != mods ? " (released with " + mods_text(release) + ")" : QString();
            log("view-stroke", QString("%1%2 %3 of %4 points %5 -> %6%7")
                                   .arg(mods_text(mods), button_text(button), what)
                                   .arg(points.size())
                                   .arg(point_text(points.front()), point_text(points.back()), released));
            drag(&v, button, mods, release, points);
        }
    }

    // --- gestures: a tool and the stroke it asks for ------------------------------------------
    //! Pure chance seldom draws a closed loop with the Sketch tool and then presses Enter, or a
    //! stroke from one part into another with Merge: these are what a user does with each tool,
    //! so the edits the tools make are reached (each gesture is logged as its parts).
    QRectF some_box() {
        std::vector<QRectF> boxes = object_boxes();
        if (boxes.empty()) {
            const Viewport& v = w_.viewport();
            return QRectF(v.width() * 0.3, v.height() * 0.3, v.width() * 0.4, v.height() * 0.4);
        }
        return pick(boxes);
    }
    QPoint in_box(const QRectF& b) {
        return clamp_to_view({b.left() + uniform_real(0.2, 0.8) * b.width(), b.top() + uniform_real(0.2, 0.8) * b.height()});
    }
    //! A line across a part, from outside its box to outside on the other side.
    std::vector<QPoint> across(const QRectF& b) {
        const bool horizontal = chance(0.5);
        const double t = uniform_real(0.25, 0.75), m = 15;
        const QPointF a = horizontal ? QPointF(b.left() - m, b.top() + t * b.height()) : QPointF(b.left() + t * b.width(), b.top() - m);
        const QPointF z = horizontal ? QPointF(b.right() + m, b.top() + uniform_real(0.25, 0.75) * b.height())
                                     : QPointF(b.left() + uniform_real(0.25, 0.75) * b.width(), b.bottom() + m);
        return line_points(clamp_to_view(a), clamp_to_view(z));
    }
    bool use_tool(const char* name) {
        QAction* a = w_.action(name);
        if (!a || !a->isEnabled() || excluded(a)) return false;
        log("gesture", QString("tool %1").arg(describe(a)));
        a->trigger();
        return true;
    }
    void stroke(const QString& what, const std::vector<QPoint>& points,
                Qt::KeyboardModifiers mods = Qt::NoModifier, Qt::MouseButton button = Qt::LeftButton) {
        log("gesture", QString("%1%2 %3 of %4 points %5 -> %6")
                           .arg(mods_text(mods), button_text(button), what)
                           .arg(points.size())
                           .arg(point_text(points.front()), point_text(points.back())));
        drag(&w_.viewport(), button, mods, mods, points);
        QTest::qWait(uniform(0, 60));
    }
    void click_at(const QString& what, QPoint p, Qt::KeyboardModifiers mods = Qt::NoModifier,
                  Qt::MouseButton button = Qt::LeftButton) {
        log("gesture", QString("%1%2 click on %3 at %4").arg(mods_text(mods), button_text(button), what, point_text(p)));
        QTest::mouseClick(&w_.viewport(), button, mods, p);
        QTest::qWait(uniform(0, 60));
    }
    void press(Qt::Key key, Qt::KeyboardModifiers mods = Qt::NoModifier) {
        log("gesture", QString("key %1").arg(keys_text(key, mods)));
        QTest::keyClick(&w_.viewport(), key, mods);
        QTest::qWait(uniform(0, 60));
    }
    void select_a_part() {
        if (!use_tool("tool_select")) return;
        click_at("a part", in_box(some_box()));
    }

    void gesture() {
        w_.viewport().setFocus(Qt::MouseFocusReason);
        switch (uniform(0, 11)) {
            case 0:  // sketch a part and inflate it, perhaps thicker or flatter
                if (!use_tool("tool_sketch")) return;
                stroke("outline", loop_points(view_point(), true));
                press(Qt::Key_Return);
                for (int i = uniform(0, 3); i > 0; --i) press(chance(0.5) ? Qt::Key_Up : Qt::Key_Down);
                break;
            case 1: {  // merge: from one part into another
                if (!use_tool("tool_merge")) return;
                const QRectF a = some_box(), b = some_box();
                stroke("merge stroke", line_points(in_box(a), in_box(b)));
                break;
            }
            case 2:  // cut across a part (Shift: keep both sides)
                if (!use_tool("tool_cut")) return;
                stroke("cut stroke", across(some_box()), chance(0.3) ? Qt::ShiftModifier : Qt::NoModifier);
                break;
            case 3: {  // a seam across a part, or a closed one
                if (!use_tool("tool_seam")) return;
                const QRectF b = some_box();
                if (chance(0.6)) stroke("seam", across(b));
                else stroke("closed seam", loop_points(in_box(b), true), Qt::ShiftModifier);
                break;
            }
            case 4: {  // paint on a part
                static const char* tools[] = {"tool_paint_curve", "tool_paint_stroke", "tool_fill"};
                const char* tool = tools[uniform(0, 2)];
                if (!use_tool(tool)) return;
                const QRectF b = some_box();
                if (std::strcmp(tool, "tool_fill") == 0) stroke("fill loop", loop_points(in_box(b), true));
                else stroke("paint", scribble_points(in_box(b)));
                if (std::strcmp(tool, "tool_paint_curve") == 0 && chance(0.5)) press(chance(0.5) ? Qt::Key_Up : Qt::Key_Down);
                break;
            }
            case 5: {  // the local disk: click a part, drag along the arrow
                if (!use_tool("tool_deform_disk")) return;
                const QPoint p = in_box(some_box());
                click_at("a part", p);
                if (chance(0.4)) press(chance(0.5) ? Qt::Key_Up : Qt::Key_Down);
                stroke("disk drag", line_points(p, clamp_to_view(QPointF(p) + QPointF(uniform(-60, 60), uniform(-60, 60)))));
                break;
            }
            case 6: {  // articulate: the joint, the bone's end, then turn it
                if (!use_tool("tool_deform_articulate")) return;
                const QRectF b = some_box();
                const QPoint joint = in_box(b), end = in_box(b);
                click_at("the joint", joint);
                click_at("the bone's end", end);
                stroke("bend", line_points(end, clamp_to_view(QPointF(end) + QPointF(uniform(-80, 80), uniform(-80, 80)))));
                break;
            }
            case 7: {  // the bounding box: the part, the axis, drag a control point
                if (!use_tool("tool_deform_box")) return;
                const QRectF b = some_box();
                const QPoint at = in_box(b);
                click_at("the part", at);
                click_at("the axis", in_box(b));
                stroke("box drag", line_points(in_box(b), clamp_to_view(QPointF(at) + QPointF(uniform(-50, 50), uniform(-50, 50)))));
                break;
            }
            case 8: {  // symmetrize: two points on the mirror line, one on the side to keep
                if (!use_tool("tool_symmetrize")) return;
                const QRectF b = some_box();
                const double x = b.center().x() + uniform_real(-0.1, 0.1) * b.width();
                click_at("the mirror line", clamp_to_view({x, b.top() - 10}));
                click_at("the mirror line", clamp_to_view({x, b.bottom() + 10}));
                click_at("the side to keep", clamp_to_view({chance(0.5) ? b.left() + 0.25 * b.width() : b.right() - 0.25 * b.width(), b.center().y()}));
                break;
            }
            case 9: {  // a lasso, then an operation on the region
                if (!use_tool("tool_region")) return;
                stroke("lasso", loop_points(in_box(some_box()), true), chance(0.3) ? Qt::ShiftModifier : Qt::NoModifier);
                static const char* ops[] = {"smooth", "simplify", "refine", "region_clear"};
                const char* op = ops[uniform(0, 3)];
                if (QAction* a = w_.action(op); a && a->isEnabled() && !excluded(a) && !over_budget(op)) {
                    log("gesture", QString("then %1").arg(describe(a)));
                    a->trigger();
                }
                break;
            }
            case 10: {  // select a part and move it, or turn or scale it
                select_a_part();
                const QPoint p = in_box(some_box());
                stroke("move", line_points(p, clamp_to_view(QPointF(p) + QPointF(uniform(-120, 120), uniform(-120, 120)))));
                break;
            }
            default: {  // select a part and do something to all of it
                select_a_part();
                static const char* ops[] = {"seam_outline", "seam_joins", "seam_suggest", "symmetrize_lr", "smooth",
                                            "simplify", "copy", "rotate_ccw", "grow", "shrink", "paint_base", "edit_curve",
                                            "delete"};
                const char* op = ops[uniform(0, static_cast<int>(std::size(ops)) - 1)];
                QAction* a = w_.action(op);
                if (!a || !a->isEnabled() || excluded(a) || over_budget(op)) return;
                log("gesture", QString("then %1").arg(describe(a)));
                a->trigger();
                break;
            }
        }
    }

    // --- keys ---------------------------------------------------------------------------------
    //! Where keys go: the focus widget when it is in the window, else the view.
    QWidget* key_target() {
        QWidget* f = QApplication::focusWidget();
        if (f && (f == &w_ || w_.isAncestorOf(f)) && f->isVisible()) return f;
        return &w_.viewport();
    }
    QAction* action_for(QKeySequence keys) const {
        for (QAction* a : w_.findChildren<QAction*>())
            if (a->isEnabled() && a->shortcuts().contains(keys)) return a;
        return nullptr;
    }

    void key_action() {
        int key = 0;
        Qt::KeyboardModifiers mods = Qt::NoModifier;
        const int r = uniform(0, 99);
        if (r < 42) {
            // The letters and digits of the tool and view shortcuts, plain, with Shift or with Alt.
            static const std::vector<int> keys = {Qt::Key_V, Qt::Key_O, Qt::Key_H, Qt::Key_S, Qt::Key_E, Qt::Key_D,
                                                  Qt::Key_J, Qt::Key_G, Qt::Key_M, Qt::Key_X, Qt::Key_Y, Qt::Key_L,
                                                  Qt::Key_N, Qt::Key_P, Qt::Key_I, Qt::Key_K, Qt::Key_B, Qt::Key_R,
                                                  Qt::Key_F, Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4, Qt::Key_7,
                                                  Qt::Key_Plus, Qt::Key_Minus, Qt::Key_BracketLeft,
                                                  Qt::Key_BracketRight};
            key = keys[std::size_t(uniform(0, int(keys.size()) - 1))];
            const int m = uniform(0, 99);
            mods = m < 60 ? Qt::NoModifier : m < 90 ? Qt::ShiftModifier : Qt::AltModifier;
        } else if (r < 80) {
            static const std::vector<int> keys = {Qt::Key_Return, Qt::Key_Return, Qt::Key_Enter,  Qt::Key_Escape,
                                                  Qt::Key_Escape, Qt::Key_Up,     Qt::Key_Up,     Qt::Key_Down,
                                                  Qt::Key_Down,   Qt::Key_Delete, Qt::Key_Backspace, Qt::Key_Home,
                                                  Qt::Key_Left,   Qt::Key_Right,  Qt::Key_Tab,    Qt::Key_Space,
                                                  Qt::Key_F2,     Qt::Key_F5,     Qt::Key_F6,     Qt::Key_F7,
                                                  Qt::Key_F8,     Qt::Key_F12};
            key = keys[std::size_t(uniform(0, int(keys.size()) - 1))];
            if ((key == Qt::Key_Up || key == Qt::Key_Down || key == Qt::Key_F8) && chance(0.3)) mods = Qt::ShiftModifier;
        } else if (r < 93) {
            const int u = uniform(0, 11);
            key = u < 11 ? Qt::Key_Z : Qt::Key_Y;
            mods = Qt::ControlModifier;
            if (u >= 8 && u < 11) mods |= Qt::ShiftModifier;  // redo
        } else {
            // The Ctrl shortcuts that neither start a new design nor quit.
            static const std::vector<std::pair<int, Qt::KeyboardModifiers>> keys = {
                {Qt::Key_1, Qt::ControlModifier}, {Qt::Key_3, Qt::ControlModifier}, {Qt::Key_7, Qt::ControlModifier},
                {Qt::Key_D, Qt::ControlModifier}, {Qt::Key_L, Qt::ControlModifier}, {Qt::Key_P, Qt::ControlModifier},
                {Qt::Key_K, Qt::ControlModifier}, {Qt::Key_F8, Qt::ControlModifier}, {Qt::Key_S, Qt::ControlModifier},
                {Qt::Key_O, Qt::ControlModifier}, {Qt::Key_E, Qt::ControlModifier}, {Qt::Key_I, Qt::ControlModifier},
                {Qt::Key_N, Qt::ControlModifier | Qt::ShiftModifier},
                {Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier},
                {Qt::Key_L, Qt::ControlModifier | Qt::ShiftModifier},
                {Qt::Key_B, Qt::ControlModifier | Qt::ShiftModifier},
                {Qt::Key_B, Qt::ControlModifier | Qt::AltModifier},
                {Qt::Key_F1, Qt::NoModifier}};
            const auto& [k, m] = keys[std::size_t(uniform(0, int(keys.size()) - 1))];
            key = k, mods = m;
        }
        const QKeySequence keys(QKeyCombination(mods, Qt::Key(key)));
        QAction* a = action_for(keys);
        if (a && excluded(a)) return;
        if (a && over_budget(a->objectName())) return;
        QWidget* target = key_target();
        log("key", QString("%1 to %2%3")
                       .arg(keys.toString(), target->objectName().isEmpty() ? target->metaObject()->className()
                                                                             : target->objectName(),
                            a ? " (" + describe(a) + ")" : ""));
        QTest::keyClick(target, Qt::Key(key), mods);
    }

    // --- docks and toolbar widgets ------------------------------------------------------------
    std::vector<QWidget*> dock_targets() const {
        std::vector<QWidget*> out;
        auto usable = [](QWidget* c) { return c->isVisible() && c->isEnabled(); };
        for (QDockWidget* d : w_.findChildren<QDockWidget*>()) {
            if (!d->isVisible()) continue;
            for (QWidget* c : d->findChildren<QWidget*>()) {
                if (!usable(c) || qobject_cast<QScrollBar*>(c) || skip_.contains(c->objectName())) continue;
                if (qobject_cast<QAbstractButton*>(c) || qobject_cast<QComboBox*>(c) || qobject_cast<QAbstractSlider*>(c) ||
                    qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QListWidget*>(c) || c->objectName() == "pattern_view")
                    out.push_back(c);
            }
        }
        // The widgets on the toolbars (primitive size, paint width, opacity) and the tabs of the
        // docks that share a side.
        for (QToolBar* tb : w_.findChildren<QToolBar*>())
            for (QWidget* c : tb->findChildren<QWidget*>())
                if (usable(c) && !skip_.contains(c->objectName()) &&
                    (qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QAbstractSlider*>(c)))
                    out.push_back(c);
        for (QTabBar* t : w_.findChildren<QTabBar*>())
            if (usable(t) && t->count() > 1) out.push_back(t);
        return out;
    }

    static QString widget_name(QWidget* c) {
        QString name = c->objectName().isEmpty() ? QString(c->metaObject()->className()) : c->objectName();
        if (auto* b = qobject_cast<QAbstractButton*>(c); b && !b->text().isEmpty()) name += " \"" + b->text() + "\"";
        for (QWidget* p = c->parentWidget(); p; p = p->parentWidget())
            if (qobject_cast<QDockWidget*>(p) || qobject_cast<QToolBar*>(p)) return p->objectName() + "/" + name;
        return name;
    }

    void dock_action() {
        std::vector<QWidget*> targets = dock_targets();
        if (targets.empty()) return;
        QWidget* c = pick(targets);
        const QString name = widget_name(c);
        if (auto* b = qobject_cast<QAbstractButton*>(c)) {
            if (qobject_cast<QCheckBox*>(b) || qobject_cast<QRadioButton*>(b)) {
                log("dock", "toggle " + name);
                b->click();
            } else {
                log("dock", "click " + name);
                QTest::mouseClick(b, Qt::LeftButton, {}, b->rect().center());
            }
        } else if (auto* combo = qobject_cast<QComboBox*>(c)) {
            const bool down = chance(0.6);
            log("dock", QString("%1 on %2 (at %3 of %4)").arg(down ? "Down" : "Up", name).arg(combo->currentIndex()).arg(combo->count()));
            combo->setFocus(Qt::TabFocusReason);
            QTest::keyClick(combo, down ? Qt::Key_Down : Qt::Key_Up);
        } else if (auto* slider = qobject_cast<QAbstractSlider*>(c)) {
            static const Qt::Key keys[] = {Qt::Key_PageUp, Qt::Key_PageDown, Qt::Key_Left, Qt::Key_Right, Qt::Key_Home,
                                           Qt::Key_End};
            const Qt::Key k = keys[uniform(0, 5)];
            log("dock", QString("%1 on %2 (at %3)").arg(QKeySequence(k).toString(), name).arg(slider->value()));
            slider->setFocus(Qt::TabFocusReason);
            QTest::keyClick(slider, k);
        } else if (auto* spin = qobject_cast<QAbstractSpinBox*>(c)) {
            spin->setFocus(Qt::TabFocusReason);
            if (chance(0.7)) {
                static const Qt::Key keys[] = {Qt::Key_Up, Qt::Key_Down, Qt::Key_PageUp, Qt::Key_PageDown};
                const Qt::Key k = keys[uniform(0, 3)];
                log("dock", QString("%1 on %2 (%3)").arg(QKeySequence(k).toString(), name, spin->text()));
                QTest::keyClick(spin, k);
            } else {
                // Mostly a number a user would type (the lower fifth of the range: a 2-200 mm
                // part, a 0.5-10 mm line), else anything up to past the maximum. Uniform over
                // the range, the parts were near a metre after the first few typings and every
                // edit after them was about giant parts.
                double lo = 0, hi = 1000;
                if (auto* d = qobject_cast<QDoubleSpinBox*>(spin)) lo = d->minimum(), hi = d->maximum();
                else if (auto* i = qobject_cast<QSpinBox*>(spin)) lo = i->minimum(), hi = i->maximum();
                const double v = chance(0.7) ? uniform_real(lo, lo + 0.2 * (hi - lo)) : uniform_real(0, 1.2 * hi);
                const QString typed = QString::number(v, 'f', v < 10 ? 1 : 0);
                log("dock", QString("type %1 Enter in %2 (%3)").arg(typed, name, spin->text()));
                spin->selectAll();
                QTest::keyClicks(spin, typed);
                QTest::keyClick(spin, Qt::Key_Return);
            }
        } else if (auto* list = qobject_cast<QListWidget*>(c)) {
            list_action(list, name);
        } else if (auto* tabs = qobject_cast<QTabBar*>(c)) {
            const int i = uniform(0, tabs->count() - 1);
            log("dock", QString("tab %1 \"%2\"").arg(i).arg(tabs->tabText(i)));
            QTest::mouseClick(tabs, Qt::LeftButton, {}, tabs->tabRect(i).center());
        } else if (c->objectName() == "pattern_view") {
            pattern_view_action(c, name);
        }
    }

    void list_action(QListWidget* list, const QString& name) {
        if (list->count() == 0) {
            log("dock", "click the empty " + name);
            QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->viewport()->rect().center());
            return;
        }
        const int row = uniform(0, list->count() - 1);
        QListWidgetItem* item = list->item(row);
        const QPoint at = list->visualItemRect(item).center();
        const int r = uniform(0, 99);
        const QString what = QString("%1 row %2 \"%3\"").arg(name).arg(row).arg(item->text().left(40));
        if (r < 45) {
            log("dock", "click " + what);
            QTest::mouseClick(list->viewport(), Qt::LeftButton, chance(0.15) ? Qt::ControlModifier : Qt::NoModifier, at);
        } else if (r < 60) {
            log("dock", "double-click " + what);
            QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, at);
        } else if (r < 80 && (item->flags() & Qt::ItemIsUserCheckable)) {
            log("dock", QString("tick %1 (%2)").arg(what, item->checkState() == Qt::Checked ? "off" : "on"));
            item->setCheckState(item->checkState() == Qt::Checked ? Qt::Unchecked : Qt::Checked);
        } else {
            static const Qt::Key keys[] = {Qt::Key_F2, Qt::Key_Delete, Qt::Key_Up, Qt::Key_Down, Qt::Key_Return};
            const Qt::Key k = keys[uniform(0, 4)];
            log("dock", QString("%1 on %2").arg(QKeySequence(k).toString(), what));
            list->setFocus(Qt::TabFocusReason);
            list->setCurrentRow(row);
            QTest::keyClick(list, k);
        }
    }

    void pattern_view_action(QWidget* view, const QString& name) {
        const QPoint p(uniform(1, std::max(1, view->width() - 2)), uniform(1, std::max(1, view->height() - 2)));
        const int r = uniform(0, 99);
        if (r < 45) {
            log("dock", QString("click %1 at %2").arg(name, point_text(p)));
            QTest::mouseClick(view, Qt::LeftButton, {}, p);
        } else if (r < 55) {
            log("dock", QString("double-click %1 at %2").arg(name, point_text(p)));
            QTest::mouseDClick(view, Qt::LeftButton, {}, p);
        } else if (r < 75) {
            const int delta = (chance(0.5) ? 1 : -1) * 120;
            log("dock", QString("wheel %1 on %2 at %3").arg(delta).arg(name, point_text(p)));
            wheel(view, p, delta, {});
        } else if (r < 90) {
            const QPoint q(uniform(1, std::max(1, view->width() - 2)), uniform(1, std::max(1, view->height() - 2)));
            const Qt::MouseButton b = chance(0.6) ? Qt::LeftButton : Qt::RightButton;
            log("dock", QString("%1 drag on %2 %3 -> %4").arg(button_text(b), name, point_text(p), point_text(q)));
            std::vector<QPoint> points;
            for (int i = 0; i <= 10; ++i) points.push_back(p + (q - p) * i / 10);
            drag(view, b, {}, {}, points);
        } else {
            static const Qt::Key keys[] = {Qt::Key_Plus, Qt::Key_Minus, Qt::Key_Home};
            const Qt::Key k = keys[uniform(0, 2)];
            log("dock", QString("%1 on %2").arg(QKeySequence(k).toString(), name));
            view->setFocus(Qt::TabFocusReason);
            QTest::keyClick(view, k);
        }
    }

    // --- dialogs ------------------------------------------------------------------------------
    //! Every 100 ms: a dialog that opened is closed (file dialogs always rejected; the colour
    //! and number dialogs sometimes accepted), a progress dialog of a long edit is cancelled
    //! now and then (else after a minute), a popup is closed.
    void watch_modals() {
        if (QWidget* popup = QApplication::activePopupWidget()) {
            log("dialog", QString("close popup %1").arg(popup->metaObject()->className()));
            popup->close();
        }
        QWidget* m = QApplication::activeModalWidget();
        if (!m) {
            modal_ = nullptr;
            return;
        }
        const qint64 now = now_ms();
        if (m != modal_) {
            modal_ = m;
            modal_since_ = now;
            modal_ticks_ = 0;
            const bool early = !ending_ && std::bernoulli_distribution(0.35)(dialog_rng_);
            cancel_after_ms_ = early ? std::uniform_int_distribution<int>(300, 3000)(dialog_rng_) : 60000;
        }
        ++modal_ticks_;
        const qint64 open_ms = now - modal_since_;
        if (auto* progress = qobject_cast<QProgressDialog*>(m)) {
            if (open_ms > cancel_after_ms_ && !progress->wasCanceled()) {
                log("progress-cancel", QString("\"%1\" after %2 ms").arg(progress->labelText()).arg(open_ms));
                progress->cancel();
            }
            return;
        }
        if (open_ms < 200) return;  // let it show and lay itself out first
        if (open_ms > 20000) {
            const QString what = QString("the dialog %1 \"%2\" could not be closed in 20 s")
                                     .arg(m->metaObject()->className(), m->windowTitle());
            dump_failure(qPrintable(what));
            std::abort();
        }
        const QString title = QString("%1 \"%2\"").arg(m->metaObject()->className(), m->windowTitle());
        const bool accept = !ending_ && std::bernoulli_distribution(0.3)(dialog_rng_);
        if (auto* files = qobject_cast<QFileDialog*>(m)) {
            log("dialog", "reject " + title);
            files->reject();
        } else if (auto* colours = qobject_cast<QColorDialog*>(m); colours && accept) {
            const QColor c(std::uniform_int_distribution<int>(0, 255)(dialog_rng_),
                           std::uniform_int_distribution<int>(0, 255)(dialog_rng_),
                           std::uniform_int_distribution<int>(0, 255)(dialog_rng_));
            log("dialog", QString("accept %1 with %2").arg(title, c.name()));
            colours->setCurrentColor(c);
            colours->accept();
        } else if (auto* input = qobject_cast<QInputDialog*>(m); input && accept) {
            log("dialog", QString("accept %1 with %2").arg(title, input->textValue()));
            input->accept();
        } else if (qobject_cast<QMessageBox*>(m) && modal_ticks_ < 20) {
            if (modal_ticks_ % 5 == 3) {  // Esc: the message box's escape button (Cancel)
                log("dialog", "Esc on " + title);
                QTest::keyClick(m, Qt::Key_Escape);
            }
        } else if (auto* dialog = qobject_cast<QDialog*>(m)) {
            log("dialog", "reject " + title);
            dialog->reject();
        } else {
            log("dialog", "close " + title);
            m->close();
        }
    }

    MainWindow& w_;
    std::mt19937_64 rng_;
    std::mt19937_64 dialog_rng_;  //!< the watcher's draws: they depend on timing, the actions' not
    qint64 start_ms_;
    qint64 hang_ms_;
    bool slow_snapshot_done_ = false;
    std::size_t max_faces_ = 600000;
    bool verbose_ = false;
    std::ofstream log_;
    QStringList skip_;  //!< EASYTOY_MONKEY_SKIP
    int snapshot_at_ = 0;
    QString snapshot_;
    QObject context_;
    QTimer watcher_;
    QWidget* modal_ = nullptr;
    qint64 modal_since_ = 0;
    int modal_ticks_ = 0;
    int cancel_after_ms_ = 60000;
    bool ending_ = false;
    std::map<std::string, int> counts_;
    int actions_ = 0;
    int crossing_warnings_ = 0;
    int errors_ = 0;
    std::size_t max_faces_seen_ = 0, max_objects_seen_ = 0;
};

}  // namespace

class MonkeyTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QVERIFY(gui_test::isolate_settings(settings_dir_)); }

    void monkey_on_the_teddy() {
        QVERIFY(work_dir_.isValid());
        const std::uint64_t seed = std::uint64_t(env_int("EASYTOY_MONKEY_SEED", 1));
        const long long seconds = env_int("EASYTOY_MONKEY_SECONDS", 20);
#if defined(__SANITIZE_ADDRESS__)
        const qint64 hang_default = 25000;
#else
        const qint64 hang_default = 5000;
#endif
        const qint64 hang_ms = env_int("EASYTOY_MONKEY_HANG_MS", hang_default);
        const QByteArray skip = qgetenv("EASYTOY_MONKEY_SKIP");
        std::snprintf(g_replay, sizeof g_replay, "replay: EASYTOY_MONKEY_SEED=%llu EASYTOY_MONKEY_SECONDS=%lld%s%s",
                      static_cast<unsigned long long>(seed), seconds, skip.isEmpty() ? "" : " EASYTOY_MONKEY_SKIP=",
                      skip.constData());
        std::printf("monkey: seed %llu, %lld s, watchdog %.1f s (%s)\n", static_cast<unsigned long long>(seed),
                    seconds, double(hang_ms) / 1000, g_replay);
        std::fflush(stdout);

        // The teddy, as a project file in the temporary folder (Save writes there).
        QString project = QString::fromLocal8Bit(qgetenv("EASYTOY_MONKEY_PROJECT"));
        if (project.isEmpty()) {
            const qint64 t0 = now_ms();
            try {
                project = make_teddy(work_dir_.path());
            } catch (const std::exception& e) {
                QFAIL(qPrintable(QString("the sample teddy could not be made: %1").arg(e.what())));
            }
            std::printf("monkey: made the teddy in %.1f s\n", double(now_ms() - t0) / 1000);
        } else {
            const QString copy = work_dir_.path() + "/" + QFileInfo(project).fileName();
            QVERIFY(QFile::copy(project, copy));
            QFile(copy).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
            project = copy;
        }

        MainWindow w;
        QVERIFY(gui_test::show_window(w, 1500, 940));
        w.activateWindow();
        (void)QTest::qWaitForWindowActive(&w, 3000);
        QVERIFY(w.open_project(project));
        Document& doc = w.editor().doc();
        QVERIFY(!doc.objects().empty());
        QVERIFY(!doc.can_undo());
        const DocPrint opened = print_of(doc);
        for (const SceneObject& o : doc.objects()) {
            const MeshReport r = validate(o.world_mesh());
            QVERIFY2(r.ok, qPrintable(QString::fromStdString("the teddy's " + o.id + " is invalid as opened: " + r.to_json().dump())));
        }
        w.viewport().fit_all();
        QTest::qWait(300);
        std::printf("monkey: opened %s\n", opened.text().c_str());
        std::fflush(stdout);

        // The watchdog and its heartbeat; crashes print the last actions.
        g_gui_thread = pthread_self();
        install_signal_handlers();
        QTimer heartbeat;
        QObject::connect(&heartbeat, &QTimer::timeout, [] {
            const qint64 now = now_ms();
            g_longest_gap = std::max(g_longest_gap, now - g_heartbeat.load());
            g_heartbeat = now;
        });
        heartbeat.start(100);
        g_heartbeat = now_ms();
        Watchdog watchdog(hang_ms);
        g_watch = true;

        Monkey monkey(w, seed, hang_ms);
        const qint64 end = now_ms() + seconds * 1000;
        while (now_ms() < end) {
            try {
                monkey.act();
            } catch (const std::exception& e) {
                // Out of an event handler: in the window this ends the program.
                const QString what = QString("an exception escaped to the event loop: %1").arg(e.what());
                dump_failure(qPrintable(what));
                QFAIL(qPrintable(what));
            }
            if (!w.isVisible()) {
                dump_failure("the window closed");
                QFAIL("an action closed the window");
            }
        }
        monkey.log("end", "the time is up");

        // Let what runs finish: a dialog still open, the patterns, suggestions and stuffing on
        // their workers, a thickness burst waiting to land.
        monkey.stop_watching_modals_after_end();
        QTest::mouseRelease(&w.viewport(), Qt::LeftButton);
        auto* patterns = w.findChild<PatternPanel*>("patterns_dock");
        QVERIFY(patterns);
        auto background_done = [&] {
            return !QApplication::activeModalWidget() && !w.editor().busy() && !patterns->busy() &&
                   !patterns->suggesting() && !patterns->stuffing();
        };
        const qint64 wait_from = now_ms();
        QTRY_VERIFY_WITH_TIMEOUT(background_done(), 300000);
        std::printf("monkey: background work finished %.1f s after the end\n", double(now_ms() - wait_from) / 1000);

        // Every mesh valid. A surface may cross itself where the window said so ("intersects
        // itself": a deformation the user is told to undo); it must still be a closed manifold.
        g_watch = false;  // the checks are the test's work, not the window's
        const DocPrint final_print = print_of(doc);
        std::printf("monkey: at the end %s\n", final_print.text().c_str());
        int crossing = 0;
        for (const SceneObject& o : doc.objects()) {
            QVERIFY2(o.mesh, o.id.c_str());
            const MeshReport r = validate(o.world_mesh());
            const bool allowed_crossing = r.self_intersections > 0 && monkey.crossing_warnings() > 0 && r.closed &&
                                          r.manifold && r.degenerate_faces == 0 && r.faces > 0;
            crossing += allowed_crossing;
            if (!r.ok && !allowed_crossing) dump_failure("an invalid mesh at the end");
            QVERIFY2(r.ok || allowed_crossing,
                     qPrintable(QString::fromStdString("object " + o.id + " is invalid at the end: " + r.to_json().dump())));
        }
        QVERIFY2(w.viewport().gl_error().isEmpty(), qPrintable(w.viewport().gl_error()));
        g_heartbeat = now_ms();
        g_watch = true;

        // Undo back to the start, with the Undo action as a user would (Ctrl+Z does the same).
        const std::size_t steps = doc.history().undo_count();
        const std::size_t dropped = doc.history().dropped();
        std::size_t undone = 0;
        while (w.action("undo")->isEnabled() && undone < steps + 10) {
            w.action("undo")->trigger();
            ++undone;
            QCoreApplication::processEvents();
        }
        QVERIFY2(!doc.can_undo(), qPrintable(QString("undo stopped with %1 steps left").arg(doc.history().undo_count())));
        QVERIFY2(undone == steps, qPrintable(QString("%1 undo steps for a history of %2").arg(undone).arg(steps)));
        QTRY_VERIFY_WITH_TIMEOUT(background_done(), 300000);
        g_watch = false;
        const DocPrint back = print_of(doc);
        if (dropped > 0) {
            // The history keeps 1 GB and drops its oldest steps beyond (README, "Your work is
            // safe"): the teddy as opened is out of reach then, by design.
            std::printf("monkey: the history dropped its %zu oldest steps (budget); back at %s\n", dropped,
                        back.text().c_str());
        } else {
            if (!(back == opened)) dump_failure("undo did not walk back to the teddy as opened");
            QVERIFY2(back == opened, qPrintable(QString::fromStdString("after undoing everything: " + back.text() +
                                                                       "\nas opened: " + opened.text())));
        }
        for (const SceneObject& o : doc.objects()) {
            const MeshReport r = validate(o.world_mesh());
            QVERIFY2(r.ok, qPrintable(QString::fromStdString("object " + o.id + " is invalid after undo: " + r.to_json().dump())));
        }

        std::printf("monkey: %d actions in %lld s (seed %llu); %zu undo steps walked back; %d errors reported, %d "
                    "self-intersection warnings, %d crossing objects at the end; at most %zu objects and %zu "
                    "triangles\n",
                    monkey.actions(), seconds, static_cast<unsigned long long>(seed), undone, monkey.errors(),
                    monkey.crossing_warnings(), crossing, monkey.max_objects_seen(), monkey.max_faces_seen());
        std::printf("monkey: the longest the GUI thread went without an event: %.1f s (limit %.1f s), in %s\n",
                    double(watchdog.longest_stall_ms()) / 1000, double(hang_ms) / 1000,
                    watchdog.longest_stall_action().c_str());
        std::printf("monkey: actions by kind:");
        for (const auto& [kind, n] : monkey.counts()) std::printf(" %s %d,", kind.c_str(), n);
        std::printf("\n");
        std::fflush(stdout);
    }

private:
    QTemporaryDir settings_dir_;
    QTemporaryDir work_dir_;
};

int main(int argc, char** argv) {
    // Autosave stays in a temporary folder when the caller (ctest sets it) does not say where.
    QTemporaryDir recovery;
    if (qEnvironmentVariableIsEmpty("EASYTOY_RECOVERY_DIR")) qputenv("EASYTOY_RECOVERY_DIR", recovery.path().toLocal8Bit());
    // QtTest stops a test function after 5 minutes: the monkey plays longer in ./test --bench.
    if (qEnvironmentVariableIsEmpty("QTEST_FUNCTION_TIMEOUT"))
        qputenv("QTEST_FUNCTION_TIMEOUT", QByteArray::number((env_int("EASYTOY_MONKEY_SECONDS", 20) + 1200) * 1000));
    // Qt's own dialogs, never the platform's: the watcher must see every one to close it.
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    easytoy_set_surface_format();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("EasyToyTest");
    QApplication::setApplicationName("EasyToyGuiTest");
    MonkeyTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "monkey_test.moc"
