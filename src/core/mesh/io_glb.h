// src/core/mesh/io_glb.h — glTF 2.0 binary (internal; use io.h).
//
// Writing (io_glb.cpp, tinygltf): see write_glb in io.h.
// Reading (io_glb_read.cpp, own parser, nlohmann-json for the JSON chunk): the GLB container with
// its JSON and BIN chunks; every triangle primitive (modes TRIANGLES, TRIANGLE_STRIP,
// TRIANGLE_FAN) of every mesh reachable from the default scene (or, without scenes, every mesh
// once), placed by the node transforms (matrix or TRS), scaled from metres to millimetres.
// POSITION must be float VEC3; indices unsigned byte/short/int. Every offset, stride and count is
// checked against the chunk before it is read; external or data-URI buffers, sparse accessors and
// Draco compression are refused. Identical positions are welded exactly, since glTF splits vertices
// along normal and texture seams.
#pragma once
#include <string_view>

#include "core/mesh/io_common.h"

namespace easytoy::io_detail {

TriangleSoup read_glb(std::string_view bytes, const ReadContext& context);

}  // namespace easytoy::io_detail
