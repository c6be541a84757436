#include "core/doc/scene_export.h"

#include <algorithm>

#include "core/mesh/io.h"
#include "core/paint/atlas.h"
#include "core/paint/paint_field.h"
#include "core/paint/textured_mesh.h"

namespace easytoy {

namespace {

constexpr double kTexelsPerMm = 4;

bool painted(const SceneObject& o) {
    return std::any_of(o.paint.begin(), o.paint.end(), [](const PaintLayer& l) { return l.visible; });
}

}  // namespace

void export_scene_objects(const std::vector<const SceneObject*>& objects, const std::filesystem::path& path) {
    const std::string ext = mesh_format_of(path);
    const bool textured = (ext == "glb" || ext == "obj") &&
                          std::any_of(objects.begin(), objects.end(), [](const SceneObject* o) { return painted(*o); });
    if (!textured) {
        std::vector<ExportObject> list;
        for (const SceneObject* o : objects) list.push_back({o->id, o->mesh.get(), o->transform, o->base_color});
        write_objects(list, path);
        return;
    }
    // One atlas per object, stacked top to bottom into one image; UVs remapped into it.
    std::vector<TexturedSoup> soups;
    std::vector<AtlasImage> images;
    for (const SceneObject* o : objects) {
        std::vector<PaintLayer> visible;
        for (const PaintLayer& l : o->paint)
            if (l.visible) visible.push_back(l);
        const PaintField field(*o->mesh, o->base_color, visible, 1 / kTexelsPerMm);
        AtlasOptions options;
        options.texels_per_mm = kTexelsPerMm;
        options.headroom = 0;
        const TextureAtlas atlas(field, options);
        soups.push_back(make_textured_soup(*o->mesh, atlas));
        images.push_back(cropped_image(atlas));
    }
    AtlasImage all;
    for (const AtlasImage& im : images) {
        all.width = std::max(all.width, im.width);
        all.height += im.height;
    }
    all.rgba.assign(std::size_t(all.width) * std::size_t(all.height) * 4, 255);
    TexturedSoup scene;                 // every object in one soup (OBJ: one object)
    std::vector<TexturedSoup> placed(objects.size());  // each in world mm (GLB: a node each)
    int y = 0;
    for (std::size_t k = 0; k < objects.size(); ++k) {
        const AtlasImage& im = images[k];
        for (int row = 0; row < im.height; ++row)
            std::copy_n(im.rgba.begin() + std::ptrdiff_t(std::size_t(row) * std::size_t(im.width) * 4),
                        std::size_t(im.width) * 4,
                        all.rgba.begin() + std::ptrdiff_t((std::size_t(y + row) * std::size_t(all.width)) * 4));
        const TexturedSoup& s = soups[k];
        const Affine& m = objects[k]->transform;
        const Affine inv_t = m.inverse();  // normals: inverse transpose
        const auto base = static_cast<std::uint32_t>(scene.positions.size());
        for (std::size_t i = 0; i < s.positions.size(); ++i) {
            scene.positions.push_back(m.apply(s.positions[i]));
            const Vec3 q = s.normals[i];
            const auto& a = inv_t.m;
            Vec3 n{a[0] * q.x + a[3] * q.y + a[6] * q.z, a[1] * q.x + a[4] * q.y + a[7] * q.z,
                   a[2] * q.x + a[5] * q.y + a[8] * q.z};
            scene.normals.push_back(normalized(n));
            scene.uvs.push_back({s.uvs[i].x * im.width / all.width, (y + s.uvs[i].y * im.height) / all.height});
        }
        const bool mirror = m.determinant() < 0;
        for (auto t : s.triangles) {
            if (mirror) std::swap(t[1], t[2]);
            scene.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
        }
        TexturedSoup& own = placed[k];
        own.positions.assign(scene.positions.begin() + base, scene.positions.end());
        own.normals.assign(scene.normals.begin() + base, scene.normals.end());
        own.uvs.assign(scene.uvs.begin() + base, scene.uvs.end());
        for (std::size_t i = scene.triangles.size() - s.triangles.size(); i < scene.triangles.size(); ++i) {
            const auto& t = scene.triangles[i];
            own.triangles.push_back({t[0] - base, t[1] - base, t[2] - base});
        }
        y += im.height;
    }
    std::vector<TexturedPart> parts;
    for (std::size_t k = 0; k < objects.size(); ++k) parts.push_back({objects[k]->id, &placed[k]});
    if (ext == "glb") write_textured_glb(parts, all, path, "EasyToy");
    else write_textured_obj(scene, all, path, "EasyToy");
}

}  // namespace easytoy
