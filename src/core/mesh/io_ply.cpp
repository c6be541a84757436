#include "core/mesh/io_ply.h"

#include <limits>
#include <ostream>

#include "core/util/atomic_file.h"

namespace easytoy::io_detail {
namespace {

enum class PlyType { kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

std::optional<PlyType> parse_type(std::string_view s) {
    if (s == "char" || s == "int8") return PlyType::kI8;
    if (s == "uchar" || s == "uint8") return PlyType::kU8;
    if (s == "short" || s == "int16") return PlyType::kI16;
    if (s == "ushort" || s == "uint16") return PlyType::kU16;
    if (s == "int" || s == "int32") return PlyType::kI32;
    if (s == "uint" || s == "uint32") return PlyType::kU32;
    if (s == "float" || s == "float32") return PlyType::kF32;
    if (s == "double" || s == "float64") return PlyType::kF64;
    return std::nullopt;
}

std::size_t size_of(PlyType t) {
    switch (t) {
        case PlyType::kI8:
        case PlyType::kU8:
            return 1;
        case PlyType::kI16:
        case PlyType::kU16:
            return 2;
        case PlyType::kI32:
        case PlyType::kU32:
        case PlyType::kF32:
            return 4;
        case PlyType::kF64:
            return 8;
    }
    return 1;
}

bool is_integer(PlyType t) {
    return t != PlyType::kF32 && t != PlyType::kF64;
}

struct Property {
    std::string name;
    PlyType type = PlyType::kF32;
    bool is_list = false;
    PlyType count_type = PlyType::kU8;
};

struct Element {
    std::string name;
    std::size_t count = 0;
    std::size_t line = 0;
    std::vector<Property> properties;
};

enum class Format { kAscii, kLittle, kBig };

struct Header {
    Format format = Format::kAscii;
    std::vector<Element> elements;
    std::size_t data_offset = 0;
    std::size_t data_line = 0;
};

Header parse_header(std::string_view bytes, const ReadContext& ctx) {
    LineReader lines(bytes);
    std::string_view line;
    if (!lines.next(line) || line != "ply") fail(ctx.name, Place::line(1), "not a PLY file (it must start with 'ply')");
    Header h;
    bool have_format = false;
    while (true) {
        if (!lines.next(line)) fail(ctx.name, {}, "the PLY header has no end_header");
        const Place here = Place::line(lines.line_number());
        Tokens t(line);
        const std::string_view key = t.next();
        if (key == "end_header") break;
        if (key == "comment" || key == "obj_info" || key.empty()) continue;
        if (key == "format") {
            const std::string_view f = t.next();
            if (f == "ascii")
                h.format = Format::kAscii;
            else if (f == "binary_little_endian")
                h.format = Format::kLittle;
            else if (f == "binary_big_endian")
                h.format = Format::kBig;
            else
                fail(ctx.name, here, "unknown PLY format " + quoted(f));
            if (t.next() != "1.0") fail(ctx.name, here, "only PLY version 1.0 is supported");
            have_format = true;
        } else if (key == "element") {
            Element e;
            e.name = std::string(t.next());
            const std::string_view count = t.next();
            const auto n = parse_int(count);
            if (e.name.empty() || !n || *n < 0)
                fail(ctx.name, here, "an element needs a name and a count, not " + quoted(line));
            e.count = static_cast<std::size_t>(*n);
            e.line = lines.line_number();
            h.elements.push_back(std::move(e));
        } else if (key == "property") {
            if (h.elements.empty()) fail(ctx.name, here, "a property before any element");
            Property p;
            std::string_view type = t.next();
            if (type == "list") {
                p.is_list = true;
                const auto ct = parse_type(t.next());
                if (!ct || !is_integer(*ct)) fail(ctx.name, here, "a list needs an integer count type");
                p.count_type = *ct;
                type = t.next();
            }
            const auto pt = parse_type(type);
            if (!pt) fail(ctx.name, here, "unknown property type " + quoted(type));
            p.type = *pt;
            p.name = std::string(t.next());
            if (p.name.empty()) fail(ctx.name, here, "a property needs a name");
            h.elements.back().properties.push_back(std::move(p));
        } else {
            fail(ctx.name, here, "unknown PLY header line " + quoted(line));
        }
    }
    if (!have_format) fail(ctx.name, {}, "the PLY header has no format line");
    h.data_offset = lines.position();
    h.data_line = lines.line_number() + 1;
    return h;
}

// Reads one value of a property from ascii tokens or binary bytes.
class ValueReader {
public:
    ValueReader(std::string_view bytes, const Header& h, const ReadContext& ctx)
        : ctx_(ctx),
          format_(h.format),
          bin_(bytes, ctx.name, h.data_offset),
          text_(bytes.substr(h.data_offset), h.data_line) {}

    Place place() const {
        return format_ == Format::kAscii ? Place::line(text_.line()) : Place::offset(bin_.position());
    }
    std::size_t bytes_left() const { return format_ == Format::kAscii ? text_.bytes_left() : bin_.bytes_left(); }
    bool ascii() const { return format_ == Format::kAscii; }

    double real(PlyType t) {
        if (format_ == Format::kAscii) {
            const std::string_view tok = next_token();
            const auto v = parse_double(tok, ctx_.name, place());
            if (!v) fail(ctx_.name, place(), quoted(tok) + " is not a number");
            return *v;
        }
        return binary(t);
    }
    std::int64_t integer(PlyType t) {
        if (format_ == Format::kAscii) {
            const std::string_view tok = next_token();
            const auto v = parse_int(tok);
            if (!v) fail(ctx_.name, place(), quoted(tok) + " is not an integer");
            return *v;
        }
        return static_cast<std::int64_t>(binary(t));
    }
    void skip(PlyType t) {
        if (format_ == Format::kAscii)
            next_token();
        else
            bin_.skip(size_of(t), "a value");
    }
    //! Checks that `n` more values of type `t` can be in the rest of the file.
    void need(std::size_t n, PlyType t, std::string_view what) {
        const std::size_t each = ascii() ? 2 : size_of(t);
        if (n > bytes_left() / each)
            fail(ctx_.name, place(),
                 std::string(what) + " announces " + std::to_string(n) +
                     " values, more than the rest of the file holds");
    }

private:
    std::string_view next_token() {
        const std::string_view tok = text_.next();
        if (tok.empty()) fail(ctx_.name, place(), "the file ends before all the elements announced in the header");
        return tok;
    }
    double binary(PlyType t) {
        const bool big = format_ == Format::kBig;
        switch (t) {
            case PlyType::kI8:
                return bin_.read<std::int8_t>(big, "a value");
            case PlyType::kU8:
                return bin_.read<std::uint8_t>(big, "a value");
            case PlyType::kI16:
                return bin_.read<std::int16_t>(big, "a value");
            case PlyType::kU16:
                return bin_.read<std::uint16_t>(big, "a value");
            case PlyType::kI32:
                return bin_.read<std::int32_t>(big, "a value");
            case PlyType::kU32:
                return bin_.read<std::uint32_t>(big, "a value");
            case PlyType::kF32:
                return bin_.read<float>(big, "a value");
            case PlyType::kF64:
                return bin_.read<double>(big, "a value");
        }
        return 0;
    }

    const ReadContext& ctx_;
    Format format_;
    ByteReader bin_;
    TokenStream text_;
};

}  // namespace

TriangleSoup read_ply(std::string_view bytes, const ReadContext& ctx) {
    const Header h = parse_header(bytes, ctx);
    SoupBuilder builder(ctx);

    // The least each element can take in the file, summed: a header cannot announce more than the
    // bytes after it hold.
    std::size_t left = bytes.size() - h.data_offset;
    for (const Element& e : h.elements) {
        std::size_t each = 0;
        for (const Property& p : e.properties)
            each += h.format == Format::kAscii ? 2 : (p.is_list ? size_of(p.count_type) : size_of(p.type));
        if (each == 0) continue;
        if (e.name == "vertex")
            builder.reserve_vertices(e.count, left, each, Place::line(e.line));
        else if (e.name == "face")
            builder.reserve_faces(e.count, left, each, Place::line(e.line));
        else if (e.count > left / each)
            fail(ctx.name, Place::line(e.line),
                 "the header announces " + std::to_string(e.count) + " " + e.name +
                     " elements, more than the file holds");
        left -= e.count * each;
    }

    ValueReader in(bytes, h, ctx);
    bool have_vertices = false, have_faces = false;
    std::int64_t max_index = -1;
    Place max_index_place;
    std::vector<std::uint32_t> corners;
    for (const Element& e : h.elements) {
        if (e.properties.empty()) continue;
        const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
        int xyz[3] = {-1, -1, -1};
        int list = -1;
        for (std::size_t i = 0; i < e.properties.size(); ++i) {
            const Property& p = e.properties[i];
            if (is_vertex && !p.is_list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
                xyz[p.name[0] - 'x'] = static_cast<int>(i);
            if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index"))
                list = static_cast<int>(i);
        }
        if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
            fail(ctx.name, Place::line(e.line), "the vertex element has no scalar x, y and z");
        if (is_face && list < 0) fail(ctx.name, Place::line(e.line), "the face element has no list vertex_indices");
        if (is_face && !is_integer(e.properties[static_cast<std::size_t>(list)].type))
            fail(ctx.name, Place::line(e.line), "vertex_indices must be integers");
        have_vertices |= is_vertex;
        have_faces |= is_face;

        for (std::size_t r = 0; r < e.count; ++r) {
            const Place record = in.place();
            Vec3 p;
            corners.clear();
            for (std::size_t i = 0; i < e.properties.size(); ++i) {
                const Property& prop = e.properties[i];
                if (prop.is_list) {
                    const std::int64_t n = in.integer(prop.count_type);
                    if (n < 0) fail(ctx.name, record, "a list with a negative length");
                    in.need(static_cast<std::size_t>(n), prop.type, "a list");
                    const bool keep = static_cast<int>(i) == list;
                    for (std::int64_t k = 0; k < n; ++k) {
                        if (!keep) {
                            in.skip(prop.type);
                            continue;
                        }
                        const std::int64_t index = in.integer(prop.type);
                        if (index < 0)
                            fail(ctx.name, record, "face " + std::to_string(r) + " has a negative vertex index");
                        if (index >= static_cast<std::int64_t>(ctx.options.max_vertices))
                            fail(ctx.name, record,
                                 "face " + std::to_string(r) + " has vertex index " + std::to_string(index) +
                                     ", out of range");
                        if (index > max_index) {
                            max_index = index;
                            max_index_place = record;
                        }
                        corners.push_back(static_cast<std::uint32_t>(index));
                    }
                } else if (is_vertex && (static_cast<int>(i) == xyz[0] || static_cast<int>(i) == xyz[1] ||
                                         static_cast<int>(i) == xyz[2])) {
                    const Place at = in.place();
                    const double v = in.real(prop.type);
                    if (!std::isfinite(v))
                        fail(ctx.name, at,
                             "vertex " + std::to_string(r) + " has a coordinate that is not a finite number");
                    p[prop.name[0] - 'x'] = v;
                } else {
                    in.skip(prop.type);
                }
            }
            if (is_vertex) builder.add_vertex(p, record);
            if (is_face) {
                if (corners.size() < 3)
                    fail(ctx.name, record,
                         "face " + std::to_string(r) + " has " + std::to_string(corners.size()) +
                             " corners, a face needs three");
                builder.add_polygon(corners, record);
            }
        }
    }
    if (!have_vertices) fail(ctx.name, {}, "the PLY file has no vertex element");
    if (!have_faces || builder.num_triangles() == 0)
        fail(ctx.name, {}, "the PLY file has no faces (a point cloud is not a mesh)");
    if (max_index >= static_cast<std::int64_t>(builder.num_vertices()))
        fail(ctx.name, max_index_place,
             "vertex index " + std::to_string(max_index) + " is out of range (the file has " +
                 count_of(builder.num_vertices(), "vertex", "vertices") + ")");
    return builder.finish();
}

void write_ply(const TriangleSoup& soup, const std::vector<Color>* colors, const std::filesystem::path& path) {
    if (soup.vertices.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw InvalidInput("PLY export: more vertices than a PLY int index holds");
    write_file_atomically(path, [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\ncomment EasyToy " << EASYTOY_VERSION
            << ", units: millimetres\nelement vertex " << soup.vertices.size()
            << "\nproperty double x\nproperty double y\nproperty double z\n";
        if (colors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
        out << "element face " << soup.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
        LittleEndianWriter w(out);
        for (std::size_t i = 0; i < soup.vertices.size(); ++i) {
            const Vec3 p = soup.vertices[i];
            w.put(p.x);
            w.put(p.y);
            w.put(p.z);
            if (colors) {
                const Color c = (*colors)[i];
                w.put(c.r);
                w.put(c.g);
                w.put(c.b);
            }
        }
        for (const auto& t : soup.triangles) {
            w.put(std::uint8_t{3});
            for (std::uint32_t i : t) w.put(static_cast<std::int32_t>(i));
        }
    });
}

}  // namespace easytoy::io_detail
