#include "core/mesh/io_common.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace easytoy::io_detail {

void fail(std::string_view name, Place place, const std::string& reason) {
    std::string msg(name);
    msg += ": ";
    if (place.kind == Place::kLine) msg += "line " + std::to_string(place.value) + ": ";
    if (place.kind == Place::kOffset) msg += "byte offset " + std::to_string(place.value) + ": ";
    throw IoError(msg + reason);
}

std::string count_of(std::size_t n, std::string_view word, std::string_view plural_word) {
    std::string s = std::to_string(n) + " ";
    if (n == 1) return s + std::string(word);
    return s + (plural_word.empty() ? std::string(word) + "s" : std::string(plural_word));
}

std::string byte_size(std::size_t bytes) {
    char buf[64];
    if (bytes < 10'000) return std::to_string(bytes) + " bytes";
    if (bytes < 10'000'000) {
        std::snprintf(buf, sizeof buf, "%.1f KB", static_cast<double>(bytes) / 1e3);
    } else if (bytes < 10'000'000'000ULL) {
        std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
    } else {
        std::snprintf(buf, sizeof buf, "%.1f GB", static_cast<double>(bytes) / 1e9);
    }
    return buf;
}

std::string format_double(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string quoted(std::string_view token) {
    std::string s = "'";
    const std::size_t n = std::min<std::size_t>(token.size(), 32);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c < 0x20 || c >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            s += buf;
        } else {
            s += static_cast<char>(c);
        }
    }
    if (token.size() > n) s += "...";
    return s + "'";
}

std::optional<double> parse_double(std::string_view token, std::string_view name, Place place) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty()) return std::nullopt;
    double v = 0;
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ptr != token.data() + token.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {
        // Underflow is harmless (the value is ~0); overflow is not. The magnitude is below 1 when
        // the exponent is negative or the integer part is all zeros.
        const std::size_t e = token.find_first_of("eE");
        const std::string_view mantissa = token.substr(0, e);
        const bool negative_exponent = e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
        const std::string_view integer_part = mantissa.substr(0, mantissa.find('.'));
        const bool small = negative_exponent || integer_part.find_first_of("123456789") == std::string_view::npos;
        if (small) return token.front() == '-' ? -0.0 : 0.0;
        fail(name, place, "the number " + quoted(token) + " is out of range");
    }
    if (ec != std::errc()) return std::nullopt;
    if (!std::isfinite(v)) fail(name, place, "coordinate " + quoted(token) + " is not a finite number");
    return v;
}

std::optional<std::int64_t> parse_int(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (token.empty() || ec != std::errc() || ptr != token.data() + token.size()) return std::nullopt;
    return v;
}

// ---------------------------------------------------------------------------------------------

void SoupBuilder::reserve_vertices(std::size_t announced, std::size_t bytes_left, std::size_t min_bytes_each,
                                   Place place) {
    if (announced > context_.options.max_vertices)
        fail(context_.name, place,
             "the file announces " + count_of(announced, "vertex", "vertices") + ", more than the limit of " +
                 std::to_string(context_.options.max_vertices));
    if (min_bytes_each > 0 && announced > bytes_left / min_bytes_each)
        fail(context_.name, place,
             "the file announces " + count_of(announced, "vertex", "vertices") + ", which need at least " +
                 byte_size(announced * min_bytes_each) + ", but only " + byte_size(bytes_left) + " follow");
    soup_.vertices.reserve(soup_.vertices.size() + announced);
}

void SoupBuilder::reserve_faces(std::size_t announced, std::size_t bytes_left, std::size_t min_bytes_each,
                                Place place) {
    if (announced > context_.options.max_faces)
        fail(context_.name, place,
             "the file announces " + count_of(announced, "face") + ", more than the limit of " +
                 std::to_string(context_.options.max_faces));
    if (min_bytes_each > 0 && announced > bytes_left / min_bytes_each)
        fail(context_.name, place,
             "the file announces " + count_of(announced, "face") + ", which need at least " +
                 byte_size(announced * min_bytes_each) + ", but only " + byte_size(bytes_left) + " follow");
    soup_.triangles.reserve(soup_.triangles.size() + announced);
}

std::uint32_t SoupBuilder::add_vertex(Vec3 p, Place place) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(context_.name, place, "a vertex coordinate is not a finite number");
    if (soup_.vertices.size() >= context_.options.max_vertices)
        fail(context_.name, place,
             "more than " + std::to_string(context_.options.max_vertices) + " vertices (the limit)");
    soup_.vertices.push_back(p);
    return static_cast<std::uint32_t>(soup_.vertices.size() - 1);
}

void SoupBuilder::check_face_limit(std::size_t more, Place place) {
    if (soup_.triangles.size() + more > context_.options.max_faces)
        fail(context_.name, place,
             "more than " + std::to_string(context_.options.max_faces) + " triangles (the limit)");
}

void SoupBuilder::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Place place) {
    if (a == b || b == c || a == c) {
        ++dropped_polygons_;
        return;
    }
    check_face_limit(1, place);
    soup_.triangles.push_back({a, b, c});
}

void SoupBuilder::add_polygon(std::span<const std::uint32_t> corners, Place place) {
    if (corners.size() == 3) return add_triangle(corners[0], corners[1], corners[2], place);
    // Drop repeated consecutive corners (also across the wrap-around).
    scratch_.clear();
    for (std::uint32_t c : corners)
        if (scratch_.empty() || scratch_.back() != c) scratch_.push_back(c);
    while (scratch_.size() > 1 && scratch_.back() == scratch_.front()) scratch_.pop_back();
    if (scratch_.size() < 3) {
        ++dropped_polygons_;
        return;
    }
    check_face_limit(scratch_.size() - 2, place);
    if (scratch_.size() == 3) {
        soup_.triangles.push_back({scratch_[0], scratch_[1], scratch_[2]});
        return;
    }
    const std::vector<std::uint32_t> poly = scratch_;
    ear_clip(poly, place);
}

void SoupBuilder::ear_clip(std::span<const std::uint32_t> poly, Place place) {
    const std::size_t n = poly.size();
    auto fan = [&](std::span<const std::uint32_t> p) {
        for (std::size_t i = 1; i + 1 < p.size(); ++i) add_triangle(p[0], p[i], p[i + 1], place);
    };
    for (std::uint32_t i : poly)
        if (i >= soup_.vertices.size()) return fan(poly);  // forward references: no geometry yet
    if (n > 256) {
        ++fanned_polygons_;
        return fan(poly);
    }
    // Newell normal, then project onto the plane of its largest component.
    Vec3 normal{};
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 a = soup_.vertices[poly[i]], b = soup_.vertices[poly[(i + 1) % n]];
        normal.x += (a.y - b.y) * (a.z + b.z);
        normal.y += (a.z - b.z) * (a.x + b.x);
        normal.z += (a.x - b.x) * (a.y + b.y);
    }
    const double ax = std::abs(normal.x), ay = std::abs(normal.y), az = std::abs(normal.z);
    if (ax + ay + az == 0) return fan(poly);
    const int drop = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    const bool flip = normal[drop] < 0;
    std::vector<Vec2> p2(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 p = soup_.vertices[poly[i]];
        p2[i] = flip ? Vec2{p[v], p[u]} : Vec2{p[u], p[v]};
    }
    std::vector<std::size_t> left(n);
    for (std::size_t i = 0; i < n; ++i) left[i] = i;
    auto inside = [&](Vec2 q, Vec2 a, Vec2 b, Vec2 c) {
        return cross(b - a, q - a) >= 0 && cross(c - b, q - b) >= 0 && cross(a - c, q - c) >= 0;
    };
    while (left.size() > 3) {
        bool clipped = false;
        const std::size_t m = left.size();
        for (std::size_t k = 0; k < m && !clipped; ++k) {
            const std::size_t ia = left[(k + m - 1) % m], ib = left[k], ic = left[(k + 1) % m];
            const Vec2 a = p2[ia], b = p2[ib], c = p2[ic];
            if (cross(b - a, c - b) <= 0) continue;  // reflex or flat corner
            bool ear = true;
            for (std::size_t j : left) {
                if (j == ia || j == ib || j == ic) continue;
                const Vec2 q = p2[j];
                if (q == a || q == b || q == c) continue;
                if (inside(q, a, b, c)) {
                    ear = false;
                    break;
                }
            }
            if (!ear) continue;
            add_triangle(poly[ia], poly[ib], poly[ic], place);
            left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
            clipped = true;
        }
        if (!clipped) {  // degenerate or self-crossing outline: a fan of what is left
            std::vector<std::uint32_t> rest;
            rest.reserve(left.size());
            for (std::size_t j : left) rest.push_back(poly[j]);
            return fan(rest);
        }
    }
    add_triangle(poly[left[0]], poly[left[1]], poly[left[2]], place);
}

TriangleSoup SoupBuilder::finish() {
    if (dropped_polygons_ > 0)
        context_.warnings.push_back("dropped " + count_of(dropped_polygons_, "face") +
                                    " with fewer than three distinct corners");
    if (fanned_polygons_ > 0)
        context_.warnings.push_back("triangulated " + count_of(fanned_polygons_, "polygon") +
                                    " of more than 256 corners as a fan");
    return std::move(soup_);
}

// ---------------------------------------------------------------------------------------------

std::uint32_t Welder::add(Vec3 p, Place place) {
    Key k;
    for (int i = 0; i < 3; ++i) {
        const double v = p[i] == 0 ? 0.0 : p[i];  // -0 and 0 are the same point
        std::memcpy(&k[static_cast<std::size_t>(i)], &v, sizeof v);
    }
    auto [it, inserted] = index_.try_emplace(k, 0);
    if (inserted) it->second = builder_.add_vertex(p, place);
    return it->second;
}

std::size_t Welder::Hash::operator()(const Key& k) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::uint64_t v : k) h = (h ^ v) * 0x100000001b3ULL + (h >> 29);
    return static_cast<std::size_t>(h ^ (h >> 32));
}

// ---------------------------------------------------------------------------------------------

bool LineReader::next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find_first_of("\r\n", pos_);
    ++line_;
    if (end == std::string_view::npos) {
        line = text_.substr(pos_);
        pos_ = text_.size();
        return true;
    }
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (text_[end] == '\r' && pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    return true;
}

namespace {
bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}
}  // namespace

std::string_view Tokens::next() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_])) ++pos_;
    return line_.substr(start, pos_ - start);
}

std::string_view Tokens::rest() {
    std::size_t start = pos_, end = line_.size();
    while (start < end && is_space(line_[start])) ++start;
    while (end > start && is_space(line_[end - 1])) --end;
    pos_ = line_.size();
    return line_.substr(start, end - start);
}

std::string_view TokenStream::next() {
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == '\n') {
            ++line_;
        } else if (c == '\r') {
            if (pos_ + 1 >= text_.size() || text_[pos_ + 1] != '\n') ++line_;
        } else if (!is_space(c)) {
            break;
        }
        ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
}

std::string_view TokenStream::rest_of_line() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string_view rest = text_.substr(start, pos_ - start);
    while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
    while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    return rest;
}

bool looks_binary(std::string_view bytes) {
    const std::size_t n = std::min<std::size_t>(bytes.size(), 4096);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\v' && c != '\f') return true;
    }
    return false;
}

void ByteReader::need(std::size_t n, std::string_view what) const {
    if (n > bytes_left())
        fail(name_, Place::offset(pos_),
             "the file ends in the middle of " + std::string(what) + " (" + byte_size(n) + " needed, " +
                 byte_size(bytes_left()) + " left)");
}

// ---------------------------------------------------------------------------------------------

std::vector<PlacedSoup> place_objects(const std::vector<ExportObject>& objects, bool local) {
    std::vector<PlacedSoup> out;
    out.reserve(objects.size());
    for (const ExportObject& o : objects) {
        if (o.mesh == nullptr) throw InvalidInput("export: object '" + o.name + "' has no mesh");
        PlacedSoup part{o.name, o.base_color, o.mesh->to_soup()};
        if (!local && !o.to_world.is_identity()) {
            for (Vec3& p : part.soup.vertices) p = o.to_world.apply(p);
            if (o.to_world.determinant() < 0)
                for (auto& t : part.soup.triangles) std::swap(t[1], t[2]);
        }
        out.push_back(std::move(part));
    }
    return out;
}

TriangleSoup merge_soups(const std::vector<PlacedSoup>& parts, std::vector<Color>* vertex_colors) {
    TriangleSoup all;
    std::size_t nv = 0, nt = 0;
    for (const PlacedSoup& p : parts) {
        nv += p.soup.vertices.size();
        nt += p.soup.triangles.size();
    }
    if (nv > 0xffffffffULL) throw InvalidInput("export: more than 2^32 vertices");
    all.vertices.reserve(nv);
    all.triangles.reserve(nt);
    if (vertex_colors) vertex_colors->reserve(nv);
    for (const PlacedSoup& p : parts) {
        const auto base = static_cast<std::uint32_t>(all.vertices.size());
        all.vertices.insert(all.vertices.end(), p.soup.vertices.begin(), p.soup.vertices.end());
        for (const auto& t : p.soup.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
        if (vertex_colors) vertex_colors->insert(vertex_colors->end(), p.soup.vertices.size(), p.color);
    }
    return all;
}

std::string safe_name(std::string_view name, std::string_view fallback) {
    std::string s;
    for (char c : name) {
        const auto u = static_cast<unsigned char>(c);
        s += (u <= 0x20 || u == 0x7f || c == '#') ? '_' : c;
    }
    return s.empty() ? std::string(fallback) : s;
}

}  // namespace easytoy::io_detail
