#pragma once

#include <omp.h>

namespace tdem::test {

/// Runs its scope on one OpenMP thread. Tests of small systems spend their time in serial
/// checks and in many tiny parallel regions; on a loaded machine idle OpenMP workers spin-wait
/// and each region's barrier waits for a descheduled thread (5-15x slower here). Results do not
/// depend on the thread count (DeterminismTest checks that), so this only saves time.
class SingleThreadScope {
public:
    SingleThreadScope() : m_threads(omp_get_max_threads()) { omp_set_num_threads(1); }
    ~SingleThreadScope() { omp_set_num_threads(m_threads); }
    SingleThreadScope(const SingleThreadScope&) = delete;
    SingleThreadScope& operator=(const SingleThreadScope&) = delete;

private:
    int m_threads;
};

} // namespace tdem::test
