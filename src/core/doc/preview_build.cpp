#include "core/doc/preview_build.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <exception>
#include <mutex>
#include <cstdio>
#include <map>

#include "core/mesh/io.h"
#include "core/pattern/sim_mesh.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

SewnShell sewn_shell(const ObjectPattern& op) {
    const Mesh& m = op.cut.mesh;
    SewnShell shell;
    shell.positions.reserve(m.num_vertices());
    for (VertexId v : m.surface().vertices()) shell.positions.push_back(m.position(v));
    // Each cut face's triangle in its patch, by the patch's source_face.
    std::vector<std::pair<int, int>> where(m.num_faces(), {-1, -1});
    for (std::size_t p = 0; p < op.cut.patches.size(); ++p) {
        const Patch& pa = op.cut.patches[p];
        for (std::size_t t = 0; t < pa.source_face.size(); ++t)
            if (pa.source_face[t] < where.size()) where[pa.source_face[t]] = {int(p), int(t)};
    }
    for (FaceId f : m.surface().faces()) {
        const auto c = m.corners(f);
        const std::array<std::uint32_t, 3> tri{std::uint32_t(c[0].idx()), std::uint32_t(c[1].idx()), std::uint32_t(c[2].idx())};
        const auto [p, t] = where[f.idx()];
        if (p < 0) throw TopologyError("the patterns of \"" + op.object + "\" do not cover every face of its surface");
        const Patch& pa = op.cut.patches[std::size_t(p)];
        const FlatPatch& fl = op.flats[std::size_t(p)];
        const auto& pt = pa.triangles[std::size_t(t)];
        std::array<Vec2, 3> rest{};
        // Corner k of the cut face is the patch corner with the same source vertex.
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                if (pa.source_vertex[pt[std::size_t(j)]] == tri[std::size_t(k)]) rest[std::size_t(k)] = fl.uv[pt[std::size_t(j)]];
        shell.triangles.push_back(tri);
        shell.rest.push_back(usable_rest({shell.positions[tri[0]], shell.positions[tri[1]], shell.positions[tri[2]]}, rest));
    }
    return shell;
}

namespace {

// One object's pieces sewn for the simulation: the preview's own mesh at about `triangles`; a
// piece whose outline cannot be resampled (it crosses itself) leaves the object on the pattern's
// triangles.
ObjectPreview sewn_object(const ObjectPattern& op, double triangles) {
    ObjectPreview pv;
    pv.object = op.object;
    pv.transform = op.transform;
    try {
        // The rough preview coarsens the outlines of folded pieces too (sim_mesh.h). The full
        // one does where their full outlines make more than twice the triangles asked for: the
        // corpus elephant's folded piece made 6,792 instead of 3,224, 103 Newton iterations
        // instead of 35, 5.6 s instead of under 2; the bunny's, 3,678 instead of 3,028, converges
        // in 24 iterations against 74 coarse (docs/performance.md).
        const double edge = sim_edge_for(fabric_area_mm2(op.cut.patches), triangles);
        const bool rough = triangles <= kRoughPreviewTriangles;
        pv.shell = sim_mesh(op.cut.patches, op.flats, {.edge_mm = edge, .coarse_folded_outlines = rough});
        if (!rough && static_cast<double>(pv.shell.triangles.size()) > 2 * triangles) {
            SewnShell coarse = sim_mesh(op.cut.patches, op.flats, {.edge_mm = edge, .coarse_folded_outlines = true});
            if (coarse.triangles.size() < pv.shell.triangles.size()) pv.shell = std::move(coarse);
        }
    } catch (const InvalidInput& e) {
        pv.shell = sewn_shell(op);
        pv.mesh_note = std::string("simulated on the pattern's own triangles (slower): ") + e.what();
    }
    return pv;
}

}  // namespace

StuffedPreview build_preview(const PatternSet& patterns, const std::string& fabric, double firmness,
                             const Progress& progress, double triangles, LinearSolver solver) {
    if (!(firmness >= 0 && firmness <= 1)) throw InvalidInput("field \"firmness\" must be from 0 (slack) to 1 (firm)");
    StuffedPreview out;
    out.fabric = fabric;
    out.firmness = firmness;
    SimulateOptions options;
    options.fabric = fabric_preset(parse_fabric_preset(fabric));
    options.pressure = stuffing_pressure(firmness);
    options.solver = solver;
    // The objects are sewn and stuffed independently, on as many cores as there are (two here):
    // the sample teddy's body on one while its muzzle and ears go on the other. Each object's
    // result is the same as alone (nothing is shared), so a replay is too. Progress is the mean
    // of the objects' own fractions, reported under a lock and never going back; the first
    // error stops the others (their progress then returns false) and is the one thrown.
    const std::size_t n = patterns.objects.size();
    std::vector<ObjectPreview> previews(n);
    std::vector<double> fraction(n, 0.0);
    std::mutex lock;
    std::exception_ptr error;
    bool stopped = false;
    double reported = 0;
    parallel_for(n, [&](std::size_t i) {
        {
            const std::lock_guard<std::mutex> guard(lock);
            if (stopped) return;
        }
        try {
            ObjectPreview& pv = previews[i];
            pv = sewn_object(patterns.objects[i], triangles);
            SimulateOptions mine = options;
            mine.progress = [&, i](double f) {
                const std::lock_guard<std::mutex> guard(lock);
                if (stopped) return false;
                fraction[i] = f;
                double sum = 0;
                for (double d : fraction) sum += d;
                reported = std::max(reported, sum / double(n));  // a solve's own estimate may dip
                return !progress || progress(reported);
            };
            pv.result = simulate(pv.shell, mine);
        } catch (...) {
            // The first error is the one reported: the others stop (their progress says so).
            const std::lock_guard<std::mutex> guard(lock);
            if (!error) error = std::current_exception();
            stopped = true;
        }
    });
    if (error) std::rethrow_exception(error);
    out.objects = std::move(previews);
    return out;
}

WorldBounds& WorldBounds::add(const std::vector<Vec3>& points, const Affine& transform) {
    for (const Vec3& p : points) {
        const Vec3 w = transform.apply(p);
        lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
        hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
    return *this;
}

std::string place_name(Vec3 point, Vec3 lo, Vec3 hi) {
    // -1 … 1 across the bounds on each axis; the outer thirds get a word.
    auto t = [](double v, double a, double b) { return b > a ? 2 * (v - a) / (b - a) - 1 : 0.0; };
    const double tx = t(point.x, lo.x, hi.x), ty = t(point.y, lo.y, hi.y), tz = t(point.z, lo.z, hi.z);
    std::string s;
    auto add = [&](const char* w) {
        if (!s.empty()) s += ' ';
        s += w;
    };
    if (ty > 1.0 / 3) add("top");
    if (ty < -1.0 / 3) add("bottom");
    if (tz > 1.0 / 3) add("front");
    if (tz < -1.0 / 3) add("back");
    if (tx > 1.0 / 3) add("right");
    if (tx < -1.0 / 3) add("left");
    return s.empty() ? "middle" : s;
}

std::string deviation_suggestion(const ObjectPreview& pv) {
    const Deviation& d = pv.result.deviation;
    // A part that stays slack and flat (well under its design's volume, its fabric nowhere
    // stretched) is not missing a seam: the stuffing cannot bend the fabric round at that size.
    // Bending a lens of radius a costs about 4πD whatever its size, the stuffing's work on it
    // grows like p·a³: the sample teddy's 17 mm felt ears (D = 2 N·mm, 4 kPa) get ~4 N·mm of
    // work against ~25 N·mm of bending, and come out at 3 % of their volume (fleece: 90 %).
    constexpr double kFlatVolume = 0.5, kSlackStrain = 0.01;
    if (d.volume_ratio < kFlatVolume && pv.result.max_strain < kSlackStrain) {
        return "it stays flat, nowhere stretched: this fabric is too stiff to round a part this small; choose a "
               "softer fabric (fleece) or stuff it firmer";
    }
    WorldBounds b;
    b.add(pv.shell.positions, pv.transform);
    const Vec3 c = pv.transform.apply(d.worst_region_centre);
    const double mm = d.worst_vertex < d.vertex_mm.size() ? d.vertex_mm[d.worst_vertex] : 0.0;
    char buf[320];
    std::snprintf(buf, sizeof buf, "the toy %s %.1f mm at the %s: %s", d.worst_bulges_out ? "bulges out" : "sinks in", mm,
                  place_name(c, b.lo, b.hi).c_str(),
                  d.worst_bulges_out ? "add a dart there to take it in" : "add a seam there to hold the hollow");
    return buf;
}

std::string convergence_note(const SimulationResult& r, const SimulateOptions& options) {
    if (r.converged) return {};
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "not converged: %s after %d steps with the forces out of balance by %.2g %% of the stuffing's push "
                  "on a point, where %.2g %% is needed (the shape is close, not final)",
                  r.iterations >= (options.solver == LinearSolver::LocalGlobal ? options.local_global_iterations
                                                                                : options.max_iterations)
                      ? "stopped"
                      : "the solver stalled",
                  r.iterations,
                  100 * r.residual, 100 * options.tolerance);
    return buf;
}

void write_preview_shape(const StuffedPreview& preview, const std::filesystem::path& path) {
    std::vector<Mesh> meshes;
    meshes.reserve(preview.objects.size());
    for (const ObjectPreview& pv : preview.objects) {
        TriangleSoup soup;
        soup.vertices = pv.result.positions;
        soup.triangles = pv.shell.triangles;
        meshes.push_back(Mesh::from_soup(soup));
    }
    std::vector<ExportObject> list;
    for (std::size_t i = 0; i < meshes.size(); ++i)
        list.push_back({preview.objects[i].object, &meshes[i], preview.objects[i].transform, Color{236, 200, 150}});
    write_objects(list, path);
}

nlohmann::json preview_report(const StuffedPreview& preview) {
    nlohmann::json objects = nlohmann::json::array();
    double worst = 0, design_volume = 0, stuffed_volume = 0;
    for (const ObjectPreview& pv : preview.objects) {
        const Deviation& d = pv.result.deviation;
        worst = std::max(worst, d.hausdorff_mm);
        const Vec3 c = pv.transform.apply(d.worst_region_centre);
        objects.push_back({{"object", pv.object},
                           {"hausdorff_mm", d.hausdorff_mm},
                           {"volume_ratio", d.volume_ratio},
                           {"iterations", pv.result.iterations},
                           {"converged", pv.result.converged},
                           {"residual", pv.result.residual},
                           {"max_strain", pv.result.max_strain},
                           {"largest_deviation_at", {c.x, c.y, c.z}},
                           {"suggestion", deviation_suggestion(pv)}});
        // Volumes for the overall ratio: the design's from the shell, the stuffed one by the ratio.
        double v = 0;
        for (const auto& t : pv.shell.triangles) {
            const Vec3 a = pv.shell.positions[t[0]], b = pv.shell.positions[t[1]], e = pv.shell.positions[t[2]];
            v += dot(a, cross(b, e)) / 6;
        }
        design_volume += v;
        stuffed_volume += v * d.volume_ratio;
    }
    return {{"easytoy_preview_report", 1},
            {"fabric", preview.fabric},
            {"firmness", preview.firmness},
            {"hausdorff_mm", worst},
            {"volume_ratio", design_volume > 0 ? stuffed_volume / design_volume : 1.0},
            {"objects", objects}};
}

}  // namespace easytoy
