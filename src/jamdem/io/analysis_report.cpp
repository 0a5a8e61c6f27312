#include "jamdem/io/analysis_report.hpp"

#include <fmt/format.h>

namespace jamdem {

std::string species_name(int species, int species_count) {
    if (species_count <= 2) return species == 0 ? "L" : "S";
    return fmt::format("s{}", species);
}

nlohmann::json to_json(const StateAnalysis& state) {
    const SpeciesContacts& c = state.by_species;
    nlohmann::json contact_ends = nlohmann::json::object();
    nlohmann::json partial_z = nlohmann::json::object();
    nlohmann::json species = nlohmann::json::object();
    for (int n = 0; n < c.count; ++n) {
        const std::string name_n = species_name(n, c.count);
        for (int m = 0; m < c.count; ++m) {
            const std::string pair = name_n + species_name(m, c.count);
            contact_ends[pair] = c.c(n, m);
            partial_z[pair] = c.z(n, m);
        }
        const SpeciesNetwork& s = state.network[static_cast<std::size_t>(n)];
        species[name_n] = {{"particles", s.particles},
                           {"in_network", s.network},
                           {"fraction_in_network", s.fraction}};
    }
    return {{"particles", state.particles},
            {"phi", state.phi},
            {"contacts", state.contacts},
            {"contact_ends", contact_ends},
            {"z_partial", partial_z},
            {"z", c.z_total()},
            {"z_mix", c.z_mix()},
            {"species", species},
            {"rattlers", state.rattlers},
            {"z_network", state.z_network},
            {"pressure", state.pressure},
            {"virial_pressure", state.virial_pressure},
            {"pressure_dimensionless", state.pressure_dimensionless},
            {"large_diameter", state.large_diameter},
            {"stiffness", state.stiffness},
            {"potential_energy", state.potential_energy},
            {"kinetic_energy", state.kinetic_energy},
            {"max_relative_overlap", state.max_relative_overlap}};
}

namespace {

const char* status_name(JammingStatus status) {
    switch (status) {
        case JammingStatus::found: return "found";
        case JammingStatus::always_jammed: return "always_jammed";
        case JammingStatus::never_jammed: return "never_jammed";
    }
    return "";
}

}  // namespace

nlohmann::json to_json(const BranchAnalysis& b) {
    nlohmann::json out = {{"status", status_name(b.status)},
                          {"phi_j", b.phi_j},
                          {"phi_j_resolution", b.phi_j_resolution},
                          {"phi_unjammed", b.phi_unjammed},
                          {"phi_jammed", b.phi_jammed},
                          {"n_large", b.n_large},
                          {"n_small", b.n_small},
                          {"z_network", b.z_network},
                          {"pressure_fit_points", b.pressure_points}};
    out["phi_j_pressure"] = b.pressure_fit ? nlohmann::json(b.phi_j_pressure) : nlohmann::json();
    out["second_transition"] = b.second_transition;
    if (b.second_candidate) {
        out["steepest_rise"] = {{"phi_jc", b.phi_jc},
                                {"phi_jc_resolution", b.phi_jc_resolution},
                                {"n_small_star", b.n_small_star},
                                {"jump", b.second_jump},
                                {"window_rise", b.window_rise},
                                {"noise", b.noise}};
    }
    return out;
}

std::string format_state(const StateAnalysis& state) {
    const SpeciesContacts& c = state.by_species;
    std::string out = fmt::format(
        "N = {}, phi = {:.6f}, contacts = {}, Z = {:.4f}, Z_mix = {:.4f}\n", state.particles,
        state.phi, state.contacts, c.z_total(), c.z_mix());
    for (int n = 0; n < c.count; ++n) {
        const std::string name_n = species_name(n, c.count);
        const SpeciesNetwork& s = state.network[static_cast<std::size_t>(n)];
        out += fmt::format("  {}: N = {}, in network {} (n = {:.4f});", name_n, s.particles,
                           s.network, s.fraction);
        for (int m = 0; m < c.count; ++m) {
            out += fmt::format(" Z_{}{} = {:.4f}", name_n, species_name(m, c.count), c.z(n, m));
        }
        out += '\n';
    }
    out += fmt::format("  rattlers = {}, Z* = {:.4f}\n", state.rattlers, state.z_network);
    out += fmt::format(
        "  p = {:.6e} Pa (virial {:.6e} Pa), p d_L/k_n = {:.6e} (d_L = {:.6g} m, k_n = {:.6g} "
        "N/m)\n",
        state.pressure, state.virial_pressure, state.pressure_dimensionless,
        state.large_diameter, state.stiffness);
    out += fmt::format("  E_pot = {:.6e} J, E_kin = {:.6e} J, max overlap / r = {:.4g}\n",
                       state.potential_energy, state.kinetic_energy, state.max_relative_overlap);
    return out;
}

std::string format_branch(const BranchAnalysis& b) {
    std::string out;
    switch (b.status) {
        case JammingStatus::never_jammed:
            return "phi_J: no large-particle network even in the densest state\n";
        case JammingStatus::always_jammed:
            out = fmt::format("phi_J: below the loosest state, phi_J < {:.6f}\n", b.phi_j);
            break;
        case JammingStatus::found:
            out = fmt::format("phi_J = {:.6f} ± {:.6f} (network vanishes between {:.6f} and "
                              "{:.6f})\n",
                              b.phi_j, b.phi_j_resolution, b.phi_unjammed, b.phi_jammed);
            break;
    }
    out += fmt::format("  at phi_J: n_L = {:.4f}, n_S = {:.4f}, Z* = {:.4f}\n", b.n_large,
                       b.n_small, b.z_network);
    out += b.pressure_fit ? fmt::format("  pressure fit p ∝ phi − phi_J over {} states: phi_J = "
                                        "{:.6f}\n",
                                        b.pressure_points, b.phi_j_pressure)
                          : std::string("  pressure fit: not possible (fewer than 2 jammed states, or p not rising)\n");
    if (!b.second_candidate) return out + "  second transition: too few jammed states to tell\n";
    out += fmt::format("  largest rise of n_S: phi = {:.6f} ± {:.6f}, jump {:.4f} to n_S* = "
                       "{:.4f}; rise over its window {:.4f}{}\n",
                       b.phi_jc, b.phi_jc_resolution, b.second_jump, b.n_small_star,
                       b.window_rise,
                       b.noise > 0.0 ? fmt::format(", binomial noise {:.4f}", b.noise) : "");
    out += fmt::format("  (a jump at this Δφ = {:.4g}: rises narrower than {:.4g} cannot be told "
                       "from a step)\n",
                       2.0 * b.phi_jc_resolution, 10.0 * b.phi_jc_resolution);
    out += b.second_transition ? fmt::format("  second transition: phi_J^c = {:.6f}\n", b.phi_jc)
                               : std::string("  no second transition\n");
    return out;
}

}  // namespace jamdem
