// The periodic-array drag law (lib/analysis/stokes_drag.hpp).
#include "analysis/stokes_drag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace softpair::analysis;

// Zick & Homsy (1982), table 2, simple cubic (as transcribed in
// paper/literature_notes.md, section 3): the series must match to 0.1 % where
// the notes checked it (phi <= 0.125), and tend to Stokes as phi -> 0.
TEST(StokesDrag, SeriesMatchesZickHomsy) {
  EXPECT_DOUBLE_EQ(periodicDragFactor(0), 1.0);
  const double phi[] = {0.027, 0.064, 0.125}, K[] = {2.008, 2.810, 4.292};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(periodicDragFactor(phi[i]) / K[i], 1, 1e-3) << phi[i];
  EXPECT_THROW(periodicDragFactor(0.2), std::invalid_argument);
  EXPECT_THROW(periodicDragFactor(-0.01), std::invalid_argument);
}

TEST(StokesDrag, RadiusInvertsTheDragLaw) {
  const double pi = 3.141592653589793, nu = 1.0 / 6, L = 64, R = 8.4;
  const double K = periodicDragFactor(4 * pi * R * R * R / (3 * L * L * L));
  const double U = 1e-4, F = 6 * pi * nu * R * U * K;
  EXPECT_NEAR(hydrodynamicRadius(F, U, nu, L), R, 1e-10);
  EXPECT_THROW(hydrodynamicRadius(F, 0, nu, L), std::invalid_argument);
  EXPECT_THROW(hydrodynamicRadius(1e3 * F, U, nu, L), std::invalid_argument);  // would need phi > 0.125
}
