// Coupled mode: heat advanced every n mechanical steps from the moving bed's contacts.

#include "tdem/workflow/CoupledHeat.hpp"

#include "tdem/io/CaseFile.hpp"
#include "tdem/solver/DemSolver.hpp"
#include "tdem/solver/HeatBalance.hpp"

#include <gtest/gtest.h>

namespace tdem {
namespace {

TEST(CoupledHeat, ColumnBetweenFloorAndPlateHeatsUpAndItsBooksClose) {
    // Three spheres stacked between the floor (500 K) and a plate (400 K) pressing down a little,
    // starting at 300 K: contacts exist from the first step, the bed jiggles as it settles.
    const CaseConfig config = parseCaseString(R"([material]
youngs_modulus = 5.0e8
[container]
radius = 0.01
height = 0.1
[particles]
count = 3
[heat]
coupled = true
every_n_steps = 5
bottom_temperature = 500.0
top_temperature = 400.0
initial_temperature = 300.0
)");
    const double r = 0.002;
    Particles particles;
    for (int k = 0; k < 3; ++k) {
        particles.add({0.0, 0.0, r * (1.0 + 2.0 * k) - 1e-6 * k}, r, 0, 300.0);
    }
    Walls walls = cylinderContainer(0.01, 6.0 * r - 3e-6, 1);
    DemSolver solver(particles, walls, {config.material, config.material},
                     DemSettings{{0, 0, -9.81}, 0.2 * rayleighTime(config.material, r), 0.0});
    CoupledHeat heat(config, solver);
    solver.setAfterStep([&] { heat.afterStep(); });
    const double stored_start = storedHeat(particles);
    solver.run(20000);

    // Heat flows in from both walls (the bed is colder than both), so every sphere warms, the
    // bottom one most; nothing leaves the range set by the walls and the start.
    EXPECT_GT(particles.temperature[0], particles.temperature[2]);
    for (const double t : particles.temperature) {
        EXPECT_GT(t, 300.0);
        EXPECT_LT(t, 500.0);
    }
    const double stored = storedHeat(particles) - stored_start;
    EXPECT_GT(stored, 0.0);
    // The books: heat in through the walls equals the heat stored, to round-off (1e-12 of the
    // heat moved, times a few thousand steps).
    EXPECT_NEAR(stored / heat.balance().wallHeatIn(), 1.0, 1e-10);
}

} // namespace
} // namespace tdem
