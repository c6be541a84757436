// Helpers shared by the Boolean and symmetrization tests.
#pragma once
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/mesh/validate.h"

namespace easytoy::test {

inline void step(Document& doc, const nlohmann::json& s, std::vector<std::string>* warnings = nullptr) {
    StepContext ctx;
    ctx.warnings = warnings;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
}

//! The recipe's view step (an action of the runner, not a command).
inline void set_view(Document& doc, ViewPreset preset, double yaw_deg = 0) {
    Camera c;
    c.preset = preset;
    c.yaw_deg = yaw_deg;
    doc.set_camera(c);
}

//! The whole scene as bytes: equal bytes mean an unchanged scene (meshes bit-exact).
inline std::vector<std::uint8_t> snapshot(const Document& doc) { return project_to_bytes(doc); }

//! Runs a step that must be refused: the error type E, the message containing `part`, and the
//! scene and its history unchanged.
template <typename E>
void expect_refused(Document& doc, const nlohmann::json& s, const std::string& part) {
    const auto before = snapshot(doc);
    const std::size_t undo_before = doc.history().undo_count();
    try {
        step(doc, s);
        ADD_FAILURE() << "not refused: " << s.dump();
    } catch (const E& e) {
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception for " << s.dump() << ": " << e.what();
    }
    EXPECT_EQ(snapshot(doc), before) << "the scene changed on refusal";
    EXPECT_EQ(doc.history().undo_count(), undo_before);
}

//! A `primitive` recipe step: `shape` centred at `c`, `size` mm, edges of `edge` mm.
inline nlohmann::json prim(const std::string& id, const std::string& shape, Vec3 c, Vec3 size, double edge) {
    return {{"op", "primitive"}, {"id", id}, {"shape", shape}, {"center", {c.x, c.y, c.z}},
            {"size", {size.x, size.y, size.z}}, {"edge_mm", edge}};
}

inline void add_object(Document& doc, const std::string& id, Mesh mesh, const Affine& transform = {}) {
    SceneObject o;
    o.id = id;
    o.mesh = std::make_shared<const Mesh>(std::move(mesh));
    o.transform = transform;
    doc.execute(std::make_unique<AddObjectCommand>(std::move(o), nlohmann::json{{"op", "add"}}, "Add " + id));
}

inline void expect_valid(const Mesh& m, const std::string& what = "") {
    const MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << what << ": " << r.to_json().dump();
}

inline double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

//! Volume of a sphere's cap of height h.
inline double cap_volume(double r, double h) { return std::numbers::pi * h * h * (3 * r - h) / 3.0; }

//! Volume of the lens where two spheres of radii r1, r2 at distance d overlap.
inline double lens_volume(double r1, double r2, double d) {
    if (d >= r1 + r2) return 0;
    if (d <= std::abs(r1 - r2)) return sphere_volume(std::min(r1, r2));
    const double a = r1 + r2 - d;
    return std::numbers::pi * a * a * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) /
           (12 * d);
}

//! Largest distance from a vertex's mirror image (across the plane through p0 with unit normal n)
//! to the nearest vertex.
inline double mirror_error(const Mesh& m, Vec3 p0, Vec3 n) {
    const double cell = 1e-3;
    struct Key {
        long long x, y, z;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        std::size_t operator()(const Key& k) const { return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL); }
    };
    auto key = [&](Vec3 p) {
        return Key{static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell)),
                   static_cast<long long>(std::floor(p.z / cell))};
    };
    std::unordered_map<Key, std::vector<Vec3>, Hash> grid;
    for (VertexId v : m.surface().vertices()) grid[key(m.position(v))].push_back(m.position(v));
    double worst = 0;
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        const Vec3 q = p - 2 * dot(p - p0, n) * n;
        const Key k = key(q);
        double best = std::numeric_limits<double>::infinity();
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -1; dz <= 1; ++dz) {
                    auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
                    if (it == grid.end()) continue;
                    for (Vec3 c : it->second) best = std::min(best, norm(c - q));
                }
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace easytoy::test
