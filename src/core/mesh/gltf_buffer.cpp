// The shared glTF writing pieces; see gltf_buffer.h.
#include "core/mesh/gltf_buffer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>

#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy::gltf {

tinygltf::Model new_model() {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = std::string("EasyToy ") + EASYTOY_VERSION;
    model.buffers.resize(1);
    return model;
}

int add_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model.buffers.at(0).data;
    const std::size_t offset = data.size();
    data.resize(offset + size);
    if (size) std::memcpy(data.data() + offset, bytes, size);
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = size;
    view.target = target;
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, const void* bytes, std::size_t size, int target, int component, int type,
                 std::size_t count) {
    tinygltf::Accessor acc;
    acc.bufferView = add_view(model, bytes, size, target);
    acc.byteOffset = 0;
    acc.componentType = component;
    acc.type = type;
    acc.count = count;
    model.accessors.push_back(acc);
    return static_cast<int>(model.accessors.size() - 1);
}

int add_positions(tinygltf::Model& model, const std::vector<Vec3>& millimetres) {
    std::vector<float> values;
    values.reserve(3 * millimetres.size());
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    for (const Vec3& p : millimetres)
        for (std::size_t i = 0; i < 3; ++i) {
            const float f = static_cast<float>(p[static_cast<int>(i)] * 0.001);
            values.push_back(f);
            lo[i] = std::min<double>(lo[i], f);
            hi[i] = std::max<double>(hi[i], f);
        }
    const int a = add_accessor(model, values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER,
                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, millimetres.size());
    model.accessors[static_cast<std::size_t>(a)].minValues = lo;
    model.accessors[static_cast<std::size_t>(a)].maxValues = hi;
    return a;
}

int add_normals(tinygltf::Model& model, const std::vector<Vec3>& normals) {
    std::vector<float> values;
    values.reserve(3 * normals.size());
    for (const Vec3& n : normals) {
        const float x = static_cast<float>(n.x), y = static_cast<float>(n.y), z = static_cast<float>(n.z);
        const float len = std::sqrt(x * x + y * y + z * z);
        if (len > 0)
            values.insert(values.end(), {x / len, y / len, z / len});
        else
            values.insert(values.end(), {0.f, 1.f, 0.f});
    }
    return add_accessor(model, values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER,
                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
}

int add_triangles(tinygltf::Model& model, const std::vector<std::array<std::uint32_t, 3>>& triangles) {
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * triangles.size());
    for (const auto& t : triangles) indices.insert(indices.end(), t.begin(), t.end());
    return add_accessor(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                        TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                        TINYGLTF_TYPE_SCALAR, indices.size());
}

void write_glb_file(tinygltf::Model& model, const std::filesystem::path& path) {
    write_file_atomically(path, [&](std::ostream& out) {
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, false, true))
            throw IoError("cannot write " + path.string() + ": tinygltf failed to serialise the scene");
    });
}

}  // namespace easytoy::gltf
