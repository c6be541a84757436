// Cancelling long operations on a large object (issue #10: "a 500k-triangle object stays
// workable: every operation either finishes or shows progress and can be cancelled"). Shared by
// tests/core/cancel_test.cpp (≈330k triangles, cancels) and bench/cancel_bench.cpp (≈500k, full
// runs and the largest gap between two progress calls).
#pragma once
#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy::test {

using Clock = std::chrono::steady_clock;

//! A closed sphere of radius `r` about `center` with about `faces` triangles: a latitude-longitude
//! grid (rows × 2·rows quads, fans at the poles) whose cells are near-square at the equator.
inline Mesh uv_sphere(std::size_t faces, double r, Vec3 center = {}) {
    const int rows = std::max(4, static_cast<int>(std::lround(std::sqrt(static_cast<double>(faces) / 4.0))));
    const int cols = 2 * rows;
    TriangleSoup s;
    s.vertices.push_back(center + Vec3{0, r, 0});
    for (int i = 1; i < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            const double th = std::numbers::pi * i / rows, ph = 2 * std::numbers::pi * j / cols;
            s.vertices.push_back(center + r * Vec3{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)});
        }
    s.vertices.push_back(center + Vec3{0, -r, 0});
    const auto south = static_cast<std::uint32_t>(s.vertices.size() - 1);
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * cols + (j + cols) % cols); };
    for (int j = 0; j < cols; ++j) {
        s.triangles.push_back({0, at(1, j + 1), at(1, j)});
        s.triangles.push_back({south, at(rows - 1, j), at(rows - 1, j + 1)});
    }
    for (int i = 1; i + 1 < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            s.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
            s.triangles.push_back({at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
        }
    return Mesh::from_soup(s);
}

//! Two overlapping spheres of `faces` triangles each, radius 50 mm: "big" at the origin and
//! "other" about 60 mm to its right (for merge), in the front view (u = x, v = y). The offset is
//! off the grid on purpose: the same latitude-longitude grid shifted by whole cells meets itself
//! in edges and vertices that coincide, which merge refuses as a tangential meeting.
inline void big_scene(Document& doc, std::size_t faces) {
    SceneObject big;
    big.id = "big";
    big.mesh = std::make_shared<const Mesh>(uv_sphere(faces, 50));
    doc.insert_object(std::move(big), 0);
    SceneObject other;
    other.id = "other";
    other.mesh = std::make_shared<const Mesh>(uv_sphere(faces, 50, {60.3, 1.7, 2.9}));
    doc.insert_object(std::move(other), 1);
}

//! The long steps of the recipe language on "big" (and "other" for merge).
inline std::vector<nlohmann::json> long_steps() {
    using nlohmann::json;
    json circle = json::array();
    for (int i = 0; i < 24; ++i)
        circle.push_back({-15 + 20 * std::cos(2 * std::numbers::pi * i / 24), 20 * std::sin(2 * std::numbers::pi * i / 24)});
    return {
        {{"op", "smooth"}, {"object", "big"}, {"iterations", 100}},
        {{"op", "refine"}, {"object", "big"}},
        {{"op", "simplify"}, {"object", "big"}, {"ratio", 0.1}},
        {{"op", "merge"}, {"stroke", {{-20, 0}, {90, 0}}}},
        {{"op", "cut"}, {"object", "big"}, {"stroke", {{-80, 5}, {80, 5}}}, {"keep", "both"}},
        {{"op", "symmetrize"}, {"object", "big"}, {"line", {{-10, -80}, {-10, 80}}}, {"keep", {-30, 0}}},
        {{"op", "deform_disk"}, {"center", {-25, 0}}, {"radius", 25}, {"drag", {5, 0}}},
        {{"op", "deform_articulate"}, {"joint", {-20, 0}}, {"bone_end", {-45, 0}}, {"to", {-45, 10}}},
        {{"op", "paint_curve"}, {"object", "big"}, {"points", {{-40, 0}, {-25, 12}, {-10, -12}, {0, 0}}}, {"color", "#aa2020"}},
        {{"op", "fill"}, {"object", "big"}, {"region", circle}, {"color", "#2020aa"}},
        {{"op", "seam"}, {"object", "big"}, {"points", {{-45, -20}, {-25, 0}, {-5, 20}}}},
        {{"op", "seam"}, {"outline", "big"}},
    };
}

//! CPU time of the calling thread (s). The machine the tests run on is shared and often loaded
//! several times over, so wall-clock time says little about how often an operation polls; the
//! thread's CPU time is the work done between two polls, which is what an idle machine's wall
//! clock would show.
inline double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

//! A progress callback standing for a user who presses Cancel once the operation has worked
//! `cancel_after` seconds (of the thread's CPU time): the first call after that returns false.
//! It records how often it was called and the longest gap between two calls (CPU seconds).
struct CancelProbe {
    Clock::time_point start = Clock::now();
    double start_cpu = thread_cpu_seconds();
    double cancel_after = 0.02;  //!< CPU seconds; < 0: never cancel
    double last_cpu = start_cpu;
    double longest_gap = 0;      //!< CPU seconds between two calls (or the start and the first)
    int calls = 0;
    bool cancelled = false;
    double last_fraction = -1;                 //!< the fraction of the latest call (-1: none yet)
    double gap_from = -1, gap_to = -1;         //!< the fractions either side of the longest gap

    void restart() {
        start = Clock::now();
        start_cpu = last_cpu = thread_cpu_seconds();
    }
    double requested_cpu() const { return start_cpu + std::max(0.0, cancel_after); }
    bool operator()(double f) {
        const double now = thread_cpu_seconds();
        if (now - last_cpu > longest_gap) {
            longest_gap = now - last_cpu;
            gap_from = last_fraction;
            gap_to = f;
        }
        last_cpu = now;
        last_fraction = f;
        ++calls;
        if (cancel_after >= 0 && now >= requested_cpu()) cancelled = true;
        return !cancelled;
    }
    std::function<bool(double)> callback() {
        return [this](double f) { return (*this)(f); };
    }
};

//! What a cancelled step must leave as it was: the objects (ids, meshes by address, paint layers
//! and seams), the history and the pattern settings.
inline std::string scene_state(const Document& doc) {
    std::string s;
    for (const SceneObject& o : doc.objects())
        s += o.id + "@" + std::to_string(reinterpret_cast<std::uintptr_t>(o.mesh.get())) + "/" +
             std::to_string(o.paint.size()) + "/" + std::to_string(o.seams.size()) + ";";
    s += "history " + std::to_string(doc.history().done().size());
    s += " allowance " + std::to_string(doc.pattern_settings().seam_allowance_mm);
    return s;
}

}  // namespace easytoy::test
