#pragma once
/// Material: the contact parameters of the paper's system (defaults are Petit et al. 2020, SI),
/// as plain data. protocol/bidisperse.hpp makes the contact model and the particle set from it.
#include <optional>

namespace jamdem {

enum class LawKind { linear, hertz };

struct Material {
    double large_radius = 1.5e-3;        // r_L [m]
    double density = 2000.0;             // ρ [kg/m^3], both species
    LawKind law = LawKind::linear;
    bool clip_tensile = false;           // f = max(f, 0) instead of keeping the tensile part
    double stiffness = 1e5;              // k_n [N/m] (Hertz: [N/m^{3/2}])
    double damping = 1.0;                // γ_n [kg/s], all pairs
    std::optional<double> restitution;   // if set, γ_n per pair from e instead of `damping`
    double drag = 1.0;                   // background drag γ_b [kg/s]
    double hertz_reference_overlap = 1e-5;  // α_ref [m] for Hertz contact times
    bool operator==(const Material&) const = default;
};

}  // namespace jamdem
