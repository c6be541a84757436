#pragma once
// Readable default names for new parts: what the Parts dock lists and the messages say.
//
// A first-time user sees "Body", "Head", "Part 3", not the identifiers "body", "part_3" (the
// issue "A first-time user makes a toy without help"). A name is also the part's id in recipes
// and project files, so it must be unique among the parts and the curves (Document::unique_id's
// rule); any name of 1 to 200 characters without control characters is a valid id.
// Cost: O(parts × tries), no allocation beyond the result. Errors: none.

#include <string>
#include <string_view>

namespace easytoy {

class Document;

//! `stem` if it is free, else "stem 2", "stem 3", … (a space, as a person numbers things).
std::string readable_unique_name(const Document& doc, std::string_view stem);

//! The name for a copy of the part `source`: the next free number of its series. A copy of
//! "Ear" is "Ear 2", of "Ear 2" "Ear 3" (not "Ear 2 2"), of "Part 3" "Part 4".
std::string copy_name(const Document& doc, std::string_view source);

//! The name for the part about to be inflated from a sketch: the first part of a toy is "Body",
//! the second "Head", then "Part 3", "Part 4"… counting a merged part as the parts it was made
//! of (with the head merged into the body, the next part, an ear, is "Part 3", not "Head" again).
//! A name already taken (the user renamed something "Head") moves on to the next free number.
std::string sketched_part_name(const Document& doc);

}  // namespace easytoy
