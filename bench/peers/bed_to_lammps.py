#!/usr/bin/python3
"""Converts a tdem bed CSV (header naming x,y,z,radius; '#' lines skipped) into a LAMMPS /
LIGGGHTS data file for atom_style sphere / granular: `id type diameter density x y z`.

usage: bed_to_lammps.py BED.csv OUT.data [density=2500] [container_radius=0.0305]
"""
import csv
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    bed, out = sys.argv[1], sys.argv[2]
    density = float(sys.argv[3]) if len(sys.argv) > 3 else 2500.0
    container = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0305
    with open(bed, newline="") as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    reader = csv.DictReader(rows)
    spheres = [(float(r["x"]), float(r["y"]), float(r["z"]), float(r["radius"])) for r in reader]
    if not spheres:
        sys.exit(f"{bed}: no particles")
    top = max(z + r for _, _, z, r in spheres)
    # The box only bounds the domain (walls are fixes); leave room for the bed to move.
    margin = 0.1 * container
    with open(out, "w") as f:
        f.write(f"tdem bed {bed}\n\n{len(spheres)} atoms\n1 atom types\n\n")
        f.write(f"{-container - margin:.17g} {container + margin:.17g} xlo xhi\n")
        f.write(f"{-container - margin:.17g} {container + margin:.17g} ylo yhi\n")
        f.write(f"{-margin:.17g} {top + container:.17g} zlo zhi\n\nAtoms # sphere\n\n")
        for i, (x, y, z, r) in enumerate(spheres, start=1):
            f.write(f"{i} 1 {2.0 * r:.17g} {density:.17g} {x:.17g} {y:.17g} {z:.17g}\n")


if __name__ == "__main__":
    main()
