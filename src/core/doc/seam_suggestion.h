// src/core/doc/seam_suggestion.h — "Suggest seams" for an object of the document: the proposals
// of pattern/suggest_seams for its mesh and its seams, remembered (the last few), so that the
// window, which computes them on a worker thread to show them, and the suggest_seams op that
// accepts them (docs/recipes.md) compute them once. The op's step stays {object, max_strain,
// darts}: a
// recipe replays it by computing again, with the same result (the algorithm is deterministic).
#pragma once
#include <functional>

#include "core/doc/document.h"
#include "core/pattern/suggest_seams.h"

namespace easytoy {

//! The proposals for `object` (its mesh and seams, object-local) at `max_strain`, with darts
//! among the candidates or (`darts` false) seams that split pieces only. Thread-safe; a second
//! call for the same mesh, seams, target and `darts` returns the remembered result at once.
//! Same errors as suggest_seams, with the object named.
SuggestSeamsResult suggest_seams_for(const SceneObject& object, double max_strain,
                                     const Progress& progress = {}, bool darts = true);

}  // namespace easytoy
