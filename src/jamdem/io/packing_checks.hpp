#pragma once
/// What the packing readers (LAMMPS dump and data files) require of a box and its positions
/// beyond being finite, so that PeriodicBox can hold them: box sides whose inverse is finite
/// too (not below ~1e-308 m), and positions within 1e15 box lengths of the box, which wrapping
/// maps into it without overflowing.
#include <cmath>

#include "jamdem/core/vec3.hpp"

namespace jamdem {

inline bool box_is_usable(const Vec3& lengths) {
    for (double l : {lengths.x, lengths.y, lengths.z}) {
        if (!(std::isfinite(l) && l > 0.0 && std::isfinite(1.0 / l))) return false;
    }
    return true;
}

inline bool position_is_wrappable(const Vec3& r, const Vec3& lengths) {
    constexpr double kMaxBoxLengths = 1e15;
    return std::abs(r.x) <= kMaxBoxLengths * lengths.x &&
           std::abs(r.y) <= kMaxBoxLengths * lengths.y &&
           std::abs(r.z) <= kMaxBoxLengths * lengths.z;
}

}  // namespace jamdem
