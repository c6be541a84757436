// src/core/util/text.h — the one home of small text helpers for messages.
#pragma once
#include <string>

namespace easytoy {

//! `s` in double quotes, as messages name objects, seams and pieces: in_quotes("ear") -> "\"ear\"".
inline std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

}  // namespace easytoy
