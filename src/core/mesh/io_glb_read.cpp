// GLB reading: our own parser, so that every offset in a hostile file is checked before use and
// every error says where (see io_glb.h).
#include <nlohmann/json.hpp>

#include <cmath>

#include "core/mesh/io_glb.h"

namespace easytoy::io_detail {
namespace {

using nlohmann::json;

constexpr std::uint32_t kMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kJson = 0x4E4F534A;   // "JSON"
constexpr std::uint32_t kBin = 0x004E4942;    // "BIN\0"
constexpr std::size_t kMaxJsonDepth = 64;
constexpr double kMillimetresPerMetre = 1000.0;

// obj[key] without the undefined behaviour of a const operator[] on a missing key.
const json& get(const json& obj, const char* key) {
    static const json null_value;
    if (!obj.is_object()) return null_value;
    const auto it = obj.find(key);
    return it == obj.end() ? null_value : *it;
}

class GlbReader {
public:
    GlbReader(const json& doc, std::string_view bin, const ReadContext& ctx, std::size_t file_bytes)
        : doc_(doc), bin_(bin), ctx_(ctx), builder_(ctx), welder_(builder_), file_bytes_(file_bytes) {}

    TriangleSoup run() {
        const json& scenes = array("scenes");
        if (!scenes.empty()) {
            const std::size_t s = doc_.contains("scene") ? index(doc_, "scene", scenes.size(), "the default scene") : 0;
            const json& scene = object(scenes[s], "scene " + std::to_string(s));
            const json& nodes = array("nodes");
            std::vector<bool> seen(nodes.size(), false);
            if (scene.contains("nodes")) {
                const json& roots = get(scene, "nodes");
                if (!roots.is_array()) bad("scene " + std::to_string(s) + ": nodes is not an array");
                for (const json& r : roots) {
                    if (!r.is_number_unsigned() || r.get<std::uint64_t>() >= nodes.size())
                        bad("scene " + std::to_string(s) + " refers to a node that does not exist");
                    visit(static_cast<std::size_t>(r.get<std::uint64_t>()), Affine{}, nodes, seen, 0);
                }
            }
        } else {
            for (std::size_t m = 0; m < array("meshes").size(); ++m) add_mesh(m, Affine{});
        }
        if (skipped_primitives_ > 0)
            ctx_.warnings.push_back("ignored " + count_of(skipped_primitives_, "primitive") + " of points or lines");
        if (builder_.num_triangles() == 0) bad("the scene has no triangles");
        return builder_.finish();
    }

private:
    [[noreturn]] void bad(const std::string& why) const { fail(ctx_.name, {}, why); }

    const json& array(const char* key) const {
        static const json empty = json::array();
        if (!doc_.contains(key)) return empty;
        const json& a = get(doc_, key);
        if (!a.is_array()) bad(std::string(key) + " is not an array");
        return a;
    }
    const json& object(const json& j, const std::string& what) const {
        if (!j.is_object()) bad(what + " is not an object");
        return j;
    }
    std::size_t index(const json& obj, const char* key, std::size_t size, const std::string& what) const {
        const json& v = get(obj, key);
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= size) bad(what + ": " + key + " is not a valid index");
        return static_cast<std::size_t>(v.get<std::uint64_t>());
    }
    std::size_t number(const json& obj, const char* key, std::size_t fallback, const std::string& what) const {
        if (!obj.contains(key)) return fallback;
        const json& v = get(obj, key);
        if (!v.is_number_unsigned()) bad(what + ": " + key + " is not a non-negative integer");
        return static_cast<std::size_t>(v.get<std::uint64_t>());
    }

    Affine local_transform(const json& node, const std::string& what) const {
        auto numbers = [&](const char* key, std::size_t n) {
            std::vector<double> v;
            const json& a = get(node, key);
            if (!a.is_array() || a.size() != n) bad(what + ": " + key + " must have " + std::to_string(n) + " numbers");
            for (const json& x : a) {
                if (!x.is_number() || !std::isfinite(x.get<double>()))
                    bad(what + ": " + key + " holds a value that is not a finite number");
                v.push_back(x.get<double>());
            }
            return v;
        };
        Affine a;
        if (node.contains("matrix")) {
            const std::vector<double> m = numbers("matrix", 16);  // column-major
            for (std::size_t r = 0; r < 3; ++r)
                for (std::size_t c = 0; c < 3; ++c) a.m[r * 3 + c] = m[c * 4 + r];
            a.t = {m[12], m[13], m[14]};
            return a;
        }
        if (node.contains("scale")) {
            const auto s = numbers("scale", 3);
            a = Affine::scaling({s[0], s[1], s[2]});
        }
        if (node.contains("rotation")) {
            const auto q = numbers("rotation", 4);
            const double x = q[0], y = q[1], z = q[2], w = q[3];
            Affine r;
            r.m = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                   2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                   2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
            a = r.compose(a);
        }
        if (node.contains("translation")) {
            const auto t = numbers("translation", 3);
            a = Affine::translation({t[0], t[1], t[2]}).compose(a);
        }
        return a;
    }

    void visit(std::size_t n, const Affine& parent, const json& nodes, std::vector<bool>& seen, int depth) {
        const std::string what = "node " + std::to_string(n);
        if (seen[n]) bad(what + " appears twice in the scene tree");
        if (depth > 256) bad("the node tree is deeper than 256 levels");
        seen[n] = true;
        const json& node = object(nodes[n], what);
        const Affine world = parent.compose(local_transform(node, what));
        if (node.contains("mesh")) add_mesh(index(node, "mesh", array("meshes").size(), what), world);
        if (node.contains("children")) {
            const json& children = get(node, "children");
            if (!children.is_array()) bad(what + ": children is not an array");
            for (const json& c : children) {
                if (!c.is_number_unsigned() || c.get<std::uint64_t>() >= nodes.size())
                    bad(what + " has a child that does not exist");
                visit(static_cast<std::size_t>(c.get<std::uint64_t>()), world, nodes, seen, depth + 1);
            }
        }
    }

    struct Strided {
        const unsigned char* data = nullptr;
        std::size_t stride = 0, count = 0;
        int component = 0;
    };

    // The bytes of an accessor, with every offset checked against its buffer view and the BIN chunk.
    Strided accessor(std::size_t a, const std::string& what) const {
        const json& accessors = array("accessors");
        if (a >= accessors.size()) bad(what + " refers to an accessor that does not exist");
        const std::string aw = "accessor " + std::to_string(a);
        const json& acc = object(accessors[a], aw);
        if (acc.contains("sparse")) bad(aw + ": sparse accessors are not supported");
        if (!acc.contains("bufferView")) bad(aw + " has no bufferView");
        const json& views = array("bufferViews");
        const std::size_t v = index(acc, "bufferView", views.size(), aw);
        const std::string vw = "bufferView " + std::to_string(v);
        const json& view = object(views[v], vw);
        const json& buffers = array("buffers");
        const std::size_t b = index(view, "buffer", buffers.size(), vw);
        const json& buffer = object(buffers[b], "buffer " + std::to_string(b));
        if (b != 0 || buffer.contains("uri"))
            bad("buffer " + std::to_string(b) + " is outside the GLB (external or data URI buffers are not supported)");
        const std::size_t buffer_length = number(buffer, "byteLength", 0, "buffer 0");
        if (buffer_length > bin_.size())
            bad("buffer 0 is longer (" + byte_size(buffer_length) + ") than the BIN chunk (" + byte_size(bin_.size()) +
                ")");
        const std::size_t view_offset = number(view, "byteOffset", 0, vw),
                          view_length = number(view, "byteLength", 0, vw);
        if (view_offset > buffer_length || view_length > buffer_length - view_offset)
            bad(vw + " lies outside its buffer");

        Strided s;
        s.component = static_cast<int>(number(acc, "componentType", 0, aw));
        std::size_t component_size = 0;
        switch (s.component) {
            case 5120:
            case 5121:
                component_size = 1;
                break;
            case 5122:
            case 5123:
                component_size = 2;
                break;
            case 5125:
            case 5126:
                component_size = 4;
                break;
            default:
                bad(aw + ": unknown componentType " + std::to_string(s.component));
        }
        const json& type = get(acc, "type");
        const std::size_t components = type == "SCALAR" ? 1
                                       : type == "VEC2" ? 2
                                       : type == "VEC3" ? 3
                                       : type == "VEC4" ? 4
                                                        : 0;
        if (components == 0) bad(aw + ": type must be SCALAR or VEC2..4 here");
        const std::size_t element = component_size * components;
        s.count = number(acc, "count", 0, aw);
        s.stride = number(view, "byteStride", element, vw);
        if (s.stride < element) bad(vw + ": byteStride is smaller than an element");
        const std::size_t offset = number(acc, "byteOffset", 0, aw);
        if (s.count == 0) bad(aw + " has no elements");
        if (offset > view_length || element > view_length - offset ||
            s.count - 1 > (view_length - offset - element) / s.stride)
            bad(aw + " reaches beyond its bufferView");
        s.data = reinterpret_cast<const unsigned char*>(bin_.data()) + view_offset + offset;
        return s;
    }

    void add_mesh(std::size_t m, const Affine& world) {
        const std::string what = "mesh " + std::to_string(m);
        const json& mesh = object(array("meshes")[m], what);
        const json& prims = get(mesh, "primitives");
        if (!prims.is_array()) bad(what + " has no primitives");
        const Affine to_mm =
            Affine::scaling({kMillimetresPerMetre, kMillimetresPerMetre, kMillimetresPerMetre}).compose(world);
        const bool mirror = to_mm.determinant() < 0;
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const std::string pw = what + " primitive " + std::to_string(p);
            const json& prim = object(prims[p], pw);
            const std::size_t mode = number(prim, "mode", 4, pw);
            if (mode < 4) {
                ++skipped_primitives_;
                continue;
            }
            if (mode > 6) bad(pw + ": unknown mode " + std::to_string(mode));
            if (get(get(prim, "extensions"), "KHR_draco_mesh_compression").is_object())
                bad(pw + ": Draco compression is not supported");
            const json& attributes = get(prim, "attributes");
            if (!attributes.is_object() || !attributes.contains("POSITION")) bad(pw + " has no POSITION");
            const Strided pos = accessor(index(attributes, "POSITION", array("accessors").size(), pw), pw);
            if (pos.component != 5126 || pos.stride < 12) bad(pw + ": POSITION must be float VEC3");

            // Instancing could multiply a small file into a huge mesh: at most one position and one
            // triangle per byte of the file, however often a mesh is used.
            positions_read_ += pos.count;
            if (positions_read_ > file_bytes_)
                bad("the scene instantiates more vertices than a file of this size can hold");
            std::vector<std::uint32_t> corner;  // the welded vertex of each position
            corner.reserve(pos.count);
            for (std::size_t i = 0; i < pos.count; ++i) {
                float f[3];
                std::memcpy(f, pos.data + i * pos.stride, sizeof f);
                if constexpr (std::endian::native == std::endian::big) bad("GLB reading needs a little-endian machine");
                const Vec3 v{f[0], f[1], f[2]};
                if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                    bad(pw + ": position " + std::to_string(i) + " is not a finite number");
                corner.push_back(welder_.add(to_mm.apply(v), {}));
            }

            std::vector<std::uint32_t> order;
            if (prim.contains("indices")) {
                const Strided idx = accessor(index(prim, "indices", array("accessors").size(), pw), pw);
                if (idx.component != 5121 && idx.component != 5123 && idx.component != 5125)
                    bad(pw + ": indices must be unsigned integers");
                if (idx.count > file_bytes_) bad(pw + " has more indices than the file can hold");
                order.reserve(idx.count);
                for (std::size_t i = 0; i < idx.count; ++i) {
                    const unsigned char* q = idx.data + i * idx.stride;
                    std::uint32_t k = 0;
                    if (idx.component == 5121)
                        k = q[0];
                    else if (idx.component == 5123)
                        k = static_cast<std::uint32_t>(q[0] | (q[1] << 8));
                    else
                        std::memcpy(&k, q, 4);
                    if (k >= pos.count)
                        bad(pw + ": index " + std::to_string(k) + " is out of range (" + std::to_string(pos.count) +
                            " positions)");
                    order.push_back(k);
                }
            } else {
                order.resize(pos.count);
                for (std::size_t i = 0; i < pos.count; ++i) order[i] = static_cast<std::uint32_t>(i);
            }

            const std::size_t n = order.size();
            const std::size_t triangles = mode == 4 ? n / 3 : (n >= 3 ? n - 2 : 0);
            if (builder_.num_triangles() + triangles > file_bytes_)
                bad("the scene instantiates more triangles than a file of this size can hold");
            auto add = [&](std::size_t a, std::size_t b, std::size_t c) {
                std::uint32_t t[3] = {corner[order[a]], corner[order[b]], corner[order[c]]};
                if (mirror) std::swap(t[1], t[2]);
                builder_.add_triangle(t[0], t[1], t[2], {});
            };
            for (std::size_t i = 0; i < triangles; ++i) {
                if (mode == 4)
                    add(3 * i, 3 * i + 1, 3 * i + 2);
                else if (mode == 5)
                    (i % 2 == 0) ? add(i, i + 1, i + 2) : add(i + 1, i, i + 2);
                else
                    add(0, i + 1, i + 2);
            }
        }
    }

    const json& doc_;
    std::string_view bin_;
    const ReadContext& ctx_;
    SoupBuilder builder_;
    Welder welder_;
    std::size_t file_bytes_;
    std::size_t skipped_primitives_ = 0;
    std::size_t positions_read_ = 0;
};

// Deeply nested JSON could exhaust the stack of a recursive consumer: refuse it up front.
std::size_t json_depth(std::string_view text) {
    std::size_t depth = 0, deepest = 0;
    bool in_string = false, escape = false;
    for (char c : text) {
        if (in_string) {
            if (escape)
                escape = false;
            else if (c == '\\')
                escape = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace

TriangleSoup read_glb(std::string_view bytes, const ReadContext& ctx) {
    ByteReader in(bytes, ctx.name);
    if (bytes.size() < 12)
        fail(ctx.name, Place::offset(0), "too short for a GLB file (" + byte_size(bytes.size()) + ")");
    if (in.read<std::uint32_t>(false, "the header") != kMagic)
        fail(ctx.name, Place::offset(0), "not a GLB file (no glTF magic)");
    const std::uint32_t version = in.read<std::uint32_t>(false, "the header");
    if (version != 2)
        fail(ctx.name, Place::offset(4), "GLB version " + std::to_string(version) + " is not supported (only 2)");
    const std::uint32_t length = in.read<std::uint32_t>(false, "the header");
    if (length > bytes.size())
        fail(ctx.name, Place::offset(8),
             "the file is truncated: its header says " + byte_size(length) + ", it has " + byte_size(bytes.size()));
    if (length < 20)
        fail(ctx.name, Place::offset(8),
             "the header's length (" + std::to_string(length) + ") leaves no room for the JSON chunk");
    if (length < bytes.size())
        ctx.warnings.push_back("ignored " + byte_size(bytes.size() - length) + " after the GLB data");
    bytes = bytes.substr(0, length);
    in = ByteReader(bytes, ctx.name, 12);

    const std::size_t json_at = in.position();
    const std::uint32_t json_length = in.read<std::uint32_t>(false, "the JSON chunk header");
    if (in.read<std::uint32_t>(false, "the JSON chunk header") != kJson)
        fail(ctx.name, Place::offset(json_at + 4), "the first chunk is not JSON");
    in.need(json_length, "the JSON chunk");
    const std::string_view text = bytes.substr(in.position(), json_length);
    in.skip(json_length, "the JSON chunk");
    std::string_view bin;
    while (in.bytes_left() >= 8) {
        const std::size_t at = in.position();
        const std::uint32_t chunk_length = in.read<std::uint32_t>(false, "a chunk header");
        const std::uint32_t type = in.read<std::uint32_t>(false, "a chunk header");
        if (chunk_length > in.bytes_left())
            fail(ctx.name, Place::offset(at), "a chunk reaches beyond the end of the file");
        if (type == kBin && bin.empty()) bin = bytes.substr(in.position(), chunk_length);
        in.skip(chunk_length, "a chunk");
    }

    if (json_depth(text) > kMaxJsonDepth) fail(ctx.name, Place::offset(json_at), "the JSON is nested too deeply");
    const json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object())
        fail(ctx.name, Place::offset(json_at + 8), "the JSON chunk is not a valid JSON object");
    if (get(doc, "extensionsRequired").is_array() && !get(doc, "extensionsRequired").empty())
        fail(ctx.name, {},
             "the file requires glTF extensions EasyToy does not support (" + get(doc, "extensionsRequired").dump() +
                 ")");
    return GlbReader(doc, bin, ctx, bytes.size()).run();
}

}  // namespace easytoy::io_detail
