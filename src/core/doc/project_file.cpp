#include "core/doc/project_file.h"

#include <zip.h>

#include <nlohmann/json.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>

#include "core/curve/curve_json.h"
#include "core/doc/document.h"
#include "core/doc/surface_json.h"
#include "core/mesh/mesh.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/view/view_orientation.h"

namespace easytoy {

namespace {

static_assert(std::endian::native == std::endian::little, "mesh buffers are written little-endian");
constexpr char kMeshMagic[8] = {'E', 'T', 'M', 'E', 'S', 'H', '1', '\0'};
// Fixed entry time, so the same document always gives the same bytes (1 Jan 2000, UTC).
constexpr time_t kEntryTime = 946684800;
// Deflate's largest expansion (a run of one byte) is about 1032:1.
constexpr std::size_t kMaxDeflateRatio = 1032;

std::string mesh_to_bytes(const Mesh& mesh) {
    const TriangleSoup soup = mesh.to_soup();
    const std::uint64_t nv = soup.vertices.size(), nf = soup.triangles.size();
    std::string out(sizeof kMeshMagic + 16 + nv * 24 + nf * 12, '\0');
    char* p = out.data();
    std::memcpy(p, kMeshMagic, 8);
    std::memcpy(p + 8, &nv, 8);
    std::memcpy(p + 16, &nf, 8);
    p += 24;
    for (const Vec3& v : soup.vertices) {
        const double xyz[3] = {v.x, v.y, v.z};
        std::memcpy(p, xyz, 24);
        p += 24;
    }
    for (const auto& t : soup.triangles) {
        std::memcpy(p, t.data(), 12);
        p += 12;
    }
    return out;
}

Mesh mesh_from_bytes(std::string_view bytes, const std::string& where) {
    if (bytes.size() < 24 || std::memcmp(bytes.data(), kMeshMagic, 8) != 0)
        throw IoError(where + ": not an EasyToy mesh buffer");
    std::uint64_t nv = 0, nf = 0;
    std::memcpy(&nv, bytes.data() + 8, 8);
    std::memcpy(&nf, bytes.data() + 16, 8);
    // Check the counts against the bytes present before allocating anything.
    if (nv > bytes.size() / 24 || nf > bytes.size() / 12 || 24 + nv * 24 + nf * 12 != bytes.size())
        throw IoError(where + ": the mesh buffer's counts (" + std::to_string(nv) + " vertices, " +
                      std::to_string(nf) + " triangles) do not match its size");
    TriangleSoup soup;
    soup.vertices.resize(nv);
    soup.triangles.resize(nf);
    const char* p = bytes.data() + 24;
    for (auto& v : soup.vertices) {
        double xyz[3];
        std::memcpy(xyz, p, 24);
        p += 24;
        if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
            throw IoError(where + ": a vertex coordinate is not a finite number");
        v = {xyz[0], xyz[1], xyz[2]};
    }
    for (auto& t : soup.triangles) {
        std::memcpy(t.data(), p, 12);
        p += 12;
    }
    try {
        return Mesh::from_soup(soup);
    } catch (const TopologyError& e) {
        throw IoError(where + ": " + e.what());
    }
}

nlohmann::json affine_to_json(const Affine& a) {
    return {{"m", a.m}, {"t", {a.t.x, a.t.y, a.t.z}}};
}

Affine affine_from_json(const nlohmann::json& j) {
    Affine a;
    a.m = j.at("m").get<std::array<double, 9>>();
    auto t = j.at("t").get<std::array<double, 3>>();
    a.t = {t[0], t[1], t[2]};
    for (double d : a.m)
        if (!std::isfinite(d)) throw IoError("a transform is not finite");
    return a;
}

// A zip archive being written into memory.
class ZipWriter {
public:
    ZipWriter() {
        zip_error_t error;
        zip_error_init(&error);
        source_ = zip_source_buffer_create(nullptr, 0, 0, &error);
        if (!source_) throw IoError("cannot create the project archive");
        zip_source_keep(source_);
        archive_ = zip_open_from_source(source_, ZIP_TRUNCATE, &error);
        if (!archive_) {
            zip_source_free(source_);
            throw IoError(std::string("cannot create the project archive: ") + zip_error_strerror(&error));
        }
    }
    ~ZipWriter() {
        if (archive_) zip_discard(archive_);
        if (source_) zip_source_free(source_);
    }
    void add(const std::string& name, std::string data, bool compress) {
        buffers_.push_back(std::make_unique<std::string>(std::move(data)));
        const std::string& d = *buffers_.back();
        zip_source_t* s = zip_source_buffer(archive_, d.data(), d.size(), 0);
        if (!s) throw IoError("cannot add " + name + " to the project archive");
        const zip_int64_t index = zip_file_add(archive_, name.c_str(), s, ZIP_FL_ENC_UTF_8);
        if (index < 0) {
            zip_source_free(s);
            throw IoError("cannot add " + name + " to the project archive");
        }
        zip_set_file_compression(archive_, static_cast<zip_uint64_t>(index), compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 6);
        zip_file_set_mtime(archive_, static_cast<zip_uint64_t>(index), kEntryTime, 0);
    }
    std::vector<std::uint8_t> finish() {
        if (zip_close(archive_) < 0) throw IoError(std::string("cannot write the project archive: ") + zip_strerror(archive_));
        archive_ = nullptr;
        std::vector<std::uint8_t> out;
        zip_stat_t st;
        if (zip_source_stat(source_, &st) < 0 || zip_source_open(source_) < 0)
            throw IoError("cannot read back the project archive");
        out.resize(st.size);
        const zip_int64_t n = zip_source_read(source_, out.data(), st.size);
        zip_source_close(source_);
        if (n < 0 || static_cast<zip_uint64_t>(n) != st.size) throw IoError("cannot read back the project archive");
        return out;
    }

private:
    zip_source_t* source_ = nullptr;
    zip_t* archive_ = nullptr;
    std::vector<std::unique_ptr<std::string>> buffers_;
};

// A zip archive read from memory, with limits on what it may expand to.
class ZipReader {
public:
    ZipReader(std::string_view bytes, std::string name, const ProjectLimits& limits)
        : name_(std::move(name)), limits_(limits) {
        zip_error_t error;
        zip_error_init(&error);
        archive_bytes_ = bytes.size();
        source_ = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
        if (!source_) throw IoError(name_ + ": cannot read the project");
        archive_ = zip_open_from_source(source_, ZIP_RDONLY | ZIP_CHECKCONS, &error);
        if (!archive_) {
            zip_source_free(source_);
            throw IoError(name_ + ": not an EasyToy project (not a valid zip archive: " +
                          zip_error_strerror(&error) + ")");
        }
    }
    ~ZipReader() {
        if (archive_) zip_discard(archive_);
    }
    bool has(const std::string& entry) const { return zip_name_locate(archive_, entry.c_str(), 0) >= 0; }
    std::string read(const std::string& entry) {
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat(archive_, entry.c_str(), 0, &st) < 0 || !(st.valid & ZIP_STAT_SIZE))
            throw IoError(name_ + ": the project has no entry " + entry);
        if (st.size > limits_.max_entry_bytes || total_ + st.size > limits_.max_total_bytes)
            throw IoError(name_ + ": entry " + entry + " is too large (" + std::to_string(st.size) + " bytes)");
        // The size in the zip header is only a claim, and the buffer is allocated from it: bound
        // it by what the entry's compressed bytes can expand to, so a 1 KB file cannot make us
        // allocate 1 GB. Only stored and deflated entries (what save_project writes) are read:
        // other methods (bzip2, xz, zstd) reach far higher ratios.
        if (!(st.valid & ZIP_STAT_COMP_SIZE) || !(st.valid & ZIP_STAT_COMP_METHOD) || st.comp_size > archive_bytes_)
            throw IoError(name_ + ": entry " + entry + " is damaged (its compressed size is missing or too large)");
        if (st.comp_method == ZIP_CM_STORE && st.size != st.comp_size)
            throw IoError(name_ + ": entry " + entry + " is damaged (stored, but its two sizes differ)");
        if (st.comp_method != ZIP_CM_STORE && st.comp_method != ZIP_CM_DEFLATE)
            throw IoError(name_ + ": entry " + entry + " uses compression method " + std::to_string(st.comp_method) +
                          " (EasyToy projects use deflate or none)");
        if (st.size > kMaxDeflateRatio * st.comp_size + 1024)
            throw IoError(name_ + ": entry " + entry + " is damaged (it claims " + std::to_string(st.size) +
                          " bytes from " + std::to_string(st.comp_size) + " compressed bytes)");
        // Many objects may name the same entry: the total read is bounded the same way.
        if (total_ + st.size > kMaxDeflateRatio * archive_bytes_ + (std::size_t{1} << 20))
            throw IoError(name_ + ": the entries expand to more than the file can hold (entry " + entry + ")");
        zip_file_t* f = zip_fopen(archive_, entry.c_str(), 0);
        if (!f) throw IoError(name_ + ": cannot open entry " + entry + ": " + zip_strerror(archive_));
        std::string data(st.size, '\0');
        const zip_int64_t n = zip_fread(f, data.data(), st.size);
        zip_fclose(f);
        if (n < 0 || static_cast<zip_uint64_t>(n) != st.size)
            throw IoError(name_ + ": entry " + entry + " is damaged (cannot decompress it)");
        total_ += st.size;
        return data;
    }

private:
    std::string name_;
    ProjectLimits limits_;
    zip_source_t* source_ = nullptr;
    zip_t* archive_ = nullptr;
    std::size_t total_ = 0;
    std::size_t archive_bytes_ = 0;
};

}  // namespace

ProjectSnapshot snapshot_of(const Document& doc) {
    return {doc.objects(), doc.curves(), doc.camera(), doc.backgrounds(), doc.pattern_settings()};
}

std::vector<std::uint8_t> project_to_bytes(const Document& doc) { return project_to_bytes(snapshot_of(doc)); }

std::vector<std::uint8_t> project_to_bytes(const ProjectSnapshot& doc) {
    ZipWriter zip;
    nlohmann::json j;
    j["easytoy_project"] = kProjectFormatVersion;
    j["generator"] = std::string("EasyToy ") + EASYTOY_VERSION;
    j["units"] = "mm";
    j["camera"] = doc.camera.to_json();
    nlohmann::json objects = nlohmann::json::array();
    std::size_t index = 0;
    for (const SceneObject& o : doc.objects) {
        const std::string entry = "meshes/" + std::to_string(index++) + ".bin";
        zip.add(entry, mesh_to_bytes(*o.mesh), true);
        nlohmann::json jo = {{"id", o.id},
                             {"mesh", entry},
                             {"transform", affine_to_json(o.transform)},
                             {"base_color", to_string(o.base_color)},
                             {"visible", o.visible}};
        if (!o.paint.empty() || !o.seams.empty() || !o.joins.empty()) {
            // Paint and seams in "anchors", joins in "join_anchors": a reader from before joins
            // ignores the fields it does not know and opens the rest.
            std::vector<const std::vector<SurfaceAnchor>*> paths, join_paths;
            // Mesh buffers hold the faces densely (garbage skipped): anchors follow the same
            // numbering, so a mesh with deleted faces gets its anchors renumbered.
            std::vector<std::vector<SurfaceAnchor>> renumbered;
            std::vector<std::uint32_t> dense;
            if (o.mesh->surface().has_garbage()) {
                dense.assign(o.mesh->surface().number_of_faces() + o.mesh->surface().number_of_removed_faces(), 0);
                std::uint32_t k = 0;
                for (FaceId f : o.mesh->surface().faces()) dense[f.idx()] = k++;
                renumbered.reserve(o.paint.size() + o.seams.size() + o.joins.size());
            }
            auto add_path = [&](const std::vector<SurfaceAnchor>& path, std::vector<const std::vector<SurfaceAnchor>*>& to) {
                if (dense.empty()) return to.push_back(&path);
                renumbered.push_back(path);
                for (SurfaceAnchor& a : renumbered.back()) a.face = a.face < dense.size() ? dense[a.face] : 0;
                to.push_back(&renumbered.back());
            };
            nlohmann::json layers = nlohmann::json::array(), seams = nlohmann::json::array(), joins = nlohmann::json::array();
            for (const PaintLayer& l : o.paint) {
                layers.push_back(paint_layer_to_json(l));
                add_path(l.path, paths);
            }
            for (const Seam& sm : o.seams) {
                seams.push_back(seam_to_json(sm));
                add_path(sm.path, paths);
            }
            for (const Seam& sm : o.joins) {
                joins.push_back(seam_to_json(sm));
                add_path(sm.path, join_paths);
            }
            if (!paths.empty()) {
                const std::string anchors = "anchors/" + std::to_string(index - 1) + ".bin";
                zip.add(anchors, anchors_to_bytes(paths), true);
                jo["anchors"] = anchors;
            }
            if (!join_paths.empty()) {
                const std::string anchors = "join_anchors/" + std::to_string(index - 1) + ".bin";
                zip.add(anchors, anchors_to_bytes(join_paths), true);
                jo["join_anchors"] = anchors;
            }
            if (!layers.empty()) jo["paint"] = std::move(layers);
            if (!seams.empty()) jo["seams"] = std::move(seams);
            if (!joins.empty()) jo["joins"] = std::move(joins);
        }
        if (!o.source_curve.empty()) {
            jo["source_curve"] = o.source_curve;
            if (!o.hole_curves.empty()) jo["hole_curves"] = o.hole_curves;
            jo["thickness"] = o.thickness;
            jo["edge_mm"] = o.edge_mm;
        }
        if (!o.drawn_from.empty()) jo["drawn_from"] = o.drawn_from;
        if (!o.opening.seam.empty())
            jo["opening"] = {{"seam", o.opening.seam}, {"at", o.opening.at}, {"length_mm", o.opening.length_mm}};
        objects.push_back(std::move(jo));
    }
    j["objects"] = std::move(objects);
    nlohmann::json curves = nlohmann::json::array();
    for (const SceneCurve& c : doc.curves) {
        nlohmann::json jc;
        jc["id"] = c.id;
        jc["view"] = c.view.to_json();
        jc["curve"] = c.curve;
        curves.push_back(std::move(jc));
    }
    j["curves"] = std::move(curves);
    if (!(doc.pattern_settings == PatternSettings{})) j["patterns"] = pattern_settings_to_json(doc.pattern_settings);
    if (!doc.backgrounds.empty()) {
        // One image per view's drawing: images/background_N.png (or .jpg), N in the stored order.
        nlohmann::json backgrounds = nlohmann::json::array();
        for (std::size_t k = 0; k < doc.backgrounds.size(); ++k) {
            const Background& bg = doc.backgrounds[k];
            const bool jpeg = bg.bytes.size() > 1 && bg.bytes[0] == 0xFF;
            const std::string entry = "images/background_" + std::to_string(k) + (jpeg ? ".jpg" : ".png");
            zip.add(entry, std::string(bg.bytes.begin(), bg.bytes.end()), false);
            const Camera view = orientation_of(bg.view);
            backgrounds.push_back({{"image", entry},
                                   {"file_name", bg.file_name},
                                   {"width_px", bg.width_px},
                                   {"height_px", bg.height_px},
                                   {"width_mm", bg.width_mm},
                                   {"center", {bg.center.x, bg.center.y}},
                                   {"visible", bg.visible},
                                   {"view", {{"preset", to_string(view.preset)},
                                             {"yaw_deg", view.yaw_deg},
                                             {"pitch_deg", view.pitch_deg}}}});
        }
        j["backgrounds"] = std::move(backgrounds);
    }
    zip.add("document.json", j.dump(2) + "\n", true);
    return zip.finish();
}

void save_project(Document& doc, const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = project_to_bytes(doc);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    doc.mark_saved();
}

void load_project(Document& doc, const std::filesystem::path& path, const ProjectLimits& limits) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw IoError(path.string() + ": cannot open the project (" + ec.message() + ")");
    if (size > limits.max_file_bytes) throw IoError(path.string() + ": the file is too large for a project");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string() + ": cannot open the project");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    load_project_from_bytes(doc, bytes, path.string(), limits);
}

void load_project_from_bytes(Document& doc, std::string_view bytes, const std::string& name,
                             const ProjectLimits& limits) {
    ZipReader zip(bytes, name, limits);
    if (!zip.has("document.json")) throw IoError(name + ": not an EasyToy project (no document.json inside)");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(zip.read("document.json"));
    } catch (const nlohmann::json::exception& e) {
        throw IoError(name + ": document.json is not valid JSON (" + e.what() + ")");
    }
    std::vector<SceneObject> objects;
    std::vector<SceneCurve> curves;
    Camera camera;
    std::vector<Background> backgrounds;
    PatternSettings pattern_settings;
    try {
        if (!j.is_object() || !j.contains("easytoy_project") || !j["easytoy_project"].is_number_integer())
            throw IoError(name + ": document.json has no format version (\"easytoy_project\")");
        const int version = j["easytoy_project"].get<int>();
        if (version > kProjectFormatVersion)
            throw IoError(name + ": the project was saved in format version " + std::to_string(version) +
                          " by a newer EasyToy; this version reads up to format " +
                          std::to_string(kProjectFormatVersion) + ": update EasyToy to open it");
        if (version < 1) throw IoError(name + ": unknown project format version " + std::to_string(version));
        if (j.contains("camera")) camera = Camera::from_json(j["camera"]);
        for (const auto& jo : j.at("objects")) {
            SceneObject o;
            o.id = jo.at("id").get<std::string>();
            if (o.id.empty()) throw IoError(name + ": an object has an empty id");
            for (const SceneObject& other : objects)
                if (other.id == o.id) throw IoError(name + ": two objects are named \"" + o.id + "\"");
            const std::string entry = jo.at("mesh").get<std::string>();
            o.mesh = std::make_shared<const Mesh>(mesh_from_bytes(zip.read(entry), name + ": " + entry));
            o.transform = affine_from_json(jo.at("transform"));
            o.base_color = parse_color(jo.value("base_color", std::string("#ecc896")));
            o.source_curve = jo.value("source_curve", std::string());
            o.hole_curves = jo.value("hole_curves", std::vector<std::string>{});
            o.drawn_from = jo.value("drawn_from", std::vector<std::string>{});
            o.thickness = jo.value("thickness", 1.0);
            o.edge_mm = jo.value("edge_mm", 0.0);
            o.visible = jo.value("visible", true);
            if (jo.contains("opening")) {
                const auto& jp = jo["opening"];
                if (!jp.is_object() || !jp.contains("seam") || !jp["seam"].is_string() || !jp.value("at", nlohmann::json()).is_number() ||
                    !jp.value("length_mm", nlohmann::json()).is_number())
                    throw IoError(name + ": object \"" + o.id + "\": its opening needs seam, at and length_mm");
                o.opening = {jp["seam"].get<std::string>(), jp["at"].get<double>(), jp["length_mm"].get<double>()};
                if (o.opening.seam.empty() || !(o.opening.at >= 0 && o.opening.at <= 1) ||
                    !(o.opening.length_mm > 0 && std::isfinite(o.opening.length_mm)))
                    throw IoError(name + ": object \"" + o.id + "\": its opening needs a seam, at from 0 to 1 and length_mm over 0");
            }
            if (jo.contains("paint"))
                for (const auto& jl : jo["paint"]) o.paint.push_back(paint_layer_from_json(jl));
            if (jo.contains("seams"))
                for (const auto& js : jo["seams"]) o.seams.push_back(seam_from_json(js));
            if (jo.contains("joins"))
                for (const auto& js : jo["joins"]) {
                    o.joins.push_back(seam_from_json(js));
                    if (!o.joins.back().closed)
                        throw IoError(name + ": object \"" + o.id + "\": join \"" + o.joins.back().id + "\" is not a closed loop");
                }
            auto read_anchors = [&](const char* field, std::size_t count) {
                if (!jo.contains(field) || !jo[field].is_string())
                    throw IoError(name + ": object \"" + o.id + "\" has paint, seams or joins but no \"" + field + "\" entry");
                const std::string buffer = jo[field].get<std::string>();
                return anchors_from_bytes(zip.read(buffer), count, o.mesh->num_faces(), name + ": " + buffer);
            };
            if (!o.paint.empty() || !o.seams.empty()) {
                auto paths = read_anchors("anchors", o.paint.size() + o.seams.size());
                std::size_t k = 0;
                for (PaintLayer& l : o.paint) l.path = std::move(paths[k++]);
                for (Seam& sm : o.seams) sm.path = std::move(paths[k++]);
            }
            if (!o.joins.empty()) {
                auto paths = read_anchors("join_anchors", o.joins.size());
                for (std::size_t k = 0; k < o.joins.size(); ++k) o.joins[k].path = std::move(paths[k]);
            }
            objects.push_back(std::move(o));
        }
        if (j.contains("curves")) {
            for (const auto& jc : j["curves"]) {
                SceneCurve c;
                c.id = jc.at("id").get<std::string>();
                if (c.id.empty()) throw IoError(name + ": a curve has an empty id");
                for (const SceneCurve& other : curves)
                    if (other.id == c.id) throw IoError(name + ": two curves are named \"" + c.id + "\"");
                for (const SceneObject& other : objects)
                    if (other.id == c.id) throw IoError(name + ": a curve and an object are both named \"" + c.id + "\"");
                c.view = Camera::from_json(jc.at("view"));
                c.curve = jc.at("curve").get<BSplineCurve>();
                curves.push_back(std::move(c));
            }
        }
        if (j.contains("patterns")) pattern_settings = pattern_settings_from_json(j["patterns"]);
        // Version 3: "backgrounds", one drawing per view. Before: one "background" for every view,
        // read as the front view's (where reference drawings were set).
        auto read_background = [&](const nlohmann::json& jb) {
            Background b;
            const std::string data = zip.read(jb.at("image").get<std::string>());
            b.bytes.assign(data.begin(), data.end());
            b.file_name = jb.value("file_name", std::string("background"));
            b.width_px = jb.value("width_px", 0);
            b.height_px = jb.value("height_px", 0);
            b.width_mm = jb.at("width_mm").get<double>();
            if (!(b.width_mm > 0) || !std::isfinite(b.width_mm)) throw IoError(name + ": the background width is not positive");
            auto c = jb.value("center", std::array<double, 2>{0, 0});
            b.center = {c[0], c[1]};
            b.visible = jb.value("visible", true);
            if (jb.contains("view")) b.view = orientation_of(Camera::from_json(jb.at("view")));
            backgrounds.push_back(std::move(b));
        };
        if (j.contains("backgrounds"))
            for (const auto& jb : j.at("backgrounds")) read_background(jb);
        else if (j.contains("background"))
            read_background(j["background"]);
    } catch (const nlohmann::json::exception& e) {
        throw IoError(name + ": document.json is malformed (" + e.what() + ")");
    } catch (const InvalidInput& e) {
        throw IoError(name + ": document.json is malformed (" + e.what() + ")");
    }
    // Everything is read: only now is the document replaced.
    doc.reset();
    for (SceneCurve& c : curves) doc.insert_curve(std::move(c), doc.curves().size());
    for (SceneObject& o : objects) doc.insert_object(std::move(o), doc.objects().size());
    doc.set_camera(camera);
    doc.set_backgrounds(std::move(backgrounds));
    doc.set_pattern_settings(pattern_settings);
    doc.mark_saved();
}

}  // namespace easytoy
