#pragma once
/// RunConfig: everything one run needs, as plain aggregates that map one-to-one onto the TOML
/// input ([system], [material], [protocol], [relaxation], [output]). Defaults are the paper's
/// parameters (Petit et al. 2020) and the protocol choices documented in docs/protocol.md.
/// io/config.cpp reads and writes it through one table of keys (make_schema), which also holds
/// every range: a new member needs one line there.
#include <cstdint>
#include <string>
#include <vector>

#include "jamdem/config/material.hpp"

namespace jamdem {

enum class Ramp { constant, cosine };
/// dynamic: the branch is damped dynamics under a continuous strain rate (the paper's DEM).
/// quasistatic: the box jumps by Δφ affinely and the state is relaxed after each jump (with
/// relaxation.method = fire this is energy minimisation, O'Hern et al. 2003).
enum class ProtocolKind { dynamic, quasistatic };
/// damped: the model's own dashpots and drag; fire: FIRE 2.0 energy minimisation.
enum class RelaxationMethod { damped, fire };

struct SystemConfig {
    std::size_t particles = 6000;     // N, total; ignored when large_particles > 0
    std::size_t large_particles = 0;  // N_L fixed instead of N (finite-size studies)
    double size_ratio = 1.0;          // δ = r_S / r_L, (0, 1]
    double x_small = 0.0;             // X_S, [0, 1]
    std::uint64_t seed = 1;
    bool operator==(const SystemConfig&) const = default;
};

/// How the threads of one simulation share a step (dynamics/particle_team.hpp): each on its own
/// copy of the positions and velocities, or all in place; automatic: both timed now and then,
/// the faster kept. The results are the same bits whichever is used.
enum class Exchange { automatic, copies, in_place };

struct DynamicsConfig {
    double time_step = 0.0;  // [s]; 0 = t_c/50 of the fastest pair (contact/regime.hpp)
    double skin = 0.0;       // Verlet skin [m]; 0 = 0.5 d_S, as in the LAMMPS peer scripts
    int threads = 1;         // threads of one simulation; 0 = hardware threads; no effect on results
    Exchange exchange = Exchange::automatic;  // with several threads; no effect on results
    bool operator==(const DynamicsConfig&) const = default;
};

struct ProtocolConfig {
    ProtocolKind kind = ProtocolKind::dynamic;
    double initial_phi = 0.3;          // φ_0 of the random start
    double initial_speed = 0.01;       // [m/s], velocity components uniform in ±this
    double phi_max = 0.85;             // end of compression
    double compression_rate = 1e-3;    // |d ln V| per large-large contact time t_c,LL
    Ramp ramp = Ramp::constant;        // constant true strain rate, or a cosine ramp
    double decompression_rate = 1e-4;  // |d ln V| per t_c,LL
    double phi_end = 0.55;             // end of decompression
    double delta_phi = 0.002;          // spacing of static states (and quasistatic jumps)
    double compression_delta_phi = 0.0;  // quasistatic jumps up to φ_max; 0 = delta_phi
    // Quasistatic only (docs/protocol.md, "Cost of a quasistatic branch"):
    double compression_force_ratio = 0.0;  // FIRE tolerance of the jumps below φ_max, whose
                                           // states are not analysed; 0 = relaxation.force_ratio
    std::uint64_t compression_max_steps = 0;  // FIRE step limit of those jumps; 0 =
                                              // relaxation.max_steps
    double coarse_delta_phi = 0.0;  // decompression states every this (a multiple of delta_phi),
                                    // an interval redone at delta_phi where the state changes;
                                    // 0 = every delta_phi
    double refine_fraction_change = 0.02;  // redo when n_L or n_S changes by this or more,
    double refine_slope_change = 0.25;     // or dp/dφ differs by this fraction or more from the
                                           // coarse interval above (both 0: redo every one)
    bool operator==(const ProtocolConfig&) const = default;
};

/// When a state counts as static (relaxed at fixed volume). damped: E_kin ≤ kinetic_ratio ·
/// E_pot, or E_kin per particle ≤ kinetic_floor · k_n d_L² for states without a network. fire:
/// the RMS net force ≤ force_ratio × the mean contact force, or E_pot per particle ≤
/// potential_floor · k_n d_L² (overlaps of ~1e-8 d_L: an unjammed state creeping apart), or
/// no contact left. For both, a state below that energy has no force network (analysis).
/// Checked every check_every steps, giving up after max_steps (recorded as not converged).
struct RelaxationConfig {
    RelaxationMethod method = RelaxationMethod::fire;  // converged at least cost (docs/protocol.md)
    double kinetic_ratio = 1e-6;
    double force_ratio = 1e-4;
    double kinetic_floor = 1e-16;
    double potential_floor = 1e-16;
    std::uint64_t max_steps = 200000;
    std::uint64_t check_every = 100;
    bool operator==(const RelaxationConfig&) const = default;
};

/// text: LAMMPS dump and data files and legacy VTK in ASCII; compressed: the dump and data files
/// gzipped (.gz, which OVITO and jamdem analyze read) and legacy VTK in binary (ParaView, VTK).
enum class SnapshotFormat { text, compressed };

struct OutputConfig {
    std::string directory = "run";
    std::uint64_t timeseries_every = 2000;   // steps between time-series rows
    std::uint64_t checkpoint_every = 500000;  // steps between checkpoints (also at phase ends and
                                              // every this many steps of one relaxation)
    std::uint64_t snapshot_every = 10;       // every k-th static state gets a snapshot (0: none)
    SnapshotFormat snapshot_format = SnapshotFormat::text;
    int threads = 0;  // relaxation workers; 0 = hardware threads (the branch mostly waits on them)
    bool operator==(const OutputConfig&) const = default;
};

/// Limits that stop a run going wrong (SimulationError with particle, step and advice).
struct HealthConfig {
    double max_relative_overlap = 0.9;  // α / min(R_i, R_j); φ_max = 0.85 reaches 0.4-0.6
    std::uint64_t check_every = 1000;   // steps
    bool operator==(const HealthConfig&) const = default;
};

struct RunConfig {
    SystemConfig system;
    Material material;
    DynamicsConfig dynamics;
    ProtocolConfig protocol;
    RelaxationConfig relaxation;
    HealthConfig health;
    OutputConfig output;
    bool operator==(const RunConfig&) const = default;
};

}  // namespace jamdem
