// src/core/mesh/gltf_buffer.h — the pieces both GLB writers share (plain objects in io_glb.cpp,
// painted objects in paint/textured_mesh.cpp): a model with EasyToy's asset header, binary
// buffer views and accessors, millimetre positions stored in metres with their bounds (glTF
// requires min/max on POSITION), unit float normals, and the atomic .glb write.
//
// Include only from .cpp files: it pulls in tiny_gltf.h. Debian's libtinygltf-dev ships the
// implementation compiled in libtinygltf.so, so no TINYGLTF_IMPLEMENTATION here, and no image
// callbacks (images are embedded as ready-made PNG bytes).
#pragma once
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy::gltf {

//! An empty model with asset version 2.0, generator "EasyToy <version>" and one (empty) buffer.
tinygltf::Model new_model();

//! Appends `size` bytes to buffer 0 (padded to 4 bytes so the next view stays aligned) and adds a
//! buffer view over them; returns the view's index. target 0 = none (e.g. an image).
int add_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target = 0);

//! add_view plus an accessor of `count` elements of `type` (TINYGLTF_TYPE_*) made of
//! `component` (TINYGLTF_COMPONENT_TYPE_*); returns the accessor's index.
int add_accessor(tinygltf::Model& model, const void* bytes, std::size_t size, int target, int component, int type,
                 std::size_t count);

//! POSITION accessor: millimetres written as float metres, with min/max.
int add_positions(tinygltf::Model& model, const std::vector<Vec3>& millimetres);
//! NORMAL accessor: normalised again in float so every stored vector is unit length in float.
int add_normals(tinygltf::Model& model, const std::vector<Vec3>& normals);
//! Index accessor (unsigned int triangles).
int add_triangles(tinygltf::Model& model, const std::vector<std::array<std::uint32_t, 3>>& triangles);

//! Writes the model as binary glTF, atomically. \throw IoError naming the path
void write_glb_file(tinygltf::Model& model, const std::filesystem::path& path);

}  // namespace easytoy::gltf
