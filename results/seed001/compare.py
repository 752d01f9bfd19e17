#!/usr/bin/env python3
"""Seed 001's statements on the Iwashita-Oda coefficient alpha, tested on the committed cases.

Reads the finished cases under results/seed001/ (each case's result.json: its `analysis`, the
figures `rollbench biaxial` measured on its curve and displacement field):

- paper/alpha_<a>/p<k>/          Iwashita-Oda, the alpha table (mu = 0.6, sigma_3 = 1 MPa);
- paper/<law>/alpha_<a>/p<k>/    Model 5 (luding_spring) and EPSD at Iwashita-Oda's strength;
- rate_half/alpha_<a>/p<k>/      the same packings at half the inertial number (alpha 0 and 1);

and writes compare.md and compare.csv next to this script: per alpha the mean over the packings
and its standard error (sample sd / sqrt(n)), then every statement of seed 001 (Mohamed &
Gutierrez 2010, sections 4-6 and conclusions; the figure each number is read from is named)
with the measured figure, the criterion it is judged by, and the verdict. The criteria are
written beside each verdict; they follow the precision the seed's own wording carries ("about
27 deg" read off a figure: 1.5 deg), and are not fitted to the figures measured here.

Verdicts: "reproduced", "not reproduced" (the measured figure contradicts the statement by the
stated criterion), "not resolved" (consistent with the statement but not confirmed by it: a
value "about X" missed by more than the criterion yet within 2 standard errors, or a difference
of the stated sign within 2 standard errors), or "open" (too few packings to judge: 3 for the
curve figures; for a band's orientation and thickness, BAND_N_MIN packings with a distinct
band). Only the Python standard library.
"""
import csv
import json
import math
import pathlib
import statistics

HERE = pathlib.Path(__file__).resolve().parent
ALPHAS = [0.0, 0.001, 0.01, 0.1, 0.2, 0.5, 1.0]
LAWS = ["luding_spring", "epsd"]
BAND_N_MIN = 2  # packings with a distinct band needed to use an alpha's band orientation or thickness

# (key in result.json's analysis, label, digits)
MEASURES = [
    ("peak_friction_deg", "peak secant friction angle phi_s (deg)", 2),
    ("residual_friction_deg", "residual friction angle (deg)", 2),
    ("dilation_deg", "dilation angle, steepest (seed eq. 11) (deg)", 2),
    ("dilation_at_peak_deg", "dilation angle at the peak (deg)", 2),
    ("young_over_kn", "E/K_n", 3),
    ("poisson_ratio", "Poisson's ratio nu", 3),
    ("band_total.orientation_acute_deg", "band orientation theta_m (deg)", 1),
    ("band_mohr_coulomb_deg", "Mohr-Coulomb orientation (deg)", 1),
    ("band_roscoe_deg", "Roscoe orientation (deg)", 1),
    ("band_arthur_vardoulakis_deg", "Arthur-Vardoulakis orientation (deg)", 1),
    ("band_total.thickness_d50", "band thickness (D50)", 1),
    ("band_total.localisation_index", "localisation index of the total displacement", 3),
    ("band_total.distinct", "distinct band (fraction of packings)", 2),
]
CURVE_MEASURES = MEASURES[:6]  # from the curve alone: the ones the other laws' table reports
RATE_MEASURES = MEASURES[:11]  # compared at the two rates (not the band's L and flag)


def fmt_alpha(a):
    return "0" if a == 0 else ("1" if a == 1 else repr(a))


def value(analysis, key):
    """The measure, or None when absent; a band's orientation and thickness only where the band
    of the total displacement is distinct and refined (and its thickness resolved), as in the
    table `rollbench biaxial` writes (app/cmd_biaxial.cpp)."""
    band = analysis.get("band_total", {})
    if key == "band_total.distinct":
        return 1.0 if band.get("distinct") and band.get("refined") else 0.0
    if key in ("band_total.orientation_acute_deg", "band_total.thickness_d50"):
        if not (band.get("distinct") and band.get("refined")):
            return None
        if key.endswith("thickness_d50") and not band.get("thickness_resolved"):
            return None
    v = analysis
    for part in key.split("."):
        if not isinstance(v, dict) or part not in v:
            return None
        v = v[part]
    if isinstance(v, bool):
        return 1.0 if v else 0.0
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def load(folder):
    """{alpha: {packing: analysis}} of the finished cases under folder/alpha_<a>/p<k>/."""
    out = {}
    for a in ALPHAS:
        d = folder / f"alpha_{fmt_alpha(a)}"
        for res in sorted(d.glob("p*/result.json")):
            data = json.loads(res.read_text())
            if "analysis" in data:
                out.setdefault(a, {})[int(res.parent.name[1:])] = data["analysis"]
    return out


class Stat:
    """Mean, sample sd and standard error of one measure over packings."""

    def __init__(self, xs):
        self.xs = [x for x in xs if x is not None]
        self.n = len(self.xs)
        self.mean = statistics.fmean(self.xs) if self.xs else float("nan")
        self.sd = statistics.stdev(self.xs) if self.n > 1 else float("nan")
        self.se = self.sd / math.sqrt(self.n) if self.n > 1 else float("nan")

    def text(self, digits):
        if self.n == 0:
            return "-"
        s = f"{self.mean:.{digits}f}"
        return s + (f" ± {self.se:.{digits}f}" if self.n > 1 else " (n = 1)")


def stat(cases, a, key):
    return Stat([value(an, key) for an in cases.get(a, {}).values()])


def diff_se(s, t):
    """Standard error of s.mean - t.mean (independent packings)."""
    return math.hypot(s.se, t.se)


def near(s, seed, base, n_min=3):
    """Verdict of "about seed": within base of it; or only within 2 standard errors (a scatter
    between packings wider than base: consistent, not confirmed); or neither."""
    if s.n < n_min:
        return "open"
    d = abs(s.mean - seed)
    if d <= base:
        return "reproduced"
    return "not resolved" if d <= 2 * s.se else "not reproduced"


def signed(d, se, enough=True):
    """Verdict of a difference the statement says is positive: beyond 2 standard errors, or
    positive but within them (not resolved), or not positive."""
    if not enough:
        return "open"
    if d > 2 * se:
        return "reproduced"
    return "not resolved" if d > 0 else "not reproduced"


def verdict(ok, enough=True):
    if not enough:
        return "open"
    return "reproduced" if ok else "not reproduced"


def main():
    io = load(HERE / "paper")
    laws = {law: load(HERE / "paper" / law) for law in LAWS}
    half = load(HERE / "rate_half")
    rows = []  # compare.csv: the per-alpha table
    tables = [("iwashita_oda", io, MEASURES)] + [(law, cases, CURVE_MEASURES) for law, cases in laws.items()]
    for law, cases, measures in tables:
        for a in ALPHAS:
            for key, _, _ in measures:
                s = stat(cases, a, key)
                if s.n:
                    rows.append({"law": law, "alpha": a, "measure": key, "n": s.n, "mean": s.mean,
                                 "se": s.se if s.n > 1 else ""})

    claims = []  # (statement, source, measured, criterion, verdict)

    def S(a, key):
        return stat(io, a, key)

    enough3 = lambda *ss: all(s.n >= 3 for s in ss)

    # --- peak secant friction angle (Fig. 4a, mu = 0.6)
    for a, seed in ((0.0, 27.0), (1.0, 39.5)):
        s = S(a, "peak_friction_deg")
        claims.append((f"phi_s is about {seed:g} deg at alpha = {fmt_alpha(a)}", "Fig. 4a, section 5",
                       f"{s.text(2)} deg", f"within 1.5 deg of {seed:g}", near(s, seed, 1.5)))
    phis = [S(a, "peak_friction_deg") for a in ALPHAS]
    drops = [(ALPHAS[i], ALPHAS[i + 1], phis[i + 1].mean - phis[i].mean, diff_se(phis[i + 1], phis[i]))
             for i in range(len(ALPHAS) - 1)]
    worst = min(drops, key=lambda d: d[2] / d[3] if d[3] > 0 else d[2])
    claims.append(("phi_s increases continuously with alpha", "Fig. 4a, conclusion 2",
                   "smallest step " + f"{fmt_alpha(worst[0])} -> {fmt_alpha(worst[1])}: {worst[2]:+.2f} ± {worst[3]:.2f} deg",
                   "no step between neighbouring alphas falls by more than 2 se",
                   verdict(all(d[2] >= -2 * d[3] for d in drops), enough3(*phis))))
    p0, p02, p1 = S(0.0, "peak_friction_deg"), S(0.2, "peak_friction_deg"), S(1.0, "peak_friction_deg")
    if p0.n and p02.n and p1.n:
        total = p1.mean - p0.mean
        frac = (p02.mean - p0.mean) / total
        # delta-method error of the fraction (independent packings)
        frac_se = math.hypot(math.hypot(p02.se, p0.se) / total, frac * math.hypot(p1.se, p0.se) / total)
        claims.append(("the largest increase of phi_s is at alpha < 0.2; above 0.2 the change is very small",
                       "Fig. 4a, conclusion 2",
                       f"phi(0.2) - phi(0) = {frac:.2f} ± {frac_se:.2f} of phi(1) - phi(0); phi(1) - phi(0.2) = "
                       f"{p1.mean - p02.mean:+.2f} ± {diff_se(p1, p02):.2f} deg",
                       "at least 0.75 of the rise from 0 to 1 by alpha = 0.2",
                       verdict(frac >= 0.75, enough3(p0, p02, p1))))
    # the size of the rise: "increased by about 8-12 deg when alpha was increased from 0 to 1"
    if p0.n and p1.n:
        rise, rise_se = p1.mean - p0.mean, diff_se(p1, p0)
        claims.append(("phi_s rises by about 8-12 deg from alpha = 0 to 1", "conclusion 2",
                       f"{rise:.2f} ± {rise_se:.2f} deg", "the rise within [8, 12] deg, widened by 2 se",
                       verdict(8 - 2 * rise_se <= rise <= 12 + 2 * rise_se, enough3(p0, p1))))

    # --- E and nu (Fig. 3, K_s/K_n = 1)
    es = [S(a, "young_over_kn") for a in ALPHAS if S(a, "young_over_kn").n]
    nus = [S(a, "poisson_ratio") for a in ALPHAS if S(a, "poisson_ratio").n]
    if es:
        e_all = statistics.fmean(s.mean for s in es)
        claims.append(("E/K_n is about 0.3 at K_s/K_n = 1", "Fig. 3a, section 4",
                       f"{min(s.mean for s in es):.3f} to {max(s.mean for s in es):.3f} over alpha",
                       "within 20 % of 0.3", verdict(all(abs(s.mean - 0.3) <= 0.06 for s in es))))
        claims.append(("alpha has a very small effect on E/K_n", "Fig. 3a, section 4",
                       f"(max - min) / mean over alpha = {(max(s.mean for s in es) - min(s.mean for s in es)) / e_all:.3f}",
                       "at most 0.10", verdict((max(s.mean for s in es) - min(s.mean for s in es)) / e_all <= 0.10,
                                              len(es) >= 5)))
    if nus:
        claims.append(("nu is about 0.25 at K_s/K_n = 1", "Fig. 3b, section 4",
                       f"{min(s.mean for s in nus):.3f} to {max(s.mean for s in nus):.3f} over alpha",
                       "within 0.05 of 0.25", verdict(all(abs(s.mean - 0.25) <= 0.05 for s in nus))))
        claims.append(("alpha has a very small effect on nu", "Fig. 3b, section 4",
                       f"max - min over alpha = {max(s.mean for s in nus) - min(s.mean for s in nus):.3f}",
                       "at most 0.05", verdict(max(s.mean for s in nus) - min(s.mean for s in nus) <= 0.05, len(nus) >= 5)))

    # --- dilation angle (Fig. 6a, eq. 11: the steepest dilation; also reported at the peak)
    for key, name in (("dilation_deg", "steepest, seed eq. 11"), ("dilation_at_peak_deg", "at the peak")):
        ps = {a: S(a, key) for a in ALPHAS}
        for a, seed in ((0.0, 14.0), (0.2, 18.5), (1.0, 15.5)):
            s = ps[a]
            if s.n:
                claims.append((f"psi is about {seed:g} deg at alpha = {fmt_alpha(a)}", f"Fig. 6a, section 5 ({name})",
                               f"{s.text(2)} deg", f"within 1.5 deg of {seed:g}", near(s, seed, 1.5)))
        have = [a for a in ALPHAS if ps[a].n]
        if len(have) >= 5:
            amax = max(have, key=lambda a: ps[a].mean)
            fall = ps[amax].mean - ps[1.0].mean
            fall_se = diff_se(ps[amax], ps[1.0])
            lowest = min(have, key=lambda a: ps[a].mean)
            shape = lowest == 0.0 and amax in (0.1, 0.2, 0.5)
            claims.append(("psi is lowest at alpha = 0, rises to a maximum near alpha = 0.2, then falls by about 2 deg "
                           "towards alpha = 1", f"Fig. 6a, conclusion 3 ({name})",
                           f"lowest at alpha = {fmt_alpha(lowest)}; maximum {ps[amax].mean:.2f} deg at alpha = {fmt_alpha(amax)}; "
                           f"maximum - psi(1) = {fall:+.2f} ± {fall_se:.2f} deg",
                           "lowest at 0, maximum at alpha in {0.1, 0.2, 0.5}, and psi(max) - psi(1) > 2 se "
                           "(> 0 only: not resolved)",
                           signed(fall, fall_se, all(ps[a].n >= 3 for a in have)) if shape else
                           verdict(False, all(ps[a].n >= 3 for a in have))))

    # --- shear bands (Fig. 8, conclusion 4)
    low = [S(a, "band_total.distinct") for a in (0.0, 0.001)]
    high = [S(a, "band_total.distinct") for a in (0.01, 0.1, 1.0)]
    if all(s.n for s in low + high):
        li_low = [S(a, "band_total.localisation_index") for a in (0.0, 0.001)]
        li_high = [S(a, "band_total.localisation_index") for a in (0.01, 0.1, 1.0)]
        claims.append(("no clear shear band at alpha = 0 and 0.001 at the residual state; distinct bands at 0.01, 0.1 "
                       "and 1", "Fig. 8, conclusion 4",
                       "distinct in " + ", ".join(f"{s.mean:.2f}" for s in low) + " of the packings at alpha = 0, 0.001 and "
                       + ", ".join(f"{s.mean:.2f}" for s in high) + " at 0.01, 0.1, 1; localisation index "
                       + ", ".join(f"{s.mean:.2f}" for s in li_low + li_high),
                       "distinct in at most 1/3 of the packings at alpha <= 0.001 and in at least 2/3 at alpha >= 0.01",
                       verdict(all(s.mean <= 1 / 3 + 1e-9 for s in low) and all(s.mean >= 2 / 3 - 1e-9 for s in high),
                               all(s.n >= 3 for s in low + high))))

        li0, li1 = S(0.0, "band_total.localisation_index"), S(1.0, "band_total.localisation_index")
        claims.append(("deformation localises more with rolling resistance (diffuse at alpha = 0, localised at 1)",
                       "Fig. 8, conclusion 4", f"localisation index L(1) - L(0) = {li1.mean - li0.mean:+.2f} ± "
                       f"{diff_se(li1, li0):.2f}", "> 2 se (> 0 only: not resolved)",
                       signed(li1.mean - li0.mean, diff_se(li1, li0), enough3(li0, li1))))

    # --- band orientation (Fig. 9, conclusion 5)
    # a band's orientation and thickness exist only where it is distinct: these use the alphas
    # with a distinct band in at least 2 packings (BAND_N_MIN)
    th = {a: S(a, "band_total.orientation_acute_deg") for a in ALPHAS}
    for a, seed in ((0.0, 54.5), (1.0, 58.0)):
        s = th[a]
        if s.n:
            claims.append((f"theta_m is about {seed:g} deg at alpha = {fmt_alpha(a)}", "Fig. 9, section 6",
                           f"{s.text(1)} deg", f"within 3 deg of {seed:g}", near(s, seed, 3.0, BAND_N_MIN)))
    have = [a for a in ALPHAS if th[a].n >= BAND_N_MIN]
    if len(have) >= 5 and 0.0 in have and 1.0 in have:
        amax = max(have, key=lambda a: th[a].mean)
        rise, rise_se = th[amax].mean - th[0.0].mean, diff_se(th[amax], th[0.0])
        fall, fall_se = th[amax].mean - th[1.0].mean, diff_se(th[amax], th[1.0])
        claims.append(("theta_m rises from alpha = 0 to a maximum of about 60 deg near alpha = 0.15-0.25, then falls "
                       "slightly towards alpha = 1", "Fig. 9, conclusion 5",
                       f"maximum {th[amax].mean:.1f} deg at alpha = {fmt_alpha(amax)}; rise from 0 {rise:+.1f} ± {rise_se:.1f}, "
                       f"fall to 1 {fall:+.1f} ± {fall_se:.1f} deg (alphas with >= {BAND_N_MIN} distinct bands: "
                       + ", ".join(fmt_alpha(a) for a in have) + ")",
                       "maximum at alpha in {0.1, 0.2, 0.5}, fall >= 0, rise > 2 se (> 0 only: not resolved)",
                       signed(rise, rise_se) if amax in (0.1, 0.2, 0.5) and fall >= 0 else verdict(False)))
        closest = []
        above_below = []
        for a in have:
            t = th[a].mean
            theo = {name: S(a, key).mean for name, key in (("Mohr-Coulomb", "band_mohr_coulomb_deg"),
                                                           ("Roscoe", "band_roscoe_deg"),
                                                           ("Arthur-Vardoulakis", "band_arthur_vardoulakis_deg"))}
            closest.append((a, min(theo, key=lambda k: abs(theo[k] - t))))
            above_below.append((a, theo["Mohr-Coulomb"] > t > theo["Roscoe"]))
        n_av = sum(1 for _, c in closest if c == "Arthur-Vardoulakis")
        claims.append(("theta_m is closest to the Arthur-Vardoulakis orientation, whatever alpha", "Fig. 9, conclusion 5",
                       f"closest to Arthur-Vardoulakis at {n_av} of {len(closest)} alphas ("
                       + ", ".join(f"{fmt_alpha(a)}: {c}" for a, c in closest) + ")",
                       "Arthur-Vardoulakis closest at every alpha", verdict(n_av == len(closest))))
        fails = [fmt_alpha(a) for a, ok in above_below if not ok]
        claims.append(("the Mohr-Coulomb orientation lies above theta_m and the Roscoe orientation below it",
                       "Fig. 9, conclusion 5", f"both hold at {len(above_below) - len(fails)} of {len(above_below)} alphas"
                       + (f" (not at alpha = {', '.join(fails)})" if fails else ""),
                       "both at every alpha", verdict(not fails)))

    # --- band thickness (Fig. 10, conclusion 6)
    tk = {a: S(a, "band_total.thickness_d50") for a in ALPHAS}
    for a, seed in ((0.0, 18.0), (0.1, 12.0), (1.0, 10.0)):
        s = tk[a]
        if s.n:
            claims.append((f"the band is about {seed:g} D50 thick at alpha = {fmt_alpha(a)}", "Fig. 10, conclusion 6",
                           f"{s.text(1)} D50 (n = {s.n})", f"within 25 % of {seed:g}", near(s, seed, 0.25 * seed, BAND_N_MIN)))
    if tk[0.0].n and tk[1.0].n:
        d, dse = tk[0.0].mean - tk[1.0].mean, diff_se(tk[0.0], tk[1.0])
        claims.append(("the band thins as alpha increases (18 -> 10 D50 from alpha = 0 to 1)", "Fig. 10, conclusion 6",
                       f"thickness(0) - thickness(1) = {d:+.1f} ± {dse:.1f} D50", "> 2 se (> 0 only: not resolved)",
                       signed(d, dse, tk[0.0].n >= BAND_N_MIN and tk[1.0].n >= BAND_N_MIN)))

    # --- quasi-static check: the same packings at half the inertial number (paired by packing)
    rate_rows = []
    for a, cases in sorted(half.items()):
        for key, label, digits in RATE_MEASURES:
            pairs = [(value(io[a][k], key), value(an, key)) for k, an in sorted(cases.items()) if k in io.get(a, {})]
            pairs = [(f, h) for f, h in pairs if f is not None and h is not None]
            if not pairs:
                continue
            change = Stat([h - f for f, h in pairs])
            spread = S(a, key)  # the packings of the alpha table at the full rate
            rate_rows.append((a, label, digits, Stat([f for f, _ in pairs]), Stat([h for _, h in pairs]), change, spread.sd))
            if key in ("peak_friction_deg", "dilation_deg", "young_over_kn", "band_total.orientation_acute_deg",
                       "band_total.thickness_d50"):
                if change.n < 3 or not math.isfinite(spread.sd):
                    v = "open"
                elif abs(change.mean) <= spread.sd:
                    v = "reproduced"
                else:  # larger than the spread: a rate effect if it is also beyond 2 se of 0
                    v = "not reproduced" if abs(change.mean) > 2 * change.se else "not resolved"
                claims.append((f"quasi-static: halving I leaves the {label} unchanged at alpha = {fmt_alpha(a)}",
                               "issue 13 (seed 001 runs quasi-statically)",
                               f"change {change.text(digits)} over {change.n} packings; sd between packings {spread.sd:.{digits}f}",
                               "mean change no larger than the sd between packings (larger but within 2 se of 0: "
                               "not resolved)", v))

    # --- other laws at Iwashita-Oda's strength
    law_rows = []
    for law, cases in laws.items():
        for a in ALPHAS:
            s = stat(cases, a, "peak_friction_deg")
            if s.n:
                law_rows.append((law, a, s, stat(cases, a, "dilation_deg"), stat(cases, a, "young_over_kn"),
                                 stat(cases, a, "band_total.orientation_acute_deg"), stat(cases, a, "band_total.thickness_d50")))

    write_csv(rows)
    write_md(io, claims, rate_rows, law_rows)


def write_csv(rows):
    with open(HERE / "compare.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["law", "alpha", "measure", "n", "mean", "se"])
        w.writeheader()
        for r in rows:
            w.writerow(r)


def write_md(io, claims, rate_rows, law_rows):
    out = []
    out.append("# Seed 001's statements, tested (written by compare.py from the committed cases)\n")
    out.append("Iwashita–Oda rolling resistance, `rollbench biaxial --preset paper` (6 556 disks, μ = 0.6, "
               "σ_3 = 1 MPa, I = 2.5·10⁻⁴). Mean ± standard error over the packings (n per α below).\n")
    head = "| α | n | " + " | ".join(label for _, label, _ in MEASURES) + " |"
    out.append(head)
    out.append("|" + "---|" * (len(MEASURES) + 2))
    for a in ALPHAS:
        if a not in io:
            continue
        cells = [fmt_alpha(a), str(len(io[a]))] + [stat(io, a, key).text(d) for key, _, d in MEASURES]
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("## The statements\n")
    out.append("| statement | where | measured | criterion | verdict |")
    out.append("|---|---|---|---|---|")
    for c in claims:
        out.append("| " + " | ".join(c) + " |")
    kinds = ("reproduced", "not resolved", "not reproduced", "open")
    counts = {v: sum(1 for c in claims if c[4] == v) for v in kinds}
    out.append("")
    out.append(", ".join(f"{counts[v]} {v}" for v in kinds) + ".\n")
    out.append("## Quasi-static check: the same packings at half the inertial number\n")
    if rate_rows:
        out.append("Per packing, the figure at I = 1.25·10⁻⁴ minus the same packing's at I = 2.5·10⁻⁴; mean ± standard "
                   "error of that change over the packings run at both rates, beside the spread between packings "
                   "(sample sd over the α table's packings at the full rate). A rate effect shows as a change larger "
                   "than that spread.\n")
        out.append("| α | measure | n | I = 2.5·10⁻⁴ | I = 1.25·10⁻⁴ | change | sd between packings |")
        out.append("|---|---|---|---|---|---|---|")
        for a, label, d, full, halfv, ch, sd in rate_rows:
            sd_text = f"{sd:.{d}f}" if math.isfinite(sd) else "-"
            out.append(f"| {fmt_alpha(a)} | {label} | {ch.n} | {full.text(d)} | {halfv.text(d)} | {ch.text(d)} | {sd_text} |")
    else:
        out.append("No case at half the rate has finished yet.")
    out.append("")
    out.append("## Other laws at Iwashita–Oda's strength (μ_r = 2α)\n")
    if law_rows:
        out.append("| law | α | n | φ_s peak (°) | ψ steepest (°) | E/K_n | θ_m (°) | thickness (D50) |")
        out.append("|---|---|---|---|---|---|---|---|")
        for a in ALPHAS:
            if a in io and any(r[1] == a for r in law_rows):
                out.append(f"| iwashita_oda | {fmt_alpha(a)} | {len(io[a])} | " + " | ".join(
                    stat(io, a, key).text(d) for key, d in (("peak_friction_deg", 2), ("dilation_deg", 2), ("young_over_kn", 3),
                                                           ("band_total.orientation_acute_deg", 1),
                                                           ("band_total.thickness_d50", 1))) + " |")
        for law, a, phi, psi, e, th, tk in law_rows:
            out.append(f"| {law} | {fmt_alpha(a)} | {phi.n} | {phi.text(2)} | {psi.text(2)} | {e.text(3)} | {th.text(1)} | {tk.text(1)} |")
    else:
        out.append("No case with another law has finished yet.")
    (HERE / "compare.md").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
