#pragma once

#include "tdem/core/Particles.hpp"
#include "tdem/parallel/Communicator.hpp"

#include <filesystem>

namespace tdem {

/// This rank's share of a bed file a run wrote (a compress stage's state.csv), for the static
/// heat stage (SavedBed, heatBed): on one rank the whole file (readParticleFile, as a serial run
/// has always read it); on several, part `rank` of `size` (readParticleCsvRows), read one line at
/// a time, so that no rank holds the whole file or bed. A bad file is the same tdem::Error on
/// every rank. Collective.
Particles readBedShare(const std::filesystem::path& file, const Communicator& comm);

} // namespace tdem
