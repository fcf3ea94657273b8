#include "tdem/workflow/BedShare.hpp"

#include "tdem/io/ParticleFile.hpp"
#include "tdem/workflow/BedView.hpp"

namespace tdem {

Particles readBedShare(const std::filesystem::path& file, const Communicator& comm) {
    if (comm.size() == 1) {
        return readParticleFile(file).particles;
    }
    Particles share;
    // A row only one rank parses may be the bad one: its error goes to every rank.
    onEveryRank(comm, [&] {
        share = readParticleCsvRows(file, static_cast<std::size_t>(comm.rank()),
                                    static_cast<std::size_t>(comm.size()))
                    .particles;
    });
    return share;
}

} // namespace tdem
