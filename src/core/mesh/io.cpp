// The format dispatch of io.h; each format lives in its own io_<format>.cpp.
#include "core/mesh/io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <new>

#include "core/mesh/io_common.h"
#include "core/mesh/io_glb.h"
#include "core/mesh/io_obj.h"
#include "core/mesh/io_off.h"
#include "core/mesh/io_ply.h"
#include "core/mesh/io_stl.h"
#include "core/mesh/soup_repair.h"
#include "core/util/errors.h"

namespace easytoy {
namespace {

std::string lower(std::string_view s) {
    std::string r(s);
    std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return r;
}

const char* const kReadable = ".obj, .ply, .stl, .off or .glb";

}  // namespace

std::string mesh_format_of(const std::filesystem::path& path) {
    std::string ext = lower(path.extension().string());
    if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
    return ext;
}

MeshReadResult read_mesh_from_memory(std::string_view bytes, std::string_view format, std::string_view name,
                                     const MeshReadOptions& options) {
    using namespace io_detail;
    const std::string f = lower(format);
    if (f != "obj" && f != "ply" && f != "stl" && f != "off" && f != "glb")
        throw IoError(std::string(name) + ": unknown mesh format '" + std::string(format) +
                      "' (readable: " + kReadable + ")");
    if (bytes.size() > options.max_file_bytes)
        throw IoError(std::string(name) + ": the file is " + byte_size(bytes.size()) + ", more than the limit of " +
                      byte_size(options.max_file_bytes));
    if (bytes.empty()) throw IoError(std::string(name) + ": the file is empty");

    MeshReadResult result;
    ReadContext context{name, options, result.warnings};
    TriangleSoup soup;
    try {
        if (f == "obj")
            soup = read_obj(bytes, context);
        else if (f == "ply")
            soup = read_ply(bytes, context);
        else if (f == "stl")
            soup = read_stl(bytes, context);
        else if (f == "off")
            soup = read_off(bytes, context);
        else
            soup = read_glb(bytes, context);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw IoError(std::string(name) + ": not enough memory to read the file");
#ifndef EASYTOY_FUZZING  // the fuzz targets want to see any other exception: it is a reader bug
    } catch (const std::exception& e) {
        throw IoError(std::string(name) + ": cannot read the file (" + e.what() + ")");
#endif
    }
    if (soup.triangles.empty()) throw IoError(std::string(name) + ": the file has no triangles");

    try {
        result.mesh = repair_soup(std::move(soup), {options.repair, options.max_hole_fill_fraction}, result.warnings);
    } catch (const TopologyError& e) {
        throw TopologyError(std::string(name) + ": " + e.what());
    }
    return result;
}

MeshReadResult read_mesh(const std::filesystem::path& path, const MeshReadOptions& options) {
    const std::string name = path.string();
    const std::string format = mesh_format_of(path);
    if (format != "obj" && format != "ply" && format != "stl" && format != "off" && format != "glb")
        throw IoError(name + ": cannot read '" + path.extension().string() + "' files (readable: " + kReadable + ")");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw IoError(name + ": is a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(name + ": cannot open: " + std::strerror(errno));
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw IoError(name + ": cannot determine the file size");
    if (static_cast<std::uintmax_t>(size) > options.max_file_bytes)
        throw IoError(name + ": the file is " + io_detail::byte_size(static_cast<std::size_t>(size)) +
                      ", more than the limit of " + io_detail::byte_size(options.max_file_bytes));
    in.seekg(0);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (!in.read(bytes.data(), size)) throw IoError(name + ": cannot read: " + std::strerror(errno));
    return read_mesh_from_memory(bytes, format, name, options);
}

void write_objects(const std::vector<ExportObject>& objects, const std::filesystem::path& path,
                   const MeshWriteOptions& options) {
    using namespace io_detail;
    const std::string f = mesh_format_of(path);
    if (f == "glb") return write_glb(objects, path);
    if (f != "obj" && f != "ply" && f != "stl" && f != "off")
        throw IoError("cannot write " + path.string() + ": unknown mesh format '" + path.extension().string() +
                      "' (writable: .obj, .ply, .stl, .off, .glb)");
    const std::vector<PlacedSoup> parts = place_objects(objects);
    if (f == "obj") return write_obj(parts, path, options.obj_write_mtl);
    std::vector<Color> colors;
    const TriangleSoup all = merge_soups(parts, options.ply_vertex_colors && f == "ply" ? &colors : nullptr);
    if (f == "ply") return write_ply(all, options.ply_vertex_colors ? &colors : nullptr, path);
    if (f == "stl") return write_stl(all, path);
    write_off(all, path);
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
    ExportObject object;
    object.name = options.name.empty() ? path.stem().string() : options.name;
    object.mesh = &mesh;
    object.base_color = options.base_color;
    write_objects({object}, path, options);
}

}  // namespace easytoy
