#include <fmt/core.h>

#include <cmath>

#include "commands.hpp"
#include "jamdem/analysis/furnas.hpp"
#include "jamdem/core/error.hpp"

namespace jamdem::cli {

namespace {

struct FurnasOptions {
    double phi_rcp = 0.64;
    double step = 0.05;
};

void print_row(double x_small, double phi_rcp, const char* note) {
    const std::string large =
        x_small < 1.0 ? fmt::format("{:.4f}", furnas_large_branch(x_small, phi_rcp)) : "-";
    fmt::print("{:8.4f}  {:>8}  {:8.4f}  {:8.4f}{}\n", x_small, large,
               furnas_mixed_branch(x_small, phi_rcp), furnas_phi_j(x_small, phi_rcp), note);
}

void run_furnas(const FurnasOptions& o) {
    if (!(o.phi_rcp > 0.0 && o.phi_rcp < 1.0)) {
        throw InputError(fmt::format("--phi-rcp = {} is outside the allowed range (0, 1)",
                                     o.phi_rcp));
    }
    if (!(o.step >= 1e-4 && o.step <= 1.0)) {
        throw InputError(fmt::format("--step = {} is outside the allowed range [1e-4, 1]", o.step));
    }
    const double crossing = furnas_crossing(o.phi_rcp);
    fmt::print("Furnas model, delta -> 0 (Petit et al. 2020, Eq. 1), phi_RCP = {}\n", o.phi_rcp);
    fmt::print("branches cross at X_S* = (1 - phi_RCP)/(2 - phi_RCP) = {:.4f}, "
               "phi = phi_RCP (2 - phi_RCP) = {:.4f}\n",
               crossing, furnas_peak(o.phi_rcp));
    fmt::print("{:>8}  {:>8}  {:>8}  {:>8}\n", "X_S", "large", "mixed", "phi_J");
    const auto rows = static_cast<int>(std::floor(1.0 / o.step + 1e-9));
    bool crossing_printed = false;
    for (int k = 0; k <= rows; ++k) {
        const double x = k * o.step;
        if (!crossing_printed && crossing <= x) {
            if (std::abs(crossing - x) > 1e-12) print_row(crossing, o.phi_rcp, "  crossing");
            crossing_printed = true;
        }
        print_row(x, o.phi_rcp, std::abs(crossing - x) <= 1e-12 ? "  crossing" : "");
    }
    if (std::abs(rows * o.step - 1.0) > 1e-9) print_row(1.0, o.phi_rcp, "");
}

}  // namespace

void add_furnas(CLI::App& app) {
    auto options = std::make_shared<FurnasOptions>();
    CLI::App* command = app.add_subcommand(
        "furnas", "the Furnas model (delta -> 0): both branches and phi_J against X_S");
    command->add_option("--phi-rcp", options->phi_rcp, "random close packing of one species, in (0, 1)")
        ->capture_default_str();
    command->add_option("--step", options->step, "X_S step of the table, in [1e-4, 1]")
        ->capture_default_str();
    command->callback([options] { run_furnas(*options); });
}

}  // namespace jamdem::cli
