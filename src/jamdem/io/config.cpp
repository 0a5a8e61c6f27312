#include "jamdem/io/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <toml++/toml.h>
#include <variant>

#include "jamdem/core/error.hpp"
#include "jamdem/io/config_schema.hpp"
#include "jamdem/io/text_file.hpp"

namespace jamdem {

namespace {

constexpr double kMaxListValues = 10000;  // of a {from, to, step} range in a sweep file

using namespace schema;  // Key, Value, Interval and the range helpers

// The sections in file order.
std::vector<std::string> section_names() {
    std::vector<std::string> names;
    for (const Key& k : schema::keys()) {
        if (names.empty() || names.back() != k.section) names.push_back(k.section);
    }
    return names;
}

// Reading: typed values from one TOML table, remembering which keys were used, so that unknown
// keys can be reported afterwards.

class Section {
public:
    // `doc` is where the section's keys are documented (named when a key is unknown).
    Section(const toml::table& root, std::string name, std::string origin,
            std::string doc = "docs/config.md")
        : name_(std::move(name)), origin_(std::move(origin)), doc_(std::move(doc)) {
        if (const toml::node* node = root.get(name_)) {
            table_ = node->as_table();
            if (table_ == nullptr) fail(name_, "must be a table [" + name_ + "]");
        }
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw InputError(fmt::format("{}: {} {}", origin_, key, what));
    }

    std::string key(const std::string& k) const { return name_ + "." + k; }

    const toml::node* find(const std::string& k) {
        used_.insert(k);
        return table_ == nullptr ? nullptr : table_->get(k);
    }

    double real(const std::string& k, const toml::node& node, const Interval& range) const {
        const auto v = node.value<double>();
        if (!v) fail(key(k), "must be a number");
        const bool ok = (range.open_lo ? *v > range.lo : *v >= range.lo) &&
                        (range.open_hi ? *v < range.hi : *v <= range.hi);
        if (!ok) {
            fail(key(k), fmt::format("= {} is outside the allowed range {}{}, {}{}", *v,
                                     range.open_lo ? "(" : "[", range.lo, range.hi,
                                     range.open_hi ? ")" : "]"));
        }
        return *v;
    }

    std::int64_t integer(const std::string& k, const toml::node& node, std::int64_t lo,
                         std::int64_t hi) const {
        const auto v = node.value_exact<std::int64_t>();
        if (!v) fail(key(k), "must be an integer");
        if (*v < lo || *v > hi) {
            fail(key(k), fmt::format("= {} is outside the allowed range [{}, {}]", *v, lo, hi));
        }
        return *v;
    }

    bool boolean(const std::string& k, const toml::node& node) const {
        const auto v = node.value_exact<bool>();
        if (!v) fail(key(k), "must be true or false");
        return *v;
    }

    std::string choice(const std::string& k, const toml::node& node,
                       const std::vector<std::string>& allowed) const {
        const auto v = node.value_exact<std::string>();
        if (!v || std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
            std::string joined;
            for (const auto& a : allowed) joined += (joined.empty() ? "\"" : ", \"") + a + "\"";
            fail(key(k), "must be one of " + joined);
        }
        return *v;
    }

    std::string text(const std::string& k, const toml::node& node) const {
        const auto v = node.value_exact<std::string>();
        if (!v || v->empty()) fail(key(k), "must be a non-empty string");
        return *v;
    }

    void reject_unknown() const {
        if (table_ == nullptr) return;
        for (const auto& [k, node] : *table_) {
            if (used_.count(std::string(k.str())) == 0) {
                fail(key(std::string(k.str())), "is not a known key (see " + doc_ + ")");
            }
        }
    }

private:
    std::string name_;
    std::string origin_;
    std::string doc_;
    const toml::table* table_ = nullptr;
    std::set<std::string> used_;
};

Value read_value(const Section& section, const Key& k, const toml::node& node) {
    switch (k.type) {
        case KeyType::real:
        case KeyType::optional_real: return section.real(k.name, node, k.real_range);
        case KeyType::integer: return section.integer(k.name, node, k.int_lo, k.int_hi);
        case KeyType::boolean: return section.boolean(k.name, node);
        case KeyType::choice: return section.choice(k.name, node, k.choices);
        case KeyType::text: return section.text(k.name, node);
    }
    throw std::logic_error("unknown key type");
}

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

// Checks that involve more than one key.
void check_across_keys(const RunConfig& c, const std::string& origin) {
    auto fail = [&](const std::string& key, const std::string& what) {
        throw InputError(fmt::format("{}: {} {}", origin, key, what));
    };
    if (c.system.large_particles > 0 && c.system.x_small >= 1.0) {
        fail("system.large_particles", "cannot be fixed when system.x_small = 1 (no large particles)");
    }
    if (!(c.protocol.phi_max > c.protocol.initial_phi)) {
        fail("protocol.phi_max", fmt::format("= {} must exceed protocol.initial_phi = {}",
                                             c.protocol.phi_max, c.protocol.initial_phi));
    }
    if (!(c.protocol.phi_end < c.protocol.phi_max)) {
        fail("protocol.phi_end", fmt::format("= {} must be below protocol.phi_max = {}",
                                             c.protocol.phi_end, c.protocol.phi_max));
    }
    if (c.protocol.coarse_delta_phi > 0.0) {
        if (c.protocol.kind != ProtocolKind::quasistatic) {
            fail("protocol.coarse_delta_phi", "needs protocol.kind = \"quasistatic\" (or 0)");
        }
        const double multiple = c.protocol.coarse_delta_phi / c.protocol.delta_phi;
        if (std::round(multiple) < 2.0 || std::abs(multiple - std::round(multiple)) > 1e-6) {
            fail("protocol.coarse_delta_phi",
                 fmt::format("= {} must be 0 or a multiple ≥ 2 of protocol.delta_phi = {}",
                             c.protocol.coarse_delta_phi, c.protocol.delta_phi));
        }
    }
}

RunConfig config_from_table(const toml::table& root, const std::string& origin) {
    const std::vector<std::string> sections = section_names();
    for (const auto& [k, node] : root) {
        if (std::find(sections.begin(), sections.end(), std::string(k.str())) == sections.end()) {
            throw InputError(fmt::format("{}: [{}] is not a known section (allowed: {})", origin,
                                         k.str(), fmt::join(sections, ", ")));
        }
    }
    RunConfig c;
    for (const std::string& name : sections) {
        Section section(root, name, origin);
        for (const Key& k : schema::keys()) {
            if (k.section != name) continue;
            if (const toml::node* node = section.find(k.name)) {
                k.set(c, read_value(section, k, *node));
            }
        }
        section.reject_unknown();
    }
    check_across_keys(c, origin);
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
    if (root["sweep"].as_table() == nullptr) {
        throw InputError(origin + ": a sweep file needs a [sweep] section");
    }
    SweepConfig sweep;
    Section section(root, "sweep", origin, "docs/sweep.md");
    sweep.size_ratios = number_list(section.find("size_ratios"), "sweep.size_ratios", origin);
    for (double d : sweep.size_ratios) {
        if (!(d > 0.0 && d <= 1.0)) {
            section.fail("sweep.size_ratios:", fmt::format("{} is outside the allowed range "
                                                          "(0, 1]", d));
        }
    }
    sweep.x_small = number_list(section.find("x_small"), "sweep.x_small", origin);
    for (double& x : sweep.x_small) {
        if (x > 1.0 && x < 1.0 + 1e-9) x = 1.0;  // a range's last step rounding past 1
        if (!(x >= 0.0 && x <= 1.0)) {
            section.fail("sweep.x_small:", fmt::format("{} is outside the allowed range [0, 1]", x));
        }
    }
    if (const toml::node* seeds = section.find("seeds")) {
        if (seeds->is_integer()) {
            const std::int64_t count = section.integer("seeds", *seeds, 1, 100000);
            for (std::int64_t s = 1; s <= count; ++s) sweep.seeds.push_back(static_cast<std::uint64_t>(s));
        } else if (const toml::array* a = seeds->as_array()) {
            for (const auto& element : *a) {
                auto v = element.value_exact<std::int64_t>();
                if (!v || *v < 0) section.fail("sweep.seeds", "must be a count or a list of integers ≥ 0");
                sweep.seeds.push_back(static_cast<std::uint64_t>(*v));
            }
        } else {
            section.fail("sweep.seeds", "must be a count or a list of integers ≥ 0");
        }
    } else {
        sweep.seeds = {1};
    }
    if (const toml::node* dir = section.find("directory")) sweep.directory = section.text("directory", *dir);
    if (const toml::node* rcp = section.find("furnas_phi_rcp")) {
        sweep.furnas_phi_rcp = section.real("furnas_phi_rcp", *rcp, open(0.0, 1.0));
    }
    section.reject_unknown();
    root.erase("sweep");
    sweep.base = config_from_table(root, origin);
    return sweep;
}

RunConfig read_config(const std::string& path, const std::vector<std::string>& overrides) {
    if (path.empty()) return parse_config("", "command line", overrides);
    return parse_config(read_maybe_gzipped(path), path, overrides);
}

}  // namespace jamdem
