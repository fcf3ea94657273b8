#pragma once

// The sizes and materials of a randomly inserted bed ([particles] size_distribution, radii, ...,
// materials, material_fractions; docs/case-file.md and docs/models.md, "Insertion"): plain data
// and the numbers derived from it (means, bounds), no drawing (workflow/BedComposition draws).

#include <cstddef>
#include <string>
#include <vector>

namespace tdem {

/// [particles] size_distribution: how the radii of inserted spheres are distributed.
enum class SizeDistributionKind {
    Mono,      ///< "mono": every sphere has particles.radius
    Discrete,  ///< "discrete": the radii `radii` in the shares `radius_fractions`
    Normal,    ///< "normal": a normal distribution of the radius, truncated to the bounds
    LogNormal, ///< "lognormal": a log-normal distribution of the radius, truncated to the bounds
};

/// [particles] fractions_by: what the shares of a discrete distribution count.
enum class FractionBasis {
    Volume, ///< "volume": the share of the solid volume (the mass share for one density)
    Number, ///< "number": the share of the spheres
};

/// The radius distribution of an inserted bed. Normal and log-normal are distributions of the
/// radius by number, given by the mean and standard deviation of the radius before truncation,
/// and truncated to [min_radius, max_radius] (a draw outside is drawn again).
struct SizeDistribution {
    SizeDistributionKind kind = SizeDistributionKind::Mono;
    std::vector<double> radii;     ///< discrete: the radii [m], ascending, > 0
    std::vector<double> fractions; ///< discrete: their shares [-], > 0, summing to 1
    FractionBasis fractions_by = FractionBasis::Volume;
    double mean_radius = 0.0; ///< normal, lognormal: mean radius before truncation [m], > 0
    double radius_std = 0.0;  ///< normal, lognormal: its standard deviation [m], > 0
    double min_radius = 0.0;  ///< normal, lognormal: the lower bound [m], > 0
    double max_radius = 0.0;  ///< normal, lognormal: the upper bound [m], > min_radius
};

/// The moments of a size distribution (of a sphere drawn from it, by number).
struct SizeMoments {
    double mean_radius = 0.0; ///< E[R] [m]
    double mean_volume = 0.0; ///< E[4/3 pi R^3] [m^3]
    double smallest = 0.0;    ///< the smallest radius that can be drawn [m]
    double largest = 0.0;     ///< the largest radius that can be drawn [m]
    double acceptance = 1.0;  ///< normal, lognormal: the share of draws inside the bounds [-]
};

/// The moments of `size`; `mono_radius` [m] is the radius of a "mono" distribution. Discrete:
/// exact sums; normal and log-normal: the truncated densities integrated by Simpson's rule on
/// 4096 intervals of R (normal) or ln R (log-normal) within 12 standard deviations of the centre
/// (relative error below 1e-10).
SizeMoments sizeMoments(const SizeDistribution& size, double mono_radius);

/// Discrete: the share of the spheres of each radius [-] (the shares by number, from volume
/// shares f_k: f_k / R_k^3 normalised).
std::vector<double> numberFractions(const SizeDistribution& size);

/// `count` split into whole numbers by `shares` (summing to 1) by the largest remainder: each
/// gets floor(count share), and the ones left go to the largest remainders (ties: the first).
std::vector<std::size_t> splitCount(std::size_t count, const std::vector<double>& shares);

/// The parameters (mu, sigma) of ln R for a log-normal radius of mean `mean` and standard
/// deviation `std` [m]: sigma^2 = ln(1 + std^2 / mean^2), mu = ln mean - sigma^2 / 2.
struct LogNormalParameters {
    double mu = 0.0;
    double sigma = 0.0;
};
LogNormalParameters logNormalParameters(double mean, double std) noexcept;

/// The mixture of materials of an inserted bed: names of the case's sphere materials with their
/// shares of the spheres (by number; as sizes are drawn independently of materials, also their
/// expected shares of the volume). Empty: every sphere has [material].
struct MaterialMixture {
    std::vector<std::string> names;
    std::vector<double> fractions; ///< summing to 1
};

} // namespace tdem
