#include "jamdem/analysis/contacts.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "jamdem/core/error.hpp"
#include "jamdem/neighbor/hgrid.hpp"

namespace jamdem {

namespace {
constexpr double kGridCellsWorthABruteForce = 1 << 20;
}  // namespace

PairList contact_candidates(const Snapshot& snapshot, double threshold) {
    const Particles& p = snapshot.particles;
    const double skin = std::max(0.0, -threshold);
    const double r_max = p.size() == 0 ? 0.0 : *std::max_element(p.radius.begin(), p.radius.end());
    const double reach = 2.0 * r_max + skin;
    const Vec3& len = snapshot.box.lengths();
    const double side = std::min({len.x, len.y, len.z});
    if (side > 2.0 * reach) {
        // A few spheres in a vast box: all pairs cost less than the grid's cells.
        const double r_min =
            p.size() == 0 ? r_max : *std::min_element(p.radius.begin(), p.radius.end());
        const double cell = 2.0 * r_min + skin;  // > 0: radii are
        const double cells = std::max(1.0, len.x / cell) * std::max(1.0, len.y / cell) *
                             std::max(1.0, len.z / cell);
        const double n = static_cast<double>(p.size());
        if (cells > kGridCellsWorthABruteForce && n * n < cells) {
            return brute_force_pairs(p, snapshot.box, skin);
        }
        PairList list;
        HierarchicalGrid grid;
        grid.build(p, snapshot.box, skin, list);
        return list;
    }
    if (side < reach) {
        throw InputError(fmt::format(
            "box side {:.4g} m is below the largest diameter {:.4g} m{}: a sphere would reach "
            "its own periodic image; not a packing",
            side, 2.0 * r_max, skin > 0.0 ? fmt::format(" plus {:.4g} m (-threshold)", skin) : ""));
    }
    return periodic_image_pairs(p, snapshot.box, skin);
}

ContactNetwork find_contacts(const Snapshot& snapshot, const PairList& candidates,
                             double threshold) {
    const Particles& p = snapshot.particles;
    const std::array<Vec3, 27> shift = image_shifts(snapshot.box);
    ContactNetwork out;
    out.degree.assign(p.size(), 0);
    for (Index i = 0; i + 1 < candidates.offsets.size(); ++i) {
        for (Index k = candidates.offsets[i]; k < candidates.offsets[i + 1]; ++k) {
            const Index j = candidates.neighbors[k];
            const double r = norm(p.position[i] - p.position[j] + shift[candidates.image[k]]);
            if (r == 0.0) {
                throw InputError(fmt::format(
                    "atoms {} and {} are at the same position ({:.17g}, {:.17g}, {:.17g}): the "
                    "contact normal is undefined; not a packing",
                    p.tag[i] + 1, p.tag[j] + 1, p.position[i].x, p.position[i].y,
                    p.position[i].z));
            }
            if (p.radius[i] + p.radius[j] - r <= threshold) continue;
            out.pairs.emplace_back(std::min(i, j), std::max(i, j));
            ++out.degree[i];
            ++out.degree[j];
        }
    }
    std::sort(out.pairs.begin(), out.pairs.end());
    return out;
}

ContactNetwork find_contacts(const Snapshot& snapshot, double threshold) {
    return find_contacts(snapshot, contact_candidates(snapshot, threshold), threshold);
}

int species_count(const Particles& particles) {
    int count = 0;
    for (Species s : particles.species) count = std::max(count, static_cast<int>(s) + 1);
    return count;
}

double SpeciesContacts::z(int n, int m) const {
    const std::size_t members = particles[static_cast<std::size_t>(n)];
    return members == 0 ? 0.0 : static_cast<double>(c(n, m)) / static_cast<double>(members);
}

double SpeciesContacts::z_total() const {
    std::size_t ends = 0, total = 0;
    for (std::size_t c_nm : contact_ends) ends += c_nm;
    for (std::size_t n_n : particles) total += n_n;
    return total == 0 ? 0.0 : static_cast<double>(ends) / static_cast<double>(total);
}

double SpeciesContacts::z_mix() const {
    std::size_t ends = 0, total = 0;
    for (int n = 0; n < count; ++n) {
        for (int m = 0; m < count; ++m) ends += n == m ? 0 : c(n, m);
    }
    for (std::size_t n_n : particles) total += n_n;
    return total == 0 ? 0.0 : static_cast<double>(ends) / static_cast<double>(total);
}

SpeciesContacts count_by_species(const Particles& particles, const ContactNetwork& network,
                                 const std::vector<std::uint8_t>* included) {
    SpeciesContacts out;
    out.count = species_count(particles);
    const auto count = static_cast<std::size_t>(out.count);
    out.particles.assign(count, 0);
    out.contact_ends.assign(count * count, 0);
    auto counted = [&](Index i) { return included == nullptr || (*included)[i] != 0; };
    for (Index i = 0; i < particles.size(); ++i) {
        if (counted(i)) ++out.particles[particles.species[i]];
    }
    // Each contact adds one end to each of its particles' rows: C_nm = C_mn by construction,
    // and N_n Z_nm = N_m Z_mn is then a check of the bookkeeping, not an assumption.
    for (const auto& [i, j] : network.pairs) {
        if (!counted(i) || !counted(j)) continue;
        const std::size_t si = particles.species[i], sj = particles.species[j];
        ++out.contact_ends[si * count + sj];
        ++out.contact_ends[sj * count + si];
    }
    return out;
}

ForceNetwork remove_rattlers(const ContactNetwork& network, int min_contacts) {
    const std::size_t n = network.degree.size();
    // Adjacency in compressed rows, both directions.
    std::vector<Index> start(n + 1, 0);
    for (const auto& [i, j] : network.pairs) {
        ++start[i + 1];
        ++start[j + 1];
    }
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<Index> adjacent(start[n]);
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (const auto& [i, j] : network.pairs) {
        adjacent[fill[i]++] = j;
        adjacent[fill[j]++] = i;
    }

    ForceNetwork out;
    out.in_network.assign(n, 1);
    out.degree = network.degree;
    const auto below = [&](Index i) { return static_cast<int>(out.degree[i]) < min_contacts; };
    std::vector<Index> queue;
    for (Index i = 0; i < n; ++i) {
        if (below(i)) {
            out.in_network[i] = 0;
            queue.push_back(i);
        }
    }
    // A removed particle takes its contacts with it; a neighbour falling below the limit joins
    // the queue. The result (the k-core) does not depend on the order of removal.
    while (!queue.empty()) {
        const Index i = queue.back();
        queue.pop_back();
        for (Index k = start[i]; k < start[i + 1]; ++k) {
            const Index j = adjacent[k];
            if (!out.in_network[j]) continue;
            --out.degree[j];
            if (below(j)) {
                out.in_network[j] = 0;
                queue.push_back(j);
            }
        }
    }
    for (Index i = 0; i < n; ++i) {
        if (out.in_network[i]) {
            ++out.size;
            out.contacts += out.degree[i];
        } else {
            out.degree[i] = 0;
        }
    }
    out.contacts /= 2;
    return out;
}

}  // namespace jamdem
