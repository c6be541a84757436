// Autosave and crash recovery (issue #10): after each edit, at most one write every few seconds,
// the design goes to a recovery file (core/doc/recovery.h); a clean exit or a save removes it;
// the next start after a crash or kill offers it back.
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include "app/background_job.h"
#include "app/editor.h"
#include "app/main_window.h"
#include "core/doc/project_file.h"
#include "core/doc/recovery.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {
constexpr int kAutosaveIntervalMs = 3000;  //!< at most one recovery write this often
}

QString MainWindow::recovery_dir() {
    const QByteArray env = qgetenv("EASYTOY_RECOVERY_DIR");
    if (!env.isEmpty()) return QString::fromLocal8Bit(env);
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
}

void MainWindow::start_autosave() {
    try {
        recovery_ = std::make_unique<RecoveryWriter>(recovery_dir().toStdString());
    } catch (const Error& e) {
        // The program still works; the user is told that there is no safety net.
        statusBar()->showMessage(tr("Autosave is off: %1").arg(QString::fromStdString(e.what())), 15000);
        return;
    }
    autosave_timer_ = new QTimer(this);
    autosave_timer_->setSingleShot(true);
    connect(autosave_timer_, &QTimer::timeout, this, &MainWindow::write_autosave);
    autosave_job_ = std::make_unique<BackgroundJob<QString>>(this, 50);
    autosave_job_->on_done = [this](const QString& error) { autosave_finished(error); };
    connect(editor_, &Editor::changed, this, [this](const ChangeEvent& e) {
        if (e.kind == ChangeKind::History || e.kind == ChangeKind::Reset) schedule_autosave();
    });
}

void MainWindow::schedule_autosave() {
    if (!recovery_) return;
    if (!editor_->doc().modified()) {
        // Saved, or undone back to the saved state: nothing would be lost.
        autosave_timer_->stop();
        recovery_->discard();
        return;
    }
    if (autosave_timer_->isActive()) return;  // a write is already due
    const qint64 since = QDateTime::currentMSecsSinceEpoch() - last_autosave_ms_;
    // The first edit after a quiet spell is written at once (a crash loses at most that edit);
    // a burst of edits is written at most every kAutosaveIntervalMs.
    const qint64 wait = last_autosave_ms_ < 0 ? 0 : std::max<qint64>(0, kAutosaveIntervalMs - since);
    autosave_timer_->start(static_cast<int>(wait));
}

void MainWindow::write_autosave() {
    if (!recovery_ || !editor_->doc().modified()) return;
    if (autosave_job_->running()) {
        autosave_again_ = true;  // written when the current write is done
        return;
    }
    // The snapshot shares the meshes (they are never edited in place), so taking it is cheap and
    // the compression and fsync of a big design happen on a worker thread: no pause in the window.
    // The error, if any, comes back as the job's value (a write is not cancelled).
    autosave_job_->start([this, snapshot = snapshot_of(editor_->doc()), generation = recovery_->generation(),
                          path = path_.toStdString()](const Progress&) {
        QString error;
        try {
            recovery_->write(snapshot, path, generation);
        } catch (const Error& e) {
            error = QString::fromStdString(e.what());
        }
        return error;
    });
}

void MainWindow::autosave_finished(const QString& error) {
    last_autosave_ms_ = QDateTime::currentMSecsSinceEpoch();  // a failure is retried after the interval
    if (!error.isEmpty()) statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 15000);
    if (autosave_again_) {
        autosave_again_ = false;
        schedule_autosave();
    }
}

bool MainWindow::offer_recovery() {
    for (const RecoveryInfo& info : find_orphaned_recoveries(recovery_dir().toStdString())) {
        const QString name = info.original_path.empty() ? tr("an unsaved design")
                                                        : QFileInfo(QString::fromStdString(info.original_path)).fileName();
        const QString when = QDateTime::fromSecsSinceEpoch(info.written_at).toString("yyyy-MM-dd HH:mm:ss");
        QMessageBox box(QMessageBox::Question, tr("Recover your work?"),
                        tr("EasyToy did not close properly while you were working on %1.\n"
                           "A copy from %2 (%3 objects) was kept. Recover it?")
                            .arg(name, when)
                            .arg(info.objects),
                        QMessageBox::NoButton, this);
        QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
        box.addButton(tr("Not now"), QMessageBox::RejectRole);
        box.setDefaultButton(recover);
        box.exec();
        if (box.clickedButton() == discard) {
            discard_recovery(info);
            continue;
        }
        if (box.clickedButton() != recover) continue;  // kept for the next start
        try {
            load_recovery(editor_->doc(), info);
        } catch (const Error& e) {
            show_error(tr("The recovery file could not be read: %1").arg(QString::fromStdString(e.what())));
            continue;
        }
        path_ = QString::fromStdString(info.original_path);
        // Written again under this program's name before the old copy goes, so it is never lost.
        try {
            if (recovery_) recovery_->write(editor_->doc(), path_.toStdString());
        } catch (const Error&) {
        }
        if (recovery_ && recovery_->has_file()) discard_recovery(info);
        update_title();
        statusBar()->showMessage(tr("Recovered %1 from %2: save it to keep it").arg(name, when), 10000);
        return true;
    }
    return false;
}

}  // namespace easytoy
