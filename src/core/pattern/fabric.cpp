// src/core/pattern/fabric.cpp — fabric presets and the firmness → pressure map.
#include "core/pattern/fabric.h"

#include <cmath>

#include "core/util/errors.h"

namespace easytoy {

Fabric fabric_preset(FabricPreset preset) {
    // Figures of the order of real plush fabrics: felt (~1.5 mm, E ~ 30 MPa) barely stretches;
    // fleece and minky are knits that stretch by tens of percent before the loops lock up.
    switch (preset) {
        case FabricPreset::Felt: return {"felt", 50.0, 0.03, 1e-5, 2.0};
        case FabricPreset::Fleece: return {"fleece", 1.0, 0.30, 1e-5, 0.2};
        case FabricPreset::Minky: return {"minky", 3.0, 0.15, 1e-5, 0.3};
    }
    throw InvalidInput("unknown fabric preset");
}

FabricPreset parse_fabric_preset(const std::string& name) {
    if (name == "felt") return FabricPreset::Felt;
    if (name == "fleece") return FabricPreset::Fleece;
    if (name == "minky") return FabricPreset::Minky;
    throw InvalidInput("unknown fabric \"" + name + "\" (expected felt, fleece or minky)");
}

std::string to_string(FabricPreset preset) { return fabric_preset(preset).name; }

double stuffing_pressure(double firmness) {
    if (!std::isfinite(firmness) || firmness < 0 || firmness > 1)
        throw InvalidInput("stuffing firmness " + std::to_string(firmness) + " is outside 0..1");
    return firmness * kFirmPressure;
}

}  // namespace easytoy
