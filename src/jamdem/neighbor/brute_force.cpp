#include "jamdem/neighbor/pair_list.hpp"

namespace jamdem {

PairList brute_force_pairs(const Particles& particles, const PeriodicBox& box, double skin) {
    PairList list;
    const auto n = static_cast<Index>(particles.size());
    list.offsets.assign(n + 1, 0);
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
            const Vec3 raw = particles.position[i] - particles.position[j];
            const Vec3 d = box.minimum_image(raw);
            const double reach = particles.radius[i] + particles.radius[j] + skin;
            if (norm2(d) < reach * reach) {
                list.neighbors.push_back(j);
                list.image.push_back(image_code(box, raw));
            }
        }
        list.offsets[i + 1] = static_cast<Index>(list.neighbors.size());
    }
    return list;
}

PairList periodic_image_pairs(const Particles& particles, const PeriodicBox& box, double skin) {
    const std::array<Vec3, 27> shift = image_shifts(box);
    PairList list;
    const auto n = static_cast<Index>(particles.size());
    list.offsets.assign(n + 1, 0);
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
            const Vec3 raw = particles.position[i] - particles.position[j];
            const double reach = particles.radius[i] + particles.radius[j] + skin;
            for (std::uint8_t code = 0; code < 27; ++code) {
                if (norm2(raw + shift[code]) < reach * reach) {
                    list.neighbors.push_back(j);
                    list.image.push_back(code);
                }
            }
        }
        list.offsets[i + 1] = static_cast<Index>(list.neighbors.size());
    }
    return list;
}

}  // namespace jamdem
