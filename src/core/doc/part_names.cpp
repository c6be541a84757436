#include "core/doc/part_names.h"

#include <algorithm>

#include "core/doc/document.h"

namespace easytoy {

namespace {

//! Free as a new part's name: Document::unique_id returns the stem itself exactly then.
bool name_free(const Document& doc, const std::string& name) { return doc.unique_id(name) == name; }

}  // namespace

std::string readable_unique_name(const Document& doc, std::string_view stem) {
    const std::string base(stem.empty() ? std::string_view("Part") : stem);
    if (name_free(doc, base)) return base;
    for (int i = 2;; ++i) {
        std::string candidate = base + " " + std::to_string(i);
        if (name_free(doc, candidate)) return candidate;
    }
}

std::string copy_name(const Document& doc, std::string_view source) {
    std::string base(source);
    std::size_t first = 2;
    const std::size_t space = base.find_last_of(' ');
    if (space != std::string::npos && space > 0 && space + 1 < base.size() && base.size() - space <= 10 &&
        std::all_of(base.begin() + std::ptrdiff_t(space) + 1, base.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        first = std::stoul(base.substr(space + 1)) + 1;
        base.resize(space);
    }
    for (std::size_t n = first;; ++n) {
        std::string candidate = base + " " + std::to_string(n);
        if (name_free(doc, candidate)) return candidate;
    }
}

std::string sketched_part_name(const Document& doc) {
    std::size_t parts = 0;
    for (const SceneObject& o : doc.objects())
        parts += std::max<std::size_t>(1, o.drawn_from.size() + (o.source_curve.empty() ? 0 : 1));
    if (parts == 0 && name_free(doc, "Body")) return "Body";
    if (parts <= 1 && name_free(doc, "Head")) return "Head";
    for (std::size_t n = std::max<std::size_t>(parts + 1, 3);; ++n) {
        std::string candidate = "Part " + std::to_string(n);
        if (name_free(doc, candidate)) return candidate;
    }
}

}  // namespace easytoy
