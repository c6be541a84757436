// src/core/pattern/fabric.h — the material of a stuffed toy: fabric presets and stuffing firmness.
//
// Units are millimetres and newtons. A fabric is a membrane (stretch stiffness k in N/mm = Young's
// modulus × thickness) with a bending stiffness (N·mm) and a stretch limit past which it stiffens
// a hundredfold. Every preset resists stretching but not compression: a woven or felted sheet
// buckles into wrinkles far finer than the toy's triangles, so at the toy's scale a compressed
// direction carries (almost) no stress — tension-field theory, as in the Mylar balloon.
#pragma once
#include <string>

namespace easytoy {

enum class FabricPreset { Felt, Fleece, Minky };

struct Fabric {
    std::string name;
    double stretch_stiffness = 50;   //!< k, N/mm: stress per unit strain along a principal direction
    double stretch_limit = 0.03;     //!< strain past which the stiffness becomes 100·k
    double compression_ratio = 1e-5; //!< stiffness under compression / k (wrinkles carry ~nothing)
    double bending_stiffness = 1;    //!< N·mm; scales the quadratic (flat-rest) bending energy
};

//! felt: nearly inextensible (k 50 N/mm, limit 3 %); fleece: stretchy (k 1 N/mm, limit 30 %);
//! minky: in between (k 3 N/mm, limit 15 %), softer in bending than felt.
Fabric fabric_preset(FabricPreset preset);
//! "felt", "fleece", "minky"; throws InvalidInput naming the text otherwise.
FabricPreset parse_fabric_preset(const std::string& name);
std::string to_string(FabricPreset preset);

//! Full firmness (1.0): 5 kPa = 0.005 N/mm², a firmly stuffed toy. Firmness maps linearly,
//! pressure = firmness × 5 kPa (0 = empty shell, 0.5 = a soft, squeezable toy at 2.5 kPa).
inline constexpr double kFirmPressure = 0.005;
//! The stuffing pressure in N/mm² for a firmness slider value in [0, 1].
//! \throw InvalidInput for a firmness outside [0, 1] or not finite
double stuffing_pressure(double firmness);

}  // namespace easytoy
