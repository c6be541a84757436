// src/app/background_job.h — one long computation on a worker thread, watched from the GUI
// thread: the future, its cancel flag, its progress and the timer that polls it, once for every
// worker of the window (the pattern build, the stuffed preview and Suggest seams in the Patterns
// dock, the autosave write).
//
// Contract:
// - start(work) runs work(progress) on a new thread. `progress(f)` records f (0..1) as percent()
//   and returns false once cancel() was called; the work then throws OperationCancelled (the core
//   operations do when their progress returns false).
// - Every `poll_ms` the GUI thread polls the job: while it runs, `on_progress` is called (the
//   panel's "Stuffing… 40 %"); when it has returned, `on_finished` (whatever the outcome), then
//   exactly one of `on_done` (its value), `on_cancelled` (it threw OperationCancelled) or
//   `on_failed` (any other std::exception) is called, on the GUI thread, after running() turned
//   false (so a handler may start the next job). A handler left empty is skipped.
// - start() while a job runs cancels that job and discards its result (no handler sees it; it is
//   still waited for before the BackgroundJob goes). The window's callers do not rely on it: they
//   wait for a cancelled job to return before starting the next one, as one job at a time keeps a
//   core free.
// - The destructor cancels the running job and waits for it (and for discarded ones); no handler
//   is called from it.
// Cost: a 0-delay check of the future per tick, from start() until the result is delivered.
#pragma once
#include <QObject>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/util/progress.h"

namespace easytoy {

template <class T>
class BackgroundJob {
public:
    //! `owner` parents the poll timer (it must live on the GUI thread, and outlive no handler).
    BackgroundJob(QObject* owner, int poll_ms) : timer_(new QTimer(owner)) {
        timer_->setInterval(poll_ms);
        QObject::connect(timer_, &QTimer::timeout, timer_, [this] { poll(); });
    }
    ~BackgroundJob() {
        cancel();
        timer_->stop();
        if (future_.valid()) future_.wait();
        for (auto& f : discarded_) f.wait();
    }
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;

    std::function<void()> on_progress;
    std::function<void()> on_finished;
    std::function<void(T)> on_done;
    std::function<void()> on_cancelled;
    std::function<void(const std::exception&)> on_failed;

    void start(std::function<T(const Progress& progress)> work) {
        if (future_.valid()) {
            state_->cancel = true;
            discarded_.push_back(std::move(future_));
        }
        state_ = std::make_shared<State>();
        future_ = std::async(std::launch::async, [work = std::move(work), state = state_] {
            return work([state](double f) {
                state->percent = int(100 * f);
                return !state->cancel;
            });
        });
        timer_->start();
    }
    //! True from start() until the result is handed to a handler.
    bool running() const { return future_.valid(); }
    //! Asks the running job to stop (its progress returns false from now on); nothing when none runs.
    void cancel() {
        if (state_) state_->cancel = true;
    }
    //! The running (or last) job's progress as last reported, 0..100.
    int percent() const { return state_ ? state_->percent.load() : 0; }

private:
    struct State {
        std::atomic<bool> cancel{false};
        std::atomic<int> percent{0};
    };
    template <class F>
    static bool ready(const F& f) {
        return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    }
    void poll() {
        std::erase_if(discarded_, [](const std::future<T>& f) { return ready(f); });
        if (!future_.valid() || !ready(future_)) {
            if (future_.valid()) {
                if (on_progress) on_progress();
            } else if (discarded_.empty()) {
                timer_->stop();
            }
            return;
        }
        std::future<T> done = std::move(future_);  // running() is false from here on
        if (discarded_.empty()) timer_->stop();
        std::optional<T> value;
        bool cancelled = false;
        std::exception_ptr error;
        try {
            value.emplace(done.get());
        } catch (const OperationCancelled&) {
            cancelled = true;
        } catch (const std::exception&) {
            error = std::current_exception();
        }
        // The handlers run outside the try: what they throw is theirs, not the job's.
        if (on_finished) on_finished();
        if (value) {
            if (on_done) on_done(std::move(*value));
        } else if (cancelled) {
            if (on_cancelled) on_cancelled();
        } else if (on_failed) {
            try {
                std::rethrow_exception(error);
            } catch (const std::exception& e) {
                on_failed(e);
            }
        }
    }

    QTimer* timer_;
    std::shared_ptr<State> state_;
    std::future<T> future_;
    std::vector<std::future<T>> discarded_;
};

}  // namespace easytoy
