#include "core/doc/document.h"

#include <algorithm>

#include "core/util/errors.h"
#include "core/view/view_orientation.h"

namespace easytoy {

Mesh SceneObject::world_mesh() const {
    Mesh m = mesh ? *mesh : Mesh{};
    if (!transform.is_identity()) m.transform(transform);
    return m;
}

namespace {
// "there is no object named "x" (there are: a, b)": names the kinds of thing there are, so a typo
// in a recipe is found at once.
template <typename List>
[[noreturn]] void throw_missing(const char* kind, std::string_view id, const List& list, const char* when_empty) {
    std::string names;
    for (const auto& item : list) names += (names.empty() ? "" : ", ") + item.id;
    throw InvalidInput(std::string("there is no ") + kind + " named \"" + std::string(id) + "\"" +
                       (names.empty() ? std::string(" (") + when_empty + ")" : " (there are: " + names + ")"));
}
}  // namespace

const SceneObject* Document::find_object(std::string_view id) const {
    for (const SceneObject& o : objects_)
        if (o.id == id) return &o;
    return nullptr;
}

const SceneObject& Document::object(std::string_view id) const {
    if (const SceneObject* o = find_object(id)) return *o;
    throw_missing("object", id, objects_, "the scene is empty");
}

std::size_t Document::index_of(std::string_view id) const {
    for (std::size_t i = 0; i < objects_.size(); ++i)
        if (objects_[i].id == id) return i;
    object(id);  // throws the helpful message
    return objects_.size();
}

void bake_curves(SceneObject& object) {
    auto add = [&](const std::string& id) {
        if (!id.empty() && std::find(object.drawn_from.begin(), object.drawn_from.end(), id) == object.drawn_from.end())
            object.drawn_from.push_back(id);
    };
    add(object.source_curve);
    for (const std::string& id : object.hole_curves) add(id);
    object.source_curve.clear();
    object.hole_curves.clear();
}

std::string Document::free_seam_label(const SceneObject& object, const std::vector<SceneObject>& pending) const {
    auto taken = [&](const std::string& label) {
        auto in = [&](const SceneObject& o) {
            return std::any_of(o.seams.begin(), o.seams.end(), [&](const Seam& s) { return s.id == label; });
        };
        return in(object) || std::any_of(objects_.begin(), objects_.end(), in) ||
               std::any_of(pending.begin(), pending.end(), in);
    };
    for (std::size_t i = 0;; ++i)
        if (!taken(seam_label(i))) return seam_label(i);
}

std::string Document::unique_id(std::string_view stem) const {
    // Not the name of a curve a baked object was drawn from either (that curve may be gone): a
    // new curve of that name would be taken for the sketch inside the part and not shown.
    auto free = [&](const std::string& id) {
        if (name_taken(id)) return false;
        for (const SceneObject& o : objects_)
            if (std::find(o.drawn_from.begin(), o.drawn_from.end(), id) != o.drawn_from.end()) return false;
        return true;
    };
    std::string base(stem.empty() ? "object" : stem);
    if (free(base)) return base;
    for (int i = 2;; ++i) {
        std::string candidate = base + "_" + std::to_string(i);
        if (free(candidate)) return candidate;
    }
}

const SceneCurve* Document::find_curve(std::string_view id) const {
    for (const SceneCurve& c : curves_)
        if (c.id == id) return &c;
    return nullptr;
}

const SceneCurve& Document::curve(std::string_view id) const {
    if (const SceneCurve* c = find_curve(id)) return *c;
    throw_missing("curve", id, curves_, "no curve has been sketched");
}

void Document::insert_curve(SceneCurve curve, std::size_t index) {
    if (curve.id.empty()) throw InvalidInput("a curve needs a name");
    if (name_taken(curve.id)) throw InvalidInput("the name \"" + curve.id + "\" is taken");
    const std::string id = curve.id;
    curves_.insert(curves_.begin() + static_cast<std::ptrdiff_t>(std::min(index, curves_.size())), std::move(curve));
    notify({ChangeKind::CurveAdded, id});
}

SceneCurve Document::take_curve(std::string_view id) {
    curve(id);
    auto it = std::find_if(curves_.begin(), curves_.end(), [&](const SceneCurve& c) { return c.id == id; });
    SceneCurve c = std::move(*it);
    curves_.erase(it);
    notify({ChangeKind::CurveRemoved, c.id});
    return c;
}

void Document::replace_curve(SceneCurve c) {
    curve(c.id);
    auto it = std::find_if(curves_.begin(), curves_.end(), [&](const SceneCurve& x) { return x.id == c.id; });
    const std::string id = c.id;
    *it = std::move(c);
    notify({ChangeKind::CurveChanged, id});
}

std::vector<const Mesh*> Document::current_meshes() const {
    std::vector<const Mesh*> out;
    for (const SceneObject& o : objects_) out.push_back(o.mesh.get());
    return out;
}

void Document::execute(std::unique_ptr<Command> command) {
    if (!command) throw InvalidInput("no command to execute");
    command->apply(*this);
    history_.push(std::move(command), current_meshes());
    notify({ChangeKind::History, {}});
}

bool Document::execute_merged(std::unique_ptr<Command> command) {
    if (!command) throw InvalidInput("no command to execute");
    command->apply(*this);
    const bool merged = history_.push_merged(std::move(command), current_meshes());
    notify({ChangeKind::History, {}});
    return merged;
}

bool Document::undo() {
    auto c = history_.take_undo();
    if (!c) return false;
    try {
        c->revert(*this);
    } catch (...) {
        history_.put_done(std::move(c));
        throw;
    }
    history_.put_undone(std::move(c));
    notify({ChangeKind::History, {}});
    return true;
}

bool Document::redo() {
    auto c = history_.take_redo();
    if (!c) return false;
    try {
        c->apply(*this);
    } catch (...) {
        history_.put_undone(std::move(c));
        throw;
    }
    history_.put_done(std::move(c));
    notify({ChangeKind::History, {}});
    return true;
}

std::size_t Document::history_bytes() const { return history_.memory_bytes(current_meshes()); }

void Document::set_camera(const Camera& camera) {
    if (camera == camera_) return;
    camera_ = camera;
    notify({ChangeKind::CameraChanged, {}});
}

void Document::reset() {
    objects_.clear();
    curves_.clear();
    camera_ = Camera{};
    backgrounds_.clear();
    pattern_settings_ = PatternSettings{};
    pattern_cache_.reset();
    history_.clear();
    saved_state_ = history_.state();
    notify({ChangeKind::Reset, {}});
}

int Document::subscribe(Listener listener) {
    listeners_.emplace_back(next_token_, std::move(listener));
    return next_token_++;
}

void Document::unsubscribe(int token) {
    std::erase_if(listeners_, [token](const auto& p) { return p.first == token; });
}

void Document::notify(const ChangeEvent& event) {
    // Copy: a listener may unsubscribe while being called.
    auto listeners = listeners_;
    for (auto& [token, fn] : listeners) fn(event);
}

void Document::insert_object(SceneObject object, std::size_t index) {
    if (object.id.empty()) throw InvalidInput("an object needs a name");
    if (name_taken(object.id)) throw InvalidInput("the name \"" + object.id + "\" is taken");
    if (!object.mesh) throw InvalidInput("object \"" + object.id + "\" has no mesh");
    const std::string id = object.id;
    objects_.insert(objects_.begin() + static_cast<std::ptrdiff_t>(std::min(index, objects_.size())), std::move(object));
    notify({ChangeKind::ObjectAdded, id});
}

SceneObject Document::take_object(std::string_view id) {
    const std::size_t i = index_of(id);
    SceneObject o = std::move(objects_[i]);
    objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(i));
    notify({ChangeKind::ObjectRemoved, o.id});
    return o;
}

void Document::replace_object(SceneObject object) {
    const std::size_t i = index_of(object.id);
    if (!object.mesh) throw InvalidInput("object \"" + object.id + "\" has no mesh");
    const std::string id = object.id;
    objects_[i] = std::move(object);
    notify({ChangeKind::ObjectChanged, id});
}

const Background* Document::background_in(const Camera& view) const {
    for (const Background& b : backgrounds_)
        if (same_orientation(b.view, view)) return &b;
    return nullptr;
}

namespace {

// The order drawings are kept in: by preset, then yaw, then pitch.
bool view_before(const Camera& a, const Camera& b) {
    if (a.preset != b.preset) return static_cast<int>(a.preset) < static_cast<int>(b.preset);
    if (a.yaw_deg != b.yaw_deg) return a.yaw_deg < b.yaw_deg;
    return a.pitch_deg < b.pitch_deg;
}

void put_background(std::vector<Background>& all, const Camera& view, std::optional<Background> b) {
    std::erase_if(all, [&](const Background& x) { return same_orientation(x.view, view); });
    if (!b) return;
    b->view = orientation_of(same_orientation(b->view, view) ? b->view : view);
    const auto at = std::find_if(all.begin(), all.end(), [&](const Background& x) { return view_before(b->view, x.view); });
    all.insert(at, std::move(*b));
}

}  // namespace

void Document::set_background(const Camera& view, std::optional<Background> background) {
    put_background(backgrounds_, view, std::move(background));
    notify({ChangeKind::BackgroundChanged, {}});
}

void Document::set_backgrounds(std::vector<Background> backgrounds) {
    backgrounds_.clear();
    for (Background& b : backgrounds) {
        const Camera view = b.view;
        put_background(backgrounds_, view, std::move(b));
    }
    notify({ChangeKind::BackgroundChanged, {}});
}

void Document::set_pattern_settings(const PatternSettings& settings) {
    pattern_settings_ = settings;
    notify({ChangeKind::PatternSettingsChanged, {}});
}

}  // namespace easytoy
