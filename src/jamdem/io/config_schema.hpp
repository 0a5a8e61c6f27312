#pragma once
/// The config schema: one Key per key of a run config, in file order, with its section, name,
/// type, range, unit, meaning and how to read and write its member of RunConfig. The parser and
/// printer (io/config.cpp), the enum names and `jamdem config --list` all read this one table
/// (config_schema.cpp): adding a key is one line there.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "jamdem/config/run_config.hpp"

namespace jamdem::schema {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr std::int64_t kMaxCount = 100000000;
inline constexpr std::int64_t kMaxSteps = std::numeric_limits<std::int64_t>::max();

/// A real range: [lo, hi] with open_lo / open_hi making either end open.
struct Interval {
    double lo = -kInf, hi = kInf;
    bool open_lo = false, open_hi = false;
};
constexpr Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Interval open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Interval open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Interval closed_open(double lo, double hi) { return {lo, hi, false, true}; }
constexpr Interval positive() { return {0.0, kInf, true, true}; }
constexpr Interval non_negative() { return {0.0, kInf, false, true}; }

enum class KeyType { real, optional_real, integer, boolean, choice, text };

/// A key's value as the file holds it: a choice as its name; an unset optional as monostate.
using Value = std::variant<std::monostate, double, std::int64_t, bool, std::string>;

struct Key {
    std::string section, name;
    KeyType type = KeyType::real;
    Interval real_range;                     // real, optional_real
    std::int64_t int_lo = 0, int_hi = 0;     // integer
    std::vector<std::string> choices;        // choice: the enum's names
    std::string unit, doc;
    std::string range_doc;                   // shown instead of the generated range if set
    std::function<Value(const RunConfig&)> get;
    std::function<void(RunConfig&, const Value&)> set;

    std::string full_name() const { return section + "." + name; }
    // Documentation only: a range that depends on another key, e.g. "(φ_0, 1)".
    Key& shown_as(std::string range) {
        range_doc = std::move(range);
        return *this;
    }
};

/// Every key of a run config, in file order.
const std::vector<Key>& keys();

}  // namespace jamdem::schema
