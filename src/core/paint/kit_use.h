// src/core/paint/kit_use.h — what a paint layer becomes in the sewing kit (issue 24, deliverable 3):
// printed on the fabric (the default), cut as an appliqué piece of felt (no allowance) or of a
// woven fabric (a 3 mm allowance turned under), or, for a paint curve or stroke, stitched as an
// embroidery line. The pieces and guides it gives are built by doc/applique_build.h.
#pragma once
#include <cstdint>
#include <string>

namespace easytoy {

enum class KitUse : std::uint8_t {
    Print,           //!< printed with the fabric's paint (PatternSettings::print_texture)
    AppliqueFelt,    //!< a fill cut from felt: the piece is its outline, no allowance
    AppliqueFabric,  //!< a fill cut from woven fabric: its outline plus kAppliqueFabricAllowanceMm
    Embroidery       //!< a curve or stroke stitched onto its host piece
};

//! The allowance of a woven-fabric appliqué, turned under before it is stitched on.
inline constexpr double kAppliqueFabricAllowanceMm = 3.0;

inline bool is_applique(KitUse u) { return u == KitUse::AppliqueFelt || u == KitUse::AppliqueFabric; }

//! "print", "felt", "fabric", "embroidery" (the project file's names).
inline std::string kit_use_name(KitUse u) {
    switch (u) {
        case KitUse::AppliqueFelt: return "felt";
        case KitUse::AppliqueFabric: return "fabric";
        case KitUse::Embroidery: return "embroidery";
        case KitUse::Print: break;
    }
    return "print";
}

}  // namespace easytoy
