# Shared by the ablation report scripts (fed by `mpslab sweep` of experiments/ablation/*.sweep.toml, or any sweep):
# reads a sweep folder's results.csv (written by mpslab sweep: run, status, every swept key, every scalar metric of
# summary.json, reason), its results.md (the plan's run count) and the run folders' summary.json (build revision).
# Reads only files; writes nothing.
import csv
import json
import math
import re
from pathlib import Path

# The scalar metrics a report looks at by default (those present in results.csv are used), in this order.
# "completed" is 1 for a run whose status is completed, else 0: its per-value mean is the fraction of runs completed.
DEFAULT_METRICS = [
    "completed", "simulated_time", "steps", "wall_time_s", "timing.us_per_particle_step", "ppe.iterations_mean",
    "validation.martin_moyce_rms_rel_error", "validation.martin_moyce_shifted_rms_rel_error",
    "validation.volume_drift", "validation.area_drift", "validation.hydrostatic_probe_mean_rel_error",
    "escaped", "soil.peak_kinetic_energy", "soil.centroid_travel_m", "soil.settle_time_s",
    "soil.max_relative_overlap",
]


def number(text):
    """A results.csv cell as a float (nan for empty, nan, non-numeric)."""
    try:
        x = float(text)
    except (TypeError, ValueError):
        return math.nan
    return x


def short(key):
    return key[key.rfind(".") + 1:]


class Sweep:
    """One sweep folder: the swept axes (in results.csv order), the rows, the metric columns."""

    def __init__(self, folder):
        self.folder = Path(folder)
        with open(self.folder / "results.csv", newline="") as f:
            reader = csv.DictReader(f)
            self.columns = reader.fieldnames or []
            self.rows = list(reader)
        if not self.rows:
            raise SystemExit("%s/results.csv: no runs with a summary" % folder)
        # mpslab sweep names each folder key=value,... from the swept keys in column order: that count tells the
        # swept columns (after run and status) from the metrics (which also have dotted names).
        n_axes = len(self.rows[0]["run"].split(","))
        self.axes = self.columns[2:2 + n_axes]
        for run_part, axis in zip(self.rows[0]["run"].split(","), self.axes):
            if run_part.split("=")[0] != short(axis).replace("/", "_"):
                raise SystemExit("%s: cannot tell swept keys from metrics (%s vs %s)" % (folder, run_part, axis))
        for row in self.rows:
            row["completed"] = "1" if row.get("status") == "completed" else "0"
        self.metric_columns = ["completed"] + [c for c in self.columns[2 + n_axes:] if c != "reason"]

    def varied_axes(self):
        """Swept keys with more than one value among the rows (a single-value key is a fixed setting)."""
        return [a for a in self.axes if len(self.values(a)) > 1]

    def fixed_axes(self):
        return {a: self.values(a)[0] for a in self.axes if len(self.values(a)) == 1}

    def values(self, axis):
        """The distinct values of one axis, numeric ones in numeric order, others in order of appearance."""
        seen = []
        for row in self.rows:
            if row[axis] not in seen:
                seen.append(row[axis])
        if all(not math.isnan(number(v)) for v in seen):
            seen.sort(key=number)
        return seen

    def metrics(self, wanted=None):
        """Numeric metric columns with at least one finite value: `wanted` in its order, or DEFAULT_METRICS."""
        names = wanted or [m for m in DEFAULT_METRICS if m in self.metric_columns]
        missing = [m for m in names if m not in self.metric_columns]
        if missing:
            raise SystemExit("not in results.csv: %s (columns: %s)" % (", ".join(missing),
                                                                      ", ".join(self.metric_columns)))
        return [m for m in names if any(math.isfinite(number(r[m])) for r in self.rows)]

    def plan_count(self):
        """Runs in the sweep's plan, from results.md ("N runs in the plan"); None without results.md."""
        try:
            match = re.search(r"(\d+) runs in the plan", (self.folder / "results.md").read_text())
        except OSError:
            return None
        return int(match.group(1)) if match else None

    def builds(self):
        """Distinct build revisions (summary.json build.git_revision) over the run folders."""
        revs = set()
        for row in self.rows:
            try:
                s = json.loads((self.folder / row["run"] / "summary.json").read_text())
                revs.add(s.get("build", {}).get("git_revision", "?"))
            except (OSError, ValueError):
                revs.add("?")
        return sorted(revs)


def mean(xs):
    xs = [x for x in xs if math.isfinite(x)]
    return sum(xs) / len(xs) if xs else math.nan


def group_means(rows, axis, values, metric):
    """{value: (mean over the rows with that value and a finite metric, number of such rows)}."""
    out = {}
    for v in values:
        xs = [number(r[metric]) for r in rows if r[axis] == v]
        finite = [x for x in xs if math.isfinite(x)]
        out[v] = (mean(finite), len(finite))
    return out


def fmt(x):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return "%.4g" % x
