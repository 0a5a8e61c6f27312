#pragma once
/// TOML ↔ RunConfig. One table of keys (section, name, member, type, range, unit, meaning, in
/// config_schema.cpp) drives the parser (config.cpp), the printer and the documentation table
/// (config_writer.cpp) and the enum names.
/// Every key of the file must be known, and every value in range; errors are InputError with
/// one line naming the file, the key (as section.key) and the allowed range.
/// `overrides` are "section.key=value" strings (value in TOML syntax) applied over the file,
/// as the CLI's --set gives them.
#include <string>
#include <vector>

#include "jamdem/config/sweep_config.hpp"

namespace jamdem {

/// Reads and validates a config file; path "" gives the defaults (plus overrides).
RunConfig read_config(const std::string& path, const std::vector<std::string>& overrides = {});

/// Parses and validates TOML text; `origin` names it in errors.
RunConfig parse_config(const std::string& text, const std::string& origin,
                       const std::vector<std::string>& overrides = {});

/// Reads a sweep file: a [sweep] section (size_ratios and x_small as lists or
/// {from, to, step}; seeds as a list or a count; directory; furnas_phi_rcp) and the base run
/// config in the other sections. Overrides may address both ("sweep.directory=...").
SweepConfig read_sweep_config(const std::string& path,
                              const std::vector<std::string>& overrides = {});

/// Parses and validates a sweep file's TOML text; `origin` names it in errors.
SweepConfig parse_sweep_config(const std::string& text, const std::string& origin,
                               const std::vector<std::string>& overrides = {});

/// The fully resolved config as TOML, every key written out; parse_config(to_toml(c)) == c.
std::string to_toml(const RunConfig& config);

/// Every key as a Markdown table (key, default, range, unit, meaning): the table of
/// docs/config.md, printed by `jamdem config --list`.
std::string key_table_markdown();

}  // namespace jamdem
