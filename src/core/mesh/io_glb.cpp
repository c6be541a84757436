// GLB writing of plain (unpainted) objects with tinygltf; the buffer/accessor plumbing is shared
// with the painted writer in core/mesh/gltf_buffer.h.
#include "core/mesh/gltf_buffer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "core/mesh/io.h"
#include "core/mesh/io_common.h"
#include "core/util/atomic_file.h"

namespace easytoy {
namespace {

double srgb_to_linear(std::uint8_t v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Angle-weighted unit vertex normals of a soup; a vertex on degenerate faces only gets the
// normal of its neighbours' average, or +y when it has none.
std::vector<Vec3> soup_normals(const TriangleSoup& s) {
    std::vector<Vec3> n(s.vertices.size());
    for (const auto& t : s.triangles) {
        const Vec3 p[3] = {s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]};
        const Vec3 fn = normalized(cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k) {
            const Vec3 e1 = normalized(p[(k + 1) % 3] - p[k]), e2 = normalized(p[(k + 2) % 3] - p[k]);
            const double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
            n[t[static_cast<std::size_t>(k)]] = n[t[static_cast<std::size_t>(k)]] + angle * fn;
        }
    }
    for (Vec3& v : n) {
        v = normalized(v);
        if (v == Vec3{}) v = {0, 1, 0};
    }
    return n;
}

}  // namespace

void write_glb(const std::vector<ExportObject>& objects, const std::filesystem::path& path) {
    const std::vector<io_detail::PlacedSoup> parts = io_detail::place_objects(objects);
    tinygltf::Model model = gltf::new_model();
    tinygltf::Scene scene;
    scene.name = "EasyToy";

    for (const io_detail::PlacedSoup& part : parts) {
        tinygltf::Node node;
        node.name = part.name;
        const TriangleSoup& s = part.soup;
        if (!s.triangles.empty()) {
            if (s.vertices.size() > std::numeric_limits<std::uint32_t>::max())
                throw InvalidInput("GLB export: object '" + part.name + "' has more than 2^32 vertices");
            const int pos = gltf::add_positions(model, s.vertices);
            const int nrm = gltf::add_normals(model, soup_normals(s));
            const int idx = gltf::add_triangles(model, s.triangles);

            tinygltf::Material material;
            material.name = part.name;
            material.pbrMetallicRoughness.baseColorFactor = {srgb_to_linear(part.color.r), srgb_to_linear(part.color.g),
                                                             srgb_to_linear(part.color.b), 1.0};
            material.pbrMetallicRoughness.metallicFactor = 0.0;
            material.pbrMetallicRoughness.roughnessFactor = 1.0;
            model.materials.push_back(material);

            tinygltf::Primitive prim;
            prim.attributes["POSITION"] = pos;
            prim.attributes["NORMAL"] = nrm;
            prim.indices = idx;
            prim.material = static_cast<int>(model.materials.size() - 1);
            prim.mode = TINYGLTF_MODE_TRIANGLES;
            tinygltf::Mesh mesh;
            mesh.name = part.name;
            mesh.primitives.push_back(prim);
            model.meshes.push_back(mesh);
            node.mesh = static_cast<int>(model.meshes.size() - 1);
        }
        model.nodes.push_back(node);
        scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    if (model.buffers[0].data.empty()) model.buffers.clear();  // glTF forbids an empty buffer
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    gltf::write_glb_file(model, path);
}

}  // namespace easytoy
