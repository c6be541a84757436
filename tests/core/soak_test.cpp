// Soak (issue #10): a long random recipe — every op that has landed, plus undo and redo — runs
// without a crash; every intermediate mesh validates; a refused step leaves the scene exactly as
// it was; the undo history stays under its memory budget (oldest steps dropped first).
//
// EASYTOY_SOAK_STEPS sets the length (default 10,000); the seed is fixed so a failure replays.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/document.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;

namespace {

//! What identifies the scene: ids, mesh pointers (meshes are never edited in place), transforms,
//! colours, curves' control points. Equal fingerprints: nothing changed.
std::string fingerprint(const Document& doc) {
    std::string s;
    for (const SceneObject& o : doc.objects()) {
        s += o.id + "@" + std::to_string(reinterpret_cast<std::uintptr_t>(o.mesh.get())) + ":";
        for (double m : o.transform.m) s += std::to_string(m) + ",";
        s += std::to_string(o.transform.t.x) + std::to_string(o.transform.t.y) + std::to_string(o.transform.t.z);
        s += std::to_string(o.base_color.r) + std::to_string(o.base_color.g) + std::to_string(o.base_color.b) + ";";
    }
    for (const SceneCurve& c : doc.curves()) {
        s += c.id + ":";
        for (const Vec2& p : c.curve.control_points()) s += std::to_string(p.x) + "," + std::to_string(p.y) + ";";
    }
    // Paint layers and seams: ids, order, what the user sees of them and their paths' lengths.
    for (const SceneObject& o : doc.objects()) {
        s += o.id + "{";
        for (const PaintLayer& l : o.paint)
            s += l.id + "/" + std::to_string(l.color.r * 65536 + l.color.g * 256 + l.color.b) + "/" +
                 std::to_string(l.width_mm) + (l.visible ? "v" : "h") + std::to_string(l.path.size()) + ",";
        s += "|";
        for (const Seam& sm : o.seams) s += sm.id + "/" + std::to_string(sm.path.size()) + ",";
        s += "}";
    }
    const PatternSettings& ps = doc.pattern_settings();
    s += "patterns:" + std::to_string(ps.seam_allowance_mm) + "," + std::to_string(ps.max_strain);
    return s;
}

//! Every paint and seam anchor lies on a live face of its object's mesh, with barycentric
//! coordinates summing to 1 and finite numbers: what the texture baker and the seam cut rely on.
std::string bad_anchor(const SceneObject& o) {
    const auto& sm = o.mesh->surface();
    const std::size_t slots = sm.number_of_faces() + sm.number_of_removed_faces();
    auto check = [&](const std::vector<SurfaceAnchor>& path, const std::string& what) -> std::string {
        for (std::size_t i = 0; i < path.size(); ++i) {
            const SurfaceAnchor& a = path[i];
            const Vec3 b = a.barycentric;
            if (a.face >= slots || sm.is_removed(FaceId(a.face)))
                return what + " anchor " + std::to_string(i) + " is on face " + std::to_string(a.face) +
                       ", not a face of the mesh";
            if (!std::isfinite(a.point.x + a.point.y + a.point.z) || std::abs(b.x + b.y + b.z - 1) > 1e-6)
                return what + " anchor " + std::to_string(i) + " has bad coordinates";
        }
        return {};
    };
    for (const PaintLayer& l : o.paint)
        if (auto e = check(l.path, "paint layer " + l.id); !e.empty()) return e;
    for (const Seam& s : o.seams)
        if (auto e = check(s.path, "seam " + s.id); !e.empty()) return e;
    return {};
}

//! Resident memory of this process, MB (Linux); 0 if unknown.
double resident_mb() {
    std::ifstream in("/proc/self/statm");
    std::size_t pages = 0, resident = 0;
    if (!(in >> pages >> resident)) return 0;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

//! Where an object's vertex centroid appears on the screen (view-plane mm).
Vec2 screen_center(const Document& doc, const std::string& id) {
    const SceneObject& o = doc.object(id);
    Vec3 c{};
    for (VertexId v : o.mesh->surface().vertices()) c = c + o.mesh->position(v);
    c = (1.0 / static_cast<double>(std::max<std::size_t>(1, o.mesh->surface().number_of_vertices()))) * c;
    return doc.camera().to_view(o.transform.apply(c)) - doc.camera().to_view(doc.camera().target);
}

class RandomRecipe {
public:
    explicit RandomRecipe(unsigned seed) : rng_(seed) {}

    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

    //! A random step for the current scene: mostly sensible, sometimes wrong on purpose (unknown
    //! names, bad sizes) so the refusal paths are soaked too.
    json next(const Document& doc) {
        std::vector<std::string> objects, curves, closed;
        for (const SceneObject& o : doc.objects()) objects.push_back(o.id);
        for (const SceneCurve& c : doc.curves()) {
            curves.push_back(c.id);
            if (c.curve.is_closed()) closed.push_back(c.id);
        }
        auto any_object = [&]() -> std::string {
            if (objects.empty() || pick(40) == 0) return "nobody";
            return objects[pick(static_cast<int>(objects.size()))];
        };
        auto fresh = [&](const char* stem) { return doc.unique_id(std::string(stem) + std::to_string(counter_++)); };
        if (!objects.empty() && objects.size() >= 2 && pick(100) < 15) return surface_step(doc, objects);
        const int kind = pick(100);
        if (kind < 12 || objects.size() < 2) {
            static const char* shapes[] = {"sphere", "cylinder", "cube", "cone"};
            const double size = pick(50) == 0 ? -5 : uniform(10, 40);
            return {{"op", "primitive"}, {"id", fresh("p")}, {"shape", shapes[pick(4)]},
                    {"center", {uniform(-60, 60), uniform(-60, 60), uniform(-20, 20)}},
                    {"size", {size, uniform(10, 40), uniform(10, 40)}}, {"edge_mm", uniform(4, 8)}};
        }
        if (kind < 20) {
            // A blob: 6–9 points on a wobbly circle, or a figure-eight now and then (refused or
            // resolved to its outer boundary).
            const int n = 6 + pick(4);
            const double r = uniform(12, 30), cx = uniform(-50, 50), cy = uniform(-50, 50);
            const bool eight = pick(10) == 0;
            json pts = json::array();
            for (int i = 0; i < n; ++i) {
                const double t = 2 * M_PI * i / n;
                const double w = r * uniform(0.8, 1.2);
                pts.push_back(eight ? json{cx + w * std::sin(t), cy + w * std::sin(2 * t) / 2}
                                    : json{cx + w * std::cos(t), cy + w * std::sin(t)});
            }
            return {{"op", "sketch"}, {"id", fresh("c")}, {"closed", pick(5) != 0}, {"points", pts}};
        }
        if (kind < 28 && !closed.empty())
            return {{"op", "inflate"}, {"id", fresh("b")}, {"curve", closed[pick(static_cast<int>(closed.size()))]},
                    {"thickness", uniform(0.4, 1.2)}, {"edge_mm", uniform(3, 6)}};
        if (kind < 34 && !curves.empty()) {
            const std::string c = curves[pick(static_cast<int>(curves.size()))];
            const int n = doc.curve(c).curve.control_point_count();
            switch (pick(3)) {
                case 0: return {{"op", "curve_edit"}, {"curve", c}, {"insert_at", uniform(0, 1)}};
                case 1: return {{"op", "curve_edit"}, {"curve", c}, {"remove", pick(n + 1)}};
                default: {
                    const int i = pick(n);
                    const Vec2 p = doc.curve(c).curve.control_point(i);
                    return {{"op", "curve_edit"}, {"curve", c}, {"move", i},
                            {"to", {p.x + uniform(-5, 5), p.y + uniform(-5, 5)}}};
                }
            }
        }
        if (kind < 44)
            return {{"op", "transform"}, {"object", any_object()},
                    {"translate", {uniform(-10, 10), uniform(-10, 10), uniform(-5, 5)}},
                    {"rotate_deg", {0, 0, uniform(-30, 30)}}, {"scale", uniform(0.8, 1.25)}};
        if (kind < 50) return {{"op", "copy"}, {"object", any_object()}, {"id", fresh("k")}, {"translate", {5, 0, 0}}};
        if (kind < 55 && objects.size() > 3) return {{"op", "delete"}, {"object", any_object()}};
        if (kind < 60) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "#%02x%02x%02x", pick(256), pick(256), pick(256));
            return {{"op", "paint_base"}, {"object", any_object()}, {"color", hex}};
        }
        if (kind < 64) {
            static const char* views[] = {"front", "back", "left", "right", "top", "bottom"};
            return {{"op", "view"}, {"preset", views[pick(6)]}, {"yaw_deg", uniform(-40, 40)}};
        }
        if (kind < 70) {
            // Deformations aimed at the screen position of an object's centre (or nowhere).
            const SceneObject& o = doc.object(any_object() == "nobody" ? objects[0] : objects[pick(static_cast<int>(objects.size()))]);
            Vec3 c{};
            for (VertexId v : o.mesh->surface().vertices()) c = c + o.mesh->position(v);
            c = (1.0 / static_cast<double>(std::max<std::size_t>(1, o.mesh->surface().number_of_vertices()))) * c;
            c = o.transform.apply(c);
            const Vec2 at = doc.camera().to_view(c) - doc.camera().to_view(doc.camera().target);
            const json uv = {at.x + uniform(-3, 3), at.y + uniform(-3, 3)};
            switch (pick(3)) {
                case 0: return {{"op", "deform_disk"}, {"center", uv}, {"radius", uniform(3, 15)},
                                {"drag", {uniform(-4, 4), uniform(-4, 4)}}};
                case 1: return {{"op", "deform_articulate"}, {"joint", uv},
                                {"bone_end", {at.x + uniform(-15, 15), at.y + uniform(-15, 15)}},
                                {"to", {at.x + uniform(-15, 15), at.y + uniform(-15, 15)}}};
                default: return {{"op", "deform_box"}, {"object", o.id},
                                 {"axis", {{at.x - 10, at.y}, {at.x + 10, at.y + uniform(-5, 5)}}},
                                 {"drags", json::array()}};
            }
        }
        if (kind < 76) {
            const std::string id = any_object();
            const SceneObject* o = doc.find_object(id);
            const std::size_t faces = o ? o->mesh->surface().number_of_faces() : 0;
            if (faces < 4000 && pick(3) == 0) return {{"op", "refine"}, {"object", id}, {"loop", pick(2) == 0}};
            if (faces > 300 && pick(2) == 0) return {{"op", "simplify"}, {"object", id}, {"ratio", uniform(0.3, 0.8)}};
            return {{"op", "smooth"}, {"object", id}, {"iterations", 1 + pick(5)}, {"tangential", pick(2) == 0}};
        }
        if (kind < 80 && objects.size() >= 2) {
            // Joining, cutting and mirroring, aimed at the screen positions of objects' centres:
            // many land on nothing or on parts that do not overlap (clean refusals).
            const Vec2 a = screen_center(doc, objects[pick(static_cast<int>(objects.size()))]);
            const Vec2 b = screen_center(doc, objects[pick(static_cast<int>(objects.size()))]);
            switch (pick(3)) {
                case 0: return {{"op", "merge"}, {"stroke", {{a.x, a.y}, {b.x, b.y}}}};
                case 1: {
                    static const char* keep[] = {"right", "left", "larger", "both"};
                    return {{"op", "cut"}, {"stroke", {{a.x - 40, a.y + uniform(-10, 10)}, {a.x + 40, a.y + uniform(-10, 10)}}},
                            {"keep", keep[pick(4)]}};
                }
                default:
                    return {{"op", "symmetrize"}, {"line", {{a.x, a.y - 50}, {a.x + uniform(-5, 5), a.y + 50}}},
                            {"keep", {a.x + (pick(2) ? 10 : -10), a.y}}};
            }
        }
        if (kind < 90) return {{"op", "undo"}, {"count", 1 + pick(3)}};
        return {{"op", "redo"}, {"count", 1 + pick(2)}};
    }

private:
    //! Painting, seams and patterns on one object, aimed at where it appears on the screen:
    //! paint_curve, paint_stroke, fill, paint_layer edits, seam (stroke, loop or outline),
    //! seam_edit, now and then patterns. Some miss the object or name nothing (clean refusals).
    json surface_step(const Document& doc, const std::vector<std::string>& objects) {
        const std::string id = objects[pick(static_cast<int>(objects.size()))];
        const SceneObject& o = doc.object(id);
        const Vec2 at = screen_center(doc, id);
        char hex[8];
        std::snprintf(hex, sizeof hex, "#%02x%02x%02x", pick(256), pick(256), pick(256));
        auto wiggle = [&](double half, int n) {
            json pts = json::array();
            const double tilt = uniform(-1, 1);
            for (int i = 0; i < n; ++i) {
                const double t = -half + 2 * half * i / (n - 1);
                pts.push_back({at.x + t, at.y + tilt * t + uniform(-1.5, 1.5)});
            }
            return pts;
        };
        auto loop = [&](double r, int n) {
            json pts = json::array();
            const double cx = at.x + uniform(-3, 3), cy = at.y + uniform(-3, 3);
            for (int i = 0; i < n; ++i) {
                const double t = 2 * M_PI * i / n, w = r * uniform(0.8, 1.2);
                pts.push_back({cx + w * std::cos(t), cy + w * std::sin(t)});
            }
            return pts;
        };
        const int kind = pick(100);
        if (kind < 22) {
            json step = {{"op", "paint_curve"}, {"points", wiggle(uniform(3, 20), 4 + pick(5))}, {"color", hex},
                         {"width", pick(30) == 0 ? -1.0 : uniform(1, 6)}};
            if (pick(2)) step["object"] = id;
            return step;
        }
        if (kind < 32)
            return {{"op", "paint_stroke"}, {"points", wiggle(uniform(2, 12), 6 + pick(10))}, {"color", hex},
                    {"width", uniform(1, 4)}, {"object", id}};
        if (kind < 48) {
            json step = {{"op", "fill"}, {"region", loop(uniform(2, 12), 5 + pick(6))}, {"color", hex}};
            if (pick(2)) step["object"] = id;
            return step;
        }
        if (kind < 62 && !o.paint.empty()) {
            const PaintLayer& l = o.paint[pick(static_cast<int>(o.paint.size()))];
            json step = {{"op", "paint_layer"}, {"object", id}, {"layer", pick(30) ? l.id : "nothing"}};
            switch (pick(6)) {
                case 0: step["remove"] = true; break;
                case 1: step["visible"] = pick(2) == 0; break;
                case 2: step["color"] = hex; break;
                case 3: step["width"] = uniform(0.5, 8); break;
                case 4: step["move_to"] = pick(static_cast<int>(o.paint.size()) + 1); break;
                default:
                    if (l.kind == PaintKind::Curve) {
                        const int i = pick(l.curve.control_point_count());
                        const Vec2 p = l.curve.control_point(i);
                        step["move_point"] = i;
                        step["to"] = {p.x + uniform(-3, 3), p.y + uniform(-3, 3)};
                    } else {
                        step["remove"] = true;
                    }
            }
            return step;
        }
        if (kind < 80) {
            switch (pick(3)) {
                case 0: return {{"op", "seam"}, {"outline", id}};
                case 1: return {{"op", "seam"}, {"points", loop(uniform(3, 10), 6 + pick(4))}, {"closed", true}, {"object", id}};
                default: return {{"op", "seam"}, {"points", wiggle(uniform(5, 25), 5 + pick(4))}, {"object", id}};
            }
        }
        if (kind < 92 && !o.seams.empty())
            return {{"op", "seam_edit"}, {"object", id}, {"seam", o.seams[pick(static_cast<int>(o.seams.size()))].id},
                    {"remove", true}};
        // Patterns: cut, flatten and lay out every sewn object (refused while a patch is not a
        // disk); rare, since it is the slow step.
        if (kind < 95 && !o.seams.empty())
            return {{"op", "patterns"}, {"seam_allowance_mm", uniform(3, 10)}, {"max_strain", uniform(0.02, 0.06)}};
        return {{"op", "paint_base"}, {"object", id}, {"color", hex}};
    }

    std::mt19937 rng_;
    int counter_ = 0;
};

//! Runs one step the way the recipe runner does (undo/redo are the document's own); returns the
//! step's warnings.
std::vector<std::string> run(Document& doc, const json& step) {
    const std::string op = step.at("op");
    std::vector<std::string> warnings;
    if (op == "undo" || op == "redo") {
        for (int i = 0; i < step.at("count").get<int>(); ++i) (op == "undo" ? doc.undo() : doc.redo());
        return warnings;
    }
    StepContext ctx;
    ctx.warnings = &warnings;
    doc.execute(CommandRegistry::builtin().make(step, doc, ctx));
    return warnings;
}

}  // namespace

TEST(Soak, TenThousandRandomStepsNeverCrashOrBreakAMesh) {
    const char* env = std::getenv("EASYTOY_SOAK_STEPS");
    const int steps = env ? std::atoi(env) : 10000;
    [[maybe_unused]] const double resident_at_start = resident_mb();  // not read under ASan
    Document doc;
    const std::size_t budget = std::size_t{64} << 20;  // small, so the oldest steps get dropped
    doc.set_history_budget(budget);
    RandomRecipe recipe(20261213);
    // Meshes already checked, by address, with whether their surface crosses itself. A weak pointer
    // tells a freed mesh from a new one at the same address (the history drops old steps, so
    // addresses are reused). A deformation may make a surface cross itself: that is flagged (a
    // warning the user can undo), not refused; such a mesh must still be closed and manifold (its
    // orientation test means nothing once it crosses itself).
    struct Checked {
        std::weak_ptr<const Mesh> mesh;
        bool crossing = false;
    };
    std::map<const Mesh*, Checked> checked;
    auto known = [&](const MeshPtr& m) -> const Checked* {
        auto it = checked.find(m.get());
        return it != checked.end() && it->second.mesh.lock() == m ? &it->second : nullptr;
    };
    std::map<std::string, int> done, refused;
    for (int i = 0; i < steps; ++i) {
        const json step = recipe.next(doc);
        const std::string op = step.at("op");
        const std::string before = fingerprint(doc);
        // Objects whose surface already crosses itself: what a step makes of them crosses too
        // (a deformation's check only looks at the faces it moved).
        std::set<std::string> crossing;
        for (const SceneObject& o : doc.objects())
            if (const Checked* c = known(o.mesh); c && c->crossing) crossing.insert(o.id);
        if (step.contains("object") && step["object"].is_string() && crossing.count(step["object"].get<std::string>()) &&
            step.contains("id"))
            crossing.insert(step["id"].get<std::string>());
        bool warned = false;
        try {
            const std::vector<std::string> warnings = run(doc, step);
            ++done[op];
            for (const std::string& w : warnings) warned = warned || w.find("intersects itself") != std::string::npos;
            // A merge keeps a self-crossing it was given away from where the parts meet: a
            // crossing part that joined another passes the crossing on.
            for (const std::string& id : crossing) warned = warned || (!doc.find_object(id) && op == "merge");
        } catch (const Error& e) {
            // A refusal is a clear message and an unchanged scene.
            ++refused[op];
            ASSERT_FALSE(std::string(e.what()).empty()) << "step " << i << ": " << step.dump();
            ASSERT_EQ(fingerprint(doc), before) << "step " << i << " was refused but changed the scene: " << step.dump();
        } catch (const std::exception& e) {
            FAIL() << "step " << i << " threw a non-EasyToy exception (" << e.what() << "): " << step.dump();
        }
        for (const SceneObject& o : doc.objects()) {
            if (known(o.mesh)) continue;
            const bool flagged = warned || crossing.count(o.id);
            checked[o.mesh.get()] = {o.mesh, flagged};
            const MeshReport r = validate(*o.mesh);
            const bool ok = flagged ? r.closed && r.manifold : r.ok;
            ASSERT_TRUE(ok) << "step " << i << " (" << step.dump() << ") left object " << o.id
                            << " invalid: " << r.to_json().dump();
        }
        for (const SceneObject& o : doc.objects()) {
            const std::string bad = bad_anchor(o);
            ASSERT_TRUE(bad.empty()) << "step " << i << " (" << step.dump() << ") left object " << o.id << ": " << bad;
        }
        ASSERT_LE(doc.history_bytes(), budget + (std::size_t{8} << 20)) << "step " << i;
    }
    std::string summary;
    for (const auto& [op, n] : done) summary += op + " " + std::to_string(n) + "/" + std::to_string(n + refused[op]) + "  ";
    std::cout << "done/tried: " << summary << "\n";
    EXPECT_GT(done["primitive"], 0);
    EXPECT_GT(done["inflate"], 0);
    EXPECT_GT(done["undo"], 0);
    EXPECT_GT(done["deform_disk"] + done["deform_articulate"] + done["deform_box"], 0);
    EXPECT_GT(done["smooth"] + done["refine"] + done["simplify"], 0);
    EXPECT_GT(done["merge"] + done["cut"] + done["symmetrize"], 0);
    if (steps >= 2000) {
        EXPECT_GT(done["paint_curve"] + done["paint_stroke"], 0);
        EXPECT_GT(done["fill"], 0);
        EXPECT_GT(done["paint_layer"], 0);
        EXPECT_GT(done["seam"], 0);
        EXPECT_GT(done["patterns"], 0);
    }
    // Independently of the history's own estimate: what the process holds at the end is the
    // scene plus a history bounded by the budget, with a generous margin for allocator slack
    // (freed blocks the allocator keeps). Sanitizers keep freed memory in quarantine: not checked.
#if !defined(__SANITIZE_ADDRESS__)
    std::set<const Mesh*> meshes;
    double scene_mb = 0;
    for (const SceneObject& o : doc.objects()) {
        if (meshes.insert(o.mesh.get()).second) scene_mb += static_cast<double>(o.mesh->memory_bytes()) / (1 << 20);
        scene_mb += static_cast<double>(surface_bytes(o)) / (1 << 20);
    }
    const double grown = resident_mb() - resident_at_start;
    std::cout << "resident memory grew by " << grown << " MB (scene " << scene_mb << " MB, history budget "
              << (budget >> 20) << " MB, " << doc.objects().size() << " objects)\n";
    EXPECT_LT(grown, 2.0 * (scene_mb + static_cast<double>(budget >> 20)) + 150)
        << "memory is not bounded by the scene and the history budget";
#endif
}
