// tinygltf: declarations only (the implementation is in Debian's libtinygltf.so, see io_glb.cpp);
// the PNG is encoded here and embedded as a buffer view, so tinygltf needs no image callbacks.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "core/paint/textured_mesh.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <unordered_map>

#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy {

AtlasImage cropped_image(const TextureAtlas& atlas) {
    AtlasImage img;
    img.width = atlas.width();
    img.height = atlas.used_height();
    const std::size_t bytes = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4;
    img.rgba.assign(atlas.rgba().begin(), atlas.rgba().begin() + static_cast<std::ptrdiff_t>(bytes));
    return img;
}

TexturedSoup make_textured_soup(const Mesh& mesh, const TextureAtlas& atlas) {
    const SurfaceMesh& sm = mesh.surface();
    // Angle-weighted vertex normals.
    std::vector<Vec3> vn(sm.num_vertices());
    for (FaceId f : sm.faces()) {
        const auto c = mesh.corners(f);
        const Vec3 p[3] = {mesh.position(c[0]), mesh.position(c[1]), mesh.position(c[2])};
        const Vec3 fn = normalized(cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k) {
            const Vec3 e1 = normalized(p[(k + 1) % 3] - p[k]), e2 = normalized(p[(k + 2) % 3] - p[k]);
            const double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
            vn[c[static_cast<std::size_t>(k)].idx()] = vn[c[static_cast<std::size_t>(k)].idx()] + angle * fn;
        }
    }
    for (Vec3& v : vn) {
        v = normalized(v);
        if (v == Vec3{}) v = {0, 1, 0};
    }
    TexturedSoup out;
    const double w = atlas.width(), h = atlas.used_height();
    struct Key {
        std::uint32_t v;
        float x, y;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::uint32_t a, b;
            std::memcpy(&a, &k.x, 4);
            std::memcpy(&b, &k.y, 4);
            return (std::size_t(k.v) * 0x9E3779B97F4A7C15ull) ^ (std::size_t(a) << 21) ^ b;
        }
    };
    std::unordered_map<Key, std::uint32_t, Hash> index;
    index.reserve(sm.number_of_faces() * 2);
    out.triangles.reserve(sm.number_of_faces());
    for (FaceId f : sm.faces()) {
        const auto c = mesh.corners(f);
        const auto& uv = atlas.uv_texels(static_cast<std::uint32_t>(f.idx()));
        std::array<std::uint32_t, 3> t{};
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec2 q{uv[k].x / w, uv[k].y / h};
            const Key key{static_cast<std::uint32_t>(c[k].idx()), static_cast<float>(q.x), static_cast<float>(q.y)};
            auto [it, fresh] = index.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
            if (fresh) {
                out.positions.push_back(mesh.position(c[k]));
                out.normals.push_back(vn[c[k].idx()]);
                out.uvs.push_back(q);
            }
            t[k] = it->second;
        }
        out.triangles.push_back(t);
    }
    return out;
}

std::vector<std::uint8_t> encode_png(const AtlasImage& image) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
        for (std::size_t k = 0; k < 3; ++k) rgb[3 * i + k] = image.rgba[4 * i + k];
    std::vector<std::uint8_t> out;
    stbi_write_png_compression_level = 9;
    const int ok = stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            auto* v = static_cast<std::vector<std::uint8_t>*>(ctx);
            v->insert(v->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
        },
        &out, image.width, image.height, 3, rgb.data(), image.width * 3);
    if (!ok) throw IoError("cannot encode the paint atlas as PNG");
    return out;
}

namespace {

template <typename T>
std::size_t append(std::vector<unsigned char>& data, const T* values, std::size_t count) {
    const std::size_t offset = data.size();
    data.resize(offset + count * sizeof(T));
    std::memcpy(data.data() + offset, values, count * sizeof(T));
    while (data.size() % 4) data.push_back(0);
    return offset;
}

int add_accessor(tinygltf::Model& model, std::size_t offset, std::size_t bytes, int target, int component, int type,
                 std::size_t count) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model.bufferViews.push_back(view);
    tinygltf::Accessor acc;
    acc.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    acc.componentType = component;
    acc.type = type;
    acc.count = count;
    model.accessors.push_back(acc);
    return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

void write_textured_glb(const TexturedSoup& soup, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name) {
    if (soup.triangles.empty()) throw IoError("cannot write " + path.string() + ": the painted object has no triangles");
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = std::string("EasyToy ") + EASYTOY_VERSION;
    model.buffers.resize(1);
    std::vector<unsigned char>& data = model.buffers[0].data;
    std::vector<float> pos, nrm, uv;
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < soup.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const float f = static_cast<float>(soup.positions[i][k] * 0.001);
            pos.push_back(f);
            lo[static_cast<std::size_t>(k)] = std::min<double>(lo[static_cast<std::size_t>(k)], f);
            hi[static_cast<std::size_t>(k)] = std::max<double>(hi[static_cast<std::size_t>(k)], f);
        }
        const Vec3 n = soup.normals[i];
        const float x = static_cast<float>(n.x), y = static_cast<float>(n.y), z = static_cast<float>(n.z);
        const float len = std::sqrt(x * x + y * y + z * z);
        nrm.insert(nrm.end(), {x / len, y / len, z / len});
        uv.insert(uv.end(), {static_cast<float>(soup.uvs[i].x), static_cast<float>(soup.uvs[i].y)});
    }
    std::vector<std::uint32_t> idx;
    for (const auto& t : soup.triangles) idx.insert(idx.end(), t.begin(), t.end());
    const std::size_t nv = soup.positions.size();
    const int a_pos = add_accessor(model, append(data, pos.data(), pos.size()), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER,
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv);
    model.accessors[static_cast<std::size_t>(a_pos)].minValues = lo;
    model.accessors[static_cast<std::size_t>(a_pos)].maxValues = hi;
    const int a_nrm = add_accessor(model, append(data, nrm.data(), nrm.size()), nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER,
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv);
    const int a_uv = add_accessor(model, append(data, uv.data(), uv.size()), uv.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER,
                                  TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, nv);
    const int a_idx = add_accessor(model, append(data, idx.data(), idx.size()), idx.size() * 4,
                                   TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                   TINYGLTF_TYPE_SCALAR, idx.size());
    const std::vector<std::uint8_t> png = encode_png(image);
    tinygltf::BufferView png_view;
    png_view.buffer = 0;
    png_view.byteOffset = append(data, png.data(), png.size());
    png_view.byteLength = png.size();
    model.bufferViews.push_back(png_view);
    tinygltf::Image img;
    img.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    img.mimeType = "image/png";
    img.name = name + "_paint";
    model.images.push_back(img);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;  // no mipmaps: one-texel fragments stay exact
    sampler.wrapS = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    model.samplers.push_back(sampler);
    tinygltf::Texture tex;
    tex.source = 0;
    tex.sampler = 0;
    model.textures.push_back(tex);
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    model.materials.push_back(material);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = a_pos;
    prim.attributes["NORMAL"] = a_nrm;
    prim.attributes["TEXCOORD_0"] = a_uv;
    prim.indices = a_idx;
    prim.material = 0;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = name;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.name = "EasyToy";
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    write_file_atomically(path, [&](std::ostream& out) {
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, false, true))
            throw IoError("cannot write " + path.string() + ": tinygltf failed to serialise the scene");
    });
}

void write_textured_obj(const TexturedSoup& soup, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name) {
    const std::string stem = path.stem().string();
    const std::filesystem::path mtl = path.parent_path() / (stem + ".mtl"), png = path.parent_path() / (stem + ".png");
    const std::vector<std::uint8_t> bytes = encode_png(image);
    write_file_atomically(png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    write_file_atomically(mtl, "newmtl " + name + "\nKd 1 1 1\nKa 0 0 0\nKs 0 0 0\nillum 1\nmap_Kd " + stem + ".png\n");
    write_file_atomically(path, [&](std::ostream& out) {
        char buf[128];
        out << "# EasyToy painted object (mm)\nmtllib " << stem << ".mtl\no " << name << "\n";
        for (const Vec3& p : soup.positions) {
            std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
            out << buf;
        }
        for (const Vec2& t : soup.uvs) {
            std::snprintf(buf, sizeof buf, "vt %.7g %.7g\n", t.x, 1 - t.y);
            out << buf;
        }
        for (const Vec3& n : soup.normals) {
            std::snprintf(buf, sizeof buf, "vn %.5g %.5g %.5g\n", n.x, n.y, n.z);
            out << buf;
        }
        out << "usemtl " << name << "\n";
        for (const auto& t : soup.triangles) {
            out << 'f';
            for (std::uint32_t i : t) out << ' ' << i + 1 << '/' << i + 1 << '/' << i + 1;
            out << '\n';
        }
    });
}

}  // namespace easytoy
