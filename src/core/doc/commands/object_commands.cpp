#include "core/doc/commands/object_commands.h"

#include "core/doc/commands/surface_carry.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "core/doc/command_registry.h"
#include "core/mesh/io.h"
#include "core/model/primitive.h"
#include "core/util/errors.h"
#include "core/util/limits.h"
#include "core/view/view_orientation.h"

namespace easytoy {

std::size_t surface_bytes(const SceneObject& o) {
    std::size_t bytes = 0;
    for (const PaintLayer& l : o.paint)
        bytes += sizeof l + l.id.capacity() + l.path.capacity() * sizeof(SurfaceAnchor) + l.points.capacity() * sizeof(Vec2) +
                 static_cast<std::size_t>(l.curve.control_point_count()) * 3 * sizeof(double);
    for (const std::vector<Seam>* list : {&o.seams, &o.joins})
        for (const Seam& s : *list)
            bytes += sizeof s + s.id.capacity() + s.path.capacity() * sizeof(SurfaceAnchor) + s.points.capacity() * sizeof(Vec2);
    return bytes;
}

// --- AddObjectCommand ---

AddObjectCommand::AddObjectCommand(SceneObject object, nlohmann::json step, std::string label)
    : object_(std::move(object)), step_(std::move(step)), label_(std::move(label)) {}

void AddObjectCommand::apply(Document& doc) { doc.insert_object(object_, doc.objects().size()); }

void AddObjectCommand::revert(Document& doc) { doc.take_object(object_.id); }

// --- RemoveObjectCommand ---

RemoveObjectCommand::RemoveObjectCommand(const Document& doc, const std::string& id)
    : object_(doc.object(id)), index_(doc.index_of(id)) {}

void RemoveObjectCommand::apply(Document& doc) { doc.take_object(object_.id); }

void RemoveObjectCommand::revert(Document& doc) { doc.insert_object(object_, index_); }

// --- ReplaceObjectsCommand ---

namespace {
const SceneObject* find_in(const std::vector<SceneObject>& list, const std::string& id) {
    for (const SceneObject& o : list)
        if (o.id == id) return &o;
    return nullptr;
}
}  // namespace

ReplaceObjectsCommand::ReplaceObjectsCommand(std::vector<SceneObject> before, std::vector<SceneObject> after,
                                             nlohmann::json step, std::string label, bool carry)
    : before_(std::move(before)), after_(std::move(after)), step_(std::move(step)), label_(std::move(label)) {
    if (!carry) return;
    for (SceneObject& a : after_)
        if (const SceneObject* b = find_in(before_, a.id)) carry_surface(*b, a);
}

void ReplaceObjectsCommand::swap_in(Document& doc, const std::vector<SceneObject>& from,
                                    const std::vector<SceneObject>& to, std::vector<std::size_t>& removed_at) {
    // Check first, so that a failure changes nothing.
    for (const SceneObject& o : from) doc.object(o.id);
    for (const SceneObject& o : to)
        if (!find_in(from, o.id) && doc.find_object(o.id))
            throw InvalidInput("there is already an object named \"" + o.id + "\"");
    removed_at.clear();
    for (const SceneObject& o : from)
        if (!find_in(to, o.id)) {
            removed_at.push_back(doc.index_of(o.id));
            doc.take_object(o.id);
        }
    for (const SceneObject& o : to) {
        if (find_in(from, o.id)) doc.replace_object(o);
        else doc.insert_object(o, doc.objects().size());
    }
}

void ReplaceObjectsCommand::apply(Document& doc) { swap_in(doc, before_, after_, removed_at_before_); }

void ReplaceObjectsCommand::revert(Document& doc) {
    // Remove what apply added, restore what it removed at their old places, replace the rest.
    for (const SceneObject& o : after_)
        if (!find_in(before_, o.id)) doc.take_object(o.id);
    std::size_t k = 0;
    for (const SceneObject& o : before_) {
        if (find_in(after_, o.id)) doc.replace_object(o);
        else doc.insert_object(o, k < removed_at_before_.size() ? removed_at_before_[k++] : doc.objects().size());
    }
}

bool ReplaceObjectsCommand::merge_with(const Command& next) {
    const auto* n = dynamic_cast<const ReplaceObjectsCommand*>(&next);
    if (!n || n->op() != op() || !step_.is_object() || !n->step_.is_object() || step_.size() != n->step_.size())
        return false;
    // The same fields naming the same things (object, layer…): only the values set differ.
    for (const auto& [key, value] : step_.items())
        if (!n->step_.contains(key) || (value.is_string() && n->step_[key] != value)) return false;
    auto ids = [](const std::vector<SceneObject>& v) {
        std::vector<std::string> out;
        for (const SceneObject& o : v) out.push_back(o.id);
        std::sort(out.begin(), out.end());
        return out;
    };
    const auto mine = ids(before_);
    if (ids(after_) != mine || ids(n->before_) != mine || ids(n->after_) != mine) return false;
    after_ = n->after_;
    step_ = n->step_;
    label_ = n->label_;
    return true;
}

std::size_t ReplaceObjectsCommand::extra_bytes() const {
    std::size_t bytes = 256;
    for (const SceneObject& o : before_) bytes += surface_bytes(o);
    for (const SceneObject& o : after_) bytes += surface_bytes(o);
    return bytes;
}

void ReplaceObjectsCommand::held_meshes(std::vector<const Mesh*>& out) const {
    for (const SceneObject& o : before_) out.push_back(o.mesh.get());
    for (const SceneObject& o : after_) out.push_back(o.mesh.get());
}

// --- SetBackgroundCommand ---

SetBackgroundCommand::SetBackgroundCommand(Camera view, std::optional<Background> before,
                                           std::optional<Background> after, nlohmann::json step)
    : view_(orientation_of(view)), before_(std::move(before)), after_(std::move(after)), step_(std::move(step)) {}

std::size_t SetBackgroundCommand::extra_bytes() const {
    return 256 + (before_ ? before_->bytes.size() : 0) + (after_ ? after_->bytes.size() : 0);
}

// --- the transform op ---

Affine transformed(const SceneObject& object, Vec3 translate, Vec3 rotate_deg, Vec3 scale) {
    const Mesh world = object.world_mesh();
    auto [lo, hi] = world.bounds();
    const Vec3 c = 0.5 * (lo + hi);
    const Affine about = Affine::translation(c + translate)
                             .compose(Affine::rotation_deg(rotate_deg))
                             .compose(Affine::scaling(scale))
                             .compose(Affine::translation(-c));
    return about.compose(object.transform);
}

// --- factories ---

namespace {

}  // namespace

std::string check_new_id(const StepArgs& a, const Document& doc) {
    const std::string id = a.string("id");
    if (id.empty() || id.size() > 200) throw InvalidInput("field \"id\" must be a name of 1 to 200 characters");
    if (doc.name_taken(id)) throw InvalidInput("the name \"" + id + "\" is taken");
    return id;
}

namespace {

std::unique_ptr<Command> make_primitive_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"id", "shape", "center", "size", "edge_mm", "color"});
    SceneObject o;
    o.id = check_new_id(a, doc);
    const PrimitiveShape shape = parse_primitive_shape(a.string("shape"));
    PrimitiveOptions options;
    options.edge_mm = a.number_or("edge_mm", 0.0);
    if (a.has("edge_mm") && !(options.edge_mm > 0)) throw InvalidInput("field \"edge_mm\" must be positive");
    options.progress = ctx.progress;
    o.mesh = std::make_shared<const Mesh>(make_primitive(shape, a.vec3_or("center", {}), a.vec3("size"), options));
    if (a.has("color")) o.base_color = a.color("color");
    return std::make_unique<AddObjectCommand>(std::move(o), a.json(), "Add " + to_string(shape));
}

std::unique_ptr<Command> make_import_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"id", "path", "scale_to_mm", "color"});
    SceneObject o;
    o.id = check_new_id(a, doc);
    MeshReadResult r = read_mesh(ctx.resolve_input(a.string("path")));
    for (const std::string& w : r.warnings) ctx.warn(a.string("path") + ": " + w);
    if (a.has("scale_to_mm")) {
        const double target = a.number("scale_to_mm");
        if (!(target >= kMinPartSizeMm && target <= kMaxPartSizeMm))
            throw InvalidInput("field \"scale_to_mm\" must be from " + format_mm(kMinPartSizeMm) + " to " +
                               format_mm(kMaxPartSizeMm) + " (the largest extent of the imported part)");
        auto [lo, hi] = r.mesh.bounds();
        const double largest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        if (!(largest > 0)) throw InvalidInput("the imported mesh has no extent to scale");
        r.mesh.transform(Affine::scaling({target / largest, target / largest, target / largest}));
    }
    o.mesh = std::make_shared<const Mesh>(std::move(r.mesh));
    if (a.has("color")) o.base_color = a.color("color");
    std::string label = "Import " + o.id;
    return std::make_unique<AddObjectCommand>(std::move(o), a.json(), std::move(label));
}

std::unique_ptr<Command> make_transform_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object", "translate", "rotate_deg", "scale"});
    SceneObject before = doc.object(a.string("object"));
    Vec3 scale{1, 1, 1};
    if (a.has("scale")) {
        if (a.json()["scale"].is_number()) {
            const double s = a.number("scale");
            scale = {s, s, s};
        } else {
            scale = a.vec3("scale");
        }
        if (!(scale.x != 0 && scale.y != 0 && scale.z != 0))
            throw InvalidInput("field \"scale\" must not be zero along any axis");
    }
    SceneObject after = before;
    after.transform = transformed(before, a.vec3_or("translate", {}), a.vec3_or("rotate_deg", {}), scale);
    std::vector<SceneObject> b{std::move(before)}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), "Move " + a.string("object"));
}

std::unique_ptr<Command> make_copy_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object", "id", "translate"});
    SceneObject o = doc.object(a.string("object"));
    o.id = check_new_id(a, doc);
    o.transform = Affine::translation(a.vec3_or("translate", {})).compose(o.transform);
    // The copy shares the mesh (copy-on-write): it costs nothing until one of them is edited.
    return std::make_unique<AddObjectCommand>(std::move(o), a.json(), "Copy " + a.string("object"));
}

std::unique_ptr<Command> make_delete_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object"});
    return std::make_unique<RemoveObjectCommand>(doc, a.string("object"));
}

std::vector<std::uint8_t> read_image_file(const std::filesystem::path& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw IoError(path.string() + ": cannot read the image (" + ec.message() + ")");
    if (size > (std::uintmax_t{256} << 20)) throw IoError(path.string() + ": the image is larger than 256 MB");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw IoError(path.string() + ": cannot read the image");
    return bytes;
}

// The view a background step means: "view" as a preset name or as {preset, yaw_deg, pitch_deg}
// (the view op's fields), else the current one.
Camera background_view(const StepArgs& a, const Document& doc) {
    if (!a.has("view")) return orientation_of(doc.camera());
    const nlohmann::json& j = a.json().at("view");
    Camera c;
    if (j.is_string()) {
        c.preset = parse_view_preset(j.get<std::string>());
        return c;
    }
    if (!j.is_object()) throw InvalidInput("field \"view\" is a view name (\"front\", \"right\"…) or {preset, yaw_deg, pitch_deg}");
    const StepArgs v(j);
    v.allow_only({"preset", "yaw_deg", "pitch_deg"});
    c.preset = parse_view_preset(v.string_or("preset", "front"));
    c.yaw_deg = v.number_or("yaw_deg", 0.0);
    c.pitch_deg = v.number_or("pitch_deg", 0.0);
    return c;
}

// The drawing a step without "image" changes or removes: the one of its view; without "view",
// when the current view has none and there is exactly one drawing, that one (a recipe written
// when there was a single drawing for every view still runs).
const Background* edited_background(const StepArgs& a, const Document& doc, Camera& view) {
    view = background_view(a, doc);
    if (const Background* b = doc.background_in(view)) return b;
    if (!a.has("view") && doc.backgrounds().size() == 1) {
        view = doc.backgrounds().front().view;
        return &doc.backgrounds().front();
    }
    return nullptr;
}

Background read_background_image(const StepArgs& a, const StepContext& ctx, const std::string& image) {
    Background b;
    const auto path = ctx.resolve_input(image);
    b.file_name = path.filename().string();
    b.bytes = read_image_file(path);
    int channels = 0;
    const bool png = b.bytes.size() > 8 && b.bytes[0] == 0x89 && b.bytes[1] == 'P';
    const bool jpeg = b.bytes.size() > 3 && b.bytes[0] == 0xFF && b.bytes[1] == 0xD8;
    if ((!png && !jpeg) || b.bytes.size() > static_cast<std::size_t>(INT32_MAX) ||
        !stbi_info_from_memory(b.bytes.data(), static_cast<int>(b.bytes.size()), &b.width_px, &b.height_px, &channels))
        throw IoError(path.string() + ": not a PNG or JPEG image");
    if (b.width_px <= 0 || b.height_px <= 0 || static_cast<long long>(b.width_px) * b.height_px > 100'000'000LL)
        throw IoError(path.string() + ": the image is empty or over 100 megapixels");
    b.width_mm = a.number_or("width_mm", 200.0);
    if (!(b.width_mm > 0)) throw InvalidInput("field \"width_mm\" must be positive");
    b.center = a.has("center") ? a.vec2("center") : Vec2{};
    b.visible = a.boolean_or("visible", true);
    return b;
}

std::string view_name(const Camera& view) {
    std::string name = to_string(view.preset);
    if (view.yaw_deg != 0 || view.pitch_deg != 0) name += " (turned)";
    return name;
}

std::unique_ptr<Command> make_background_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"image", "width_mm", "center", "visible", "remove", "view"});
    Camera view;
    const Background* current = edited_background(a, doc, view);
    std::optional<Background> before = current ? std::optional<Background>(*current) : std::nullopt;
    if (a.boolean_or("remove", false)) {
        if (a.has("image") || a.has("width_mm") || a.has("center") || a.has("visible"))
            throw InvalidInput("field \"remove\" takes the reference image away: give no other field with it");
        if (!current)
            throw InvalidInput(doc.backgrounds().empty()
                                   ? "there is no reference image to remove"
                                   : "there is no reference image to remove in the " + view_name(view) + " view");
        return std::make_unique<SetBackgroundCommand>(view, std::move(before), std::nullopt, a.json());
    }
    const std::string image = a.string_or("image", "");
    std::optional<Background> after;
    if (!image.empty()) {
        view = background_view(a, doc);  // a new drawing goes to the view named, or the current one
        after = read_background_image(a, ctx, image);
        after->view = orientation_of(view);
        const Background* there = doc.background_in(view);
        before = there ? std::optional<Background>(*there) : std::nullopt;
    } else if (current) {
        // Without an image the step edits the view's drawing (size, place, visibility).
        after = *current;
        after->width_mm = a.number_or("width_mm", after->width_mm);
        if (!(after->width_mm > 0)) throw InvalidInput("field \"width_mm\" must be positive");
        if (a.has("center")) after->center = a.vec2("center");
        after->visible = a.boolean_or("visible", after->visible);
    } else if (a.has("width_mm") || a.has("center") || a.has("visible")) {
        throw InvalidInput(doc.backgrounds().empty()
                               ? "there is no reference image to change: give \"image\""
                               : "there is no reference image in the " + view_name(view) +
                                     " view to change: give \"image\"");
    } else {
        return std::make_unique<SetBackgroundCommand>(view, before, before, a.json());  // nothing to change
    }
    return std::make_unique<SetBackgroundCommand>(view, std::move(before), std::move(after), a.json());
}

}  // namespace

void register_object_commands(CommandRegistry& r) {
    r.add("primitive", make_primitive_command);
    r.add("import", make_import_command);
    r.add("transform", make_transform_command);
    r.add("copy", make_copy_command);
    r.add("delete", make_delete_command);
    r.add("background", make_background_command);
}

}  // namespace easytoy
