// GLB writing with tinygltf. Debian's libtinygltf-dev ships the implementation compiled in
// libtinygltf.so, so this file includes only the declarations (no TINYGLTF_IMPLEMENTATION); the
// image callbacks are not needed (no textures), hence no stb.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "core/mesh/io.h"
#include "core/mesh/io_common.h"
#include "core/util/atomic_file.h"

namespace easytoy {
namespace {

constexpr double kMetresPerMillimetre = 0.001;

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

template <typename T>
std::size_t append(std::vector<unsigned char>& data, const std::vector<T>& values) {
    const std::size_t offset = data.size();
    data.resize(offset + values.size() * sizeof(T));
    std::memcpy(data.data() + offset, values.data(), values.size() * sizeof(T));
    return offset;
}

int add_view_and_accessor(tinygltf::Model& model, std::size_t offset, std::size_t bytes, int target, int component,
                          int type, std::size_t count) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model.bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    acc.byteOffset = 0;
    acc.componentType = component;
    acc.type = type;
    acc.count = count;
    model.accessors.push_back(acc);
    return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

void write_glb(const std::vector<ExportObject>& objects, const std::filesystem::path& path) {
    const std::vector<io_detail::PlacedSoup> parts = io_detail::place_objects(objects);
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = std::string("EasyToy ") + EASYTOY_VERSION;
    model.buffers.resize(1);
    std::vector<unsigned char>& data = model.buffers[0].data;
    tinygltf::Scene scene;
    scene.name = "EasyToy";

    for (const io_detail::PlacedSoup& part : parts) {
        tinygltf::Node node;
        node.name = part.name;
        const TriangleSoup& s = part.soup;
        if (!s.triangles.empty()) {
            if (s.vertices.size() > std::numeric_limits<std::uint32_t>::max())
                throw InvalidInput("GLB export: object '" + part.name + "' has more than 2^32 vertices");
            std::vector<float> positions, normals;
            positions.reserve(3 * s.vertices.size());
            normals.reserve(3 * s.vertices.size());
            std::vector<double> lo(3, std::numeric_limits<double>::infinity()),
                hi(3, -std::numeric_limits<double>::infinity());
            for (const Vec3& p : s.vertices)
                for (int i = 0; i < 3; ++i) {
                    const float f = static_cast<float>(p[i] * kMetresPerMillimetre);
                    positions.push_back(f);
                    lo[static_cast<std::size_t>(i)] = std::min<double>(lo[static_cast<std::size_t>(i)], f);
                    hi[static_cast<std::size_t>(i)] = std::max<double>(hi[static_cast<std::size_t>(i)], f);
                }
            for (const Vec3& n : soup_normals(s)) {
                // Normalise again in float so the stored vector is unit length in float.
                const float x = static_cast<float>(n.x), y = static_cast<float>(n.y), z = static_cast<float>(n.z);
                const float len = std::sqrt(x * x + y * y + z * z);
                normals.insert(normals.end(), {x / len, y / len, z / len});
            }
            std::vector<std::uint32_t> indices;
            indices.reserve(3 * s.triangles.size());
            for (const auto& t : s.triangles) indices.insert(indices.end(), t.begin(), t.end());

            const int pos = add_view_and_accessor(model, append(data, positions), positions.size() * 4,
                                                  TINYGLTF_TARGET_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                  TINYGLTF_TYPE_VEC3, s.vertices.size());
            model.accessors[static_cast<std::size_t>(pos)].minValues = lo;
            model.accessors[static_cast<std::size_t>(pos)].maxValues = hi;
            const int nrm =
                add_view_and_accessor(model, append(data, normals), normals.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER,
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, s.vertices.size());
            const int idx = add_view_and_accessor(
                model, append(data, indices), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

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
    if (data.empty()) model.buffers.clear();  // glTF forbids an empty buffer
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    write_file_atomically(path, [&](std::ostream& out) {
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, false, true))
            throw IoError("cannot write " + path.string() + ": tinygltf failed to serialise the scene");
    });
}

}  // namespace easytoy
