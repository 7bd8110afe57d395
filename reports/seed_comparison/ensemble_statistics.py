# Statistics of an ensemble of seed-comparison runs, shared by the report scripts: settle times with censoring (the
# rule of experiments/src/soil_settling.hpp), Kaplan-Meier curves of the fraction of runs still moving, medians and
# interquartile ranges, bootstrap confidence intervals and permutation tests of a difference between two models.
# E. L. Kaplan and P. Meier, "Nonparametric estimation from incomplete observations", J. Am. Stat. Assoc. 53 (1958)
# 457-481. B. Efron and R. J. Tibshirani, "An Introduction to the Bootstrap", Chapman & Hall, 1993.
import numpy as np

from runs_common import moving_average

WINDOW = 0.1  # s, the centred moving average of the soil kinetic energy
HOLD = 2 * WINDOW  # s, how long the energy must stay below a threshold to count as rest
ABSOLUTE_THRESHOLD = 1e-3  # J per metre depth, the same for every model
RNG_SEED = 20261225


def settle(t, energy, relative=None, absolute=None):
    """(time, settled): the first time after which the smoothed energy stays at or below the threshold (relative x
    the run's smoothed peak, or absolute), settled only if that lasts HOLD before the run's last sample; otherwise
    (time of the last sample, False): censored there."""
    if len(t) == 0:
        return float("nan"), False
    smooth = moving_average(t, energy, WINDOW)
    threshold = relative * smooth.max() if relative is not None else absolute
    below = smooth <= threshold
    k = len(below)
    while k > 0 and below[k - 1]:
        k -= 1
    if k == len(below) or t[-1] - t[k] < HOLD:
        return float(t[-1]), False
    return float(t[k]), True


def kaplan_meier(times, events):
    """Steps (t, S(t)) of the Kaplan-Meier estimate of the fraction still moving; events[i] is True when run i
    settled at times[i], False when it was censored there (still moving at its end, or failed)."""
    times, events = np.asarray(times, float), np.asarray(events, bool)
    t_out, s_out, s = [0.0], [1.0], 1.0
    for u in np.unique(times[events]):
        at_risk = np.count_nonzero(times >= u)
        settled = np.count_nonzero((times == u) & events)
        s *= 1.0 - settled / at_risk
        t_out.append(float(u))
        s_out.append(s)
    return np.array(t_out), np.array(s_out)


def km_quantile(times, events, q):
    """The q-quantile of the settle time from the Kaplan-Meier estimate: the first time the fraction still moving
    falls to 1 - q or below; inf if it never does (too many runs censored before settling)."""
    t, s = kaplan_meier(times, events)
    below = np.nonzero(s <= 1.0 - q + 1e-12)[0]
    return float(t[below[0]]) if below.size else float("inf")


def km_median(times, events):
    return km_quantile(times, events, 0.5)


def median_iqr(values):
    v = np.asarray([x for x in values if np.isfinite(x)], float)
    if v.size == 0:
        return float("nan"), float("nan"), float("nan")
    return float(np.median(v)), float(np.percentile(v, 25)), float(np.percentile(v, 75))


def restricted_mean(times, events, horizon):
    """Restricted mean settle time: the area under the Kaplan-Meier curve from 0 to horizon (the run's end), the mean
    time a run keeps moving within the horizon. Finite whatever the censoring (Royston & Parmar, BMC Med. Res.
    Methodol. 13 (2013) 152)."""
    t, s = kaplan_meier(times, events)
    t = np.append(t[t < horizon], horizon)
    return float(np.sum(np.diff(t) * s[:len(t) - 1]))


def compare(a, b, statistic, n=10000):
    """(effect, ci_low, ci_high, p) for two lists of per-run items: statistic(a, b), its 95 % percentile-bootstrap
    interval (each list resampled with replacement) and the two-sided permutation-test p-value of the labels (n
    random relabellings, the observed one counted, so p >= 1/(n+1))."""
    a, b = list(a), list(b)
    if not a or not b:
        return float("nan"), float("nan"), float("nan"), float("nan")
    rng = np.random.default_rng(RNG_SEED)
    effect = statistic(a, b)
    boot = []
    for _ in range(n):
        x = [a[k] for k in rng.integers(0, len(a), len(a))]
        y = [b[k] for k in rng.integers(0, len(b), len(b))]
        boot.append(statistic(x, y))
    boot = np.asarray([x for x in boot if np.isfinite(x)], float)
    low, high = (np.percentile(boot, 2.5), np.percentile(boot, 97.5)) if boot.size else (float("nan"),) * 2
    pooled = a + b
    extreme = 1
    for _ in range(n):
        order = rng.permutation(len(pooled))
        x = [pooled[k] for k in order[:len(a)]]
        y = [pooled[k] for k in order[len(a):]]
        if abs(statistic(x, y)) >= abs(effect) - 1e-12:
            extreme += 1
    return float(effect), float(low), float(high), extreme / (n + 1)
