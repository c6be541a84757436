#include "core/mesh/io_stl.h"

#include <algorithm>
#include <ostream>

#include "core/util/atomic_file.h"

namespace easytoy::io_detail {
namespace {

constexpr std::size_t kHeader = 84;  // 80 bytes of text, a uint32 triangle count
constexpr std::size_t kRecord = 50;  // normal, three corners (12 floats), uint16 attribute

TriangleSoup read_binary(std::string_view bytes, const ReadContext& ctx) {
    if (bytes.size() < kHeader)
        fail(ctx.name, Place::offset(0),
             "too short for a binary STL (" + byte_size(bytes.size()) + "; the header alone takes 84 bytes)");
    SoupBuilder builder(ctx);
    ByteReader in(bytes, ctx.name, 80);
    const std::uint32_t count = in.read<std::uint32_t>(false, "the triangle count");
    const std::size_t body = bytes.size() - kHeader;
    if (static_cast<std::size_t>(count) > body / kRecord)
        fail(ctx.name, Place::offset(80),
             "the file is truncated: its header announces " + count_of(count, "triangle") + " (" +
                 byte_size(kHeader + std::size_t{count} * kRecord) + ") but it has " + byte_size(bytes.size()));
    if (count == 0) fail(ctx.name, Place::offset(80), "the STL has no triangles");
    builder.reserve_faces(count, body, kRecord, Place::offset(80));
    builder.reserve_vertices(std::min<std::size_t>(count / 2 + 8, ctx.options.max_vertices), body, 0,
                             Place::offset(80));
    if (const std::size_t extra = body - std::size_t{count} * kRecord; extra > 0)
        ctx.warnings.push_back("ignored " + byte_size(extra) + " after the last triangle");
    Welder welder(builder);
    welder.reserve(count / 2 + 8);
    for (std::uint32_t t = 0; t < count; ++t) {
        const Place at = Place::offset(in.position());
        in.skip(12, "a normal");
        std::uint32_t c[3];
        for (std::uint32_t& corner : c) {
            Vec3 p;
            for (int i = 0; i < 3; ++i) p[i] = in.read<float>(false, "a corner");
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                fail(ctx.name, at, "triangle " + std::to_string(t) + " has a coordinate that is not a finite number");
            corner = welder.add(p, at);
        }
        in.skip(2, "an attribute");
        builder.add_triangle(c[0], c[1], c[2], at);
    }
    return builder.finish();
}

TriangleSoup read_ascii(std::string_view bytes, const ReadContext& ctx) {
    SoupBuilder builder(ctx);
    Welder welder(builder);
    TokenStream in(bytes);
    auto expect = [&](std::string_view word) {
        const std::string_view t = in.next();
        if (t != word)
            fail(ctx.name, Place::line(in.line()),
                 "expected '" + std::string(word) + "', found " +
                     (t.empty() ? std::string("the end of the file") : quoted(t)));
    };
    expect("solid");
    in.rest_of_line();
    std::vector<std::uint32_t> corners;
    std::size_t facets = 0;
    while (true) {
        std::string_view t = in.next();
        if (t.empty()) break;  // a missing endsolid is harmless
        if (t == "endsolid") {
            in.rest_of_line();
            t = in.next();
            if (t.empty()) break;
            if (t != "solid")
                fail(ctx.name, Place::line(in.line()), "expected 'solid' or the end of the file, found " + quoted(t));
            in.rest_of_line();
            continue;
        }
        if (t != "facet") fail(ctx.name, Place::line(in.line()), "expected 'facet' or 'endsolid', found " + quoted(t));
        const Place facet = Place::line(in.line());
        expect("normal");
        for (int i = 0; i < 3; ++i)  // exporters write "nan" normals for slivers: not used anyway
            if (in.next().empty()) fail(ctx.name, Place::line(in.line()), "the file ends inside a facet");
        expect("outer");
        expect("loop");
        corners.clear();
        for (t = in.next(); t == "vertex"; t = in.next()) {
            const Place here = Place::line(in.line());
            Vec3 p;
            for (int i = 0; i < 3; ++i) {
                const std::string_view v = in.next();
                const auto value = parse_double(v, ctx.name, here);
                if (!value)
                    fail(ctx.name, here,
                         "vertex coordinate " + (v.empty() ? std::string("missing") : quoted(v)) + " is not a number");
                p[i] = *value;
            }
            corners.push_back(welder.add(p, here));
        }
        if (t != "endloop")
            fail(ctx.name, Place::line(in.line()),
                 "expected 'vertex' or 'endloop', found " +
                     (t.empty() ? std::string("the end of the file") : quoted(t)));
        expect("endfacet");
        if (corners.size() < 3)
            fail(ctx.name, facet, "a facet needs three vertices, this one has " + std::to_string(corners.size()));
        builder.add_polygon(corners, facet);
        ++facets;
    }
    if (facets == 0) fail(ctx.name, {}, "the STL has no facets");
    return builder.finish();
}

}  // namespace

TriangleSoup read_stl(std::string_view bytes, const ReadContext& ctx) {
    std::size_t start = 0;
    while (start < bytes.size() &&
           (bytes[start] == ' ' || bytes[start] == '\t' || bytes[start] == '\r' || bytes[start] == '\n'))
        ++start;
    const bool solid = bytes.substr(start, 5) == "solid";
    bool exact_binary = false;
    if (bytes.size() >= kHeader) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
        exact_binary = bytes.size() == kHeader + std::size_t{count} * kRecord;
    }
    if (solid && !exact_binary && !looks_binary(bytes)) return read_ascii(bytes, ctx);
    return read_binary(bytes, ctx);
}

void write_stl(const TriangleSoup& soup, const std::filesystem::path& path) {
    if (soup.triangles.size() > 0xffffffffULL) throw InvalidInput("STL export: more than 2^32 triangles");
    write_file_atomically(path, [&](std::ostream& out) {
        // The header must not start with "solid", or readers take the file for ascii.
        char header[80] = {};
        const std::string text = std::string("EasyToy ") + EASYTOY_VERSION + " binary STL, units: millimetres";
        std::copy_n(text.begin(), std::min<std::size_t>(text.size(), sizeof header), header);  // not a C string
        LittleEndianWriter w(out);
        w.bytes(header, sizeof header);
        w.put(static_cast<std::uint32_t>(soup.triangles.size()));
        for (const auto& t : soup.triangles) {
            const Vec3 a = soup.vertices[t[0]], b = soup.vertices[t[1]], c = soup.vertices[t[2]];
            const Vec3 n = normalized(cross(b - a, c - a));
            for (int i = 0; i < 3; ++i) w.put(static_cast<float>(n[i]));
            for (const Vec3& p : {a, b, c})
                for (int i = 0; i < 3; ++i) w.put(static_cast<float>(p[i]));
            w.put(std::uint16_t{0});
        }
    });
}

}  // namespace easytoy::io_detail
