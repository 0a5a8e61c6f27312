#include "jamdem/analysis/furnas.hpp"

#include "jamdem/core/error.hpp"

namespace jamdem {

double furnas_large_branch(double x_small, double phi_rcp) {
    JAMDEM_ASSERT(phi_rcp > 0.0 && phi_rcp < 1.0 && x_small >= 0.0 && x_small < 1.0);
    return phi_rcp / (1.0 - x_small);
}

double furnas_mixed_branch(double x_small, double phi_rcp) {
    JAMDEM_ASSERT(phi_rcp > 0.0 && phi_rcp < 1.0 && x_small >= 0.0 && x_small <= 1.0);
    return phi_rcp / (phi_rcp + (1.0 - phi_rcp) * x_small);
}

double furnas_crossing(double phi_rcp) { return (1.0 - phi_rcp) / (2.0 - phi_rcp); }

double furnas_peak(double phi_rcp) { return phi_rcp * (2.0 - phi_rcp); }

double furnas_phi_j(double x_small, double phi_rcp) {
    return x_small < furnas_crossing(phi_rcp) ? furnas_large_branch(x_small, phi_rcp)
                                              : furnas_mixed_branch(x_small, phi_rcp);
}

}  // namespace jamdem
