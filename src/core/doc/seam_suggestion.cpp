// src/core/doc/seam_suggestion.cpp — see seam_suggestion.h.
#include "core/doc/seam_suggestion.h"

#include <deque>
#include <memory>
#include <mutex>

#include "core/util/errors.h"

namespace easytoy {

namespace {

bool same_seams(const std::vector<Seam>& a, const std::vector<Seam>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].id != b[i].id || a[i].closed != b[i].closed || a[i].path != b[i].path) return false;
    return true;
}

struct Remembered {
    std::weak_ptr<const Mesh> mesh;
    const Mesh* raw = nullptr;
    std::vector<Seam> seams;
    double max_strain = 0;
    bool darts = true;
    SuggestSeamsResult result;
};

std::mutex memo_mutex;
std::deque<Remembered> memo;  // newest first, a few entries (each holds seams, not meshes)

}  // namespace

SuggestSeamsResult suggest_seams_for(const SceneObject& object, double max_strain,
                                     const Progress& progress, bool darts) {
    if (!object.mesh) throw InvalidInput("object \"" + object.id + "\" has no mesh to suggest seams on");
    {
        std::lock_guard lock(memo_mutex);
        for (const Remembered& r : memo)
            if (r.raw == object.mesh.get() && !r.mesh.expired() && r.max_strain == max_strain && r.darts == darts &&
                same_seams(r.seams, object.seams))
                return r.result;
    }
    SuggestSeamsOptions options;
    options.max_strain = max_strain;
    options.darts = darts;
    options.progress = progress;
    SuggestSeamsResult result;
    try {
        result = suggest_seams(*object.mesh, object.seams, options);
    } catch (const OperationCancelled&) {
        throw;
    } catch (const InvalidInput& e) {
        throw InvalidInput(std::string(e.what()) + " (object \"" + object.id + "\")");
    } catch (const TopologyError& e) {
        throw TopologyError(std::string(e.what()) + " (object \"" + object.id + "\")");
    }
    std::lock_guard lock(memo_mutex);
    memo.push_front({object.mesh, object.mesh.get(), object.seams, max_strain, darts, result});
    if (memo.size() > 4) memo.pop_back();
    return result;
}

}  // namespace easytoy
