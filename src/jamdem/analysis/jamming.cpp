#include "jamdem/analysis/jamming.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "jamdem/core/error.hpp"

namespace jamdem {

namespace {

// Least-squares line p = a φ + b through the points; returns its zero −b/a, or NaN when the
// slope is not positive (the pressure must rise with φ above jamming).
double pressure_zero(const std::vector<BranchState>& states, std::size_t first,
                     std::size_t count) {
    double mean_phi = 0.0, mean_p = 0.0;
    for (std::size_t k = first; k < first + count; ++k) {
        mean_phi += states[k].phi;
        mean_p += states[k].pressure;
    }
    mean_phi /= static_cast<double>(count);
    mean_p /= static_cast<double>(count);
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = first; k < first + count; ++k) {
        sxy += (states[k].phi - mean_phi) * (states[k].pressure - mean_p);
        sxx += (states[k].phi - mean_phi) * (states[k].phi - mean_phi);
    }
    const double slope = sxy / sxx;
    if (!(slope > 0.0)) return std::nan("");
    return mean_phi - mean_p / slope;
}

}  // namespace

BranchAnalysis analyze_branch(const std::vector<BranchState>& states,
                              const BranchOptions& options) {
    for (std::size_t k = 1; k < states.size(); ++k) {
        JAMDEM_ASSERT(states[k].phi > states[k - 1].phi);
    }
    BranchAnalysis out;
    const auto jammed = [&](const BranchState& s) { return s.n_large > options.unjammed_n_large; };
    if (states.empty() || !jammed(states.back())) return out;

    // Walk down from the densest state, as the decompression does: φ_J lies between the last
    // state that still holds a network and the first one that has lost it.
    std::size_t first_jammed = states.size() - 1;
    while (first_jammed > 0 && jammed(states[first_jammed - 1])) --first_jammed;
    const BranchState& at_jamming = states[first_jammed];
    out.phi_jammed = at_jamming.phi;
    out.n_large = at_jamming.n_large;
    out.n_small = at_jamming.n_small;
    out.z_network = at_jamming.z_network;
    if (first_jammed == 0) {
        out.status = JammingStatus::always_jammed;
        out.phi_j = at_jamming.phi;
    } else {
        out.status = JammingStatus::found;
        out.phi_unjammed = states[first_jammed - 1].phi;
        out.phi_j = 0.5 * (out.phi_unjammed + out.phi_jammed);
        out.phi_j_resolution = 0.5 * (out.phi_jammed - out.phi_unjammed);
    }

    const std::size_t jammed_count = states.size() - first_jammed;
    out.pressure_points = std::min(options.pressure_fit_points, jammed_count);
    if (out.pressure_points >= 2) {
        const double zero = pressure_zero(states, first_jammed, out.pressure_points);
        out.pressure_fit = std::isfinite(zero);
        out.phi_j_pressure = out.pressure_fit ? zero : 0.0;
    }

    // Second transition: the largest rise of n_S over one interval between consecutive jammed
    // states, against the largest rise over `window` consecutive intervals that hold it. The
    // interval that starts at the first jammed state is skipped: its rise is the tail of the
    // first jump (at δ ≳ 0.3 n_S keeps climbing steeply right above φ_J), not a second one.
    // The densest interval is not a candidate either: a rise there cannot be told from one that
    // goes on above φ_max (no plateau is seen after it), but it may lie in a window.
    const std::size_t intervals = jammed_count - 1;
    const std::size_t skip = options.skip_first_intervals;
    const std::size_t window = std::max<std::size_t>(options.window, 1);
    if (intervals < skip + window || intervals < skip + 2) return out;
    out.second_candidate = true;
    auto n_small_at = [&](std::size_t k) { return states[first_jammed + k].n_small; };
    auto rise = [&](std::size_t k) { return n_small_at(k + 1) - n_small_at(k); };
    // A rise the states above it do not keep is a spike, not a step: one state that found
    // another minimum, whose neighbours are back on the branch. A rise persists when each of the
    // next kPersistStates states above it keeps at least half of it; the largest persistent rise
    // is the candidate (the largest of all when none persists, and then no transition).
    constexpr std::size_t kPersistStates = 2;
    auto persists = [&](std::size_t k) {
        const double keep = n_small_at(k) + 0.5 * rise(k);
        for (std::size_t m = k + 2; m <= std::min(k + 1 + kPersistStates, intervals); ++m) {
            if (n_small_at(m) < keep) return false;
        }
        return true;
    };
    auto steepest_of = [&](bool persistent_only) {
        std::optional<std::size_t> best;
        for (std::size_t k = skip; k + 1 < intervals; ++k) {
            if (persistent_only && !persists(k)) continue;
            if (!best || rise(k) > rise(*best)) best = k;
        }
        return best;
    };
    const std::optional<std::size_t> persistent = steepest_of(true);
    const std::size_t steepest = persistent ? *persistent : *steepest_of(false);
    // Windows [first, first + window) of candidate intervals that contain the steepest one.
    const std::size_t lowest = steepest + 1 >= skip + window ? steepest + 1 - window : skip;
    const std::size_t highest = std::min(steepest, intervals - window);
    out.window_rise = -1.0;
    for (std::size_t first = lowest; first <= highest; ++first) {
        out.window_rise = std::max(out.window_rise, n_small_at(first + window) - n_small_at(first));
    }
    const BranchState& before = states[first_jammed + steepest];
    const BranchState& after = states[first_jammed + steepest + 1];
    out.phi_jc = 0.5 * (before.phi + after.phi);
    out.phi_jc_resolution = 0.5 * (after.phi - before.phi);
    out.n_small_star = after.n_small;
    out.second_jump = after.n_small - before.n_small;
    if (options.small_particles > 0) {
        const double n = std::clamp(0.5 * (before.n_small + after.n_small), 0.0, 1.0);
        out.noise = std::sqrt(2.0 * n * (1.0 - n) / static_cast<double>(options.small_particles));
    }
    out.second_transition = persistent.has_value() && out.second_jump >= options.min_jump &&
                            out.second_jump >= options.significance * out.noise &&
                            out.second_jump >= options.concentration * out.window_rise;
    return out;
}

}  // namespace jamdem
