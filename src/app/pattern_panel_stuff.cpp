// The Patterns dock's stuffed-toy preview (issue 11): sews and stuffs the pieces on a worker
// thread (a rough toy first, then the full one), shows the result on the model coloured by its
// distance from the design with the worst place ringed, and stuffs again when the edits pause.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>

#include <algorithm>

#include "app/background_job.h"
#include "app/color_legend.h"
#include "app/editor.h"
#include "app/pattern_panel.h"
#include "app/viewport.h"
#include "core/doc/pattern_overlay.h"
#include "core/util/errors.h"
#include "core/util/progress.h"

namespace easytoy {

void PatternPanel::stuff() {
    if (stuffing_->running()) {  // running: this click cancels
        stuffing_->cancel();
        restuff_ = false;
        restuff_timer_->stop();
        return;
    }
    start_stuffing();
}

void PatternPanel::request_restuff() {
    if (!stuffed_ || !show_stuffed_->isChecked()) return;
    restuff_ = true;
    stuffing_->cancel();  // out of date already
    if (!stuffed_stale_) {
        stuffed_stale_ = true;
        // Hidden at once, the design shown, until the new one arrives: an out-of-date stuffed toy
        // drawn in place of the design made an undo look as if it had lost the eyes.
        show_stuffed(true);
    }
    status_->setText(tr("The stuffed toy is out of date: hidden until it is stuffed again, when the edits pause…"));
    restuff_timer_->start();
}

void PatternPanel::restuff_when_ready() {
    if (!restuff_) return;
    // The pieces first (their build is debounced too), and the cancelled run must have returned.
    if (busy() || stuffing_->running()) {
        restuff_timer_->start();
        return;
    }
    restuff_ = false;
    if (!set_) {
        status_->setText(tr("The stuffed toy is out of date: the seams make no pieces now"));
        return;
    }
    start_stuffing();
}

void PatternPanel::start_stuffing() {
    if (!set_) {
        editor_.report_error(tr("There are no pattern pieces to stuff yet: draw seams first"));
        return;
    }
    auto set = set_;
    const std::string fabric = fabric_->currentText().toStdString();
    const double firmness = firmness_->value() / 100.0;
    stuff_->setText(tr("Cancel"));
    status_->setText(tr("Stuffing…"));
    rough_ = std::make_shared<RoughPreview>();
    auto rough = rough_;
    // A rough toy first (about 400 triangles an object, shown while the rest is solved), then the
    // preview's own resolution; the progress is 0-10 % for the first, 10-100 % for the second.
    stuffing_->start([set, fabric, firmness, rough](const Progress& progress) {
        double best = 0;
        auto stage = [&progress, &best](double from, double to) {
            return [&progress, &best, from, to](double f) {
                // Shown as the most reached so far: a solve's own estimate can dip when the line
                // search backs off, and a bar that goes back reads as lost work.
                best = std::max(best, from + (to - from) * f);
                return progress(best);
            };
        };
        auto first = std::make_shared<StuffedPreview>(build_preview(*set, fabric, firmness, stage(0, 0.1), kRoughPreviewTriangles));
        {
            const std::lock_guard<std::mutex> lock(rough->mutex);
            rough->preview = std::move(first);
        }
        return std::make_shared<StuffedPreview>(build_preview(*set, fabric, firmness, stage(0.1, 1)));
    });
}

void PatternPanel::show_stuffing_progress() {
    std::shared_ptr<StuffedPreview> first;
    if (rough_) {
        const std::lock_guard<std::mutex> lock(rough_->mutex);
        if (rough_->preview && !rough_->shown) first = rough_->preview, rough_->shown = true;
    }
    if (first && !restuff_) present(std::move(first));
    if (rough_ && rough_->shown && !restuff_)
        status_->setText(tr("A rough stuffed toy is shown; refining… %1 %").arg(stuffing_->percent()));
    else
        status_->setText(tr("Stuffing… %1 %").arg(stuffing_->percent()));
}

void PatternPanel::present(std::shared_ptr<StuffedPreview> preview) {
    stuffed_ = std::move(preview);
    // The stuffed shapes as meshes in each object's frame, coloured by the distance per face.
    stuffed_meshes_.clear();
    stuffed_colors_.clear();
    QString summary;
    for (const ObjectPreview& pv : stuffed_->objects) {
        TriangleSoup soup;
        soup.vertices = pv.result.positions;
        soup.triangles = pv.shell.triangles;
        try {
            stuffed_meshes_[pv.object] = std::make_shared<const Mesh>(Mesh::from_soup(soup));
        } catch (const Error&) {
            continue;
        }
        auto [lo, hi] = stuffed_meshes_[pv.object]->bounds();
        const double scale = std::max(1e-9, 0.1 * norm(hi - lo));
        std::vector<Color>& c = stuffed_colors_[pv.object];
        for (const auto& t : pv.shell.triangles) {
            const double d = (pv.result.deviation.vertex_mm[t[0]] + pv.result.deviation.vertex_mm[t[1]] +
                              pv.result.deviation.vertex_mm[t[2]]) / 3;
            const QColor q = heat_color(d, scale / 2);
            c.push_back(Color{std::uint8_t(q.red()), std::uint8_t(q.green()), std::uint8_t(q.blue())});
        }
        summary += tr("%1: %2 mm off at most, volume %3 %%4; %5 (the place is ringed). ")
                       .arg(QString::fromStdString(pv.object))
                       .arg(pv.result.deviation.hausdorff_mm, 0, 'f', 1)
                       .arg(pv.result.deviation.volume_ratio * 100, 0, 'f', 0)
                       .arg(pv.result.converged ? QString() : " (" + QString::fromStdString(convergence_note(pv.result)) + ")")
                       .arg(QString::fromStdString(deviation_suggestion(pv)));
    }
    status_->setText(summary);
    stuffed_stale_ = restuff_;
    if (restuff_) return;  // a newer edit is waiting: its run follows
    show_stuffed_->setEnabled(true);
    if (show_stuffed_->isChecked()) show_stuffed(true);
    else show_stuffed_->setChecked(true);
}

void PatternPanel::show_worst_marker() {
    // A ring around the largest deviation of each object, on the stuffed toy, facing out.
    std::vector<std::vector<Vec3>> rings;
    for (const ObjectPreview& pv : stuffed_->objects)
        if (std::vector<Vec3> ring = deviation_ring(pv); !ring.empty()) rings.push_back(std::move(ring));
    viewport_.set_highlight(std::move(rings), true);  // dashed where the place is on the far side
}

void PatternPanel::show_stuffed(bool on) {
    showing_stuffed_ = on && stuffed_ && !stuffed_stale_;
    if (showing_stuffed_) {
        viewport_.set_preview_meshes(stuffed_meshes_);
        // Short labels: three under a 150-pixel bar ("5 % of its size" ran into "10 % or more").
        viewport_.set_face_colors(stuffed_colors_, ColorLegend{tr("Stuffed toy: distance from the design, of its size"),
                                                               tr("on it"), tr("5 %"), tr("10 %+")});
        show_worst_marker();
    } else {
        viewport_.set_highlight({});
        viewport_.set_preview_meshes({});
        show_strain_on_model();
    }
}

}  // namespace easytoy
