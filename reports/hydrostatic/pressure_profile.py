#!/usr/bin/python3
"""Hydrostatic tank: where each run's pressure vanishes, row by row, from its last snapshot.

For every fluid particle of the last snapshot more than 3 l0 from the side walls, h_i = p_i / (rho g) + y_i is the
height at which a hydrostatic line through its pressure reaches zero. Averaged over the particles of each lattice
row (bins of l0 in y) and taken relative to H_eff = top particle centres + l0/2 (from summary.json:
hydrostatic_expected_pa = rho g (H_eff - y_probe)), it is zero everywhere for a pressure exact against the issue's
H_eff, and -1/2 l0 for one that is zero on the surface particles' centres. Fed by experiments/hydrostatic (any run
folders of hydrostatic.toml with a final snapshot, e.g. the surface_interface and gradient_corrected sweeps). Reads
only run folders: resolved.toml (rho, g, l0, tank width, the first probe's y), summary.json, the last
snapshot_*.vtu.

    reports/hydrostatic/pressure_profile.py RUN_FOLDER... [--out reports/hydrostatic/pressure_profile.png]
"""
import argparse
import glob
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def toml_number(text, section, key):
    block = re.search(r"^\[" + section + r"\]\n(.*?)(?=^\[|\Z)", text, re.S | re.M)
    match = re.search(r"^" + key + r"\s*=\s*([-+0-9.eE]+)", block.group(1), re.M)
    return float(match.group(1))


def data_array(text, name):
    match = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % name, text, re.S)
    return np.array(match.group(1).split(), dtype=float)


def profile(folder):
    resolved = open(os.path.join(folder, "resolved.toml")).read()
    summary = json.load(open(os.path.join(folder, "summary.json")))
    rho = toml_number(resolved, "fluid", "density")
    g = float(re.search(r"^gravity\s*=\s*([-+0-9.eE]+)", resolved, re.M).group(1))
    l0 = toml_number(resolved, "particles", "l0")
    width = toml_number(resolved, "geometry", "tank_width")
    y_probe = float(re.search(r"^\[\[probes\]\]\n(?:.*\n)*?y\s*=\s*([-+0-9.eE]+)", resolved, re.M).group(1))
    h_eff = summary["validation"]["hydrostatic_expected_pa"] / (rho * g) + y_probe
    snapshot = sorted(glob.glob(os.path.join(folder, "snapshot_*.vtu")))[-1]
    text = open(snapshot).read()
    xyz = data_array(text, "position").reshape(-1, 3)
    kind = data_array(text, "kind")
    p = data_array(text, "pressure")
    keep = (kind == 0) & (xyz[:, 0] > 3 * l0) & (xyz[:, 0] < width - 3 * l0)
    y, h = xyz[keep, 1], p[keep] / (rho * g) + xyz[keep, 1]
    rows = np.floor(y / l0).astype(int)
    levels = np.unique(rows)
    offset = np.array([np.mean(h[rows == r]) for r in levels])
    return (levels + 0.5), (offset - h_eff) / l0, summary


def label_of(summary, folder):
    pol = summary.get("policies", {})
    return "%s, %s, %s, p = 0 at the %s" % (pol.get("constraint", "?"), pol.get("gradient", "?"),
                                          pol.get("laplacian", "?"), pol.get("surface_pressure", "particle"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", default=os.path.join(HERE, "pressure_profile.png"))
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(6.5, 5))
    lines = ["| run | mean offset over the rows, l0 | lower half | upper quarter |", "|---|---|---|---|"]
    for folder in args.runs:
        depth, offset, summary = profile(folder)
        label = label_of(summary, folder)
        ax.plot(offset, depth, marker=".", label=label)
        n = len(depth)
        lines.append("| %s | %+.2f | %+.2f | %+.2f |" % (label, offset.mean(), offset[: n // 2].mean(),
                                                        offset[3 * n // 4:].mean()))
    ax.axvline(0.0, color="k", lw=1, ls="--")
    ax.axvline(-0.5, color="0.5", lw=1, ls=":")
    ax.set_xlabel("(p / (rho g) + y - H_eff) / l0, row mean at the last snapshot")
    ax.set_ylabel("row height y / l0")
    ax.set_title("Where the pressure vanishes (0: at H_eff; -0.5: on the top centres)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(args.out)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
