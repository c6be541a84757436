// src/core/doc/sewing_order.h — the order a maker sews a toy's pieces in (issue 24, "the sewing
// order"), computed from the built patterns' seams and pieces, the way a published plush pattern
// lists its steps.
//
// Contract: sewing_order(set) returns the steps, in order:
//   1. every dart (a seam whose every sewn stretch joins a piece to itself: sewing_pairs.h), small
//      parts' first, the body's last; so a dart is sewn before any seam it crosses;
//   2. per small part (every sewn object but the body, in scene order): its seams, shortest
//      first, the one holding its opening last; then "turn right side out, stuff, close the
//      opening with a ladder stitch" (an object with an open border: "turn and stuff", its open
//      edge goes onto the body); then attaching it to the body piece nearest to its centre;
//   3. the body's seams, shortest first, the one holding the opening last (it ends at the opening);
//   4. "turn right side out, stuff, close the opening with a ladder stitch".
// The body is the closed sewn object of the largest volume (of the largest area when none is
// closed). Every seam that joins pieces appears in exactly one step (darts included; a seam the
// cut left without a sewn stretch, e.g. a sliver merged away, in none). Each seam step names the
// seam, the pieces of every stretch, and the notches it runs between ("Sew seam C: ear 1 to
// ear 2, right sides together, from notch C1 to C3."; a seam of several stretches, whose notches
// are numbered along each, "matching the notches of each stretch (C1 to C3)"); the opening's seam
// adds "leaving the opening (60 mm, between the bars marked "leave open") unsewn".
// Cost: one sewing_pairs pass per object, O(boundary edges · log); no building.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/doc/pattern_build.h"

namespace easytoy {

enum class SewingStepKind { Dart, Seam, Close, Attach };

//! "dart", "seam", "close", "attach".
const char* sewing_step_kind_name(SewingStepKind kind);

struct SewingStep {
    SewingStepKind kind = SewingStepKind::Seam;
    std::string object;
    int seam = -1;               //!< index into the object's seams (Dart, Seam), else -1
    std::string seam_label;      //!< as printed on the pieces
    //! The pieces sewn, one pair per stretch (a dart: its piece twice); Attach: {part, body piece}.
    std::vector<std::pair<std::string, std::string>> pieces;
    std::string from_notch, to_notch;  //!< empty when the seam has no notches
    double length_mm = 0;        //!< the sewn length (mean of both sides, every stretch)
    bool ends_at_opening = false;
    std::string text;            //!< the instruction, one sentence or two
};

std::vector<SewingStep> sewing_order(const PatternSet& set);

//! The steps for the pattern report: [{"step" (from 1), "kind", "object", "seam" (label or null),
//! "pieces" [[a, b]…], "from_notch", "to_notch", "length_mm", "ends_at_opening", "text"}].
nlohmann::json sewing_order_json(const std::vector<SewingStep>& steps);

//! The index (into set.objects) of the body (see the contract); -1 for an empty set.
int body_object(const PatternSet& set);

//! The volume of an object's cut mesh in the world (its transform applied), mm³; signed like
//! mesh_volume (positive for an outward closed surface). O(faces).
double world_volume(const ObjectPattern& op);

}  // namespace easytoy
