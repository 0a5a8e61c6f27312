#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "jamdem/analysis/state_analysis.hpp"
#include "jamdem/core/error.hpp"
#include "jamdem/io/lammps_dump.hpp"
#include "jamdem/io/snapshot_writer.hpp"
#include "jamdem/protocol/bidisperse.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

const std::string kData = JAMDEM_TEST_DATA_DIR;

// Values LAMMPS printed for the last frame of lammps_frames.dump.gz (the CHECK line and the
// last thermo line of make_lammps_dump.lmp): virial and total pressure [Pa], contacts (compute
// contact/atom summed / 2), kinetic energy [J].
constexpr double kLammpsVirialPressure = 410085.136982;
constexpr double kLammpsPressure = 410086.25;
constexpr std::size_t kLammpsContacts = 947;
constexpr double kLammpsKineticEnergy = 4.33492939736e-06;

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

// Expects read_lammps_dump(path) to throw an InputError naming path:line and containing `what`.
void expect_error(const std::string& name, const std::string& text, int line,
                  const std::string& what) {
    const std::string path = write_temp(name, text);
    try {
        read_lammps_dump(path);
        FAIL() << name << " must not load";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path + ":" + std::to_string(line) + ":"), std::string::npos)
            << message;
        EXPECT_NE(message.find(what), std::string::npos) << message;
    }
}

const std::string kHeader =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n"
    "0 1\n0 1\n0 1\n";

TEST(LammpsDump, ReadsEveryFrameOfADumpWrittenByLammps) {
    const auto frames = read_lammps_dump(kData + "/lammps_frames.dump.gz");
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].timestep, 60000);
    EXPECT_EQ(frames[1].timestep, 62000);
    const Snapshot& s = frames[1].snapshot;
    ASSERT_EQ(s.particles.size(), 300u);
    EXPECT_DOUBLE_EQ(s.box.lengths().x, 1.5904222475109760e-02 - 2.1557485102436397e-03);
    std::size_t large = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        EXPECT_EQ(s.particles.tag[i], i);  // dump_modify sort id
        const bool is_large = s.particles.species[i] == 0;
        large += is_large;
        EXPECT_DOUBLE_EQ(s.particles.radius[i], is_large ? 1.5e-3 : 0.75e-3);
        const Vec3& r = s.particles.position[i];
        EXPECT_TRUE(r.x >= 0 && r.x < s.box.lengths().x && r.y >= 0 && r.z >= 0);
    }
    EXPECT_EQ(large, 100u);
    ASSERT_EQ(frames[1].extra_names, std::vector<std::string>{"c_cont"});
}

TEST(LammpsDump, ContactsAndPressureAgreeWithLammps) {
    const auto frames = read_lammps_dump(kData + "/lammps_frames.dump.gz");
    const ContactModel model = make_contact_model(Material{}, {1.0, 1.0});
    for (const DumpFrame& f : frames) {
        // Per particle: jamdem's contacts = LAMMPS's compute contact/atom.
        const ContactNetwork network = find_contacts(f.snapshot);
        const std::vector<double>& lammps = f.extra[0];
        for (std::size_t i = 0; i < network.degree.size(); ++i) {
            EXPECT_EQ(network.degree[i], lammps[i]) << "particle id " << i + 1;
        }
    }
    const StateAnalysis state = analyze_state(frames[1].snapshot, model);
    EXPECT_EQ(state.contacts, kLammpsContacts);
    // LAMMPS evaluates the dashpot with the half-step velocities of velocity Verlet and dumps
    // the full-step ones, which moves the virial by ~3e-8 of its value here.
    EXPECT_NEAR(state.virial_pressure, kLammpsVirialPressure, 1e-6 * kLammpsVirialPressure);
    EXPECT_NEAR(state.pressure, kLammpsPressure, 1e-6 * kLammpsPressure);
    EXPECT_NEAR(state.kinetic_energy, kLammpsKineticEnergy, 1e-9 * kLammpsKineticEnergy);
    EXPECT_NEAR(state.phi, 0.68, 1e-9);
}

TEST(LammpsDump, ScaledReorderedColumnsGiveTheSameState) {
    const auto frames = read_lammps_dump(kData + "/lammps_frames.dump.gz");
    const auto scaled = read_lammps_dump(kData + "/lammps_scaled.dump");
    ASSERT_EQ(scaled.size(), 1u);
    const Snapshot& a = frames[1].snapshot;
    const Snapshot& b = scaled[0].snapshot;
    ASSERT_EQ(b.particles.size(), a.particles.size());
    std::map<Index, std::size_t> slot;  // tag → index in b (write_dump does not sort)
    for (std::size_t i = 0; i < b.particles.size(); ++i) slot[b.particles.tag[i]] = i;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        const std::size_t j = slot.at(a.particles.tag[i]);
        EXPECT_EQ(b.particles.species[j], a.particles.species[i]);
        EXPECT_DOUBLE_EQ(b.particles.radius[j], a.particles.radius[i]);
        const Vec3 d = b.box.minimum_image(b.particles.position[j] - a.particles.position[i]);
        EXPECT_LT(norm(d), 1e-15) << "id " << a.particles.tag[i] + 1;
    }
    auto by_tag = [](const Snapshot& s) {
        std::vector<std::pair<Index, Index>> pairs;
        for (const auto& [i, j] : find_contacts(s).pairs) {
            pairs.emplace_back(std::min(s.particles.tag[i], s.particles.tag[j]),
                               std::max(s.particles.tag[i], s.particles.tag[j]));
        }
        std::sort(pairs.begin(), pairs.end());
        return pairs;
    };
    EXPECT_EQ(by_tag(a), by_tag(b));
}

TEST(LammpsDump, AcceptsDiameterUnwrappedPositionsAndUnknownItems) {
    const std::string path = write_temp(
        "variants.dump",
        "ITEM: UNITS\nsi\nITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\n"
        "ITEM: BOX BOUNDS pp pp pp\n-1 1\n-1 1\n-1 1\n"
        "ITEM: ATOMS type diameter xu yu zu id vx vy vz\n"
        "2 0.2 1.5 0 -1.25 2 1 2 3\n1 0.4 0 0 0 1 0 0 0\n");
    const auto frames = read_lammps_dump(path, {1000.0});
    ASSERT_EQ(frames.size(), 1u);
    const Particles& p = frames[0].snapshot.particles;
    EXPECT_EQ(frames[0].timestep, 7);
    EXPECT_EQ(p.tag[0], 1u);
    EXPECT_EQ(p.species[0], 1);
    EXPECT_DOUBLE_EQ(p.radius[0], 0.1);
    EXPECT_DOUBLE_EQ(p.position[0].x, 0.5);  // 1.5 − (−1), wrapped by L = 2
    EXPECT_DOUBLE_EQ(p.position[0].y, 1.0);
    EXPECT_DOUBLE_EQ(p.position[0].z, 1.75);
    EXPECT_EQ(p.velocity[0], (Vec3{1, 2, 3}));
    EXPECT_NEAR(1.0 / p.inv_mass[0], 1000.0 * Particles::sphere_volume(0.1), 1e-15);
    EXPECT_TRUE(frames[0].extra_names.empty());
}

TEST(LammpsDump, MalformedOrTruncatedFilesNameFileAndLine) {
    const std::string atoms = "ITEM: ATOMS id type x y z radius\n";
    expect_error("truncated.dump", kHeader + atoms + "1 1 0.1 0.1 0.1 0.05\n", 10,
                 "file ends after 1 of 3 atoms of the frame at line 1");
    expect_error("bad_number.dump", kHeader + atoms + "1 1 0.1 abc 0.1 0.05\n", 10,
                 "column 'y': 'abc' is not a finite number");
    expect_error("short_line.dump", kHeader + atoms + "1 1 0.1 0.1 0.05\n", 10,
                 "expected 6 columns, found 5");
    expect_error("no_radius.dump", kHeader + "ITEM: ATOMS id type x y z\n", 9,
                 "ATOMS needs columns id, type, radius");
    expect_error("repeated_id.dump",
                 kHeader + atoms + "1 1 0.1 0.1 0.1 0.05\n1 1 0.5 0.5 0.5 0.05\n", 11,
                 "atom id 1 is not a positive integer or repeated");
    expect_error("bad_type.dump", kHeader + atoms + "1 0 0.1 0.1 0.1 0.05\n", 10,
                 "type 0 is not an integer in [1, 255]");
    expect_error("walls.dump",
                 "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp ff\n", 5,
                 "boundary 'ff' is not periodic");
    expect_error("triclinic.dump",
                 "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS xy xz yz pp pp "
                 "pp\n",
                 5, "triclinic boxes are not supported");
    expect_error("empty_box.dump",
                 "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 1\n"
                 "2 1\n",
                 7, "expected box bounds 'lo hi' with hi > lo");
    expect_error("next_frame_cut.dump",
                 kHeader + atoms + "1 1 0.1 0.1 0.1 0.05\n2 1 0.3 0.1 0.1 0.05\n"
                                   "3 1 0.6 0.1 0.1 0.05\nITEM: TIMESTEP\n10\n",
                 14, "file ends before 'ITEM: NUMBER OF ATOMS'");
    expect_error("interrupted.dump", kHeader + atoms + "1 1 0.1 0.1 0.1 0.05\nITEM: TIMESTEP\n",
                 11, "'ITEM:' after 1 of 3 atoms");
    expect_error("not_a_dump.dump", "hello\n", 1, "expected an 'ITEM:' line, found 'hello'");
    expect_error("empty.dump", "", 0, "no 'ITEM: TIMESTEP' frame");
    EXPECT_THROW(read_lammps_dump(kData + "/no_such_file.dump"), InputError);
}

}  // namespace
}  // namespace jamdem

namespace jamdem {
namespace {

// jamdem's own snapshot dumps (17 digits, tag order) read back bit for bit, with the state's
// velocities, and its contact counts and rattler flags as the extra columns.
TEST(LammpsDump, JamdemSnapshotsRoundTripExactly) {
    Snapshot s = test::random_system(400, 0.4, 0.3, 0.6, 23);
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        s.particles.velocity[i] = {1e-3 * double(i), -2e-3, 3e-3 / double(i + 1)};
    }
    const StateAnalysis a = analyze_state(s, make_contact_model({}, {1.0, 1.0}));
    ASSERT_GT(a.contacts, 0u);
    ASSERT_GT(a.rattlers, 0u);
    const std::string path = (std::filesystem::temp_directory_path() / "jamdem_roundtrip.dump").string();
    {
        std::ofstream out(path);
        out << lammps_dump_text(s, a, 1234);
    }
    const auto frames = read_lammps_dump(path, {});
    ASSERT_EQ(frames.size(), 1u);
    const DumpFrame& f = frames[0];
    const Snapshot& back = f.snapshot;
    ASSERT_EQ(back.particles.size(), s.particles.size());
    EXPECT_EQ(back.box.lengths(), s.box.lengths());
    ASSERT_EQ(f.extra_names, (std::vector<std::string>{"contacts", "rattler"}));
    std::size_t rattlers = 0, ends = 0;
    for (std::size_t k = 0; k < back.particles.size(); ++k) {
        const Index tag = back.particles.tag[k];
        EXPECT_EQ(back.particles.position[k], s.box.wrap(s.particles.position[tag]));
        EXPECT_EQ(back.particles.velocity[k], s.particles.velocity[tag]);
        EXPECT_EQ(back.particles.radius[k], s.particles.radius[tag]);
        EXPECT_EQ(back.particles.species[k], s.particles.species[tag]);
        EXPECT_EQ(f.extra[0][k], a.contact_network.degree[tag]);
        EXPECT_EQ(f.extra[1][k], a.rattler[tag]);
        rattlers += static_cast<std::size_t>(f.extra[1][k]);
        ends += static_cast<std::size_t>(f.extra[0][k]);
    }
    EXPECT_EQ(rattlers, a.rattlers);
    EXPECT_EQ(ends, 2 * a.contacts);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace jamdem
