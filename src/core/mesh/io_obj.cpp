#include "core/mesh/io_obj.h"

#include <ostream>
#include <set>

#include "core/util/atomic_file.h"

namespace easytoy::io_detail {
namespace {

bool is_text_byte(unsigned char c) {
    return c >= 0x20 || c == '\t' || c == '\v' || c == '\f';
}

}  // namespace

TriangleSoup read_obj(std::string_view bytes, const ReadContext& context) {
    SoupBuilder builder(context);
    LineReader lines(bytes);
    std::string_view line;
    std::vector<std::uint32_t> corners;
    // Positive indices may point forward; the largest one is checked at the end, at its line.
    std::uint64_t max_index = 0;
    std::size_t max_index_line = 0;
    std::size_t faces = 0;

    while (lines.next(line)) {
        const std::size_t n = lines.line_number();
        const Place here = Place::line(n);
        for (char c : line)
            if (!is_text_byte(static_cast<unsigned char>(c)))
                fail(context.name, here, "this is not a text OBJ file (byte " + quoted(std::string_view(&c, 1)) + ")");
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        Tokens tokens(line);
        const std::string_view key = tokens.next();
        if (key == "v") {
            Vec3 p;
            for (int i = 0; i < 3; ++i) {
                const std::string_view t = tokens.next();
                if (t.empty()) fail(context.name, here, "a vertex needs three coordinates");
                const auto value = parse_double(t, context.name, here);
                if (!value) fail(context.name, here, "coordinate " + quoted(t) + " is not a number");
                p[i] = *value;
            }
            builder.add_vertex(p, here);
        } else if (key == "f") {
            corners.clear();
            for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
                const std::string_view head = t.substr(0, t.find('/'));
                const auto index = parse_int(head);
                if (!index) fail(context.name, here, "face corner " + quoted(t) + " is not a vertex index");
                const std::int64_t have = static_cast<std::int64_t>(builder.num_vertices());
                std::int64_t zero_based = 0;
                if (*index > 0) {
                    zero_based = *index - 1;
                    if (zero_based >= static_cast<std::int64_t>(context.options.max_vertices))
                        fail(context.name, here, "vertex index " + std::to_string(*index) + " is out of range");
                    if (static_cast<std::uint64_t>(*index) > max_index) {
                        max_index = static_cast<std::uint64_t>(*index);
                        max_index_line = n;
                    }
                } else if (*index < 0) {
                    zero_based = have + *index;
                    if (zero_based < 0)
                        fail(context.name, here,
                             "vertex index " + std::to_string(*index) + " is out of range (only " +
                                 count_of(static_cast<std::size_t>(have), "vertex", "vertices") + " so far)");
                } else {
                    fail(context.name, here, "vertex index 0 is invalid (OBJ counts from 1)");
                }
                corners.push_back(static_cast<std::uint32_t>(zero_based));
                if (corners.size() > context.options.max_vertices)
                    fail(context.name, here, "a face with more corners than the vertex limit");
            }
            if (corners.size() < 3)
                fail(context.name, here,
                     "a face needs at least three corners, this one has " + std::to_string(corners.size()));
            builder.add_polygon(corners, here);
            ++faces;
        }
        // Every other statement (vt, vn, vp, usemtl, mtllib, o, g, s, l, p, ...) carries nothing
        // EasyToy uses.
    }
    if (max_index > builder.num_vertices())
        fail(context.name, Place::line(max_index_line),
             "vertex index " + std::to_string(max_index) + " is out of range (the file has " +
                 count_of(builder.num_vertices(), "vertex", "vertices") + ")");
    if (faces == 0)
        fail(context.name, {}, builder.num_vertices() == 0 ? "no vertices and no faces (not an OBJ mesh)" : "no faces");
    return builder.finish();
}

void write_obj(const std::vector<PlacedSoup>& parts, const std::filesystem::path& path, bool write_mtl) {
    // Unique material names, one per object.
    std::vector<std::string> names;
    std::set<std::string> used;
    for (const PlacedSoup& p : parts) {
        std::string base = safe_name(p.name, "object"), name = base;
        for (int k = 2; used.count(name); ++k) name = base + "_" + std::to_string(k);
        used.insert(name);
        names.push_back(name);
    }
    std::filesystem::path mtl = path;
    mtl.replace_extension(".mtl");
    if (write_mtl) {
        write_file_atomically(mtl, [&](std::ostream& out) {
            out << "# EasyToy " << EASYTOY_VERSION << " materials: Kd is the base colour (sRGB)\n";
            for (std::size_t i = 0; i < parts.size(); ++i) {
                const Color c = parts[i].color;
                out << "newmtl " << names[i] << "\nKa 0 0 0\nKd " << format_double(c.r / 255.0) << ' '
                    << format_double(c.g / 255.0) << ' ' << format_double(c.b / 255.0)
                    << "\nKs 0 0 0\nd 1\nillum 1\n\n";
            }
        });
    }
    write_file_atomically(path, [&](std::ostream& out) {
        out << "# EasyToy " << EASYTOY_VERSION << ", units: millimetres\n";
        if (write_mtl) out << "mtllib " << mtl.filename().string() << '\n';
        std::uint64_t base = 1;
        std::string line;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const TriangleSoup& s = parts[i].soup;
            out << "o " << names[i] << '\n';
            if (write_mtl) out << "usemtl " << names[i] << '\n';
            for (const Vec3& p : s.vertices) {
                line = "v ";
                line += format_double(p.x);
                line += ' ';
                line += format_double(p.y);
                line += ' ';
                line += format_double(p.z);
                line += '\n';
                out << line;
            }
            for (const auto& t : s.triangles)
                out << "f " << (t[0] + base) << ' ' << (t[1] + base) << ' ' << (t[2] + base) << '\n';
            base += s.vertices.size();
        }
    });
}

}  // namespace easytoy::io_detail
