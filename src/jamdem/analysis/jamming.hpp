#pragma once
/// The two jamming densities along a decompression branch (Petit et al., PRL 125, 215501
/// (2020)): φ_J, where the large-particle force network vanishes, and φ_J^c, where the small
/// particles join the already jammed network in a second jump of n_S. A pure function of
/// per-state records. The second jump is told from a smooth rise by refinement: a
/// discontinuity keeps its height as Δφ shrinks, a rise of width w does not once Δφ ≤ w/5, so
/// a jump counts only when one interval holds most of the rise over the `window` intervals
/// around it (docs/analysis.md, "φ_J^c and the second transition").
///
/// Precondition: states sorted by increasing φ, φ strictly increasing.
#include <cstddef>
#include <vector>

namespace jamdem {

/// What analyze_branch() needs of one static state.
struct BranchState {
    double phi = 0.0;
    double n_large = 0.0;    // n_L, fraction of large particles in the force network
    double n_small = 0.0;    // n_S
    double z_network = 0.0;  // Z* of the non-rattlers
    double pressure = 0.0;   // any consistent unit, e.g. p·d_L/k_n
};

struct BranchOptions {
    double unjammed_n_large = 0.0;  // a state is unjammed when n_L ≤ this (network vanished)
    std::size_t pressure_fit_points = 5;  // jammed states just above φ_J in the fit p ∝ φ − φ_J
    std::size_t skip_first_intervals = 1;  // intervals right above φ_J belong to the first jump
    std::size_t window = 5;      // k: the jump is compared with the rise over k intervals
    double concentration = 0.5;  // second jump: Δn_S ≥ this × the rise over its window
    double min_jump = 0.05;      // and Δn_S ≥ this (an absolute floor: avalanches of a few
                                 // small spheres are jumps too, but not a transition)
    double significance = 5.0;   // and Δn_S ≥ this × the binomial noise of two n_S values
    std::size_t small_particles = 0;  // N_S for that noise; 0: unknown, not tested
};

enum class JammingStatus {
    found,          // bracketed between two states
    always_jammed,  // even the loosest state holds a large-particle network
    never_jammed,   // the densest state has none
};

struct BranchAnalysis {
    JammingStatus status = JammingStatus::never_jammed;
    double phi_j = 0.0;             // midpoint of (phi_unjammed, phi_jammed]; always_jammed:
                                    // the loosest state, an upper bound
    double phi_j_resolution = 0.0;  // half the bracket width
    double phi_unjammed = 0.0;      // densest unjammed state below the network
    double phi_jammed = 0.0;        // loosest state of the network (first one above φ_J)
    double n_large = 0.0;           // n_L at phi_jammed (the first jump)
    double n_small = 0.0;           // n_S at phi_jammed
    double z_network = 0.0;         // Z* at phi_jammed

    bool pressure_fit = false;      // false: fewer than 2 jammed states or a non-rising fit
    double phi_j_pressure = 0.0;    // zero of the least-squares line p = a (φ − φ_J)
    std::size_t pressure_points = 0;

    bool second_transition = false;
    bool second_candidate = false;  // at least skip_first_intervals + window jammed intervals
    double phi_jc = 0.0;            // midpoint of the interval of largest n_S rise
    double phi_jc_resolution = 0.0; // half that interval's width: the branch's Δφ there
    double n_small_star = 0.0;      // n_S* after the jump (upper end of the interval)
    double second_jump = 0.0;       // Δn_S over that interval
    double window_rise = 0.0;       // largest rise of n_S over `window` intervals holding it
    double noise = 0.0;             // binomial noise of Δn_S, √(2 n (1 − n) / N_S); 0: unknown
};

/// φ_J, its pressure cross-check and the second transition of one branch.
BranchAnalysis analyze_branch(const std::vector<BranchState>& states,
                              const BranchOptions& options = {});

}  // namespace jamdem
