#!/usr/bin/python3
"""Where a dam-break run breaks up: per snapshot, the fastest fluid particles, where they are, their pressure and
free-surface flag, the distance to their nearest neighbour (fluid or wall) and their number density n/n0 (w = re/r - 1
within re_n l0, n0 of the initial lattice interior), and the largest pressure and where.

Reads a run folder: resolved.toml (l0, re_n), snapshot_*.vtu (ASCII VTK XML as mpslab writes them). Writes markdown
to stdout (or --out).

    reports/dam_break/breakup.py RUN_FOLDER [--top 5] [--out FILE]
"""
import argparse
import glob
import json
import math
import os
import re

import numpy as np

KIND = {0: "fluid", 1: "soil", 2: "wall", 3: "dummy"}


def arrays(path):
    text = open(path).read()
    out = {}
    for m in re.finditer(r'<DataArray [^>]*Name="(\w+)"[^>]*NumberOfComponents="(\d+)"[^>]*>(.*?)</DataArray>', text, re.S):
        out[m.group(1)] = np.array(m.group(3).split(), dtype=float).reshape(-1, int(m.group(2)))
    t = float(re.search(r'Name="TimeValue"[^>]*>\s*([^<\s]+)', text).group(1))
    return t, out


def number_density(x, i, radius):
    r = np.linalg.norm(x - x[i], axis=1)
    r = r[(r > 0) & (r < radius)]
    return float(np.sum(radius / r - 1.0)), float(r.min()) if r.size else math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run")
    parser.add_argument("--top", type=int, default=5)
    parser.add_argument("--out")
    args = parser.parse_args()
    conf = open(os.path.join(args.run, "resolved.toml")).read()
    l0 = float(re.search(r"^l0\s*=\s*([-+0-9.eE]+)", conf, re.M).group(1))
    re_n = float(re.search(r"^re_n\s*=\s*([-+0-9.eE]+)", conf, re.M).group(1))
    # n0: a particle of the infinite square lattice
    g = np.array([(i, j) for i in range(-4, 5) for j in range(-4, 5) if (i, j) != (0, 0)], dtype=float) * l0
    rg = np.linalg.norm(g, axis=1)
    n0 = float(np.sum(re_n * l0 / rg[rg < re_n * l0] - 1.0))
    build = json.load(open(os.path.join(args.run, "summary.json"))).get("build", {}).get("git_revision", "?")
    lines = ["# Break-up of %s" % os.path.normpath(args.run), "",
             "Run by build %s; l0 = %g m, re_n = %g, n0 = %.3f (square lattice); `reports/dam_break/breakup.py`." % (
                 build, l0, re_n, n0), ""]
    for path in sorted(glob.glob(os.path.join(args.run, "snapshot_*.vtu"))):
        t, a = arrays(path)
        x, kind, p, v, fs = a["position"][:, :2], a["kind"][:, 0], a["pressure"][:, 0], a["velocity"][:, :2], a["free_surface"][:, 0]
        fluid = np.where(kind == 0)[0]
        speed = np.linalg.norm(v, axis=1)
        ip = fluid[np.argmax(p[fluid])]
        lines += ["## t = %.6f s" % t, "",
                  "fluid %d, speed max %.3g m/s, mean %.3g m/s; pressure max %.4g Pa at (%.4f, %.4f), surface %g; "
                  "fluid flagged free surface %d" % (len(fluid), speed[fluid].max(), speed[fluid].mean(), p[ip],
                                                      x[ip, 0], x[ip, 1], fs[ip], int(np.nansum(fs[fluid]))), "",
                  "| particle | x (m) | y (m) | speed (m/s) | pressure (Pa) | surface | nearest (l0) | nearest kind | n/n0 |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for i in fluid[np.argsort(-speed[fluid])][:args.top]:
            r = np.linalg.norm(x - x[i], axis=1)
            r[i] = math.inf
            j = int(np.argmin(r))
            n, _ = number_density(x, i, re_n * l0)
            lines.append("| %d | %.4f | %.4f | %.3g | %.4g | %g | %.3f | %s | %.3f |" % (
                i, x[i, 0], x[i, 1], speed[i], p[i], fs[i], r[j] / l0, KIND.get(int(kind[j]), "?"), n / n0))
        lines.append("")
    text = "\n".join(lines) + "\n"
    if args.out:
        open(args.out, "w").write(text)
    else:
        print(text, end="")


if __name__ == "__main__":
    main()
