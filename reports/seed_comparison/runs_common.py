# Shared by the seed-comparison report scripts (fed by experiments/seed_comparison/run): finds the cells and run
# folders of one case (<case>/<cell>/cell.json and <case>/<cell>/seed_<k>/ with summary.json, timeseries.csv,
# soil.csv, snapshot.pvd) and reads them.
# Reads only run folders; writes nothing.
import csv
import json
import re
from pathlib import Path

import numpy as np

WATER_LABELS = {"seed": "seed water", "emps": "EMPS water", "validated": "validated water",
                "validated_particle": "validated water, p = 0 on particles"}
SOIL_LABELS = {"grains": "grains", "groups": "groups"}
DENSITY_LABELS = {"mass_matched": "mass matched", "buoyancy_matched": "buoyancy matched"}


def case_description(case_dir):
    try:
        return json.loads((Path(case_dir) / "case.json").read_text())
    except (OSError, ValueError):
        return {}


def case_cells(case_dir):
    """[(name, cell)] of one case: the cell folders with a cell.json (config, sets, soil_model, water_model,
    group_density), in case.json's order, then any others by name."""
    found = {}
    for f in sorted(Path(case_dir).glob("*/cell.json")):
        try:
            found[f.parent.name] = json.loads(f.read_text())
        except (OSError, ValueError):
            continue
    order = [c for c in case_description(case_dir).get("cells", []) if c in found]
    order += [c for c in sorted(found) if c not in order]
    return [(c, found[c]) for c in order if cell_runs(case_dir, c)]


def cell_label(name, cell):
    """"groups, seed water, mass matched"; a cell without factors (a config run as it is) by its name."""
    if not cell.get("soil_model"):
        return name
    parts = [SOIL_LABELS.get(cell["soil_model"], cell["soil_model"]),
             WATER_LABELS.get(cell["water_model"], cell["water_model"])]
    if cell.get("group_density"):
        parts.append(DENSITY_LABELS.get(cell["group_density"], cell["group_density"]))
    return ", ".join(parts)


def cell_runs(case_dir, name):
    """Run folders of one cell, by seed, that have a summary.json."""
    folders = sorted((Path(case_dir) / name).glob("seed_*"), key=lambda p: int(p.name.split("_")[1]))
    return [f for f in folders if (f / "summary.json").exists()]


def summary(folder):
    return json.loads((Path(folder) / "summary.json").read_text())


def timeseries(folder):
    with open(Path(folder) / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in (rows[0].keys() if rows else [])}


def moving_average(t, y, window):
    """Centred moving average over `window` seconds (the same rule as experiments/src/soil_settling.cpp)."""
    out = np.zeros_like(y)
    for k in range(len(y)):
        sel = (t >= t[k] - window / 2) & (t <= t[k] + window / 2)
        out[k] = y[sel].mean()
    return out


def snapshots(folder):
    """[(time, path)] from snapshot.pvd."""
    pvd = Path(folder) / "snapshot.pvd"
    if not pvd.exists():
        return []
    text = pvd.read_text()
    return [(float(t), Path(folder) / f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def read_vtu(path):
    """The ASCII VTK arrays of one snapshot, by name (vectors as rows)."""
    text = Path(path).read_text()
    out = {}
    for m in re.finditer(r"<DataArray ([^>]*)>(.*?)</DataArray>", text, re.S):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        a = np.array(m.group(2).split(), dtype=float)
        nc = int(attrs.get("NumberOfComponents", "1"))
        out[attrs["Name"]] = a.reshape(-1, nc) if nc > 1 else a
    return out
