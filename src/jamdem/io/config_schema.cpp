#include "jamdem/io/config_schema.hpp"

#include <array>
#include <optional>
#include <stdexcept>
#include <utility>

namespace jamdem::schema {

namespace {

// Appends the keys of one section; each call is one key: its member, range, unit and meaning.
template <class S>
class SectionKeys {
public:
    SectionKeys(std::vector<Key>& table, std::string name, S RunConfig::*member)
        : keys_(table), name_(std::move(name)), member_(member) {}

    Key& real(std::string name, double S::*field, Interval range, std::string unit,
              std::string doc) {
        Key& k = add(std::move(name), KeyType::real, std::move(unit), std::move(doc));
        k.real_range = range;
        k.get = [m = member_, field](const RunConfig& c) { return Value(c.*m.*field); };
        k.set = [m = member_, field](RunConfig& c, const Value& v) {
            c.*m.*field = std::get<double>(v);
        };
        return k;
    }

    Key& optional_real(std::string name, std::optional<double> S::*field, Interval range,
                       std::string unit, std::string doc) {
        Key& k = add(std::move(name), KeyType::optional_real, std::move(unit), std::move(doc));
        k.real_range = range;
        k.get = [m = member_, field](const RunConfig& c) {
            const std::optional<double>& v = c.*m.*field;
            return v ? Value(*v) : Value();
        };
        k.set = [m = member_, field](RunConfig& c, const Value& v) {
            c.*m.*field = std::get<double>(v);
        };
        return k;
    }

    template <class T>
    Key& integer(std::string name, T S::*field, std::int64_t lo, std::int64_t hi,
                 std::string unit, std::string doc) {
        Key& k = add(std::move(name), KeyType::integer, std::move(unit), std::move(doc));
        k.int_lo = lo;
        k.int_hi = hi;
        k.get = [m = member_, field](const RunConfig& c) {
            return Value(static_cast<std::int64_t>(c.*m.*field));
        };
        k.set = [m = member_, field](RunConfig& c, const Value& v) {
            c.*m.*field = static_cast<T>(std::get<std::int64_t>(v));
        };
        return k;
    }

    Key& boolean(std::string name, bool S::*field, std::string doc) {
        Key& k = add(std::move(name), KeyType::boolean, "", std::move(doc));
        k.get = [m = member_, field](const RunConfig& c) { return Value(c.*m.*field); };
        k.set = [m = member_, field](RunConfig& c, const Value& v) {
            c.*m.*field = std::get<bool>(v);
        };
        return k;
    }

    // An enum: every value with its name, so that each name parses to its own value and a
    // value without a name cannot be written (std::logic_error) rather than pass for another.
    template <class E, std::size_t kCount>
    Key& choice(std::string name, E S::*field,
                const std::array<std::pair<E, const char*>, kCount>& names, std::string doc) {
        Key& k = add(std::move(name), KeyType::choice, "", std::move(doc));
        for (const auto& [value, text] : names) k.choices.emplace_back(text);
        k.get = [m = member_, field, names, full = k.full_name()](const RunConfig& c) {
            for (const auto& [value, text] : names) {
                if (value == c.*m.*field) return Value(std::string(text));
            }
            throw std::logic_error(full + ": an enum value without a name in the config schema");
        };
        k.set = [m = member_, field, names](RunConfig& c, const Value& v) {
            for (const auto& [value, text] : names) {
                if (std::get<std::string>(v) == text) c.*m.*field = value;
            }
        };
        return k;
    }

    Key& text(std::string name, std::string S::*field, std::string doc) {
        Key& k = add(std::move(name), KeyType::text, "", std::move(doc));
        k.get = [m = member_, field](const RunConfig& c) { return Value(c.*m.*field); };
        k.set = [m = member_, field](RunConfig& c, const Value& v) {
            c.*m.*field = std::get<std::string>(v);
        };
        return k;
    }

private:
    Key& add(std::string name, KeyType type, std::string unit, std::string doc) {
        Key k;
        k.section = name_;
        k.name = std::move(name);
        k.type = type;
        k.unit = std::move(unit);
        k.doc = std::move(doc);
        keys_.push_back(std::move(k));
        return keys_.back();
    }

    std::vector<Key>& keys_;
    std::string name_;
    S RunConfig::*member_;
};

// The keys of a run config, in file order. Adding a key: one line in its section (and the
// member in config/run_config.hpp); then `jamdem config --list` regenerates the table of
// docs/config.md (test cli.config_doc_table compares them).
std::vector<Key> make_schema() {
    std::vector<Key> table;  // a builder's Key& is valid until the next key is added

    SectionKeys<SystemConfig> sys(table, "system", &RunConfig::system);
    sys.integer("particles", &SystemConfig::particles, 2, kMaxCount, "", "N, total");
    sys.integer("large_particles", &SystemConfig::large_particles, 0, kMaxCount, "",
                "if > 0: N_L fixed instead of N (N_S follows from X_S)");
    sys.real("size_ratio", &SystemConfig::size_ratio, open_closed(0.0, 1.0), "", "δ = r_S / r_L");
    sys.real("x_small", &SystemConfig::x_small, closed(0.0, 1.0), "",
             "X_S, volume fraction of small spheres");
    sys.integer("seed", &SystemConfig::seed, 0, kMaxSteps, "", "random start");

    SectionKeys<Material> mat(table, "material", &RunConfig::material);
    mat.real("large_radius", &Material::large_radius, positive(), "m", "r_L");
    mat.real("density", &Material::density, positive(), "kg/m³", "ρ, both species");
    mat.choice("law", &Material::law,
               std::array{std::pair{LawKind::linear, "linear"}, std::pair{LawKind::hertz, "hertz"}},
               "contact law ([physics.md](physics.md))");
    mat.boolean("clip_tensile", &Material::clip_tensile,
                "f = max(f, 0) instead of keeping the tensile part");
    mat.real("stiffness", &Material::stiffness, positive(), "N/m (Hertz: N/m^{3/2})", "k_n");
    mat.real("damping", &Material::damping, non_negative(), "kg/s", "γ_n, all pairs");
    mat.optional_real("restitution", &Material::restitution, open_closed(0.0, 1.0), "",
                      "if set: γ_n per pair from e (overrides damping)");
    mat.real("drag", &Material::drag, non_negative(), "kg/s", "background drag γ_b");
    mat.real("hertz_reference_overlap", &Material::hertz_reference_overlap, positive(), "m",
             "α_ref for Hertz contact times");

    SectionKeys<DynamicsConfig> dyn(table, "dynamics", &RunConfig::dynamics);
    dyn.real("time_step", &DynamicsConfig::time_step, non_negative(), "s",
             "0 = t_c/50 of the fastest pair")
        .shown_as("[0, dt_max]");
    dyn.real("skin", &DynamicsConfig::skin, non_negative(), "m",
             "Verlet skin; 0 = 0.5 d_S (the LAMMPS peer scripts' choice)");
    dyn.integer("threads", &DynamicsConfig::threads, 0, 1024, "",
                "threads of one simulation (MD steps and FIRE minimisation); 0 = hardware "
                "threads; results are bit-identical whatever the count "
                "([performance.md](performance.md))");
    dyn.choice("exchange", &DynamicsConfig::exchange,
               std::array{std::pair{Exchange::automatic, "auto"},
                          std::pair{Exchange::copies, "copies"},
                          std::pair{Exchange::in_place, "in_place"}},
               "with several threads: each steps on its own copy of the particles, or all in "
               "place; auto = both timed every 8192 steps, the faster kept; results are "
               "bit-identical whichever");

    SectionKeys<ProtocolConfig> pro(table, "protocol", &RunConfig::protocol);
    pro.choice("kind", &ProtocolConfig::kind,
               std::array{std::pair{ProtocolKind::dynamic, "dynamic"},
                          std::pair{ProtocolKind::quasistatic, "quasistatic"}},
               "damped dynamics under a continuous strain rate, or affine jumps of Δφ with a "
               "relaxation after each ([protocol.md](protocol.md))");
    pro.real("initial_phi", &ProtocolConfig::initial_phi, open(0.0, 0.5), "",
             "φ_0 of the random start");
    pro.real("initial_speed", &ProtocolConfig::initial_speed, non_negative(), "m/s",
             "velocity components uniform in ± this");
    pro.real("phi_max", &ProtocolConfig::phi_max, open(0.0, 1.0), "", "end of compression")
        .shown_as("(φ_0, 1)");
    pro.real("compression_rate", &ProtocolConfig::compression_rate, open_closed(0.0, 1.0), "",
             "\\|Δ ln V\\| per large-large contact time");
    pro.choice("ramp", &ProtocolConfig::ramp,
               std::array{std::pair{Ramp::constant, "constant"}, std::pair{Ramp::cosine, "cosine"}},
               "compression at constant true strain rate or along a cosine ramp");
    pro.real("decompression_rate", &ProtocolConfig::decompression_rate, open_closed(0.0, 1.0), "",
             "\\|Δ ln V\\| per large-large contact time (dynamic only, like `compression_rate` "
             "and `ramp`)");
    pro.real("phi_end", &ProtocolConfig::phi_end, open(0.0, 1.0), "", "end of decompression")
        .shown_as("(0, φ_max)");
    pro.real("delta_phi", &ProtocolConfig::delta_phi, open_closed(0.0, 0.1), "",
             "spacing of static states");
    pro.real("compression_delta_phi", &ProtocolConfig::compression_delta_phi, closed(0.0, 0.1),
             "", "quasistatic only: jump size on the way up to φ_max (not measured); 0 = "
             "`delta_phi`");
    pro.real("compression_force_ratio", &ProtocolConfig::compression_force_ratio,
             closed_open(0.0, 1.0), "",
             "quasistatic only: FIRE tolerance of the jumps up to φ_max (not analysed; the state "
             "at φ_max is relaxed to `relaxation.force_ratio`); 0 = `relaxation.force_ratio`");
    pro.integer("compression_max_steps", &ProtocolConfig::compression_max_steps, 0, kMaxSteps, "",
                "quasistatic only: FIRE step limit of each jump up to φ_max (not analysed; the "
                "state at φ_max is relaxed within `relaxation.max_steps`); 0 = "
                "`relaxation.max_steps`");
    pro.real("coarse_delta_phi", &ProtocolConfig::coarse_delta_phi, closed(0.0, 0.1), "",
             "quasistatic only: adaptive decompression, states every `coarse_delta_phi`, an "
             "interval redone at `delta_phi` where the state changes; 0 = every `delta_phi`")
        .shown_as("0 or a multiple ≥ 2 of `delta_phi`, ≤ 0.1");
    pro.real("refine_fraction_change", &ProtocolConfig::refine_fraction_change, closed(0.0, 1.0),
             "", "adaptive decompression: redo an interval when n_L or n_S changes by this or more");
    pro.real("refine_slope_change", &ProtocolConfig::refine_slope_change, non_negative(), "",
             "adaptive decompression: or when dp/dφ differs by this fraction or more from the "
             "coarse interval above (both 0: redo every interval, the uniform branch)");

    SectionKeys<RelaxationConfig> rel(table, "relaxation", &RunConfig::relaxation);
    rel.choice("method", &RelaxationConfig::method,
               std::array{std::pair{RelaxationMethod::damped, "damped"},
                          std::pair{RelaxationMethod::fire, "fire"}},
               "relax static states by the model's own dashpots and drag, or by FIRE energy "
               "minimisation ([protocol.md](protocol.md) says why FIRE is the default)");
    rel.real("kinetic_ratio", &RelaxationConfig::kinetic_ratio, open_closed(0.0, 1.0), "",
             "damped: static when E_kin ≤ this × E_pot ...");
    rel.real("force_ratio", &RelaxationConfig::force_ratio, open_closed(0.0, 1.0), "",
             "fire: static when the RMS net force ≤ this × the mean contact force");
    rel.real("kinetic_floor", &RelaxationConfig::kinetic_floor, open_closed(0.0, 1.0), "",
             "damped: ... or E_kin ≤ N × this × k_n d_L²");
    rel.real("potential_floor", &RelaxationConfig::potential_floor, open_closed(0.0, 1.0), "",
             "a state with E_pot ≤ N × this × k_n d_L² has no force network (and ends a FIRE "
             "minimisation)");
    rel.integer("max_steps", &RelaxationConfig::max_steps, 1, kMaxSteps, "",
                "give up (state recorded as not converged, and `jamdem run` warns: such a state's "
                "n_L, n_S are not those of a static state, [results.md](results.md))");
    rel.integer("check_every", &RelaxationConfig::check_every, 1, 1000000, "",
                "steps between checks");

    SectionKeys<HealthConfig> hea(table, "health", &RunConfig::health);
    hea.real("max_relative_overlap", &HealthConfig::max_relative_overlap, open_closed(0.0, 1.0),
             "", "stop when an overlap exceeds this fraction of the smaller radius");
    hea.integer("check_every", &HealthConfig::check_every, 1, kMaxCount, "",
                "steps between health checks");

    SectionKeys<OutputConfig> out(table, "output", &RunConfig::output);
    out.text("directory", &OutputConfig::directory, "run directory");
    out.integer("timeseries_every", &OutputConfig::timeseries_every, 1, kMaxSteps, "",
                "steps between time-series rows");
    out.integer("checkpoint_every", &OutputConfig::checkpoint_every, 1, kMaxSteps, "",
                "steps between checkpoints (also at phase ends and every this many steps of "
                "one relaxation)");
    out.integer("snapshot_every", &OutputConfig::snapshot_every, 0, kMaxCount, "",
                "every k-th static state gets a dump and a VTK file (0: none)");
    out.choice("snapshot_format", &OutputConfig::snapshot_format,
               std::array{std::pair{SnapshotFormat::text, "text"},
                          std::pair{SnapshotFormat::compressed, "compressed"}},
               "text: dump, data and VTK files in ASCII; compressed: dump.gz and data.gz (about "
               "a third of the size) and VTK in binary (read without parsing), for large "
               "packings");
    out.integer("threads", &OutputConfig::threads, 0, 1024, "",
                "relaxation workers; 0 = hardware threads divided by `dynamics.threads` (at "
                "least 1; near φ_J the branch mostly waits for them); results do not depend on "
                "it");
    return table;
}

}  // namespace

const std::vector<Key>& keys() {
    static const std::vector<Key> table = make_schema();
    return table;
}

}  // namespace jamdem::schema
