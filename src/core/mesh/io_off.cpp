#include "core/mesh/io_off.h"

#include <ostream>

#include "core/util/atomic_file.h"

namespace easytoy::io_detail {
namespace {

// The next line with content, without its comment; false at the end.
bool next_content(LineReader& lines, std::string_view& line) {
    while (lines.next(line)) {
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        if (line.find_first_not_of(" \t\v\f") != std::string_view::npos) return true;
    }
    return false;
}

}  // namespace

TriangleSoup read_off(std::string_view bytes, const ReadContext& ctx) {
    if (looks_binary(bytes)) fail(ctx.name, {}, "not a text OFF file (binary OFF is not supported)");
    LineReader lines(bytes);
    std::string_view line;
    if (!next_content(lines, line)) fail(ctx.name, {}, "the file is empty");
    Tokens head(line);
    const std::string_view key = head.next();
    if (key.size() < 3 || key.substr(key.size() - 3) != "OFF" ||
        key.find_first_not_of("STCN4nOF") != std::string_view::npos)
        fail(ctx.name, Place::line(lines.line_number()), "not an OFF file (it must start with 'OFF')");
    if (key.find_first_of("4n") != std::string_view::npos)
        fail(ctx.name, Place::line(lines.line_number()), "only 3D OFF files are supported");

    // The counts: on the keyword's line or on the next line with content.
    std::string_view counts[3];
    Tokens* source = &head;
    Tokens next_line{{}};
    counts[0] = head.next();
    if (counts[0] == "BINARY") fail(ctx.name, Place::line(lines.line_number()), "binary OFF is not supported");
    if (counts[0].empty()) {
        if (!next_content(lines, line)) fail(ctx.name, {}, "the file ends before the vertex and face counts");
        next_line = Tokens(line);
        source = &next_line;
        counts[0] = source->next();
    }
    counts[1] = source->next();
    counts[2] = source->next();
    const Place count_place = Place::line(lines.line_number());
    const auto nv = parse_int(counts[0]), nf = parse_int(counts[1]);
    if (!nv || !nf || *nv < 0 || *nf < 0)
        fail(ctx.name, count_place, "expected the vertex and face counts, found " + quoted(line));

    SoupBuilder builder(ctx);
    // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n").
    builder.reserve_vertices(static_cast<std::size_t>(*nv), lines.bytes_left(), 6, count_place);
    builder.reserve_faces(static_cast<std::size_t>(*nf), lines.bytes_left(), 8, count_place);

    for (std::int64_t i = 0; i < *nv; ++i) {
        if (!next_content(lines, line))
            fail(ctx.name, Place::line(lines.line_number()),
                 "the file ends after " + count_of(static_cast<std::size_t>(i), "vertex", "vertices") + " of the " +
                     std::to_string(*nv) + " announced");
        const Place here = Place::line(lines.line_number());
        Tokens t(line);
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            const std::string_view tok = t.next();
            const auto v = parse_double(tok, ctx.name, here);
            if (!v)
                fail(ctx.name, here,
                     "vertex coordinate " + (tok.empty() ? std::string("missing") : quoted(tok)) + " is not a number");
            p[k] = *v;
        }
        builder.add_vertex(p, here);
    }
    std::vector<std::uint32_t> corners;
    for (std::int64_t i = 0; i < *nf; ++i) {
        if (!next_content(lines, line))
            fail(ctx.name, Place::line(lines.line_number()),
                 "the file ends after " + count_of(static_cast<std::size_t>(i), "face") + " of the " +
                     std::to_string(*nf) + " announced");
        const Place here = Place::line(lines.line_number());
        Tokens t(line);
        const std::string_view first = t.next();
        const auto n = parse_int(first);
        if (!n) fail(ctx.name, here, "expected a face's corner count, found " + quoted(first));
        if (*n < 3) fail(ctx.name, here, "a face needs at least three corners, this one has " + std::to_string(*n));
        if (static_cast<std::uint64_t>(*n) > line.size() / 2)
            fail(ctx.name, here, "the face announces " + std::to_string(*n) + " corners but the line is shorter");
        corners.clear();
        for (std::int64_t k = 0; k < *n; ++k) {
            const std::string_view tok = t.next();
            const auto index = parse_int(tok);
            if (!index)
                fail(ctx.name, here,
                     "face corner " + (tok.empty() ? std::string("missing") : quoted(tok)) + " is not a vertex index");
            if (*index < 0 || *index >= *nv)
                fail(ctx.name, here,
                     "vertex index " + std::to_string(*index) + " is out of range (the file has " +
                         count_of(static_cast<std::size_t>(*nv), "vertex", "vertices") + ")");
            corners.push_back(static_cast<std::uint32_t>(*index));
        }
        builder.add_polygon(corners, here);
    }
    if (*nf == 0) fail(ctx.name, count_place, "the OFF file has no faces");
    return builder.finish();
}

void write_off(const TriangleSoup& soup, const std::filesystem::path& path) {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "OFF\n# EasyToy " << EASYTOY_VERSION << ", units: millimetres\n"
            << soup.vertices.size() << ' ' << soup.triangles.size() << " 0\n";
        std::string line;
        for (const Vec3& p : soup.vertices) {
            line = format_double(p.x);
            line += ' ';
            line += format_double(p.y);
            line += ' ';
            line += format_double(p.z);
            line += '\n';
            out << line;
        }
        for (const auto& t : soup.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    });
}

}  // namespace easytoy::io_detail
