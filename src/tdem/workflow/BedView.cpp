#include "tdem/workflow/BedView.hpp"

#include "tdem/core/Error.hpp"
#include "tdem/parallel/Distribute.hpp"
#include "tdem/parallel/ParticlePacking.hpp"
#include "tdem/solver/HeatBalance.hpp"

#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <utility>
#include <vector>

namespace tdem {

const DemSolver& BedView::whole() {
    if (m_run == nullptr) {
        return *m_solver;
    }
    m_gathered.reset(); // the previous copy first: one bed's worth of memory at a time
    m_gathered = std::make_unique<GatheredBed>(*m_run, GatherTo::root);
    return m_gathered->solver();
}

Particles BedView::heatShare() const {
    if (m_run == nullptr) {
        Particles copy = m_solver->particles();
        copy.resize(copy.localCount());
        return copy;
    }
    return ownParticles();
}

Particles BedView::ownParticles() const {
    Particles mine = m_solver->particles();
    mine.resize(mine.localCount()); // the ghosts dropped
    sortById(mine);                 // a serial bed is renumbered along a Morton curve as it runs
    return mine;
}

double BedView::storedHeat() const {
    if (m_run == nullptr) {
        return tdem::storedHeat(m_solver->particles());
    }
    Particles whole = allParticlesById(m_run->particles(), m_comm);
    whole.setDerived(m_run->solver().materials()); // the capacities' specific heats
    return tdem::storedHeat(whole);
}

double BedView::meanKineticEnergy() const {
    if (m_run == nullptr) {
        const Particles& p = m_solver->particles();
        return p.kineticEnergy() / static_cast<double>(std::max<std::size_t>(p.localCount(), 1));
    }
    // Each particle's energy with its id (16 bytes, not the particle's every field) to rank 0.
    const Particles& p = m_run->particles();
    Bytes mine;
    for (std::size_t i = 0; i < p.localCount(); ++i) {
        appendBytes<std::uint64_t>(mine, p.id[i]);
        appendBytes<double>(mine, p.kineticEnergyOf(i));
    }
    Bytes mean(sizeof(double));
    if (m_comm.rank() == 0) {
        std::vector<std::pair<std::uint64_t, double>> energies;
        for (const Bytes& part : m_comm.gatherToRoot(mine)) {
            for (std::size_t at = 0; at < part.size();) {
                const auto id = readBytes<std::uint64_t>(part, at);
                energies.emplace_back(id, readBytes<double>(part, at));
            }
        }
        std::sort(energies.begin(), energies.end());
        double energy = 0.0;
        for (const auto& [id, e] : energies) {
            energy += e;
        }
        const double value =
            energy / static_cast<double>(std::max<std::size_t>(energies.size(), 1));
        std::memcpy(mean.data(), &value, sizeof(value));
    } else {
        m_comm.gatherToRoot(mine);
    }
    mean = m_comm.broadcast(std::move(mean));
    double value = 0.0;
    std::memcpy(&value, mean.data(), sizeof(value));
    return value;
}

namespace {

/// Throws `message` (empty on ranks that succeeded) on every rank as the first non-empty one.
void agreeOn(const Communicator& comm, const std::string& message) {
    for (const Bytes& part : comm.allGatherBytes(bytesOf(message))) {
        if (!part.empty()) {
            throw Error(textOf(part));
        }
    }
}

} // namespace

void BedView::onWriter(const std::function<void()>& write) const {
    if (m_run == nullptr) {
        write(); // a serial run's errors as they always were
        return;
    }
    onFirstRank(m_comm, write);
}

void BedView::together(const std::function<void()>& check) const {
    if (m_run == nullptr) {
        check();
        return;
    }
    onEveryRank(m_comm, check);
}

void onFirstRank(const Communicator& comm, const std::function<void()>& write) {
    if (comm.size() == 1) {
        write();
        return;
    }
    std::string message;
    if (comm.rank() == 0) {
        try {
            write();
        } catch (const Error& e) {
            message = e.what();
        } catch (const std::filesystem::filesystem_error& e) {
            message = e.what();
        }
    }
    agreeOn(comm, message);
}

void onEveryRank(const Communicator& comm, const std::function<void()>& check) {
    if (comm.size() == 1) {
        check();
        return;
    }
    std::string message;
    try {
        check();
    } catch (const Error& e) {
        message = e.what();
    }
    agreeOn(comm, message);
}

} // namespace tdem
