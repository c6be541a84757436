// tests/core/deform_test_support.h — what the deformation tests share (deform_test.cpp,
// deform_articulate_test.cpp): a recipe step run on a document and checked valid, the test
// sphere, the vertex nearest a point, and two spheres in one mesh.
#pragma once
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/mesh/validate.h"
#include "core/model/primitive.h"

namespace easytoy::test {

inline std::vector<std::string> step(Document& doc, const nlohmann::json& s) {
    std::vector<std::string> warnings;
    StepContext ctx;
    ctx.warnings = &warnings;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
    for (const SceneObject& o : doc.objects()) {
        const MeshReport r = validate(o.world_mesh());
        EXPECT_TRUE(r.ok) << o.id << ": " << r.to_json().dump();
    }
    return warnings;
}

inline const Mesh& sphere50() {
    static const Mesh m = make_primitive(PrimitiveShape::Sphere, {}, {100, 100, 100}, {.edge_mm = 3.5});
    return m;
}

inline VertexId nearest_vertex(const Mesh& m, Vec3 p) {
    VertexId best;
    double d = 1e300;
    for (VertexId v : m.surface().vertices())
        if (norm(m.position(v) - p) < d) d = norm(m.position(v) - p), best = v;
    return best;
}

inline std::vector<Vec3> positions(const Mesh& m) {
    std::vector<Vec3> out;
    for (VertexId v : m.surface().vertices()) out.push_back(m.position(v));
    return out;
}

// Two separate spheres in one mesh (two components).
inline Mesh two_spheres(Vec3 a, Vec3 b) {
    TriangleSoup s = make_primitive(PrimitiveShape::Sphere, a, {20, 20, 20}, {.edge_mm = 2}).to_soup();
    TriangleSoup t = make_primitive(PrimitiveShape::Sphere, b, {20, 20, 20}, {.edge_mm = 2}).to_soup();
    const auto offset = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), t.vertices.begin(), t.vertices.end());
    for (auto tri : t.triangles) s.triangles.push_back({tri[0] + offset, tri[1] + offset, tri[2] + offset});
    return Mesh::from_soup(s);
}


}  // namespace easytoy::test
