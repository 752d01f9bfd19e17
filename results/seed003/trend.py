#!/usr/bin/env python3
"""Seed 003's critical-state trends against the rolling friction mu_r, from the committed sweeps.

Reads results/seed003/sweeps/mu_*/ (one `rollbench sweep` per mu_r: EPSD, Lees-Edwards shear,
n packings, two inertial numbers) and writes trend.csv and trend.md next to this script:

- per case, the means over the steady window (gamma >= the plan's steady_from) of the stress
  ratio tau/P and the solid fraction (curve.csv; void ratio e = 1/phi - 1) and of the
  micro-structure (fabric.csv: q/p of the contacts and its stress-force-fabric estimate,
  anisotropies, coordination, rattlers, friction and rolling mobilisation, strong-network
  fraction, Gini coefficient, the normal-force tail fits and the exponential fit's r^2 minus the
  Gaussian's);
- per (mu_r, I), the mean over the packings and its standard error (sample sd / sqrt(n));
- per quantity, the slope of a straight line through the packing means at I = the lowest rate
  against mu_r on [0, 0.6] (seed 003 reports its trends as linear there), with its standard
  error, and the seed's statement beside it; a trend counts as reproduced when the slope has the
  seed's sign and is at least 2 standard errors from 0.

Only the Python standard library is used.
"""
import csv
import json
import math
import pathlib
import statistics
import sys

HERE = pathlib.Path(__file__).resolve().parent

# (column, source file, label) of the steady means reported
QUANTITIES = [
    ("tau_over_p", "curve", "stress ratio tau/P (eta_c)"),
    ("void_ratio", "curve", "void ratio e_c = 1/phi - 1"),
    ("q_over_p_contacts", "fabric", "q/p of the contacts"),
    ("q_over_p_sff", "fabric", "stress-force-fabric q/p"),
    ("a_c", "fabric", "fabric anisotropy a_c"),
    ("a_n", "fabric", "normal-force anisotropy a_n"),
    ("a_t", "fabric", "tangential-force anisotropy a_t"),
    ("coordination", "fabric", "coordination Z"),
    ("rattler_fraction", "fabric", "rattler fraction"),
    ("friction_mobilisation", "fabric", "mean friction mobilisation"),
    ("rolling_mobilisation", "fabric", "mean rolling mobilisation"),
    ("strong_fraction", "fabric", "strong-network fraction"),
    ("a_c_strong", "fabric", "fabric anisotropy of the strong network"),
    ("gini", "fabric", "Gini coefficient of f_n"),
    ("tail_exp_r2", "fabric", "r^2 of the exponential tail"),
    ("tail_gauss_r2", "fabric", "r^2 of the Gaussian tail"),
    ("tail_exp_advantage", "derived", "r^2 of the exponential tail minus that of the Gaussian"),
]

# Seed 003's statements (Wu et al. 2019, sections 4-6 and conclusions), with the sign of the
# trend they state against mu_r (+1 increases, -1 decreases, 0: no sign stated here)
SEED = {
    "tau_over_p": (+1, "eta_c increases with mu_r, linearly correlated with e_c (Fig. 3a)"),
    "void_ratio": (+1, "e_c increases with mu_r (Fig. 3a)"),
    "q_over_p_sff": (+1, "the stress-force-fabric relation holds; at mu_r = 0.6 its q/p is slightly above the external one (Fig. 4b)"),
    "a_c": (+1, "the anisotropies increase about linearly with mu_r, slopes nearly equal (Fig. 18)"),
    "a_n": (+1, "idem"),
    "a_t": (+1, "idem"),
    "friction_mobilisation": (+1, "increases with mu_r; at the critical state nearly the same above mu_r = 0.1 (Fig. 7b)"),
    "strong_fraction": (-1, "the proportion of strong contacts decreases towards a steady value (Fig. 8a)"),
    "gini": (+1, "increases with mu_r, about constant above 0.6 (Fig. 12b)"),
    "tail_exp_advantage": (+1, "the exponential tail turns towards a Gaussian as mu_r decreases (Fig. 11): the exponential "
                               "fit's advantage shrinks as mu_r decreases"),
}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def steady_means(case_dir, steady_from):
    curve = [r for r in read_csv(case_dir / "curve.csv") if float(r["gamma"]) >= steady_from]
    fabric = [r for r in read_csv(case_dir / "fabric.csv") if float(r["gamma"]) >= steady_from]
    if not curve or not fabric:
        raise SystemExit(f"{case_dir}: no row in the steady window gamma >= {steady_from}")
    out = {
        "tau_over_p": statistics.fmean(float(r["tau_over_p"]) for r in curve),
        "void_ratio": statistics.fmean(1.0 / float(r["solid_fraction"]) - 1.0 for r in curve),
    }
    for name, src, _ in QUANTITIES:
        if src == "fabric":
            vals = [float(r[name]) for r in fabric if r[name] not in ("nan", "")]
            out[name] = statistics.fmean(vals) if vals else math.nan
    out["tail_exp_advantage"] = out["tail_exp_r2"] - out["tail_gauss_r2"]
    return out


def mean_se(values):
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return math.nan, math.nan, 0
    if len(v) == 1:
        return v[0], math.nan, 1
    return statistics.fmean(v), statistics.stdev(v) / math.sqrt(len(v)), len(v)


def fit_slope(xs, ys):
    """Least-squares slope and its standard error (residual-based)."""
    n = len(xs)
    if n < 3:
        return math.nan, math.nan
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    s2 = sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / (n - 2)
    return b, math.sqrt(s2 / sxx)


def fmt(v, d=4):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}g}"


def main():
    sweeps = sorted(HERE.glob("sweeps/mu_*"))
    rows = []  # (mu_r, I, quantity) -> mean, se, n
    table = {}
    for sw in sweeps:
        plan = json.loads((sw / "plan.json").read_text())
        mu_r, steady_from = float(plan["mu_r"]), float(plan["steady_from"])
        per = {}
        for rj in sorted(sw.glob("cases/*/result.json")):
            res = json.loads(rj.read_text())
            if res.get("status") != "ok" or not (rj.parent / "fabric.csv").exists():
                continue
            per.setdefault(float(res["inertial_number"]), []).append(steady_means(rj.parent, steady_from))
        for I, cases in per.items():
            for name, _, _ in QUANTITIES:
                table[(mu_r, I, name)] = mean_se([c[name] for c in cases])
    if not table:
        sys.exit("trend.py: no finished case under results/seed003/sweeps/")
    mus = sorted({k[0] for k in table})
    rates = sorted({k[1] for k in table})
    with open(HERE / "trend.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["mu_r", "inertial_number", "quantity", "mean", "standard_error", "packings"])
        for mu in mus:
            for I in rates:
                for name, _, _ in QUANTITIES:
                    if (mu, I, name) in table:
                        m, se, n = table[(mu, I, name)]
                        w.writerow([mu, I, name, repr(m), repr(se), n])
    I0 = rates[0]
    lines = ["# Seed 003's critical-state trends against mu_r, measured (trend.py)", "",
             f"EPSD (c = 3, 2D), Lees-Edwards simple shear at constant sigma_gg, steady window of each case; "
             f"mean +- standard error over the packings. Inputs: `presets/`, the sweeps: `sweeps/`. "
             f"Rate check: every quantity also at I = {fmt(rates[-1])} (trend.csv).", ""]
    head = "| quantity | " + " | ".join(f"mu_r = {fmt(m, 3)}" for m in mus) + " |"
    lines += [f"## At I = {fmt(I0)}", "", head, "|" + "---|" * (len(mus) + 1)]
    for name, _, label in QUANTITIES:
        cells = []
        for mu in mus:
            m, se, n = table.get((mu, I0, name), (math.nan, math.nan, 0))
            cells.append(f"{fmt(m)} +- {fmt(se, 2)} ({n})")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines += ["", "## Trends: slope against mu_r on [0, 0.6] at I = " + fmt(I0) + ", and seed 003's statement", "",
              "| quantity | slope +- se | measured | seed 003 | reproduced |", "|---|---|---|---|---|"]
    for name, _, label in QUANTITIES:
        pts = [(mu, table[(mu, I0, name)][0]) for mu in mus if mu <= 0.6 + 1e-12 and (mu, I0, name) in table
               and not math.isnan(table[(mu, I0, name)][0])]
        b, se = fit_slope([p[0] for p in pts], [p[1] for p in pts])
        measured = "-" if math.isnan(b) or math.isnan(se) else ("increases" if b > 2 * se else "decreases" if b < -2 * se else "no trend (|slope| < 2 se)")
        sign, text = SEED.get(name, (0, ""))
        if sign == 0 or measured == "-":
            verdict = "-"
        else:
            verdict = "yes" if (sign > 0 and measured == "increases") or (sign < 0 and measured == "decreases") else "no"
        lines.append(f"| {label} | {fmt(b)} +- {fmt(se, 2)} | {measured} | {text} | {verdict} |")
    (HERE / "trend.md").write_text("\n".join(lines) + "\n")
    print((HERE / "trend.md").read_text())


if __name__ == "__main__":
    main()
