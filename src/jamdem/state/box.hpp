#pragma once
/// PeriodicBox: an orthorhombic periodic box [0, L) in each direction. It owns all periodic
/// geometry: no other code rounds a coordinate. Deformation is affine and named: scale() maps
/// every position with the box so fractional coordinates are unchanged; velocities are untouched
/// (they are the non-affine part).
#include <cmath>
#include <vector>

#include "jamdem/core/vec3.hpp"

namespace jamdem {

class PeriodicBox {
public:
    PeriodicBox() = default;
    /// lengths [m], each > 0.
    explicit PeriodicBox(Vec3 lengths) { set_lengths(lengths); }

    const Vec3& lengths() const { return lengths_; }
    double volume() const { return lengths_.x * lengths_.y * lengths_.z; }

    /// Shortest periodic image of a separation vector; valid for any input.
    Vec3 minimum_image(Vec3 d) const {
        d.x -= lengths_.x * std::nearbyint(d.x * inverse_.x);
        d.y -= lengths_.y * std::nearbyint(d.y * inverse_.y);
        d.z -= lengths_.z * std::nearbyint(d.z * inverse_.z);
        return d;
    }

    /// Position mapped into [0, L).
    Vec3 wrap(Vec3 r) const {
        r.x -= lengths_.x * std::floor(r.x * inverse_.x);
        r.y -= lengths_.y * std::floor(r.y * inverse_.y);
        r.z -= lengths_.z * std::floor(r.z * inverse_.z);
        // floor can leave r == L for r slightly below 0 in floating point.
        if (r.x >= lengths_.x) r.x = 0.0;
        if (r.y >= lengths_.y) r.y = 0.0;
        if (r.z >= lengths_.z) r.z = 0.0;
        return r;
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
    }

private:
    Vec3 lengths_{1.0, 1.0, 1.0};
    Vec3 inverse_{1.0, 1.0, 1.0};
};

}  // namespace jamdem

namespace jamdem {

/// Affine isotropic deformation: multiplies the box lengths and every position by `factor`
/// (fractional coordinates unchanged). Velocities are not touched: they are the non-affine part.
inline void deform_affinely(PeriodicBox& box, std::vector<Vec3>& positions, double factor) {
    box.set_lengths(box.lengths() * factor);
    for (auto& r : positions) r = box.wrap(r * factor);
}

}  // namespace jamdem
