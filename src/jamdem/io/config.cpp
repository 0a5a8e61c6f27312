#include "jamdem/io/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "jamdem/core/error.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxListValues = 10000;  // of a {from, to, step} range in a sweep file

// Reads typed values from one TOML table, remembering which keys were used, so that unknown keys
// can be reported afterwards.
class Section {
public:
    Section(const toml::table& root, std::string name, std::string origin)
        : name_(std::move(name)), origin_(std::move(origin)) {
        if (const toml::node* node = root.get(name_)) {
            table_ = node->as_table();
            if (table_ == nullptr) fail(name_, "must be a table [" + name_ + "]");
        }
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw InputError(fmt::format("{}: {} {}", origin_, key, what));
    }

    std::string key(const std::string& k) const { return name_ + "." + k; }

    // Closed or open numeric ranges: [lo, hi] with open_lo / open_hi making them (lo or hi).
    void real(const std::string& k, double& value, double lo, double hi, bool open_lo = false,
              bool open_hi = false) {
        const toml::node* node = find(k);
        if (node == nullptr) return;
        if (auto v = node->value<double>()) {
            value = *v;
        } else {
            fail(key(k), "must be a number");
        }
        const bool ok = (open_lo ? value > lo : value >= lo) && (open_hi ? value < hi : value <= hi);
        if (!ok) {
            fail(key(k), fmt::format("= {} is outside the allowed range {}{}, {}{}", value,
                                     open_lo ? "(" : "[", lo, hi, open_hi ? ")" : "]"));
        }
    }

    template <class Int>
    void integer(const std::string& k, Int& value, std::int64_t lo, std::int64_t hi) {
        const toml::node* node = find(k);
        if (node == nullptr) return;
        auto v = node->value_exact<std::int64_t>();
        if (!v) fail(key(k), "must be an integer");
        if (*v < lo || *v > hi) {
            fail(key(k), fmt::format("= {} is outside the allowed range [{}, {}]", *v, lo, hi));
        }
        value = static_cast<Int>(*v);
    }

    void boolean(const std::string& k, bool& value) {
        const toml::node* node = find(k);
        if (node == nullptr) return;
        auto v = node->value_exact<bool>();
        if (!v) fail(key(k), "must be true or false");
        value = *v;
    }

    std::string choice(const std::string& k, const std::string& current,
                       const std::vector<std::string>& allowed) {
        const toml::node* node = find(k);
        if (node == nullptr) return current;
        auto v = node->value_exact<std::string>();
        std::string joined;
        for (const auto& a : allowed) joined += (joined.empty() ? "\"" : ", \"") + a + "\"";
        if (!v || std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
            fail(key(k), "must be one of " + joined);
        }
        return *v;
    }

    void text(const std::string& k, std::string& value) {
        const toml::node* node = find(k);
        if (node == nullptr) return;
        auto v = node->value_exact<std::string>();
        if (!v || v->empty()) fail(key(k), "must be a non-empty string");
        value = *v;
    }

    bool has(const std::string& k) const { return table_ != nullptr && table_->contains(k); }

    void reject_unknown() const {
        if (table_ == nullptr) return;
        for (const auto& [k, node] : *table_) {
            if (used_.count(std::string(k.str())) == 0) {
                fail(key(std::string(k.str())), "is not a known key (see docs/config.md)");
            }
        }
    }

private:
    const toml::node* find(const std::string& k) {
        used_.insert(k);
        return table_ == nullptr ? nullptr : table_->get(k);
    }

    std::string name_;
    std::string origin_;
    const toml::table* table_ = nullptr;
    std::set<std::string> used_;
};

void apply_override(toml::table& root, const std::string& assignment) {
    const auto eq = assignment.find('=');
    const auto dot = assignment.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
        throw InputError(fmt::format("--set {}: expected section.key=value", assignment));
    }
    const std::string section = assignment.substr(0, dot);
    const std::string key = assignment.substr(dot + 1, eq - dot - 1);
    std::string value = assignment.substr(eq + 1);
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
        // Bare words are taken as strings, so --set output.directory=out works unquoted.
        parsed = toml::parse("v = \"" + value + "\"");
    }
    if (!root.contains(section)) root.insert(section, toml::table{});
    toml::table* target = root[section].as_table();
    if (target == nullptr) throw InputError(fmt::format("--set {}: {} is not a table", assignment, section));
    target->insert_or_assign(key, *parsed.get("v"));
}

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char ch : text) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "\"";
}

const char* law_name(LawKind law) { return law == LawKind::linear ? "linear" : "hertz"; }
const char* ramp_name(Ramp ramp) { return ramp == Ramp::constant ? "constant" : "cosine"; }
const char* kind_name(ProtocolKind kind) {
    return kind == ProtocolKind::dynamic ? "dynamic" : "quasistatic";
}
const char* method_name(RelaxationMethod method) {
    return method == RelaxationMethod::damped ? "damped" : "fire";
}


toml::table parse_toml(const std::string& text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
    toml::table root;
    try {
        root = toml::parse(text, origin);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}: {}", origin, e.source().begin.line, e.description()));
    }
    for (const auto& o : overrides) apply_override(root, o);
    return root;
}

RunConfig config_from_table(const toml::table& root, const std::string& origin) {
    for (const auto& [k, node] : root) {
        static const std::set<std::string> known = {"system", "material", "dynamics", "protocol",
                                                    "relaxation", "health", "output"};
        if (known.count(std::string(k.str())) == 0) {
            throw InputError(fmt::format("{}: [{}] is not a known section (allowed: system, "
                                         "material, dynamics, protocol, relaxation, health, "
                                         "output)", origin, k.str()));
        }
    }

    RunConfig c;
    constexpr std::int64_t kMaxCount = 100000000;
    constexpr std::int64_t kMaxSteps = std::numeric_limits<std::int64_t>::max();

    Section sys(root, "system", origin);
    sys.integer("particles", c.system.particles, 2, kMaxCount);
    sys.integer("large_particles", c.system.large_particles, 0, kMaxCount);
    sys.real("size_ratio", c.system.size_ratio, 0.0, 1.0, /*open_lo=*/true);
    sys.real("x_small", c.system.x_small, 0.0, 1.0);
    sys.integer("seed", c.system.seed, 0, kMaxSteps);
    sys.reject_unknown();
    if (c.system.large_particles > 0 && c.system.x_small >= 1.0) {
        sys.fail("system.large_particles", "cannot be fixed when system.x_small = 1 (no large particles)");
    }

    Section mat(root, "material", origin);
    mat.real("large_radius", c.material.large_radius, 0.0, kInf, true, true);
    mat.real("density", c.material.density, 0.0, kInf, true, true);
    c.material.law = mat.choice("law", law_name(c.material.law), {"linear", "hertz"}) == "linear"
                         ? LawKind::linear
                         : LawKind::hertz;
    mat.boolean("clip_tensile", c.material.clip_tensile);
    mat.real("stiffness", c.material.stiffness, 0.0, kInf, true, true);
    mat.real("damping", c.material.damping, 0.0, kInf, false, true);
    if (mat.has("restitution")) {
        double e = 1.0;
        mat.real("restitution", e, 0.0, 1.0, true);
        c.material.restitution = e;
    }
    mat.real("drag", c.material.drag, 0.0, kInf, false, true);
    mat.real("hertz_reference_overlap", c.material.hertz_reference_overlap, 0.0, kInf, true, true);
    mat.reject_unknown();

    Section dyn(root, "dynamics", origin);
    dyn.real("time_step", c.dynamics.time_step, 0.0, kInf, false, true);
    dyn.real("skin", c.dynamics.skin, 0.0, kInf, false, true);
    dyn.integer("threads", c.dynamics.threads, 0, 1024);
    dyn.reject_unknown();

    Section pro(root, "protocol", origin);
    c.protocol.kind = pro.choice("kind", kind_name(c.protocol.kind), {"dynamic", "quasistatic"}) ==
                              "dynamic"
                          ? ProtocolKind::dynamic
                          : ProtocolKind::quasistatic;
    pro.real("initial_phi", c.protocol.initial_phi, 0.0, 0.5, true, true);
    pro.real("initial_speed", c.protocol.initial_speed, 0.0, kInf, false, true);
    pro.real("phi_max", c.protocol.phi_max, 0.0, 1.0, true, true);
    pro.real("compression_rate", c.protocol.compression_rate, 0.0, 1.0, true);
    c.protocol.ramp = pro.choice("ramp", ramp_name(c.protocol.ramp), {"constant", "cosine"}) ==
                              "constant"
                          ? Ramp::constant
                          : Ramp::cosine;
    pro.real("decompression_rate", c.protocol.decompression_rate, 0.0, 1.0, true);
    pro.real("phi_end", c.protocol.phi_end, 0.0, 1.0, true, true);
    pro.real("delta_phi", c.protocol.delta_phi, 0.0, 0.1, true);
    pro.real("compression_delta_phi", c.protocol.compression_delta_phi, 0.0, 0.1, false);
    pro.reject_unknown();
    if (!(c.protocol.phi_max > c.protocol.initial_phi)) {
        pro.fail("protocol.phi_max", fmt::format("= {} must exceed protocol.initial_phi = {}",
                                                 c.protocol.phi_max, c.protocol.initial_phi));
    }
    if (!(c.protocol.phi_end < c.protocol.phi_max)) {
        pro.fail("protocol.phi_end", fmt::format("= {} must be below protocol.phi_max = {}",
                                                 c.protocol.phi_end, c.protocol.phi_max));
    }

    Section rel(root, "relaxation", origin);
    c.relaxation.method = rel.choice("method", method_name(c.relaxation.method),
                                     {"damped", "fire"}) == "damped"
                              ? RelaxationMethod::damped
                              : RelaxationMethod::fire;
    rel.real("kinetic_ratio", c.relaxation.kinetic_ratio, 0.0, 1.0, true);
    rel.real("force_ratio", c.relaxation.force_ratio, 0.0, 1.0, true);
    rel.real("kinetic_floor", c.relaxation.kinetic_floor, 0.0, 1.0, true);
    rel.real("potential_floor", c.relaxation.potential_floor, 0.0, 1.0, true);
    rel.integer("max_steps", c.relaxation.max_steps, 1, kMaxSteps);
    rel.integer("check_every", c.relaxation.check_every, 1, 1000000);
    rel.reject_unknown();

    Section hea(root, "health", origin);
    hea.real("max_relative_overlap", c.health.max_relative_overlap, 0.0, 1.0, true);
    hea.integer("check_every", c.health.check_every, 1, 100000000);
    hea.reject_unknown();

    Section out(root, "output", origin);
    out.text("directory", c.output.directory);
    out.integer("timeseries_every", c.output.timeseries_every, 1, kMaxSteps);
    out.integer("checkpoint_every", c.output.checkpoint_every, 1, kMaxSteps);
    out.integer("snapshot_every", c.output.snapshot_every, 0, kMaxCount);
    out.integer("threads", c.output.threads, 0, 1024);
    out.reject_unknown();
    return c;
}

// A list of numbers, or {from, to, step} with both ends included (to within step/1000).
std::vector<double> number_list(const toml::node* node, const std::string& key,
                                const std::string& origin) {
    auto fail = [&](const std::string& what) {
        throw InputError(fmt::format("{}: {} {}", origin, key, what));
    };
    std::vector<double> values;
    if (node == nullptr) fail("is missing");
    if (const toml::array* a = node->as_array()) {
        for (const auto& element : *a) {
            auto v = element.value<double>();
            if (!v) fail("must be a list of numbers");
            values.push_back(*v);
        }
    } else if (const toml::table* t = node->as_table()) {
        auto from = (*t)["from"].value<double>();
        auto to = (*t)["to"].value<double>();
        auto step = (*t)["step"].value<double>();
        if (!from || !to || !step || t->size() != 3) fail("must be {from = a, to = b, step = s}");
        if (!(*step > 0.0) || *to < *from) fail("needs step > 0 and to ≥ from");
        const double steps = std::floor((*to - *from) / *step + 1e-3);
        if (!(steps < kMaxListValues)) {
            fail(fmt::format("gives {:.3g} values; at most {} are allowed", steps + 1.0,
                             static_cast<long>(kMaxListValues)));
        }
        const auto n = static_cast<long>(steps);
        for (long i = 0; i <= n; ++i) values.push_back(*from + static_cast<double>(i) * *step);
    } else {
        fail("must be a list of numbers or {from, to, step}");
    }
    if (values.empty()) fail("is empty");
    return values;
}

}  // namespace

RunConfig parse_config(const std::string& text, const std::string& origin,
                       const std::vector<std::string>& overrides) {
    return config_from_table(parse_toml(text, origin, overrides), origin);
}

SweepConfig read_sweep_config(const std::string& path, const std::vector<std::string>& overrides) {
    if (path.empty()) return parse_sweep_config("", "command line", overrides);
    return parse_sweep_config(read_maybe_gzipped(path), path, overrides);
}

SweepConfig parse_sweep_config(const std::string& text, const std::string& origin,
                               const std::vector<std::string>& overrides) {
    toml::table root = parse_toml(text, origin, overrides);
    SweepConfig sweep;
    const toml::table* table = root["sweep"].as_table();
    if (table == nullptr) throw InputError(origin + ": a sweep file needs a [sweep] section");
    static const std::set<std::string> known = {"size_ratios", "x_small", "seeds", "directory",
                                                "furnas_phi_rcp"};
    for (const auto& [k, node] : *table) {
        if (known.count(std::string(k.str())) == 0) {
            throw InputError(fmt::format("{}: sweep.{} is not a known key (size_ratios, x_small, "
                                         "seeds, directory, furnas_phi_rcp)", origin, k.str()));
        }
    }
    sweep.size_ratios = number_list(table->get("size_ratios"), "sweep.size_ratios", origin);
    for (double d : sweep.size_ratios) {
        if (!(d > 0.0 && d <= 1.0)) {
            throw InputError(fmt::format("{}: sweep.size_ratios: {} is outside the allowed range "
                                         "(0, 1]", origin, d));
        }
    }
    sweep.x_small = number_list(table->get("x_small"), "sweep.x_small", origin);
    for (double& x : sweep.x_small) {
        if (x > 1.0 && x < 1.0 + 1e-9) x = 1.0;  // a range's last step rounding past 1
        if (!(x >= 0.0 && x <= 1.0)) {
            throw InputError(fmt::format("{}: sweep.x_small: {} is outside the allowed range "
                                         "[0, 1]", origin, x));
        }
    }
    if (const toml::node* seeds = table->get("seeds")) {
        if (auto count = seeds->value_exact<std::int64_t>()) {
            if (*count < 1 || *count > 100000) {
                throw InputError(fmt::format("{}: sweep.seeds = {} is outside the allowed range "
                                             "[1, 100000]", origin, *count));
            }
            for (std::int64_t s = 1; s <= *count; ++s) sweep.seeds.push_back(static_cast<std::uint64_t>(s));
        } else if (const toml::array* a = seeds->as_array()) {
            for (const auto& element : *a) {
                auto v = element.value_exact<std::int64_t>();
                if (!v || *v < 0) throw InputError(origin + ": sweep.seeds must be a count or a list of integers ≥ 0");
                sweep.seeds.push_back(static_cast<std::uint64_t>(*v));
            }
        } else {
            throw InputError(origin + ": sweep.seeds must be a count or a list of integers ≥ 0");
        }
    } else {
        sweep.seeds = {1};
    }
    if (auto dir = (*table)["directory"].value_exact<std::string>()) sweep.directory = *dir;
    if (const toml::node* rcp = table->get("furnas_phi_rcp")) {
        auto v = rcp->value<double>();
        if (!v || !(*v > 0.0 && *v < 1.0)) {
            throw InputError(origin + ": sweep.furnas_phi_rcp is outside the allowed range (0, 1)");
        }
        sweep.furnas_phi_rcp = *v;
    }
    root.erase("sweep");
    sweep.base = config_from_table(root, origin);
    return sweep;
}

RunConfig read_config(const std::string& path, const std::vector<std::string>& overrides) {
    if (path.empty()) return parse_config("", "command line", overrides);
    return parse_config(read_maybe_gzipped(path), path, overrides);
}

std::string to_toml(const RunConfig& c) {
    // Hand-written rather than through toml++'s printer, to keep the order, the comments and
    // every double at full precision (17 significant digits round-trip).
    auto real = [](double v) { return fmt::format("{:.17g}", v); };
    std::string s;
    s += "# Fully resolved jamdem run configuration: every key, defaults included.\n";
    s += "[system]\n";
    s += fmt::format("particles = {}\n", c.system.particles);
    s += fmt::format("large_particles = {}\n", c.system.large_particles);
    s += fmt::format("size_ratio = {}\n", real(c.system.size_ratio));
    s += fmt::format("x_small = {}\n", real(c.system.x_small));
    s += fmt::format("seed = {}\n", c.system.seed);
    s += "\n[material]\n";
    s += fmt::format("large_radius = {}\n", real(c.material.large_radius));
    s += fmt::format("density = {}\n", real(c.material.density));
    s += fmt::format("law = \"{}\"\n", law_name(c.material.law));
    s += fmt::format("clip_tensile = {}\n", c.material.clip_tensile);
    s += fmt::format("stiffness = {}\n", real(c.material.stiffness));
    s += fmt::format("damping = {}\n", real(c.material.damping));
    if (c.material.restitution) s += fmt::format("restitution = {}\n", real(*c.material.restitution));
    s += fmt::format("drag = {}\n", real(c.material.drag));
    s += fmt::format("hertz_reference_overlap = {}\n", real(c.material.hertz_reference_overlap));
    s += "\n[dynamics]\n";
    s += fmt::format("time_step = {}\n", real(c.dynamics.time_step));
    s += fmt::format("skin = {}\n", real(c.dynamics.skin));
    s += fmt::format("threads = {}\n", c.dynamics.threads);
    s += "\n[protocol]\n";
    s += fmt::format("kind = \"{}\"\n", kind_name(c.protocol.kind));
    s += fmt::format("initial_phi = {}\n", real(c.protocol.initial_phi));
    s += fmt::format("initial_speed = {}\n", real(c.protocol.initial_speed));
    s += fmt::format("phi_max = {}\n", real(c.protocol.phi_max));
    s += fmt::format("compression_rate = {}\n", real(c.protocol.compression_rate));
    s += fmt::format("ramp = \"{}\"\n", ramp_name(c.protocol.ramp));
    s += fmt::format("decompression_rate = {}\n", real(c.protocol.decompression_rate));
    s += fmt::format("phi_end = {}\n", real(c.protocol.phi_end));
    s += fmt::format("delta_phi = {}\n", real(c.protocol.delta_phi));
    s += fmt::format("compression_delta_phi = {}\n", real(c.protocol.compression_delta_phi));
    s += "\n[relaxation]\n";
    s += fmt::format("method = \"{}\"\n", method_name(c.relaxation.method));
    s += fmt::format("kinetic_ratio = {}\n", real(c.relaxation.kinetic_ratio));
    s += fmt::format("force_ratio = {}\n", real(c.relaxation.force_ratio));
    s += fmt::format("kinetic_floor = {}\n", real(c.relaxation.kinetic_floor));
    s += fmt::format("potential_floor = {}\n", real(c.relaxation.potential_floor));
    s += fmt::format("max_steps = {}\n", c.relaxation.max_steps);
    s += fmt::format("check_every = {}\n", c.relaxation.check_every);
    s += "\n[health]\n";
    s += fmt::format("max_relative_overlap = {}\n", real(c.health.max_relative_overlap));
    s += fmt::format("check_every = {}\n", c.health.check_every);
    s += "\n[output]\n";
    s += fmt::format("directory = {}\n", quoted(c.output.directory));
    s += fmt::format("timeseries_every = {}\n", c.output.timeseries_every);
    s += fmt::format("checkpoint_every = {}\n", c.output.checkpoint_every);
    s += fmt::format("snapshot_every = {}\n", c.output.snapshot_every);
    s += fmt::format("threads = {}\n", c.output.threads);
    return s;
}

}  // namespace jamdem
