#include <gtest/gtest.h>
#include "sph/lucy_kernel.hpp"
TEST(Smoke, Builds) { EXPECT_GT(capsim::LucyKernel(1.0).value(0.0), 0.0); }
