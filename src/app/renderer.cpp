#include "app/renderer.h"

#include <QImage>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/mesh/normals.h"
#include "core/mesh/normals_update.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

const char* kMeshVert = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_color;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_world;  // inverse transpose of the model's linear part
uniform mat3 u_world_to_view; // rows u, v, w of the camera
uniform float u_push_mm;      // the outline pass pushes the surface out along its normal
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_color;
void main() {
    v_uv = a_uv;
    v_color = a_color;
    vec3 nw = normalize(u_normal_world * a_normal);
    vec4 world = u_model * vec4(a_pos, 1.0);
    world.xyz += nw * u_push_mm;
    v_normal = u_world_to_view * nw;
    gl_Position = u_view_proj * world;
})";

const char* kMeshFrag = R"(#version 330 core
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_color;
uniform bool u_vertex_color;  // a heat map: the colour comes per face
uniform vec4 u_color;
uniform bool u_lit;
uniform bool u_textured;     // the paint atlas gives the colour
uniform sampler2D u_paint;
out vec4 frag;
void main() {
    vec4 base = u_textured ? vec4(texture(u_paint, v_uv).rgb, u_color.a) : u_color;
    if (u_vertex_color) base = vec4(v_color, u_color.a);
    if (!u_lit) { frag = base; return; }
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    // A key light from the upper left front, a weak fill from the lower right, a soft sheen:
    // fabric is matte, so the highlight stays small.
    vec3 key = normalize(vec3(-0.45, 0.6, 1.0));
    vec3 fill = normalize(vec3(0.6, -0.3, 0.7));
    float d = max(dot(n, key), 0.0);
    float f = max(dot(n, fill), 0.0);
    float s = pow(max(dot(n, normalize(key + vec3(0, 0, 1))), 0.0), 24.0);
    vec3 c = base.rgb * (0.30 + 0.62 * d + 0.18 * f) + vec3(0.10 * s);
    frag = vec4(c, base.a);
})";

const char* kImageVert = R"(#version 330 core
layout(location = 0) in vec2 a_corner;  // 0..1
uniform vec4 u_rect;                    // x0, y0, x1, y1 in normalized device coordinates
out vec2 v_tex;
void main() {
    v_tex = vec2(a_corner.x, 1.0 - a_corner.y);
    gl_Position = vec4(mix(u_rect.xy, u_rect.zw, a_corner), 0.999, 1.0);
})";

const char* kImageFrag = R"(#version 330 core
in vec2 v_tex;
uniform sampler2D u_image;
out vec4 frag;
void main() { frag = texture(u_image, v_tex); })";

QVector4D to_rgba(Color c, float alpha) { return {c.r / 255.f, c.g / 255.f, c.b / 255.f, alpha}; }

QMatrix4x4 model_matrix(const Affine& a, Vec3 offset) {
    const auto& m = a.m;
    return QMatrix4x4(float(m[0]), float(m[1]), float(m[2]), float(a.t.x + offset.x),  //
                      float(m[3]), float(m[4]), float(m[5]), float(a.t.y + offset.y),  //
                      float(m[6]), float(m[7]), float(m[8]), float(a.t.z + offset.z),  //
                      0, 0, 0, 1);
}

QMatrix3x3 normal_matrix(const Affine& a) {
    // Inverse transpose of the linear part; its scale does not matter (the shader normalizes).
    const auto& m = a.m;
    const float c[9] = {float(m[4] * m[8] - m[5] * m[7]), float(m[5] * m[6] - m[3] * m[8]), float(m[3] * m[7] - m[4] * m[6]),
                        float(m[2] * m[7] - m[1] * m[8]), float(m[0] * m[8] - m[2] * m[6]), float(m[1] * m[6] - m[0] * m[7]),
                        float(m[1] * m[5] - m[2] * m[4]), float(m[2] * m[3] - m[0] * m[5]), float(m[0] * m[4] - m[1] * m[3])};
    // The cofactor matrix is det * inverse transpose: flip it for mirrors so normals stay outward.
    const float sign = a.determinant() < 0 ? -1.f : 1.f;
    QMatrix3x3 n;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) n(i, j) = sign * c[i * 3 + j];
    return n;
}

// Farthest any object reaches from the target's plane, so nothing is clipped in depth.
double depth_range(const Document& doc, const Camera& camera) {
    double r = 500;
    for (const SceneObject& o : doc.objects()) {
        if (!o.visible || !o.mesh) continue;
        auto [lo, hi] = o.mesh->bounds();
        for (int k = 0; k < 8; ++k) {
            const Vec3 p{k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
            r = std::max(r, std::abs(camera.depth(o.transform.apply(p))) * 1.5 + 100);
        }
    }
    return r;
}

// Four texels a millimetre, as the exports: what the window shows is what gets printed.
constexpr double kTexelsPerMm = 4;

}  // namespace

Renderer::Renderer() = default;
Renderer::~Renderer() = default;

QMatrix4x4 Renderer::view_projection(const Camera& camera, double aspect, double depth_range_mm) {
    const Vec3 u = camera.u_axis(), v = camera.v_axis(), w = camera.w_axis(), t = camera.target;
    const double hh = camera.view_height_mm() / 2, hw = hh * aspect, r = depth_range_mm;
    // x = u·(p − t)/hw, y = v·(p − t)/hh, z = −w·(p − t)/r: nearer the viewer is smaller z.
    return QMatrix4x4(float(u.x / hw), float(u.y / hw), float(u.z / hw), float(-dot(u, t) / hw),  //
                      float(v.x / hh), float(v.y / hh), float(v.z / hh), float(-dot(v, t) / hh),  //
                      float(-w.x / r), float(-w.y / r), float(-w.z / r), float(dot(w, t) / r),   //
                      0, 0, 0, 1);
}

void Renderer::initialize() {
    initializeOpenGLFunctions();
    mesh_program_ = std::make_unique<QOpenGLShaderProgram>();
    image_program_ = std::make_unique<QOpenGLShaderProgram>();
    if (!mesh_program_->addShaderFromSourceCode(QOpenGLShader::Vertex, kMeshVert) ||
        !mesh_program_->addShaderFromSourceCode(QOpenGLShader::Fragment, kMeshFrag) || !mesh_program_->link())
        throw std::runtime_error("mesh shader: " + mesh_program_->log().toStdString());
    if (!image_program_->addShaderFromSourceCode(QOpenGLShader::Vertex, kImageVert) ||
        !image_program_->addShaderFromSourceCode(QOpenGLShader::Fragment, kImageFrag) || !image_program_->link())
        throw std::runtime_error("image shader: " + image_program_->log().toStdString());

    const float corners[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glGenVertexArrays(1, &quad_vao_);
    glGenBuffers(1, &quad_vbo_);
    glBindVertexArray(quad_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    initialized_ = true;
}

void Renderer::release() {
    if (!initialized_) return;
    for (auto& [id, gpu] : meshes_) free_mesh(gpu);
    meshes_.clear();
    glDeleteBuffers(1, &quad_vbo_);
    glDeleteVertexArrays(1, &quad_vao_);
    for (GpuImage& image : images_)
        if (image.texture) glDeleteTextures(1, &image.texture);
    images_.clear();
    mesh_program_.reset();
    image_program_.reset();
    initialized_ = false;
}

namespace {
// Gaps of at most this many unchanged slots between two changed ones are sent along in one
// glBufferSubData (fewer calls): a span's bytes are at most 1 + kSpanGap times its changed slots'.
constexpr std::size_t kSpanGap = 4;

void keep_staging(std::vector<float>& staging, std::vector<Vec3>& normals, std::vector<float>&& data,
                  std::vector<Vec3>&& vertex_normals, bool keep) {
    if (keep) {
        staging = std::move(data);
        normals = std::move(vertex_normals);
    } else {
        std::vector<float>().swap(staging);
        std::vector<Vec3>().swap(normals);
    }
}
}  // namespace

void Renderer::upload(GpuMesh& gpu, const Mesh& mesh, bool keep) {
    const TriangleSoup soup = mesh.to_soup();
    std::vector<Vec3> normals = vertex_normals(mesh);
    // to_soup() numbers the live vertices in index order; vertex_normals() is indexed by idx().
    std::vector<float> data;
    data.reserve(soup.vertices.size() * 6);
    std::size_t k = 0;
    for (VertexId v : mesh.surface().vertices()) {
        const Vec3 p = soup.vertices[k++], n = normals[v.idx()];
        data.insert(data.end(), {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z)});
    }
    if (!gpu.vao) {
        glGenVertexArrays(1, &gpu.vao);
        glGenBuffers(1, &gpu.vbo);
        glGenBuffers(1, &gpu.ebo);
    }
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(soup.triangles.size() * 3 * sizeof(std::uint32_t)),
                 soup.triangles.data(), GL_STATIC_DRAW);
    upload_bytes_ += data.size() * sizeof(float) + soup.triangles.size() * 3 * sizeof(std::uint32_t);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    gpu.index_count = GLsizei(soup.triangles.size() * 3);
    ++uploads_;
    keep_staging(gpu.staging, gpu.normals, std::move(data), std::move(normals), keep && !mesh.surface().has_garbage());
}

bool Renderer::upload_moved(GpuMesh& gpu, const Mesh& mesh, const std::vector<VertexId>& moved) {
    const SurfaceMesh& sm = mesh.surface();
    const std::size_t slot_count = gpu.textured ? 3 * sm.num_faces() : sm.num_vertices();
    if (!gpu.vao || gpu.heat || sm.has_garbage() || gpu.staging.size() != 6 * slot_count || gpu.normals.size() != sm.num_vertices())
        return false;
    // The same normals vertex_normals() gives, bit for bit, so a partial frame draws what a full
    // upload of the same mesh draws.
    update_vertex_normals(mesh, moved, gpu.normals, changed_, gpu.textured ? &changed_faces_ : nullptr);
    std::vector<std::pair<std::size_t, std::size_t>> spans;  // [begin, end) in slots, ascending
    const auto write = [&](std::size_t slot, VertexId v) {
        const Vec3 p = mesh.position(v), n = gpu.normals[v.idx()];
        float* d = gpu.staging.data() + 6 * slot;
        d[0] = float(p.x), d[1] = float(p.y), d[2] = float(p.z);
        d[3] = float(n.x), d[4] = float(n.y), d[5] = float(n.z);
        if (!spans.empty() && slot <= spans.back().second + kSpanGap) spans.back().second = slot + 1;
        else spans.emplace_back(slot, slot + 1);
    };
    if (gpu.textured) {
        // A painted object's corners, three a face in face order (no garbage: slot 3 f + i).
        for (std::uint32_t f : changed_faces_) {
            const auto c = mesh.corners(FaceId(f));
            for (std::size_t i = 0; i < 3; ++i) write(3 * std::size_t(f) + i, c[i]);
        }
    } else {
        for (std::uint32_t v : changed_) write(v, VertexId(v));
    }
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    for (const auto& [begin, end] : spans) {
        const std::size_t bytes = (end - begin) * 6 * sizeof(float);
        glBufferSubData(GL_ARRAY_BUFFER, GLintptr(begin * 6 * sizeof(float)), GLsizeiptr(bytes),
                        gpu.staging.data() + 6 * begin);
        upload_bytes_ += bytes;
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    ++partial_uploads_;
    return true;
}

void Renderer::free_mesh(GpuMesh& gpu) {
    if (gpu.paint && gpu.paint->texture) glDeleteTextures(1, &gpu.paint->texture);
    if (gpu.uv_vbo) glDeleteBuffers(1, &gpu.uv_vbo);
    if (gpu.color_vbo) glDeleteBuffers(1, &gpu.color_vbo);
    if (gpu.vao) {
        glDeleteBuffers(1, &gpu.vbo);
        glDeleteBuffers(1, &gpu.ebo);
        glDeleteVertexArrays(1, &gpu.vao);
    }
    gpu = GpuMesh{};
}

void Renderer::upload_painted(GpuMesh& gpu, const Mesh& mesh, bool keep) {
    // Every corner its own vertex: a face's UVs are its fragment's, unrelated to its neighbours'.
    std::vector<Vec3> normals = vertex_normals(mesh);
    std::vector<float> data;
    data.reserve(mesh.num_faces() * 18);
    for (FaceId f : mesh.surface().faces())
        for (VertexId v : mesh.corners(f)) {
            const Vec3 p = mesh.position(v), n = normals[v.idx()];
            data.insert(data.end(), {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z)});
        }
    if (gpu.vao && !gpu.textured) free_mesh(gpu);
    if (!gpu.vao) {
        glGenVertexArrays(1, &gpu.vao);
        glGenBuffers(1, &gpu.vbo);
        glGenBuffers(1, &gpu.ebo);
        glGenBuffers(1, &gpu.uv_vbo);
    }
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    upload_bytes_ += data.size() * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    gpu.index_count = GLsizei(mesh.num_faces() * 3);
    gpu.textured = true;
    ++uploads_;
    keep_staging(gpu.staging, gpu.normals, std::move(data), std::move(normals), keep && !mesh.surface().has_garbage());
}

void Renderer::upload_uvs(GpuMesh& gpu, const Mesh& mesh) {
    const TextureAtlas& atlas = *gpu.paint->bake.atlas();
    std::vector<float> uv;
    uv.reserve(mesh.num_faces() * 6);
    for (FaceId f : mesh.surface().faces())
        for (Vec2 t : atlas.uv(static_cast<std::uint32_t>(f.idx()))) uv.insert(uv.end(), {float(t.x), float(t.y)});
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.uv_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(uv.size() * sizeof(float)), uv.data(), GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glBindVertexArray(0);
}

void Renderer::upload_face_colors(GpuMesh& gpu, const Mesh& mesh, const std::vector<Color>& colors) {
    std::vector<float> c;
    c.reserve(mesh.num_faces() * 9);
    std::size_t k = 0;
    for (FaceId f : mesh.surface().faces()) {
        (void)f;
        const Color col = k < colors.size() ? colors[k] : Color{128, 128, 128};
        ++k;
        for (int i = 0; i < 3; ++i) c.insert(c.end(), {col.r / 255.f, col.g / 255.f, col.b / 255.f});
    }
    if (!gpu.color_vbo) glGenBuffers(1, &gpu.color_vbo);
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.color_vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(c.size() * sizeof(float)), c.data(), GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
}

void Renderer::upload_texture(GpuPaint& p) {
    const TextureAtlas& atlas = *p.bake.atlas();
    if (!p.texture) glGenTextures(1, &p.texture);
    glBindTexture(GL_TEXTURE_2D, p.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (p.tex_w == atlas.width() && p.tex_h == atlas.height()) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas.width(), atlas.height(), GL_RGBA, GL_UNSIGNED_BYTE, atlas.rgba().data());
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, atlas.width(), atlas.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     atlas.rgba().data());
        p.tex_w = atlas.width();
        p.tex_h = atlas.height();
    }
    // Back to OpenGL's default: QPainter's glyph cache uploads its 4-byte-aligned rows with the
    // state it finds, and with 1 the text drawn over a painted object came out sheared.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    // No mipmaps: the gutters guard bilinear filtering, not the averaging of a mip chain.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::sync_paint(GpuMesh& gpu, const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers,
                          bool mesh_changed) {
    if (!gpu.paint) {
        AtlasOptions options;
        options.texels_per_mm = kTexelsPerMm;
        gpu.paint = std::make_unique<GpuPaint>(PaintBake(1 / kTexelsPerMm, options));
    }
    GpuPaint& p = *gpu.paint;
    const auto started = std::chrono::steady_clock::now();
    const PaintBake::Sync done = p.bake.sync(mesh, base, layers, mesh_changed);
    if (done == PaintBake::Sync::Unchanged) return;
    ++(done == PaintBake::Sync::Rebaked ? paint_bakes_ : paint_updates_);
    upload_uvs(gpu, mesh);
    upload_texture(p);
    last_paint_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
}

void Renderer::sync_meshes(const Document& doc, const RenderState& s) {
    for (auto it = meshes_.begin(); it != meshes_.end();) {
        if (doc.find_object(it->first)) {
            ++it;
        } else {
            free_mesh(it->second);
            it = meshes_.erase(it);
        }
    }
    for (const SceneObject& o : doc.objects()) {
        GpuMesh& gpu = meshes_[o.id];
        const auto preview = s.preview_meshes.find(o.id);
        const bool is_preview = preview != s.preview_meshes.end();
        const MeshPtr& mesh = is_preview ? preview->second : o.mesh;
        if (!mesh) continue;
        // A preview edited in place since the last frame (same pointer, some vertices moved).
        const auto moved = s.preview_moved.find(o.id);
        const bool in_place = is_preview && gpu.source == mesh && moved != s.preview_moved.end() && !moved->second.empty();
        const auto preview_paint = s.preview_paint.find(o.id);
        const std::vector<PaintLayer>& layers = preview_paint != s.preview_paint.end() ? preview_paint->second : o.paint;
        const bool painted = std::any_of(layers.begin(), layers.end(), [](const PaintLayer& l) { return l.visible; });
        const auto heat = s.face_colors.find(o.id);
        if (heat != s.face_colors.end()) {
            // A heat map: every corner its own vertex (as painted), coloured by its face.
            const bool changed = gpu.source != mesh || in_place;
            if (changed || !gpu.textured) upload_painted(gpu, *mesh);
            if (changed || !gpu.heat || gpu.heat_colors != heat->second) {
                upload_face_colors(gpu, *mesh, heat->second);
                gpu.heat_colors = heat->second;
            }
            gpu.heat = true;
            gpu.source = mesh;
            continue;
        }
        if (gpu.heat) free_mesh(gpu);  // back to the object's own colours: upload again below
        const bool mesh_changed = gpu.source != mesh;
        try {
            if (painted) {
                // During a drag the paint stays baked as it was at the drag's start (the surface
                // carries it as it moves); the command's new mesh is baked again when it lands.
                if (mesh_changed || !gpu.textured || (in_place && !upload_moved(gpu, *mesh, moved->second)))
                    upload_painted(gpu, *mesh, is_preview);
                sync_paint(gpu, *mesh, o.base_color, layers, mesh_changed || !gpu.paint);
            } else if (mesh_changed || gpu.textured) {
                if (gpu.textured) free_mesh(gpu);
                upload(gpu, *mesh, is_preview);
            } else if (in_place && !upload_moved(gpu, *mesh, moved->second)) {
                upload(gpu, *mesh, is_preview);
            }
        } catch (const Error&) {
            // Paint that cannot be baked (an atlas over the size limit) shows the base colour.
            free_mesh(gpu);
            upload(gpu, *mesh);
        }
        gpu.source = mesh;
    }
}

void Renderer::sync_background(const Document& doc) {
    if (!background_dirty_) return;
    background_dirty_ = false;
    // One texture per view's drawing, in the document's order; a drawing whose image did not
    // change (only its size, place or visibility did) keeps its texture.
    std::vector<GpuImage> old = std::move(images_);
    images_.clear();
    for (const Background& bg : doc.backgrounds()) {
        const auto same = std::find_if(old.begin(), old.end(), [&](const GpuImage& g) { return g.texture && g.bytes == bg.bytes; });
        if (same != old.end()) {
            images_.push_back(std::move(*same));
            same->texture = 0;
            continue;
        }
        GpuImage& image = images_.emplace_back();
        image.bytes = bg.bytes;
        QImage decoded = QImage::fromData(bg.bytes.data(), int(bg.bytes.size()));
        if (decoded.isNull()) continue;  // the core checked the header; a broken body just shows nothing
        decoded = decoded.convertToFormat(QImage::Format_RGBA8888);
        glGenTextures(1, &image.texture);
        glBindTexture(GL_TEXTURE_2D, image.texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, decoded.width(), decoded.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     decoded.constBits());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    for (GpuImage& g : old)
        if (g.texture) glDeleteTextures(1, &g.texture);
}

void Renderer::draw_background(const Document& doc, const RenderState& s) {
    // Only the drawing of the view the camera looks along shows (a front drawing is not behind
    // the model in the side view).
    const Background* bg = doc.background_in(s.camera);
    if (!bg) return;
    const auto k = static_cast<std::size_t>(bg - doc.backgrounds().data());
    const GLuint texture = k < images_.size() ? images_[k].texture : 0;
    if (!bg->visible || !texture || bg->width_px <= 0) return;
    // The image centre is given in view-plane mm measured from the world origin's projection, so
    // the drawing stays put under the model when the view pans or zooms.
    const Vec2 origin = s.camera.to_view({0, 0, 0});
    const Vec2 c = bg->center + s.background_offset + origin;
    const double w = bg->width_mm * s.background_scale, h = w * bg->height_px / bg->width_px;
    const double hh = s.camera.view_height_mm() / 2, hw = hh * s.width_px / s.height_px;
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    image_program_->bind();
    image_program_->setUniformValue("u_rect", QVector4D(float((c.x - w / 2) / hw), float((c.y - h / 2) / hh),
                                                        float((c.x + w / 2) / hw), float((c.y + h / 2) / hh)));
    image_program_->setUniformValue("u_image", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindVertexArray(quad_vao_);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
}

void Renderer::draw_object(const SceneObject& o, const RenderState& s, const QMatrix4x4& view_proj, QVector4D color,
                           bool lit, float push_mm) {
    const auto it = meshes_.find(o.id);
    if (it == meshes_.end() || !it->second.vao) return;
    const bool previewed = o.id == s.preview_id;
    const Vec3 offset = previewed ? s.preview_offset : Vec3{};
    const Affine& transform = previewed && s.preview_transform ? *s.preview_transform : o.transform;
    mesh_program_->setUniformValue("u_view_proj", view_proj);
    mesh_program_->setUniformValue("u_model", model_matrix(transform, offset));
    mesh_program_->setUniformValue("u_normal_world", normal_matrix(transform));
    mesh_program_->setUniformValue("u_color", color);
    mesh_program_->setUniformValue("u_lit", lit);
    mesh_program_->setUniformValue("u_push_mm", push_mm);
    const bool textured = !it->second.heat && it->second.textured && it->second.paint && it->second.paint->texture && lit;
    mesh_program_->setUniformValue("u_textured", textured);
    mesh_program_->setUniformValue("u_vertex_color", it->second.heat && lit);
    if (textured) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, it->second.paint->texture);
        mesh_program_->setUniformValue("u_paint", 1);
    }
    // A mirroring transform reverses the winding seen on screen.
    glFrontFace(transform.determinant() < 0 ? GL_CW : GL_CCW);
    glBindVertexArray(it->second.vao);
    if (it->second.textured) glDrawArrays(GL_TRIANGLES, 0, it->second.index_count);
    else glDrawElements(GL_TRIANGLES, it->second.index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    if (textured) {
        glBindTexture(GL_TEXTURE_2D, 0);
        glActiveTexture(GL_TEXTURE0);
    }
    triangles_drawn_ += std::size_t(it->second.index_count / 3);
}

void Renderer::draw_objects(const Document& doc, const RenderState& s, const QMatrix4x4& view_proj) {
    const Vec3 u = s.camera.u_axis(), v = s.camera.v_axis(), w = s.camera.w_axis();
    QMatrix3x3 to_view;
    for (int j = 0; j < 3; ++j) {
        to_view(0, j) = float(u[j]);
        to_view(1, j) = float(v[j]);
        to_view(2, j) = float(w[j]);
    }
    mesh_program_->bind();
    mesh_program_->setUniformValue("u_world_to_view", to_view);
    const float mm_per_px = float(s.camera.view_height_mm() / s.height_px);

    // Selection outline: the selected object's back faces pushed out by a few pixels, so only a
    // rim around its silhouette shows beyond the object itself.
    if (const SceneObject* sel = doc.find_object(s.selected); sel && sel->visible) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        draw_object(*sel, s, view_proj, QVector4D(0.16f, 0.45f, 0.95f, 1), false, 3.0f * mm_per_px);
        glDisable(GL_CULL_FACE);
    }
    const auto visible = [&](auto&& fn) {
        for (const SceneObject& o : doc.objects())
            if (o.visible) fn(o);
    };
    switch (s.mode) {
        case RenderMode::Shaded:
            visible([&](const SceneObject& o) { draw_object(o, s, view_proj, to_rgba(o.base_color, 1), true, 0); });
            break;
        case RenderMode::Wireframe:
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            visible([&](const SceneObject& o) {
                const QVector4D c = to_rgba(o.base_color, 1);
                draw_object(o, s, view_proj, QVector4D(c.x() * 0.55f, c.y() * 0.55f, c.z() * 0.55f, 1), false, 0);
            });
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            break;
        case RenderMode::WireframeOverShaded:
            // The filled pass is pushed back in depth so the edges on the surface win the test.
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.f, 1.f);
            visible([&](const SceneObject& o) { draw_object(o, s, view_proj, to_rgba(o.base_color, 1), true, 0); });
            glDisable(GL_POLYGON_OFFSET_FILL);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            visible([&](const SceneObject& o) { draw_object(o, s, view_proj, QVector4D(0.1f, 0.1f, 0.12f, 0.45f), false, 0); });
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            break;
        case RenderMode::Translucent:
            // Depth first, then colour where the depth matches: only the nearest surface is blended
            // over the drawing, in any object order, without sorting triangles.
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            visible([&](const SceneObject& o) { draw_object(o, s, view_proj, {}, false, 0); });
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDepthFunc(GL_LEQUAL);
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            visible([&](const SceneObject& o) { draw_object(o, s, view_proj, to_rgba(o.base_color, s.opacity), true, 0); });
            glDisable(GL_BLEND);
            glDepthFunc(GL_LESS);
            break;
    }
    mesh_program_->release();
}

void Renderer::render(const Document& doc, const RenderState& s) {
    triangles_drawn_ = 0;
    const auto started = std::chrono::steady_clock::now();
    sync_meshes(doc, s);
    last_upload_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    sync_background(doc);
    glViewport(0, 0, s.width_px, s.height_px);
    // QPainter's OpenGL engine leaves its state behind when it has drawn (the seams, a tool's
    // handles, the F12 overlay): a painter without antialiasing turns multisampling off, and the
    // next frame's edges came out aliased; the masks and tests it sets are reset as well.
    glEnable(GL_MULTISAMPLE);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glClearColor(0.87f, 0.89f, 0.92f, 1.f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    draw_background(doc, s);
    const double aspect = double(s.width_px) / std::max(1, s.height_px);
    draw_objects(doc, s, view_projection(s.camera, aspect, depth_range(doc, s.camera)));
    glDisable(GL_DEPTH_TEST);
    glFrontFace(GL_CCW);
}

}  // namespace easytoy
