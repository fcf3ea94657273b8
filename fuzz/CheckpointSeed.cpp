// Writes the checkpoint target's seed: a valid checkpoint of a tiny bed, a few steps into a run
// so that every section has content (pairs and wall contacts in the neighbour list, with
// tangential history). scripts/fuzz writes one before every run, so the seed always has the
// current format version; corpus/checkpoint/ keeps a copy. Usage: tdem_fuzz_checkpoint_seed FILE
#include "tdem/core/Error.hpp"
#include "tdem/io/Checkpoint.hpp"
#include "tdem/solver/DemSolver.hpp"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FILE\n", argv[0]);
        return 2;
    }
    constexpr double radius = 1e-3;
    // A row of five spheres on the floor, each pressed into the next, sliding sideways under a
    // plate that touches the middle one.
    tdem::Particles particles;
    for (int k = 0; k < 5; ++k) {
        const std::size_t i = particles.add({1.9 * radius * (k - 2), 0.0, 0.99 * radius}, radius);
        particles.velocity[i] = {0.01, 0.02 * k, 0.0};
    }
    tdem::Walls walls = tdem::cylinderContainer(6 * radius, 1.99 * radius);
    tdem::Material material;
    material.youngs_modulus = 1e7;
    tdem::DemSettings settings;
    settings.dt = 0.1 * tdem::rayleighTime(material, radius);
    tdem::DemSolver solver(particles, walls, {material}, settings);
    solver.run(5);
    try {
        tdem::writeCheckpoint(argv[1], {"settle", {{"start_time", 0.0}}, "[particles]\n", ""},
                              solver);
    } catch (const tdem::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
