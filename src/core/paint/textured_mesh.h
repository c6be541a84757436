// src/core/paint/textured_mesh.h — exporting a painted object: an indexed triangle list with
// normals and atlas UVs, and writers for GLB (atlas embedded as the base-colour PNG) and OBJ +
// MTL + PNG.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/paint/atlas.h"

namespace easytoy {

//! Vertices are shared where position, normal and UV all agree (so a painted square's diagonal
//! and one-colour areas share theirs). Positions in mm, object-local. UVs glTF-style (v down) in
//! [0, 1] of the cropped image.
struct TexturedSoup {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;  //!< unit, angle-weighted per mesh vertex
    std::vector<Vec2> uvs;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

//! The atlas cropped to its used rows (what the exports store).
struct AtlasImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  //!< rows top to bottom
};

AtlasImage cropped_image(const TextureAtlas& atlas);
//! \pre the atlas was baked from a field over `mesh`. O(F).
TexturedSoup make_textured_soup(const Mesh& mesh, const TextureAtlas& atlas);
//! PNG bytes (stb_image_write, RGB: the atlas is opaque). \throw IoError if encoding fails
std::vector<std::uint8_t> encode_png(const AtlasImage& image);

//! One mesh, one material whose base colour is the embedded PNG; sampler linear without mipmaps
//! (one-texel fragments stay exact), clamped. Metres, like write_glb. \throw IoError
void write_textured_glb(const TexturedSoup& soup, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name = "object");
//! A named piece of a scene written as its own glTF node.
struct TexturedPart {
    std::string name;
    const TexturedSoup* soup = nullptr;
};
//! The same with one mesh and one node per part (each object of a scene its own node, as
//! docs/recipes.md says), all sharing the one texture `image`.
void write_textured_glb(const std::vector<TexturedPart>& parts, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name = "object");
//! Writes path (.obj), and beside it path.stem().mtl and path.stem().png. OBJ's v runs up, so
//! it stores 1 − v. Millimetres, like write_obj. \throw IoError
void write_textured_obj(const TexturedSoup& soup, const AtlasImage& image, const std::filesystem::path& path,
                        const std::string& name = "object");

}  // namespace easytoy
