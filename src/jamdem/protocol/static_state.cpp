#include "jamdem/protocol/static_state.hpp"

#include <fmt/format.h>

namespace jamdem {

BranchState branch_state(const StaticState& s, bool large_present) {
    return {s.phi, large_present ? s.n_large : s.n_small, s.n_small, s.z_network,
            s.pressure_scaled};
}

std::string static_state_csv_header() {
    return "index,branch_step,phi,pressure,pressure_scaled,kinetic_energy,potential_energy,"
           "contacts,z,z_ll,z_ls,z_sl,z_ss,z_mix,n_large,n_small,z_network,rattlers,"
           "max_relative_overlap,relaxation_steps,converged\n";
}

std::string static_state_csv_row(const StaticState& s) {
    return fmt::format(
        "{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{},{}\n",
        s.index, s.branch_step, s.phi, s.pressure, s.pressure_scaled, s.kinetic_energy,
        s.potential_energy, s.contacts, s.z, s.z_ll, s.z_ls, s.z_sl, s.z_ss, s.z_mix, s.n_large,
        s.n_small, s.z_network, s.rattlers, s.max_relative_overlap, s.relaxation_steps,
        s.converged ? 1 : 0);
}

}  // namespace jamdem
