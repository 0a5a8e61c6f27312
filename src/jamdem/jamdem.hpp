#pragma once
/// The public API of the jamdem library in one include: packings and their files, the engine,
/// the analysis of static states and branches, and the run and sweep protocols
/// (docs/library.md). Installed with the library; find_package(jamdem) → jamdem::jamdem, or
/// pkg-config jamdem.
#include "jamdem/analysis/contacts.hpp"
#include "jamdem/analysis/furnas.hpp"
#include "jamdem/analysis/jamming.hpp"
#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/contact/contact_law.hpp"
#include "jamdem/contact/regime.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/dynamics/simulation.hpp"
#include "jamdem/io/analysis_report.hpp"
#include "jamdem/io/config.hpp"
#include "jamdem/io/lammps_data.hpp"
#include "jamdem/io/lammps_dump.hpp"
#include "jamdem/io/snapshot_writer.hpp"
#include "jamdem/io/text_file.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "jamdem/protocol/relaxation.hpp"
#include "jamdem/protocol/run.hpp"
#include "jamdem/protocol/static_state.hpp"
#include "jamdem/protocol/sweep.hpp"
#include "jamdem/state/box.hpp"
#include "jamdem/state/initial_packing.hpp"
#include "jamdem/state/particles.hpp"
#include "jamdem/state/snapshot.hpp"
#include "jamdem/version.hpp"
