// Forces and pressure as derivatives of the elastic energy.
#include <gtest/gtest.h>

#include <cmath>

#include "jamdem/dynamics/pair_kernel.hpp"
#include "jamdem/neighbor/hgrid.hpp"
#include "support/scenes.hpp"

namespace jamdem {
namespace {

template <class Law>
void expect_force_is_energy_derivative(const Law& law, double stiffness) {
    const PairCoefficients c{stiffness, 0.7};
    for (double overlap : {1e-7, 3e-6, 1e-5, 2e-4}) {
        const double h = 1e-4 * overlap;
        const double derivative = (law.energy(c, overlap + h) - law.energy(c, overlap - h)) / (2 * h);
        EXPECT_NEAR(law.force(c, overlap, 0.0) / derivative, 1.0, 1e-7) << "overlap " << overlap;
    }
}

TEST(Derivatives, LinearForceIsEnergyDerivative) {
    expect_force_is_energy_derivative(LinearSpringDashpot{}, 1e5);
}

TEST(Derivatives, HertzForceIsEnergyDerivative) { expect_force_is_energy_derivative(Hertz{}, 1e8); }

double elastic_energy(const ContactModel& model, const PeriodicBox& box, const Particles& p,
                      double skin) {
    HierarchicalGrid grid;
    PairList list;
    grid.build(p, box, skin, list);
    return measure_contacts(model, box, list, p).potential_energy;
}

class SystemDerivatives : public ::testing::TestWithParam<int> {
protected:
    ContactModel model() const {
        if (GetParam() == 0) return {LinearSpringDashpot{}, ContactTable(2, {1e5, 1.0})};
        return {Hertz{}, ContactTable(2, {1e8, 1.0})};
    }
};

TEST_P(SystemDerivatives, ForceOnEachParticleIsMinusEnergyGradient) {
    Snapshot s = test::random_system(300, 0.5, 0.5, 0.62, 13);
    const double skin = 1e-4;
    const ContactModel m = model();
    HierarchicalGrid grid;
    PairList list;
    grid.build(s.particles, s.box, skin, list);
    Particles with_forces = s.particles;
    compute_forces(m, s.box, list, with_forces);
    const double h = 1e-9;
    for (Index i = 0; i < 300; i += 37) {
        for (int axis = 0; axis < 3; ++axis) {
            Particles plus = s.particles, minus = s.particles;
            double* coordinate_plus = &plus.position[i].x + axis;
            double* coordinate_minus = &minus.position[i].x + axis;
            *coordinate_plus += h;
            *coordinate_minus -= h;
            const double gradient =
                (elastic_energy(m, s.box, plus, skin) - elastic_energy(m, s.box, minus, skin)) /
                (2 * h);
            const double force = (&with_forces.force[i].x)[axis];
            EXPECT_NEAR(force, -gradient, 1e-5 * (std::abs(force) + 1e-3))
                << "particle " << i << " axis " << axis;
        }
    }
}

TEST_P(SystemDerivatives, VirialPressureIsMinusEnergyVolumeDerivative) {
    Snapshot s = test::random_system(600, 0.3, 0.3, 0.62, 17);
    const double skin = 1e-4;
    const ContactModel m = model();
    HierarchicalGrid grid;
    PairList list;
    grid.build(s.particles, s.box, skin, list);
    const Particles& p = s.particles;
    const ForceTotals totals = measure_contacts(m, s.box, list, p);
    const double pressure = totals.virial / (3.0 * s.box.volume());
    ASSERT_GT(pressure, 0.0);

    const double eps = 1e-7;
    auto energy_at = [&](double factor) {
        PeriodicBox box = s.box;
        Particles q = s.particles;
        deform_affinely(box, q.position, factor);
        return std::pair{elastic_energy(m, box, q, skin), box.volume()};
    };
    const auto [e_plus, v_plus] = energy_at(1.0 + eps);
    const auto [e_minus, v_minus] = energy_at(1.0 - eps);
    EXPECT_NEAR(pressure / (-(e_plus - e_minus) / (v_plus - v_minus)), 1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Laws, SystemDerivatives, ::testing::Values(0, 1),
                         [](const auto& param_info) { return param_info.param == 0 ? "Linear" : "Hertz"; });

}  // namespace
}  // namespace jamdem
