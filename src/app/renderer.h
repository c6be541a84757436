// src/app/renderer.h — draws a Document with OpenGL 3.3 core: the reference drawing of the view
// the camera looks along as a textured quad on the view plane, the objects shaded / wireframe / wireframe over shaded / translucent,
// and the selection outline. Parallel projection built from the core Camera's axes and
// view_height_mm(), so what is drawn is exactly what recipes and picking compute.
//
// A painted object is drawn with its paint baked into a per-triangle texture atlas
// (core/paint/atlas.h, kept current by core/paint/paint_bake.h): when a layer is edited, added
// or erased only the faces it touches are re-baked.
//
// GPU buffers are kept per object id and uploaded again only when the object's mesh pointer
// changes (meshes are copy-on-write, so a new pointer is the only way a mesh changes); moving or
// recolouring an object only changes uniforms. The one exception is a drag's preview
// (RenderState::preview_moved): a tool moves some vertices of its own copy in place, says which,
// and only those vertices and the normals around them are written again (glBufferSubData over
// the changed spans, from a copy of the buffer kept while the mesh is a preview).
#pragma once
#include <QMatrix4x4>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/paint/paint_bake.h"

namespace easytoy {

enum class RenderMode { Shaded, Wireframe, WireframeOverShaded, Translucent };

//! What one frame shows besides the Document.
struct RenderState {
    Camera camera;
    int width_px = 1, height_px = 1;  //!< framebuffer size in device pixels
    RenderMode mode = RenderMode::Shaded;
    float opacity = 0.5f;             //!< of objects in translucent mode
    std::string selected;
    //! A drag in progress: the object drawn moved by this world offset until the command lands.
    std::string preview_id;
    Vec3 preview_offset{};
    //! Or drawn with this transform instead of its own (a thickness preview).
    std::optional<Affine> preview_transform;
    //! Objects drawn with another mesh than their own (an inflated part following a curve edit).
    std::map<std::string, MeshPtr> preview_meshes;
    //! Preview meshes edited in place (a deformation drag): the vertices moved since the frame
    //! before, when the mesh is the same pointer as then. Only they and the normals around them
    //! are uploaded again; without an entry, or with another pointer, the mesh is uploaded whole.
    //! The connectivity must be the one drawn last.
    std::map<std::string, std::vector<VertexId>> preview_moved;
    //! Objects drawn with these paint layers instead of their own (a control point being dragged).
    std::map<std::string, std::vector<PaintLayer>> preview_paint;
    //! Objects drawn in these colours, one per mesh face (a heat map), instead of their paint.
    std::map<std::string, std::vector<Color>> face_colors;
    //! The reference image being dragged / scaled by the reference tool.
    Vec2 background_offset{};
    double background_scale = 1;
};

class Renderer : protected QOpenGLFunctions_3_3_Core {
public:
    Renderer();
    ~Renderer();
    //! Needs the GL context current. Throws std::runtime_error when the shaders do not build.
    void initialize();
    //! Frees every GL object; needs the context current.
    void release();
    void render(const Document& doc, const RenderState& state);
    //! The reference drawings must be looked at again (one may have been set, changed or removed).
    void background_changed() { background_dirty_ = true; }

    std::size_t triangles_drawn() const { return triangles_drawn_; }
    //! Mesh uploads since start: stays put while the scene only moves (checked by the tests).
    std::size_t uploads() const { return uploads_; }
    //! Partial uploads (RenderState::preview_moved) since start; they are not in uploads().
    std::size_t partial_uploads() const { return partial_uploads_; }
    //! Bytes of vertex and index data handed to OpenGL for meshes since start, partial uploads
    //! included.
    std::size_t upload_bytes() const { return upload_bytes_; }
    //! What bringing the meshes up to date took in the last render(), CPU work included (ms).
    double last_upload_ms() const { return last_upload_ms_; }

    //! The world → clip matrix of the camera for a framebuffer of the given aspect (w / h).
    static QMatrix4x4 view_projection(const Camera& camera, double aspect, double depth_range_mm);

private:
    //! A painted object's baked paint: the field and atlas are kept so that a changed layer
    //! re-bakes only the fragments it touches.
    struct GpuPaint {
        explicit GpuPaint(PaintBake b) : bake(std::move(b)) {}
        PaintBake bake;  //!< the field and atlas the texture shows
        GLuint texture = 0;
        int tex_w = 0, tex_h = 0;
    };
    struct GpuMesh {
        MeshPtr source;
        GLuint vao = 0, vbo = 0, ebo = 0;
        GLsizei index_count = 0;
        bool textured = false;  //!< unindexed corners with atlas UVs (a painted object)
        bool heat = false;      //!< unindexed corners coloured per face (face_colors)
        GLuint color_vbo = 0;
        std::vector<Color> heat_colors;  //!< what the colour buffer holds
        GLuint uv_vbo = 0;
        std::unique_ptr<GpuPaint> paint;
        //! While the mesh is a preview: what vbo holds (6 floats a vertex, or a painted face's
        //! corner) and the mesh's vertex_normals(), so that a move uploads only what changed.
        std::vector<float> staging;
        std::vector<Vec3> normals;
    };
    void sync_meshes(const Document& doc, const RenderState& state);
    //! keep: the mesh is a preview a tool will edit in place: keep the staging copy.
    void upload(GpuMesh& gpu, const Mesh& mesh, bool keep = false);
    void upload_painted(GpuMesh& gpu, const Mesh& mesh, bool keep = false);
    //! Writes again only the vertices (or painted corners) whose position or normal the move of
    //! `moved` changed. False when it cannot (no staging copy, another size, garbage in the
    //! mesh): then the caller uploads the mesh whole.
    bool upload_moved(GpuMesh& gpu, const Mesh& mesh, const std::vector<VertexId>& moved);
    void upload_uvs(GpuMesh& gpu, const Mesh& mesh);
    void upload_face_colors(GpuMesh& gpu, const Mesh& mesh, const std::vector<Color>& colors);
    void upload_texture(GpuPaint& paint);
    //! Brings the object's baked paint up to date with `layers` (nothing to do when equal).
    void sync_paint(GpuMesh& gpu, const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers, bool mesh_changed);
    void free_mesh(GpuMesh& gpu);
    void sync_background(const Document& doc);
    void draw_background(const Document& doc, const RenderState& state);
    void draw_objects(const Document& doc, const RenderState& state, const QMatrix4x4& view_proj);
    void draw_object(const SceneObject& o, const RenderState& state, const QMatrix4x4& view_proj, QVector4D color,
                     bool lit, float push_mm);

    std::unique_ptr<QOpenGLShaderProgram> mesh_program_, image_program_;
    std::map<std::string, GpuMesh> meshes_;
    //! A reference drawing's texture and the encoded image it was made from.
    struct GpuImage {
        std::vector<std::uint8_t> bytes;
        GLuint texture = 0;
    };
    GLuint quad_vao_ = 0, quad_vbo_ = 0;
    std::vector<GpuImage> images_;  //!< one per Document::backgrounds(), in its order
    bool background_dirty_ = true;
    bool initialized_ = false;
    std::size_t triangles_drawn_ = 0, uploads_ = 0, upload_bytes_ = 0, partial_uploads_ = 0;
    std::vector<std::uint32_t> changed_, changed_faces_;  //!< upload_moved()'s scratch
    double last_upload_ms_ = 0;
    std::size_t paint_bakes_ = 0, paint_updates_ = 0;
    double last_paint_ms_ = 0;

public:
    //! Full paint bakes and incremental re-bakes since start (checked by the tests).
    std::size_t paint_bakes() const { return paint_bakes_; }
    std::size_t paint_updates() const { return paint_updates_; }
    //! What the last bake or re-bake took, texture upload included (ms).
    double last_paint_ms() const { return last_paint_ms_; }
};

}  // namespace easytoy
