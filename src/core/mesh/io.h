// src/core/mesh/io.h — reading and writing mesh files.
//
// Readers: OBJ, PLY (ascii, binary little and big endian), STL (ascii and binary), OFF and GLB.
// They are EasyToy's own parsers, written for hostile input: every error names the file and the
// place (line for text, byte offset for binary) and the reason, nothing crashes, and no header can
// make them allocate more than a small multiple of the file size (counts are checked against the
// bytes that are actually there before anything is reserved). What a file holds becomes a triangle
// soup (polygons triangulated by ear clipping), which is repaired where that is safe (see
// soup_repair.h) and turned into a Mesh.
//
// Writers: OBJ (+ .mtl with the base colour), PLY (binary little endian, double positions),
// STL (binary), OFF and GLB. Every writer writes a temporary file and renames it over the target
// (atomic_file.h), so a failed export never leaves a half-written file.
//
// Units: EasyToy works in millimetres and writes OBJ/PLY/STL/OFF in millimetres. glTF's unit is
// the metre, so GLB output is scaled by 0.001 and GLB input by 1000.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/geometry.h"

namespace easytoy {

//! Limits and repair policy of the readers. The limits stop hostile sizes: a file over
//! max_file_bytes, or one that holds more than max_vertices / max_faces (after triangulation),
//! is refused with IoError before it is read further.
struct MeshReadOptions {
    std::size_t max_file_bytes = std::size_t{1} << 30;
    std::size_t max_vertices = 20'000'000;
    std::size_t max_faces = 40'000'000;
    //! Repair the soup where that is safe (merge duplicate vertices, drop degenerate and duplicate
    //! triangles, orient consistently, split non-manifold vertices, stitch borders, fill small
    //! holes, turn components outward), with one warning per kind of change; an open result is then
    //! refused. false: the file is taken as it is (an open mesh is accepted; only faces with fewer
    //! than three distinct corners are dropped, with a warning) and TopologyError is thrown when it
    //! is not an oriented 2-manifold.
    bool repair = true;
    //! A hole is filled when the disc its boundary of length L could span, L²/4π (the largest area
    //! a minimal surface with that boundary can have), is at most this fraction of the mesh's
    //! surface area; a larger hole makes the read fail with TopologyError.
    double max_hole_fill_fraction = 0.05;
};

struct MeshReadResult {
    Mesh mesh;
    std::vector<std::string> warnings;  //!< one sentence per repair or oddity, for the user
};

//! Reads a mesh file, choosing the format by extension (.obj .ply .stl .off .glb, any case).
//! All of a GLB's meshes are merged, placed by their node transforms, in millimetres.
//! Cost: O(file size) plus the repair (O(n log n)); memory a small multiple of the file size.
//! \throw IoError: unreadable, unknown extension, too large, malformed (file + line/offset + reason),
//!        or no triangles
//! \throw TopologyError: not repairable (e.g. a hole too large to fill), or not a manifold with
//!        repair off
//! Nothing else escapes: a std::exception from a reader (which would be a bug) becomes an IoError,
//! except in builds with EASYTOY_FUZZING defined, where fuzz targets are meant to see it.
MeshReadResult read_mesh(const std::filesystem::path& path, const MeshReadOptions& options = {});

//! Same from bytes in memory. `format` is "obj", "ply", "stl", "off" or "glb" (any case);
//! `name_for_messages` stands for the file in error messages. The fuzz targets call this.
MeshReadResult read_mesh_from_memory(std::string_view bytes, std::string_view format,
                                     std::string_view name_for_messages, const MeshReadOptions& options = {});

//! Lower-case extension without the dot ("obj"), the format key used above.
std::string mesh_format_of(const std::filesystem::path& path);

struct MeshWriteOptions {
    std::string name;               //!< object name in OBJ/GLB; empty: the file's stem
    Color base_color{};             //!< OBJ's .mtl Kd, PLY vertex colours, GLB baseColorFactor
    bool obj_write_mtl = true;      //!< write NAME.mtl beside an .obj and refer to it
    bool ply_vertex_colors = true;  //!< PLY: red/green/blue uchar per vertex from base_color
};

//! Writes one mesh in its local coordinates (millimetres; metres for GLB), the format chosen by
//! extension: .obj (+ .mtl), .ply, .stl, .off, .glb. Positions in OBJ and OFF are written in the
//! shortest decimal form that reads back to the same double, PLY as doubles: all three round-trip
//! exactly; STL and GLB store floats. Atomic per file.
//! \throw IoError: unknown extension, cannot write (path and reason)
void write_mesh(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options = {});

//! One object of a multi-object export: its mesh in local coordinates, placed by `to_world`.
struct ExportObject {
    std::string name;
    const Mesh* mesh = nullptr;
    Affine to_world{};
    Color base_color{};
};

//! GLB (glTF 2.0 binary): one node + mesh + PBR material per object. The node carries no
//! transform: vertices are placed in the world and scaled from millimetres to metres (×0.001),
//! so any affine map (also shears and mirrors) is exported exactly; a mirroring map reverses the
//! triangles so they stay outward. Float positions with min/max, unit vertex normals
//! (angle-weighted), uint32 indices, baseColorFactor = the sRGB base colour in linear space,
//! metallic 0, roughness 1 (fabric). Axes as glTF: y up, z towards the front viewer. Atomic.
//! \pre every `mesh` is non-null
//! \throw IoError: cannot write; InvalidInput: a null mesh or more than 2^32 vertices
void write_glb(const std::vector<ExportObject>& objects, const std::filesystem::path& path);

//! Writes several objects to one file, chosen by extension: .glb as write_glb; .obj with one
//! `o NAME` group and one material per object (+ .mtl unless `options.obj_write_mtl` is false);
//! .ply / .stl / .off merge the objects in world millimetres into one mesh (PLY keeps each object's
//! colour per vertex). `options.name` and `options.base_color` are not used.
//! \throw IoError, InvalidInput as above
void write_objects(const std::vector<ExportObject>& objects, const std::filesystem::path& path,
                   const MeshWriteOptions& options = {});

}  // namespace easytoy
