#include <gtest/gtest.h>

#include <limits>

#include "jamdem/core/flush_denormals.hpp"

namespace jamdem {
namespace {

double halved(double x) {
    volatile double v = x;  // keeps the arithmetic at run time, in the current mode
    return v * 0.5;
}

TEST(FlushDenormals, FlushesInsideTheScopeAndRestoresTheCallersMode) {
    const double smallest_normal = std::numeric_limits<double>::min();
    const double subnormal = halved(smallest_normal);
    ASSERT_GT(subnormal, 0.0);  // the test runs with gradual underflow
    {
        const ScopedFlushDenormals flush;
        EXPECT_EQ(halved(smallest_normal) == 0.0, ScopedFlushDenormals::kFlushes);
        EXPECT_EQ(halved(subnormal * 4.0) == 0.0, ScopedFlushDenormals::kFlushes);  // DAZ
        EXPECT_EQ(halved(4.0), 2.0);
    }
    EXPECT_EQ(halved(smallest_normal), subnormal);
}

}  // namespace
}  // namespace jamdem
