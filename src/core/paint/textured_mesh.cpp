// tinygltf: declarations only (the implementation is in Debian's libtinygltf.so, see io_glb.cpp);
// the PNG is encoded here and embedded as a buffer view, so tinygltf needs no image callbacks.
#include "core/mesh/gltf_buffer.h"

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

void write_textured_glb(const TexturedSoup& soup, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name) {
    write_textured_glb(std::vector<TexturedPart>{{name, &soup}}, image, path, name);
}

void write_textured_glb(const std::vector<TexturedPart>& parts, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name) {
    if (parts.empty() || std::all_of(parts.begin(), parts.end(), [](const TexturedPart& p) { return p.soup->triangles.empty(); }))
        throw IoError("cannot write " + path.string() + ": the painted object has no triangles");
    tinygltf::Model model = gltf::new_model();
    // One image, sampler, texture and material, shared by every part.
    const std::vector<std::uint8_t> png = encode_png(image);
    tinygltf::Image img;
    img.bufferView = gltf::add_view(model, png.data(), png.size());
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
    tinygltf::Scene scene;
    scene.name = "EasyToy";
    // One mesh and one node a part (an object of the scene).
    for (const TexturedPart& part : parts) {
        const TexturedSoup& soup = *part.soup;
        if (soup.triangles.empty()) continue;
        std::vector<float> uv;
        uv.reserve(2 * soup.uvs.size());
        for (const Vec2& t : soup.uvs) uv.insert(uv.end(), {static_cast<float>(t.x), static_cast<float>(t.y)});
        tinygltf::Primitive prim;
        prim.attributes["POSITION"] = gltf::add_positions(model, soup.positions);
        prim.attributes["NORMAL"] = gltf::add_normals(model, soup.normals);
        prim.attributes["TEXCOORD_0"] = gltf::add_accessor(model, uv.data(), uv.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER,
                                                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, soup.uvs.size());
        prim.indices = gltf::add_triangles(model, soup.triangles);
        prim.material = 0;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh mesh;
        mesh.name = part.name;
        mesh.primitives.push_back(prim);
        model.meshes.push_back(mesh);
        tinygltf::Node node;
        node.name = part.name;
        node.mesh = static_cast<int>(model.meshes.size() - 1);
        model.nodes.push_back(node);
        scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    gltf::write_glb_file(model, path);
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
