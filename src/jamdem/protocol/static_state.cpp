#include "jamdem/protocol/static_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <sstream>

#include "jamdem/core/error.hpp"

namespace jamdem {

StaticState static_state(const StateAnalysis& a, std::uint64_t index, std::uint64_t branch_step,
                         const RelaxationResult& r) {
    StaticState s;
    s.index = index;
    s.branch_step = branch_step;
    s.phi = a.phi;
    s.pressure = a.pressure;
    s.pressure_scaled = a.pressure_dimensionless;
    s.kinetic_energy = a.kinetic_energy;
    s.potential_energy = a.potential_energy;
    s.contacts = a.contacts;
    s.z = a.by_species.z_total();
    const bool two = a.by_species.count > 1;
    s.z_ll = a.by_species.z(0, 0);
    s.z_ls = two ? a.by_species.z(0, 1) : 0.0;
    s.z_sl = two ? a.by_species.z(1, 0) : 0.0;
    s.z_ss = two ? a.by_species.z(1, 1) : 0.0;
    s.z_mix = a.by_species.z_mix();
    s.n_large = a.network[0].fraction;
    s.n_small = two ? a.network[1].fraction : 0.0;
    s.z_network = a.z_network;
    s.rattlers = a.rattlers;
    s.max_relative_overlap = a.max_relative_overlap;
    s.relaxation_steps = r.steps;
    s.converged = r.converged;
    return s;
}

BranchState branch_state(const StaticState& s, bool large_present) {
    return {s.phi, large_present ? s.n_large : s.n_small, s.n_small, s.z_network,
            s.pressure_scaled};
}

BranchAnalysis analyze_static_states(const std::vector<StaticState>& states, std::size_t large,
                                     std::size_t small) {
    std::vector<BranchState> b;
    for (const auto& s : states) b.push_back(branch_state(s, large > 0));
    std::sort(b.begin(), b.end(), [](const auto& x, const auto& y) { return x.phi < y.phi; });
    BranchOptions options;
    options.small_particles = small;
    return analyze_branch(b, options);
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

std::vector<StaticState> parse_static_state_csv(const std::string& text, const std::string& origin) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line) || line + "\n" != static_state_csv_header()) {
        throw InputError(origin + ": not a jamdem states.csv (its header differs)");
    }
    std::vector<StaticState> states;
    for (std::size_t number = 2; std::getline(in, line); ++number) {
        const char* p = line.data();
        const char* const end = p + line.size();
        std::size_t field = 0;
        bool ok = true;
        auto next = [&](auto& value) {
            if (!ok) return;
            const auto [stop, ec] = std::from_chars(p, end, value);
            ok = ec == std::errc() && (stop == end || *stop == ',');
            p = stop == end ? end : stop + 1;
            ++field;
        };
        StaticState s;
        std::uint64_t converged = 0;
        next(s.index);
        next(s.branch_step);
        for (double* x : {&s.phi, &s.pressure, &s.pressure_scaled, &s.kinetic_energy,
                          &s.potential_energy}) {
            next(*x);
        }
        next(s.contacts);
        for (double* x : {&s.z, &s.z_ll, &s.z_ls, &s.z_sl, &s.z_ss, &s.z_mix, &s.n_large,
                          &s.n_small, &s.z_network}) {
            next(*x);
        }
        next(s.rattlers);
        next(s.max_relative_overlap);
        next(s.relaxation_steps);
        next(converged);
        if (!ok || p != end || converged > 1) {
            throw InputError(fmt::format("{}:{}: field {} is not a number of the states table",
                                         origin, number, field));
        }
        s.converged = converged == 1;
        states.push_back(s);
    }
    return states;
}

}  // namespace jamdem
