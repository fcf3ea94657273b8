#!/usr/bin/python3
"""Plot tdem's CSV outputs as PNGs.

Usage: /usr/bin/python3 tools/plot.py OUTPUT_DIR

Walks OUTPUT_DIR recursively and, for each known CSV it finds, writes a PNG beside it:

  plate.csv        time,plate_z,force,pressure           -> plate_force.png (Fig. 4)
  profile.csv      time,z,temperature,solid_fraction,analytic -> profile.png (Figs. 6, 8)
  probe.csv        time,temperature[,analytic]           -> probe.png (Fig. 9; Fourier number on a
                   second axis when summary.json beside it has `alpha` and `bed_height`)
  contacts.csv     phi,pdf                               -> contact_angle_pdf.png (Fig. 5)
  state.csv        x,y,z,radius[,temperature,...]        -> state_slice.png (Fig. 3 view)
  study.csv        pressure_bar,gamma,tau[,...]          -> study_gamma.png, study_tau.png
                   (Figs. 7, 10, each with a fit y = a p^b + c)
  conductance.csv  force,k_<law>...                      -> conductance.png (Fig. 2)

Absent files are skipped. A file that cannot be plotted is reported and the others are still
plotted; the exit status is then 1. A missing OUTPUT_DIR is exit status 2.
"""

import csv
import json
import math
import os
import sys

# numpy and matplotlib are imported on the first file to plot (load_libraries): a directory with
# nothing to plot, or none at all, is answered without paying for them.
np = None
plt = None
EllipseCollection = None


def load_libraries():
    global np, plt, EllipseCollection
    if plt is None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.collections
        import matplotlib.pyplot
        import numpy

        np, plt = numpy, matplotlib.pyplot
        EllipseCollection = matplotlib.collections.EllipseCollection


class PlotError(Exception):
    pass


def read_csv(path):
    """Columns by header name as float arrays (a cell that is not a number becomes NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise PlotError("empty file")
    header = [name.strip() for name in rows[0]]

    def number(text):
        try:
            return float(text)
        except ValueError:
            return math.nan

    data = [[number(cell) for cell in row] for row in rows[1:] if row]
    columns = {}
    for k, name in enumerate(header):
        columns[name] = np.array([row[k] if k < len(row) else math.nan for row in data])
    return columns


def need(columns, *names):
    missing = [n for n in names if n not in columns]
    if missing:
        raise PlotError("missing column(s) " + ", ".join(missing))
    return [columns[n] for n in names]


def read_summary(folder):
    path = os.path.join(folder, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(path)


def plot_plate(columns, folder):
    time, force = need(columns, "time", "force")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(time, force, "k-")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("plate force [N]")
    if "pressure" in columns:
        # Pressure is force / plate area: a second scale on the same curve.
        right = ax.twinx()
        right.plot(time, columns["pressure"] / 1e5, alpha=0)
        right.set_ylabel("pressure [bar]")
    ax.set_title("Plate force during compression")
    save(fig, os.path.join(folder, "plate_force.png"))


def plot_profile(columns, folder):
    time, z, temperature = need(columns, "time", "z", "temperature")
    fraction = columns.get("solid_fraction")
    analytic = columns.get("analytic")
    fig, axes = plt.subplots(1, 2 if fraction is not None else 1, figsize=(10, 4), squeeze=False)
    ax = axes[0][0]
    for k, t in enumerate(np.unique(time[np.isfinite(time)])):
        rows = time == t
        colour = "C%d" % (k % 10)
        ax.plot(z[rows], temperature[rows], "-", color=colour, label="t = %g s" % t)
        if analytic is not None and np.isfinite(analytic[rows]).any():
            ax.plot(z[rows], analytic[rows], "--", color=colour)
    ax.set_xlabel("height z [m]")
    ax.set_ylabel("temperature [K]")
    ax.set_title("Binned TDEM (solid) and analytical (dashed)")
    ax.legend(fontsize="small")
    if fraction is not None:
        first = time == time[0]
        axes[0][1].plot(z[first], fraction[first], "k.-")
        axes[0][1].set_xlabel("height z [m]")
        axes[0][1].set_ylabel("solid fraction [-]")
        axes[0][1].set_title("Solid fraction per bin")
    save(fig, os.path.join(folder, "profile.png"))


def plot_probe(columns, folder):
    time, temperature = need(columns, "time", "temperature")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(time, temperature, "k-", label="TDEM, mid-height")
    if "analytic" in columns and np.isfinite(columns["analytic"]).any():
        ax.plot(time, columns["analytic"], "r--", label="analytical")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("temperature [K]")
    ax.legend(fontsize="small")
    summary = read_summary(folder)
    alpha = summary.get("alpha")
    height = summary.get("bed_height")
    if isinstance(alpha, (int, float)) and isinstance(height, (int, float)) and alpha > 0 \
            and height > 0:
        scale = alpha / height**2
        top = ax.secondary_xaxis("top", functions=(lambda t: t * scale, lambda fo: fo / scale))
        top.set_xlabel("Fourier number alpha t / L^2")
    save(fig, os.path.join(folder, "probe.png"))


def plot_contacts(columns, folder):
    phi, pdf = need(columns, "phi", "pdf")
    fig, ax = plt.subplots(figsize=(6, 4))
    width = np.diff(phi).mean() if len(phi) > 1 else math.pi / 2
    ax.bar(phi, pdf, width=width, color="0.6", edgecolor="k")
    ax.plot(phi, np.sin(phi), "r--", label="isotropic: sin(phi)")
    ax.set_xticks([0, math.pi / 6, math.pi / 3, math.pi / 2])
    ax.set_xticklabels(["0", "pi/6", "pi/3", "pi/2"])
    ax.set_xlabel("contact angle from vertical phi_c [rad]")
    ax.set_ylabel("PDF [1/rad]")
    ax.legend(fontsize="small")
    save(fig, os.path.join(folder, "contact_angle_pdf.png"))


def plot_state(columns, folder):
    x, y, z, radius = need(columns, "x", "y", "z", "radius")
    # The spheres the plane y = 0 cuts, drawn as the circles it cuts them in.
    cut = np.abs(y) < radius
    if not cut.any():
        raise PlotError("no sphere crosses the plane y = 0")
    section = np.sqrt(radius[cut] ** 2 - y[cut] ** 2)
    colour = columns.get("temperature")
    label = "temperature [K]"
    if colour is None or not np.isfinite(colour[cut]).any():
        colour, label = z, "height z [m]"
    fig, ax = plt.subplots(figsize=(5, 7))
    circles = EllipseCollection(2 * section, 2 * section, np.zeros(section.size), units="xy",
                                offsets=np.column_stack([x[cut], z[cut]]),
                                offset_transform=ax.transData, cmap="inferno")
    circles.set_array(colour[cut])
    ax.add_collection(circles)
    pad = radius.max()
    ax.set_xlim(x[cut].min() - pad, x[cut].max() + pad)
    ax.set_ylim(z[cut].min() - pad, z[cut].max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    fig.colorbar(circles, ax=ax, label=label)
    ax.set_title("Vertical slice |y| < R")
    save(fig, os.path.join(folder, "state_slice.png"))


def fit_power_law(p, y):
    """y = a p^b + c: for fixed b, a and c are linear least squares, so b is scanned, coarse then
    fine around the best. A guide line for the plot; the program's own fit is Levenberg-Marquardt
    (tdem::fitPowerLaw) and is what summary.json reports."""

    def best_on(grid):
        best = None
        for b in grid:
            if abs(b) < 1e-9:
                continue
            design = np.column_stack([p**b, np.ones_like(p)])
            coefficients = np.linalg.lstsq(design, y, rcond=None)[0]
            rss = float(np.sum((design @ coefficients - y) ** 2))
            if best is None or rss < best[0]:
                best = (rss, coefficients[0], b, coefficients[1])
        return best

    coarse = best_on(np.linspace(-3, 3, 601))
    return best_on(np.linspace(coarse[2] - 0.01, coarse[2] + 0.01, 2001))[1:]


def plot_study(columns, folder):
    # A scaled bed (tdem reproduce --scale small) also lists the paper's pressure at the same
    # p/E*: plot and fit against that, as report.md does.
    paper_scale = "paper_pressure_bar" in columns
    (pressure,) = need(columns, "paper_pressure_bar" if paper_scale else "pressure_bar")
    plotted = False
    for name, symbol, unit in (("gamma", "gamma", "[-]"), ("tau", "tau", "[s]")):
        if name not in columns:
            continue
        y = columns[name]
        ok = np.isfinite(pressure) & np.isfinite(y) & (pressure > 0)
        if not ok.any():
            continue
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(pressure[ok], y[ok], "ko", label="TDEM")
        if ok.sum() >= 3:
            a, b, c = fit_power_law(pressure[ok], y[ok])
            grid = np.geomspace(pressure[ok].min(), pressure[ok].max(), 200)
            ax.plot(grid, a * grid**b + c, "r-", label="%s = %.4g p^%.4g %+.4g" % (symbol, a, b, c))
        ax.set_xlabel("paper-equivalent pressure p [bar] (same p/E*)" if paper_scale
                      else "pressure p [bar]")
        ax.set_ylabel("%s %s" % (symbol, unit))
        ax.legend(fontsize="small")
        save(fig, os.path.join(folder, "study_%s.png" % name))
        plotted = True
    if not plotted:
        raise PlotError("no gamma or tau column with data")


def plot_conductance(columns, folder):
    (force,) = need(columns, "force")
    laws = [name for name in columns if name.startswith("k_")]
    if not laws:
        raise PlotError("no k_<law> column")
    fig, ax = plt.subplots(figsize=(6, 4))
    for name in laws:
        ax.loglog(force, columns[name], label=name[2:].replace("_", "-"))
    ax.set_xlabel("normal force [N]")
    ax.set_ylabel("contact conductance [W/K]")
    ax.legend(fontsize="small")
    save(fig, os.path.join(folder, "conductance.png"))


PLOTTERS = {
    "plate.csv": plot_plate,
    "profile.csv": plot_profile,
    "probe.csv": plot_probe,
    "contacts.csv": plot_contacts,
    "state.csv": plot_state,
    "study.csv": plot_study,
    "conductance.csv": plot_conductance,
}


def main(argv):
    if len(argv) != 2:
        print("usage: plot.py OUTPUT_DIR", file=sys.stderr)
        return 2
    root = argv[1]
    if not os.path.isdir(root):
        print("plot.py: output directory '%s' does not exist" % root, file=sys.stderr)
        return 2
    failures = 0
    for folder, subfolders, files in os.walk(root):
        subfolders.sort()
        for name in sorted(files):
            plotter = PLOTTERS.get(name)
            if plotter is None:
                continue
            path = os.path.join(folder, name)
            load_libraries()
            try:
                columns = read_csv(path)
                if not columns or all(len(v) == 0 for v in columns.values()):
                    print("plot.py: %s has no data rows, skipped" % path, file=sys.stderr)
                    continue
                plotter(columns, folder)
            except (PlotError, OSError, ValueError) as error:
                print("plot.py: cannot plot %s: %s" % (path, error), file=sys.stderr)
                failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
