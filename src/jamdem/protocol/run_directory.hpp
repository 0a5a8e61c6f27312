#pragma once
/// RunDirectory: the RunStore of output.directory (docs/config.md lists its files). Opening it
/// creates it if needed and takes jamdem.lock; a directory holding summary.json, config.toml and
/// states.csv of this configuration is a finished run (read back, not recomputed); one holding
/// checkpoint.bin resumes from it; one holding only config.toml of this configuration, or only
/// what a run writes before its config, starts afresh; anything else is refused. Configurations
/// are compared by parsed values, thread counts and the directory left out.
#include <filesystem>
#include <optional>

#include "jamdem/config/run_config.hpp"
#include "jamdem/io/file_lock.hpp"
#include "jamdem/protocol/resolved_run.hpp"
#include "jamdem/protocol/run_store.hpp"

namespace jamdem {

class RunDirectory final : public RunStore {
public:
    /// `config` and `resolved` must outlive the directory.
    RunDirectory(const RunConfig& config, const ResolvedRun& resolved);

    SavedRun open() override;
    void save_start(const Snapshot& start) override;
    void save_snapshot(const StaticState& state, const Snapshot& snapshot,
                       const StateAnalysis& analysis, std::uint64_t step) override;
    void save_checkpoint(Simulation& sim, const ProtocolBlock& protocol,
                         const std::string& timeseries,
                         const std::vector<StaticState>& states, Simulation* kept) override;
    void save_summary(const RunSummary& summary, const std::vector<StaticState>& states) override;

    /// Fills `saved` (kind finished) and returns true when the directory holds the finished run
    /// of this configuration. Takes no lock: a finished run's files no longer change.
    bool read_finished_run(SavedRun& saved) const;
    /// Whether the directory holds config.toml of another configuration. Takes no lock.
    bool holds_other_run() const;

private:
    std::string path(const std::string& name) const;
    void read_checkpoint(SavedRun& saved) const;

    const RunConfig& config_;
    const ResolvedRun& resolved_;
    std::filesystem::path dir_;
    std::optional<FileLock> lock_;  // on dir_/jamdem.lock, from open() to the end
    // The last checkpoint this process wrote, for summary.json.
    std::uint64_t checkpoint_bytes_ = 0;
    double checkpoint_seconds_ = 0.0;
};

}  // namespace jamdem
