// src/core/doc/scene_export.h — writes the scene's objects to a mesh file, with their paint.
//
// Without paint this is io.h's write_objects (one node and material per object). When a painted
// object goes to GLB or OBJ, every object's paint is baked (paint/atlas.h, 4 texels per mm; an
// unpainted object is one texel of its base colour), the atlases are stacked into one image, and
// the objects are written in world millimetres as one textured mesh whose base-colour texture is
// that image (GLB: embedded PNG; OBJ: a .mtl and a .png beside it). STL, PLY and OFF carry no
// texture: they get the geometry (PLY: base colours per vertex) as before.
#pragma once
#include <filesystem>
#include <vector>

#include "core/doc/document.h"

namespace easytoy {

//! \throw IoError, InvalidInput as write_objects
void export_scene_objects(const std::vector<const SceneObject*>& objects, const std::filesystem::path& path);

}  // namespace easytoy
