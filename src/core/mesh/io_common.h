// src/core/mesh/io_common.h — pieces shared by the mesh readers and writers (internal to
// src/core/mesh/io*.cpp; not part of the public API).
//
// Errors: every reader failure is an IoError "NAME: line N: reason" or "NAME: byte offset N:
// reason" so the user can find the place. Allocation: readers reserve only what the remaining
// bytes can hold (reserve_checked), so a header cannot make them allocate more than the file does.
#pragma once
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/mesh/io.h"
#include "core/mesh/mesh.h"
#include "core/util/errors.h"

namespace easytoy::io_detail {

//! A place in a file for messages: a line (text) or a byte offset (binary); none = whole file.
struct Place {
    enum Kind { kNone, kLine, kOffset } kind = kNone;
    std::size_t value = 0;
    static Place line(std::size_t n) { return {kLine, n}; }
    static Place offset(std::size_t n) { return {kOffset, n}; }
};

//! Throws IoError "NAME: line N: reason" (or byte offset, or just "NAME: reason").
[[noreturn]] void fail(std::string_view name, Place place, const std::string& reason);

//! "1 face", "3 faces"; `plural_word` defaults to word + "s".
std::string count_of(std::size_t n, std::string_view word, std::string_view plural_word = {});
//! "1.5 KB"-style sizes for messages.
std::string byte_size(std::size_t bytes);
//! Shortest decimal text that parses back to exactly `v` (std::to_chars).
std::string format_double(double v);
//! A printable form of a token for messages: at most 32 characters, control bytes as \xNN.
std::string quoted(std::string_view token);

//! Parses a whole token as a finite double (leading '+' allowed). nullopt if it is not a number;
//! throws (via fail) if it is a number but not finite (nan, inf, out of double's range).
std::optional<double> parse_double(std::string_view token, std::string_view name, Place place);
//! Parses a whole token as a signed 64-bit integer; nullopt if it is not one.
std::optional<std::int64_t> parse_int(std::string_view token);

//! What every reader gets: the name for messages, the limits, where to put warnings.
struct ReadContext {
    std::string_view name;
    const MeshReadOptions& options;
    std::vector<std::string>& warnings;
};

//! Collects vertices and polygons with the limits of MeshReadOptions, triangulating polygons by
//! ear clipping in their best-fit plane (a fan for polygons over 256 corners). Polygons with
//! fewer than three distinct corners are dropped and counted. Index ranges are the caller's job.
class SoupBuilder {
public:
    explicit SoupBuilder(const ReadContext& context) : context_(context) {}

    //! Reserves room for `announced` vertices, after checking the limit and that the `bytes_left`
    //! can hold them at `min_bytes_each`; otherwise fails at `place` naming the numbers.
    void reserve_vertices(std::size_t announced, std::size_t bytes_left, std::size_t min_bytes_each, Place place);
    //! Same for faces (triangles are reserved one per announced face).
    void reserve_faces(std::size_t announced, std::size_t bytes_left, std::size_t min_bytes_each, Place place);

    //! Adds a vertex; fails on a non-finite coordinate or when the limit is exceeded.
    std::uint32_t add_vertex(Vec3 p, Place place);
    //! Adds a polygon by vertex indices (already 0-based and checked, or checked later).
    void add_polygon(std::span<const std::uint32_t> corners, Place place);
    void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, Place place);

    std::size_t num_vertices() const { return soup_.vertices.size(); }
    std::size_t num_triangles() const { return soup_.triangles.size(); }
    TriangleSoup& soup() { return soup_; }
    //! Moves the soup out and adds the builder's warnings (dropped polygons) to the context.
    TriangleSoup finish();

private:
    void check_face_limit(std::size_t more, Place place);
    void ear_clip(std::span<const std::uint32_t> corners, Place place);

    ReadContext context_;
    TriangleSoup soup_;
    std::vector<std::uint32_t> scratch_;
    std::size_t dropped_polygons_ = 0;
    std::size_t fanned_polygons_ = 0;
};

//! Adds vertices through a builder, welding bit-equal positions (-0 equals 0) into one.
class Welder {
public:
    explicit Welder(SoupBuilder& builder) : builder_(builder) {}
    std::uint32_t add(Vec3 p, Place place);
    void reserve(std::size_t n) { index_.reserve(n); }

private:
    using Key = std::array<std::uint64_t, 3>;
    struct Hash {
        std::size_t operator()(const Key& k) const;
    };
    SoupBuilder& builder_;
    std::unordered_map<Key, std::uint32_t, Hash> index_;
};

//! Splits text into lines ("\n", "\r\n" or "\r"), counting from 1.
class LineReader {
public:
    explicit LineReader(std::string_view text, std::size_t first_line = 1) : text_(text), line_(first_line - 1) {}
    //! Next line without its terminator; false at the end.
    bool next(std::string_view& line);
    std::size_t line_number() const { return line_; }
    //! Bytes after the current line.
    std::size_t bytes_left() const { return text_.size() - pos_; }
    std::size_t position() const { return pos_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_;
};

//! Splits one line into whitespace-separated tokens.
class Tokens {
public:
    explicit Tokens(std::string_view line) : line_(line) {}
    //! Next token; empty at the end.
    std::string_view next();
    //! The rest of the line after the current token, trimmed.
    std::string_view rest();

private:
    std::string_view line_;
    std::size_t pos_ = 0;
};

//! Whitespace-separated tokens across lines, with the line of the last token.
class TokenStream {
public:
    explicit TokenStream(std::string_view text, std::size_t first_line = 1) : text_(text), line_(first_line) {}
    //! Next token; empty at the end of the text.
    std::string_view next();
    //! The rest of the current line (after the last token), trimmed, and moves to the next line.
    std::string_view rest_of_line();
    std::size_t line() const { return token_line_; }
    std::size_t bytes_left() const { return text_.size() - pos_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_;
    std::size_t token_line_ = 1;
};

//! True when the first 4 KB hold a NUL or another control byte that text mesh formats never
//! contain (tab, CR, LF, VT, FF are text).
bool looks_binary(std::string_view bytes);

//! Bounds-checked little/big-endian reads from bytes; fails with the byte offset.
class ByteReader {
public:
    ByteReader(std::string_view bytes, std::string_view name, std::size_t pos = 0)
        : bytes_(bytes), name_(name), pos_(pos) {}
    std::size_t position() const { return pos_; }
    std::size_t bytes_left() const { return pos_ < bytes_.size() ? bytes_.size() - pos_ : 0; }
    void need(std::size_t n, std::string_view what) const;
    void skip(std::size_t n, std::string_view what) {
        need(n, what);
        pos_ += n;
    }
    template <typename T>
    T read(bool big_endian, std::string_view what) {
        need(sizeof(T), what);
        T value;
        std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        if (big_endian != (std::endian::native == std::endian::big)) value = byteswap(value);
        return value;
    }

private:
    template <typename T>
    static T byteswap(T v) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        std::memcpy(&v, b, sizeof(T));
        return v;
    }
    std::string_view bytes_;
    std::string_view name_;
    std::size_t pos_;
};

//! Buffered little-endian binary output to a stream.
class LittleEndianWriter {
public:
    explicit LittleEndianWriter(std::ostream& out) : out_(out) { buffer_.reserve(kSize); }
    ~LittleEndianWriter() { flush(); }
    template <typename T>
    void put(T v) {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if constexpr (std::endian::native == std::endian::big)
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        bytes(reinterpret_cast<const char*>(b), sizeof(T));
    }
    void bytes(const char* p, std::size_t n) {
        if (buffer_.size() + n > kSize) flush();
        buffer_.append(p, n);
    }
    void flush() {
        out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

private:
    static constexpr std::size_t kSize = 1 << 16;
    std::ostream& out_;
    std::string buffer_;
};

//! One object's triangles in the coordinates an export wants (world mm, or local).
struct PlacedSoup {
    std::string name;
    Color color;
    TriangleSoup soup;
};
//! The objects' meshes as soups placed by to_world (a mirroring map reverses the triangles), or
//! in local coordinates when `local` is set. Throws InvalidInput on a null mesh.
std::vector<PlacedSoup> place_objects(const std::vector<ExportObject>& objects, bool local = false);
//! All objects merged into one soup (indices offset).
TriangleSoup merge_soups(const std::vector<PlacedSoup>& parts, std::vector<Color>* vertex_colors = nullptr);

//! A name safe for OBJ/MTL statements: whitespace and control characters become '_'.
std::string safe_name(std::string_view name, std::string_view fallback);

}  // namespace easytoy::io_detail
