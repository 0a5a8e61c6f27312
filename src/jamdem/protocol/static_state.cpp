#include "jamdem/protocol/static_state.hpp"

#include <fmt/format.h>

namespace jamdem {

std::string static_state_csv_header() {
    return "index,branch_step,phi,pressure,pressure_scaled,kinetic_energy,potential_energy,"
           "contacts,contact_number,relaxation_steps,converged\n";
}

std::string static_state_csv_row(const StaticState& s) {
    return fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g},{},{}\n", s.index,
                       s.branch_step, s.phi, s.pressure, s.pressure_scaled, s.kinetic_energy,
                       s.potential_energy, s.contacts, s.contact_number, s.relaxation_steps,
                       s.converged ? 1 : 0);
}

}  // namespace jamdem
