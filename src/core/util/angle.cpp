#include "core/util/angle.h"

#include <cstddef>

namespace easytoy {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void corner_angles(std::span<const double> y, std::span<const double> x, std::span<double> out) {
    const double* yp = y.data();
    const double* xp = x.data();
    double* o = out.data();
    const std::size_t n = out.size();
    for (std::size_t i = 0; i < n; ++i) o[i] = corner_angle(yp[i], xp[i]);
}

}  // namespace easytoy
