// The writing half of config.hpp: a RunConfig as TOML (to_toml, every key at full precision,
// so that parse_config reads back the same config) and the key table of docs/config.md
// (key_table_markdown), both generated from the one schema (config_schema.hpp). The reading
// half, with its checks, is config.cpp.
#include "jamdem/io/config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <variant>

#include "jamdem/io/config_schema.hpp"

namespace jamdem {

namespace {

using namespace schema;  // Key, Value, Interval and the range helpers

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char ch : text) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "\"";
}

// A value as TOML; doubles at full precision (17 significant digits round-trip).
std::string toml_value(const Value& v) {
    struct {
        std::string operator()(std::monostate) const { return ""; }
        std::string operator()(double x) const { return fmt::format("{:.17g}", x); }
        std::string operator()(std::int64_t x) const { return fmt::format("{}", x); }
        std::string operator()(bool x) const { return x ? "true" : "false"; }
        std::string operator()(const std::string& x) const { return quoted(x); }
    } visit;
    return std::visit(visit, v);
}

// A number as the documentation shows it: 1e8 rather than 100000000, 1e-5 rather than 1e-05.
std::string doc_number(double x) {
    if (x >= 1e5 && x == std::pow(10.0, std::round(std::log10(x)))) {
        return fmt::format("1e{}", static_cast<int>(std::round(std::log10(x))));
    }
    std::string text = fmt::format("{}", x);
    const auto e = text.find('e');
    if (e == std::string::npos) return text;
    const std::string sign = text[e + 1] == '-' ? "-" : "";
    const auto digits = text.find_first_not_of("+-0", e + 1);
    return text.substr(0, e + 1) + sign + text.substr(digits);
}

std::string doc_range(const Key& k) {
    if (!k.range_doc.empty()) return k.range_doc;
    switch (k.type) {
        case KeyType::real:
        case KeyType::optional_real: {
            const Interval& r = k.real_range;
            if (r.hi == kInf) return fmt::format("{} {}", r.open_lo ? ">" : "≥", doc_number(r.lo));
            return fmt::format("{}{}, {}{}", r.open_lo ? "(" : "[", doc_number(r.lo),
                               doc_number(r.hi), r.open_hi ? ")" : "]");
        }
        case KeyType::integer:
            if (k.int_hi == kMaxSteps) return fmt::format("≥ {}", k.int_lo);
            return fmt::format("[{}, {}]", k.int_lo, doc_number(static_cast<double>(k.int_hi)));
        case KeyType::choice: {
            std::string joined;
            for (const auto& name : k.choices) joined += (joined.empty() ? "" : ", ") + quoted(name);
            return joined;
        }
        case KeyType::boolean: return "true, false";
        case KeyType::text: return "non-empty";
    }
    return "";
}

std::string doc_default(const Value& v) {
    if (std::holds_alternative<std::monostate>(v)) return "unset";
    if (const double* x = std::get_if<double>(&v)) return doc_number(*x);
    return toml_value(v);
}

}  // namespace

std::string to_toml(const RunConfig& c) {
    std::string s = "# Fully resolved jamdem run configuration: every key, defaults included.\n";
    std::string section;
    for (const Key& k : schema::keys()) {
        if (k.section != section) {
            s += fmt::format("{}[{}]\n", section.empty() ? "" : "\n", k.section);
            section = k.section;
        }
        const Value v = k.get(c);
        if (!std::holds_alternative<std::monostate>(v)) {
            s += fmt::format("{} = {}\n", k.name, toml_value(v));
        }
    }
    return s;
}

std::string key_table_markdown() {
    const RunConfig defaults;
    std::string s = "| key | default | range | unit | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const Key& k : schema::keys()) {
        s += fmt::format("| `{}` | {} | {} | {} | {} |\n", k.full_name(), doc_default(k.get(defaults)),
                         doc_range(k), k.unit, k.doc);
    }
    return s;
}

}  // namespace jamdem
