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

}  // namespace jamdem
