#include "tdem/workflow/Reproduce.hpp"

#include "tdem/analysis/PowerLawFit.hpp"
#include "tdem/core/Error.hpp"
#include "tdem/io/AtomicFile.hpp"
#include "tdem/io/CaseFile.hpp"
#include "tdem/io/Csv.hpp"
#include "tdem/io/Json.hpp"
#include "tdem/thermal/laws/BatchelorOBrien.hpp"
#include "tdem/thermal/laws/KianiJalali.hpp"
#include "tdem/workflow/BedShare.hpp"
#include "tdem/workflow/BedView.hpp"
#include "tdem/workflow/DataFiles.hpp"
#include "tdem/workflow/HeatStage.hpp"
#include "tdem/workflow/Plots.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/core.h>
#include <numbers>

namespace tdem {
namespace {

namespace fs = std::filesystem;

constexpr double kPaperModulus = 5.0e10;

struct BedResult {
    double pressure = 0.0;  ///< plate pressure at the save [Pa]
    double paper_bar = 0.0; ///< the paper's pressure with the same p/E* [bar]
    double plate_z = 0.0;
    double height_decrease = 0.0;
    double solid_fraction = 0.0;
    double coordination = 0.0;
    std::string label;
    double gamma[2] = {NAN, NAN};
    double tau[2] = {NAN, NAN};
    double kappa_eff = NAN;
    double kappa_affine = NAN; ///< the affine estimate (docs/models.md)
    double tau_tail_fraction[2] = {NAN, NAN};
    double heat_duration[2] = {NAN, NAN}; ///< simulated heating time [s]
    double gamma_rms[2] = {NAN, NAN};
    double pdf_peak = NAN;
    double mean_stress = NAN;        ///< Love-Weber, whole bed [Pa]
    double bottom_force_ratio = NAN; ///< floor force / (plate force + weight) [-]
};

double pdfPeak(const fs::path& contacts) {
    const CsvTable table = readCsvTable(contacts);
    double best = -1.0;
    double angle = NAN;
    for (std::size_t r = 0; r < table.rows(); ++r) {
        if (table.at(r, 1) > best) {
            best = table.at(r, 1);
            angle = table.at(r, 0);
        }
    }
    return angle;
}

/// Whether a quantity moved with pressure the way the paper reports (`paper_sign` +1: grows).
std::string trend(double at_low, double at_high, double paper_sign) {
    if (!std::isfinite(at_low) || !std::isfinite(at_high)) {
        return "not measurable here";
    }
    const bool same = (at_high - at_low) * paper_sign > 0.0;
    return same ? "the paper's trend"
                : "the opposite of the paper's trend: in this model every contact conducts "
                  "k ~ kappa a with a growing with load, so a more compressed bed conducts better "
                  "and relaxes faster (docs/models.md, \"Analysis\")";
}

std::string number(double value, const char* format = "{:.4g}") {
    return std::isfinite(value) ? fmt::format(fmt::runtime(format), value) : std::string("n/a");
}

std::string bedLabel(double target) {
    return fmt::format("p{:g}", target / 1e5);
}

/// Heats the bed saved at `target` again with case B's temperatures (under MPI over the ranks,
/// each reading its share of the bed, rank 0 writing). Collective.
void heatCaseB(const CaseConfig& case_b, const fs::path& out, double target, Progress& progress) {
    const fs::path saved = out / "compress" / bedLabel(target);
    heatBed(case_b, readBedShare(saved / "state.csv", Communicator()),
            readJsonFile(saved / "summary.json").number("plate_z"),
            out / "heat-case-b" / bedLabel(target), progress);
}

/// One saved bed's numbers from the run's output and case B's heating of it.
BedResult gatherBed(const fs::path& out, double target, double scale_to_paper) {
    BedResult bed;
    bed.label = bedLabel(target);
    const fs::path saved = out / "compress" / bed.label;
    const Json summary = readJsonFile(saved / "summary.json");
    bed.pressure = summary.number("pressure");
    bed.paper_bar = bed.pressure * scale_to_paper / 1e5;
    bed.plate_z = summary.number("plate_z");
    bed.height_decrease = summary.number("height_decrease");
    bed.solid_fraction = summary.number("solid_fraction");
    bed.coordination = summary.number("coordination");
    bed.mean_stress = summary.number("mean_stress");
    bed.bottom_force_ratio = summary.number("bottom_force_ratio");
    if (fs::exists(saved / "contacts.csv")) {
        bed.pdf_peak = pdfPeak(saved / "contacts.csv");
    }
    const fs::path heat_dirs[2] = {out / "heat" / bed.label, out / "heat-case-b" / bed.label};
    for (int c = 0; c < 2; ++c) {
        const Json heat = readJsonFile(heat_dirs[c] / "summary.json");
        bed.gamma[c] = heat.number("gamma");
        bed.tau[c] = heat.number("tau");
        bed.gamma_rms[c] = heat.number("gamma_rms_residual");
        bed.tau_tail_fraction[c] = heat.number("tau_tail_fraction");
        bed.heat_duration[c] = heat.number("duration");
        if (c == 0) {
            bed.kappa_eff = heat.number("kappa_eff");
            bed.kappa_affine = heat.number("kappa_affine");
        }
    }
    return bed;
}

/// Power laws over pressure (Figs. 7, 10), fitted when three or more beds give a value.
struct StudyFits {
    std::optional<PowerLawFit> gamma;
    std::optional<PowerLawFit> tau;
};

/// study.csv, one row per bed, and the fits over the beds.
StudyFits writeStudyTable(const std::vector<BedResult>& beds, const fs::path& file) {
    CsvTable study({"pressure_bar", "paper_pressure_bar", "gamma", "tau", "gamma_case_b",
                    "kappa_eff", "solid_fraction", "coordination", "height_decrease",
                    "tau_tail_fraction", "heat_duration", "kappa_affine", "kappa_affine_ratio",
                    "mean_stress_bar", "bottom_force_ratio"});
    std::vector<double> p_bar;
    std::vector<double> gammas;
    std::vector<double> p_tau;
    std::vector<double> taus;
    for (const BedResult& b : beds) {
        study.addRow({b.pressure / 1e5, b.paper_bar, b.gamma[0], b.tau[0], b.gamma[1], b.kappa_eff,
                      b.solid_fraction, b.coordination, b.height_decrease, b.tau_tail_fraction[0],
                      b.heat_duration[0], b.kappa_affine, b.kappa_eff / b.kappa_affine,
                      b.mean_stress / 1e5, b.bottom_force_ratio});
        if (std::isfinite(b.gamma[0])) {
            p_bar.push_back(b.paper_bar);
            gammas.push_back(b.gamma[0]);
        }
        if (std::isfinite(b.tau[0])) {
            p_tau.push_back(b.paper_bar);
            taus.push_back(b.tau[0]);
        }
    }
    study.write(file);
    StudyFits fits;
    if (p_bar.size() >= 3) {
        fits.gamma = fitPowerLaw(p_bar, gammas);
    }
    if (p_tau.size() >= 3) {
        fits.tau = fitPowerLaw(p_tau, taus);
    }

    return fits;
}

/// report.md's header and its table of the paper's claims against tdem's numbers.
std::string reportClaims(const std::string& name, const CaseConfig& config,
                         const std::vector<BedResult>& beds, const StudyFits& fits,
                         double scale_to_paper, double wall_time) {
    // The conductance ratio of the two laws at equal load (Fig. 2): independent of the load.
    const double a_hertz = 1e-4;
    const double k_kj = 1.0 / (2.0 * KianiJalali{}.halfResistance(1.0, std::sqrt(2.0) * a_hertz));
    const double k_bob = 1.0 / (2.0 * BatchelorOBrien{}.halfResistance(1.0, a_hertz));

    const BedResult& low = beds.front();
    const BedResult& high = beds.back();
    auto nearest = [&](double paper_bar) {
        return *std::min_element(beds.begin(), beds.end(), [&](const auto& x, const auto& y) {
            return std::abs(std::log(x.paper_bar / paper_bar)) <
                   std::abs(std::log(y.paper_bar / paper_bar));
        });
    };
    const BedResult& at16 = nearest(16.0);

    std::string md;
    md += fmt::format("# tdem reproduce {}\n\n", name);
    md += fmt::format("Case: `{}` ({} spheres, E = {:.3g} Pa). Wall-clock time: {:.0f} s.\n\n",
                      config.source.string(), config.particles.count,
                      config.material.youngs_modulus, wall_time);
    if (scale_to_paper != 1.0) {
        md += fmt::format("The bed is softer than the paper's by {:.3g}x and its target pressures "
                          "are scaled by the same factor, so p/E* (hence overlaps and contact "
                          "radii relative to R) matches the paper at the 'paper bar' column.\n\n",
                          scale_to_paper);
    }
    md += "| claim (paper) | paper | tdem | comment |\n|---|---|---|---|\n";
    md += fmt::format(
        "| k(kiani-jalali) / k(batchelor-obrien), any load (Fig. 2) | 2.066 / 2 = "
        "1.033 | {:.4f} | from the two laws' half-resistances with a_g = sqrt(2) a_H |\n",
        k_kj / k_bob);
    md += fmt::format("| height decrease at 4770 N (16 bar) | 2.9 mm | {} mm at {} paper bar | "
                      "bed height {} mm vs the paper's ~140 mm: compare strains |\n",
                      number(at16.height_decrease * 1e3, "{:.3g}"),
                      number(at16.paper_bar, "{:.3g}"), number(at16.plate_z * 1e3, "{:.3g}"));
    md +=
        fmt::format("| height decrease at 1.184e5 N (405 bar) | 12.1 mm | {} mm at {} paper "
                    "bar | strain {} (paper 12.1/140 = 0.086) |\n",
                    number(high.height_decrease * 1e3, "{:.3g}"), number(high.paper_bar, "{:.3g}"),
                    number(high.height_decrease / (high.plate_z + high.height_decrease), "{:.3g}"));
    md += fmt::format("| contact-angle PDF peak at 405 bar (Fig. 5) | near pi/3 = 1.047 | {} rad "
                      "| 5 degree bins |\n",
                      number(high.pdf_peak, "{:.3g}"));
    md += fmt::format("| gamma falls with pressure (Fig. 7) | 0.01039 p^-0.2919 + 5.353e-4 | {} "
                      "| gamma from {} (lowest p) to {} (highest p): {} |\n",
                      fits.gamma ? fmt::format("{:.4g} p^{:.4g} + {:.4g}", fits.gamma->a,
                                               fits.gamma->b, fits.gamma->c)
                                 : std::string("too few points"),
                      number(low.gamma[0]), number(high.gamma[0]),
                      trend(low.gamma[0], high.gamma[0], -1.0));
    md += fmt::format(
        "| tau grows with pressure (Fig. 10) | 1.945 p^0.1084 - 1.332 | {} | tau "
        "from {} s to {} s: {} |\n",
        fits.tau ? fmt::format("{:.4g} p^{:.4g} + {:.4g}", fits.tau->a, fits.tau->b, fits.tau->c)
                 : std::string("too few points"),
        number(low.tau[0]), number(high.tau[0]), trend(low.tau[0], high.tau[0], 1.0));
    md += fmt::format("| TDEM profiles follow the analytical 1D solution (Figs. 6, 8) | close | "
                      "rms {} K (case A), {} K (case B) at the highest load | residual of the "
                      "gamma fit over all bins and profile times |\n\n",
                      number(high.gamma_rms[0], "{:.3g}"), number(high.gamma_rms[1], "{:.3g}"));
    return md;
}

/// report.md's table of every bed and its closing note.
std::string reportBeds(const std::vector<BedResult>& beds) {
    std::string md;
    md += "## Per bed\n\n| bed | p [bar] | paper bar | phi | Z | height decrease [mm] | "
          "kappa_eff [W/m/K] | kappa_eff / affine | gamma A | gamma B | tau A [s] | tau tail A | "
          "heated A [s] | mean stress [bar] | floor share |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BedResult& b : beds) {
        md += fmt::format(
            "| {} | {:.4g} | {:.4g} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} "
            "|\n",
            b.label, b.pressure / 1e5, b.paper_bar, number(b.solid_fraction, "{:.4f}"),
            number(b.coordination, "{:.3f}"), number(b.height_decrease * 1e3, "{:.3f}"),
            number(b.kappa_eff), number(b.kappa_eff / b.kappa_affine, "{:.3f}"), number(b.gamma[0]),
            number(b.gamma[1]), number(b.tau[0]), number(b.tau_tail_fraction[0], "{:.2g}"),
            number(b.heat_duration[0], "{:.0f}"), number(b.mean_stress / 1e5),
            number(b.bottom_force_ratio, "{:.3f}"));
    }
    md += "\nkappa_eff / affine: the steady network's kappa_eff over the uniform-gradient estimate "
          "phi Z H / (2 pi R), H at the mean contact force 4 pi R^2 p / (phi Z) (docs/models.md, "
          "\"Affine estimate\"). tau tail: the share of tau extrapolated beyond the heated time "
          "(a heat case with duration = \"steady\" stops when the mid-height probe is within "
          "heat.steady_tolerance of its steady value). Mean stress: Love-Weber over the cylinder "
          "under the plate, wall contacts included; floor share: the floor's force over plate "
          "force plus weight, 1 when the side wall carries nothing (docs/models.md, \"Stress in "
          "the bed\").\n";
    md += "\nThe model's physical time scale is set by C / k (docs/models.md, \"Physical time "
          "scale\"): with Table 1's "
          "values a bed relaxes over tens of seconds to minutes, not the seconds of the paper's "
          "figures; this report gives what the model produces. Where a value differs from the "
          "paper, the table says so rather than tuning anything.\n";
    return md;
}

} // namespace

void reproduceStudy(const std::string& scale, const RunOptions& options) {
    RunOptions run = options;
    if (run.output_dir.empty()) {
        run.output_dir = fs::path("tdem-out") / ("reproduce-" + scale);
    }
    reproduceStudy(studyCase(scale), "--scale " + scale, run);
}

CaseConfig studyCase(const std::string& scale) {
    CaseConfig config;
    if (scale == "small") {
        config = defaultCase();
    } else if (scale == "paper") {
        const fs::path paper = dataFile("cases/paper.toml", "cases/paper.toml");
        if (paper.empty()) {
            throw Error("reproduce: cases/paper.toml is missing beside tdem (share/tdem/cases/) "
                        "and in the source tree; reinstall tdem");
        }
        config = loadCaseFile(paper);
    } else {
        throw Error("reproduce: --scale must be 'small' or 'paper', not '" + scale + "'");
    }
    return config;
}

void reproduceStudy(CaseConfig config, const std::string& name, const RunOptions& options) {
    if (!config.compress || !config.heat) {
        throw Error("reproduce " + name + ": the case needs [compress] and [heat] sections");
    }
    RunOptions run = options;
    run.no_plots = true; // once, below, over both cases and the report
    if (run.output_dir.empty()) {
        run.output_dir = config.output.dir;
    }
    const auto start = std::chrono::steady_clock::now();
    // Case A (the paper's "second case", Figs. 6b, 7, 8, 9, 10: bottom 500 K, plate 400 K, bed
    // 300 K) runs with the stages.
    config.heat->bottom_temperature = 500.0;
    config.heat->top_temperature = 400.0;
    config.heat->initial_temperature = 300.0;
    runCase(config, run);

    // Case B (the paper's "first case", Fig. 6a: 500 / 300 / 400 K) on the same saved beds.
    CaseConfig case_b = config;
    case_b.heat->top_temperature = 300.0;
    case_b.heat->initial_temperature = 400.0;
    // Under mpirun every rank heats each bed (the solves run over the ranks); rank 0 reads the
    // results, writes the table and the report, and an error there ends every rank.
    const Communicator world;
    Progress progress(options.quiet || world.rank() != 0);
    for (const double target : config.compress->target_pressures) {
        heatCaseB(case_b, run.output_dir, target, progress);
    }
    onFirstRank(world, [&] {
        const double scale_to_paper = kPaperModulus / config.material.youngs_modulus;
        std::vector<BedResult> beds;
        for (const double target : config.compress->target_pressures) {
            beds.push_back(gatherBed(run.output_dir, target, scale_to_paper));
        }
        const StudyFits fits = writeStudyTable(beds, run.output_dir / "study.csv");
        const double wall_time = secondsSince(start);
        const std::string md =
            reportClaims(name, config, beds, fits, scale_to_paper, wall_time) + reportBeds(beds);
        writeFileAtomic(run.output_dir / "report.md", md);
        if (config.output.plots && !options.no_plots) {
            plotOutputs(run.output_dir, options.quiet);
        }
    });
}

} // namespace tdem
