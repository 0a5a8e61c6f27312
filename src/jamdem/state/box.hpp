#pragma once
/// PeriodicBox: an orthorhombic periodic box [0, L) in each direction. It owns all periodic
/// geometry: no other code rounds a coordinate. Deformation is affine and named: scale() maps
/// every position with the box so fractional coordinates are unchanged; velocities are untouched
/// (they are the non-affine part).
#include <cmath>
#include <vector>

#include "jamdem/core/error.hpp"
#include "jamdem/core/vec3.hpp"

namespace jamdem {

class PeriodicBox {
public:
    PeriodicBox() = default;
    /// lengths [m], each > 0.
    explicit PeriodicBox(Vec3 lengths) { set_lengths(lengths); }

    const Vec3& lengths() const { return lengths_; }
    double volume() const { return lengths_.x * lengths_.y * lengths_.z; }

    /// Shortest periodic image of a separation vector whose components lie in (−L, L), as the
    /// difference of two wrapped positions (or fractional-coordinate offsets) does. Compares
    /// instead of rounding: this sits in the innermost pair loop.
    Vec3 minimum_image(Vec3 d) const {
        JAMDEM_ASSERT(std::abs(d.x) < lengths_.x && std::abs(d.y) < lengths_.y &&
                      std::abs(d.z) < lengths_.z);
        d.x += d.x > half_.x ? -lengths_.x : (d.x < -half_.x ? lengths_.x : 0.0);
        d.y += d.y > half_.y ? -lengths_.y : (d.y < -half_.y ? lengths_.y : 0.0);
        d.z += d.z > half_.z ? -lengths_.z : (d.z < -half_.z ? lengths_.z : 0.0);
        return d;
    }

    /// Position mapped into [0, L); cheap for positions already inside.
    Vec3 wrap(Vec3 r) const {
        return {wrap_axis(r.x, lengths_.x, inverse_.x), wrap_axis(r.y, lengths_.y, inverse_.y),
                wrap_axis(r.z, lengths_.z, inverse_.z)};
    }

    Vec3 to_fractional(const Vec3& r) const {
        return {r.x * inverse_.x, r.y * inverse_.y, r.z * inverse_.z};
    }
    Vec3 from_fractional(const Vec3& f) const {
        return {f.x * lengths_.x, f.y * lengths_.y, f.z * lengths_.z};
    }

    void set_lengths(Vec3 lengths) {
        lengths_ = lengths;
        inverse_ = {1.0 / lengths.x, 1.0 / lengths.y, 1.0 / lengths.z};
        half_ = lengths * 0.5;
    }

private:
    static double wrap_axis(double x, double length, double inverse) {
        if (x >= 0.0 && x < length) return x;
        x -= length * std::floor(x * inverse);
        return x < length ? x : 0.0;  // floor can leave x == L for x slightly below 0
    }

    Vec3 lengths_{1.0, 1.0, 1.0};
    Vec3 inverse_{1.0, 1.0, 1.0};
    Vec3 half_{0.5, 0.5, 0.5};
};

}  // namespace jamdem

namespace jamdem {

/// Affine isotropic deformation: multiplies the box lengths and every position by `factor`
/// (fractional coordinates unchanged; a wrapped position stays wrapped). Velocities are not
/// touched: they are the non-affine part.
inline void deform_affinely(PeriodicBox& box, std::vector<Vec3>& positions, double factor) {
    box.set_lengths(box.lengths() * factor);
    for (auto& r : positions) r *= factor;
}

}  // namespace jamdem
