#!/usr/bin/env python3
"""ctest engine_export_lammps / engine_export_liggghts (label engines): `rollbench export` ->
`mpirun -np 2 lmp` (or liggghts) -> `rollbench import`, and the engine's run against rollbench's own
`rollbench run` of the same case. Usage: engine_export.py ENGINE ROLLBENCH WORK_DIR CASE_JSON.

LIGGGHTS case (app/tests/engine_case_walls.json): the same disks prepared between walls, wall-driven
shear (LIGGGHTS cannot shear a periodic cell), rolling epsd with c = k_t/(k_n mu_r^2) -> LIGGGHTS
`rolling_friction epsd2` (whose rolling stiffness is kt R*^2); in 2D LIGGGHTS's disk inertia is
(2/5) m R^2 (no disc option), rollbench's (1/2) m R^2: a stated difference of the comparison.

LAMMPS case (app/tests/engine_case.json): 400 disks (2D), radii uniform in [0.9, 1.1] mm, prepared by
rollbench at P = 1000 N/m (preparation friction 0.1); Lees-Edwards simple shear at constant volume,
I = 0.01 (at the sample's pressure), strain 2; linear normal law k_n = 1e6 N/m, e = 0.5; slider
k_t = 2/7 k_n, mu = 0.5; rolling luding_spring (M5) k_r = 0.25 k_n, mu_r = 0.1 -> LAMMPS
`rolling sds` (the law's trait engine_counterparts).

Criterion (stated, not tuned): for Z, sigma_gg and tau/P, the time average over the steady window,
the second half of the case's strain (LAMMPS case: gamma in [1, 2]; at constant volume sigma_gg
still rises through [0.5, 1]). The engine's run is one trajectory of a chaotic system; it agrees
with rollbench when it lies within the spread of rollbench's own trajectories of the same case:
rollbench runs the case ENSEMBLE times, the k-th with the inertial number scaled by 1 + k 1e-9
(the same physics; the trajectories part within the transient), and the engine agrees when
|mean_engine - m_r| <= t s_r sqrt(1 + 1/ENSEMBLE), m_r and s_r the mean and standard deviation of
the ensemble's window averages, t the two-sided 99.7 % Student quantile at ENSEMBLE - 1 degrees
of freedom (a prediction interval for one more member of the ensemble).
Why not the block means of one run: their standard error (5 blocks of one trajectory) is smaller
than the run-to-run spread near jamming. Measured on 8 samples of this case (prepare seeds 1-7 with
the build of 3602079, and seed 7 of the next build, whose sample differs at round-off), that
criterion failed on 2 of them (seed 1 and the second seed 7), while the same 3602079 build passed
it on its own seed 7: the verdict was set by the sample, not by the code. The ensemble's spread
is the honest width: near jamming one trajectory's sigma_gg average varies by about 10 % between
trajectories of one sample (sd 1100-1400 N/m at 12 000 N/m, measured), so the bound on sigma_gg is
wide (about 45 %); Z and tau/P are held to about 8 % and 15-30 %. That is too wide to catch every
mapping error: with the engine's k_n doubled in the deck (measured), sigma_gg rose 56 % (3.7 sd)
and Z and tau/P stayed within 1.5 sd, so the test still passed. A sharper test needs an ensemble
of the engine too, or a case farther from jamming (an open item, stop 24's closing note).

Before the engine part (run also without the engines): export refuses, naming what the engine
lacks, the nearest equivalent and what differs, a stress servo, Lees-Edwards on LIGGGHTS, a rolling
law with no LAMMPS counterpart, and mu_r_s != mu_r_d (one mu_roll); import refuses a changed line
of the engine's curve file naming file and line. Exit 77 (ctest SKIP) when lmp or mpirun is missing.
"""
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ENGINE, RB, WORK, CASE = sys.argv[1], sys.argv[2], Path(sys.argv[3]), Path(sys.argv[4])
EXE = {"lammps": "lmp", "liggghts": "liggghts"}[ENGINE]
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1",
           OMPI_MCA_btl_vader_single_copy_mechanism="none")
# 8 trajectories; the sanitizer build sets fewer (app/CMakeLists.txt: it checks memory, not statistics)
_ens = os.environ.get("ROLLBENCH_EXPORT_ENSEMBLE", "8")
if not _ens.isdigit() or int(_ens) < 2:
    sys.exit(f"FAILED: ROLLBENCH_EXPORT_ENSEMBLE = '{_ens}'; allowed an integer >= 2 (a spread needs two trajectories)")
ENSEMBLE = int(_ens)
# the second half of the case's strain (the first half: the transient from the prepared state)
WINDOW = (0.5 * json.loads(CASE.read_text())["case"]["strain_end"], json.loads(CASE.read_text())["case"]["strain_end"])
BLOCKS = 5
failures = []


def run(cmd, cwd, ok=True):
    p = subprocess.run(cmd, cwd=cwd, env=ENV, capture_output=True, text=True)
    if ok and p.returncode != 0:
        sys.exit(f"FAILED: {' '.join(map(str, cmd))}\n{p.stdout[-3000:]}{p.stderr[-3000:]}")
    return p


def refused(what, cmd, cwd, needles):
    p = run(cmd, cwd, ok=False)
    msg = p.stdout + p.stderr
    if p.returncode == 0 or not all(n in msg for n in needles):
        failures.append(f"{what}: exit {p.returncode}, expected a refusal naming {needles}; got: {msg.strip()[-400:]}")
    else:
        print(f"refused as expected: {what}: {msg.strip().splitlines()[-1][:300]}")


if WORK.exists():
    shutil.rmtree(WORK)
WORK.mkdir(parents=True)
base = json.loads(CASE.read_text())
(WORK / "case.json").write_text(json.dumps(base, indent=1))


def variant(name, edit):
    c = json.loads(json.dumps(base))
    edit(c)
    (WORK / name).write_text(json.dumps(c, indent=1))
    return name


# the sample is prepared once (rollbench's preparation), every variant reuses it
run([RB, "run", "--case", "case.json", "--write-lammps-data", "prepared.data"], WORK)
if ENGINE == "lammps":  # the refusals depend on the case, not on the engine run: checked once
    refused("stress servo", [RB, "export", "--engine", "lammps", "--case",
            variant("servo.json", lambda c: c["case"].update(control="stress_servo")), "--out", "x1"], WORK,
            ["stress_servo", "nearest equivalent", "constant_volume", "what differs"])
    refused("Lees-Edwards on LIGGGHTS", [RB, "export", "--engine", "liggghts", "--case", "case.json", "--out", "x2"], WORK,
            ["lees_edwards", "nearest equivalent", "walls", "what differs"])
    refused("rolling law without a LAMMPS counterpart", [RB, "export", "--engine", "lammps", "--case",
            variant("kb.json", lambda c: c["case"]["model"].update(rolling="kuhn_bagi_spring")), "--out", "x3"], WORK,
            ["kuhn_bagi_spring", "no lammps counterpart", "rolling sds", "luding_spring"])
    refused("two rolling coefficients", [RB, "export", "--engine", "lammps", "--case",
            variant("mud.json", lambda c: c["case"]["model"]["rolling_params"].update(mu_r_d=0.05)), "--out", "x4"], WORK,
            ["mu_r_d", "0.05", "nearest", "mu_r_d = 0.1"])
    for d in ("x1", "x2", "x3", "x4"):
        if (WORK / d / "rollbench_export.json").exists():
            failures.append(f"a refused export left a finished-looking {d}/rollbench_export.json")

else:
    # epsd with another stiffness than epsd2's kt R*^2 is written as epsd3 (rollingStiffness c)
    run([RB, "export", "--engine", "liggghts", "--case",
         variant("c.json", lambda c: c["case"]["model"]["rolling_params"].update(c=3, eta_r=0.2)), "--out", "x5"], WORK)
    deck5 = (WORK / "x5" / "in.rollbench").read_text()
    for needle in ("rolling_friction epsd3", "rollingStiffness scalar 3", "coefficientRollingViscousDamping peratomtypepair 1 0.2"):
        if needle not in deck5:
            failures.append(f"epsd with c = 3, eta_r = 0.2: the LIGGGHTS deck lacks '{needle}'")
    refused("a parameter no LIGGGHTS epsd holds", [RB, "export", "--engine", "liggghts", "--case",
            variant("f.json", lambda c: c["case"]["model"]["rolling_params"].update(f=0.5)), "--out", "x7"], WORK,
            ["'f' = 0.5", "rolling_friction epsd2", "nearest", "f = 0"])
    refused("rolling law without a LIGGGHTS counterpart", [RB, "export", "--engine", "liggghts", "--case",
            variant("m5.json", lambda c: c["case"]["model"].update(rolling="luding_spring", rolling_params={})),
            "--out", "x6"], WORK, ["luding_spring", "no liggghts counterpart", "rolling_friction epsd2", "epsd"])

missing = [e for e in (EXE, "mpirun") if shutil.which(e) is None]
if missing:
    if failures:
        sys.exit("FAILED:\n  " + "\n  ".join(failures))
    print(f"SKIP: {', '.join(missing)} not found (./run.sh installs lammps, liggghts and openmpi-bin)")
    sys.exit(77)

out = WORK / ENGINE
run([RB, "export", "--engine", ENGINE, "--case", "case.json", "--out", str(out)], WORK)
t0 = time.time()
run(["mpirun", "-np", "2", "--bind-to", "none", EXE, "-in", "in.rollbench", "-log", "log.rollbench"], out)
t_engine = time.time() - t0
run([RB, "import", "--engine", ENGINE, str(out)], WORK)
t0 = time.time()
run([RB, "run", "--case", "case.json", "--threads", "1", "--csv", "rollbench_curve.csv", "--json", "rollbench_result.json"], WORK)
t_rb = time.time() - t0
# rollbench's ensemble (see the criterion): member 0 is the run above
for k in range(1, ENSEMBLE):
    c = json.loads(json.dumps(base))
    c["case"]["inertial_number"] *= 1 + k * 1e-9
    (WORK / f"ensemble_{k}.json").write_text(json.dumps(c, indent=1))
    run([RB, "run", "--case", f"ensemble_{k}.json", "--threads", "1", "--csv", f"rollbench_curve_{k}.csv"], WORK)

# import is strict: a changed number in the engine's curve file is refused naming file and line
curve = (out / "curve.engine.txt").read_text().splitlines()
bad = list(curve)
bad[5 if ENGINE == "lammps" else 4] = bad[5 if ENGINE == "lammps" else 4].replace(" ", " x", 1)
(out / "curve.engine.txt").write_text("\n".join(bad) + "\n")
refused("a changed curve line", [RB, "import", "--engine", ENGINE, str(out), "--csv", "bad.csv", "--json", "bad.json"],
        WORK, [f"curve.engine.txt:{6 if ENGINE == 'lammps' else 5}", "not a finite number"])
(out / "curve.engine.txt").write_text("\n".join(curve) + "\n")
other = "liggghts" if ENGINE == "lammps" else "lammps"
refused("import as the other engine", [RB, "import", "--engine", other, str(out), "--csv", "bad.csv", "--json", "bad.json"],
        WORK, ["rollbench_export.json", ENGINE])


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def steady(rs, col):
    """mean of BLOCKS block means over WINDOW and its standard error"""
    width = (WINDOW[1] - WINDOW[0]) / BLOCKS
    blocks = [[] for _ in range(BLOCKS)]
    for r in rs:
        g = float(r["gamma"])
        if WINDOW[0] <= g <= WINDOW[1] + 1e-9:
            blocks[min(BLOCKS - 1, int((g - WINDOW[0]) / width))].append(float(r[col]))
    if any(len(b) < 3 for b in blocks):
        sys.exit(f"FAILED: a block of the window {WINDOW} has fewer than 3 rows: {[len(b) for b in blocks]}")
    return statistics.fmean(statistics.fmean(b) for b in blocks)


def t_quantile(p, dof):
    """two-sided p quantile of Student's t: the x with P(|T| <= x) = p (Simpson's rule and bisection)"""
    c = math.exp(math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2)) / math.sqrt(dof * math.pi)
    def mass(x, n=2000):  # P(|T| <= x)
        h = x / n
        f = [c * (1 + (i * h) ** 2 / dof) ** (-(dof + 1) / 2) for i in range(n + 1)]
        return 2 * h / 3 * (f[0] + f[-1] + 4 * sum(f[1:-1:2]) + 2 * sum(f[2:-1:2]))
    lo, hi = 0.0, 100.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mass(mid) < p else (lo, mid)
    return 0.5 * (lo + hi)


eng, rb = rows(out / "curve.csv"), rows(WORK / "rollbench_curve.csv")
ensemble = [rb] + [rows(WORK / f"rollbench_curve_{k}.csv") for k in range(1, ENSEMBLE)]
T = t_quantile(0.997, ENSEMBLE - 1)
with open(WORK / "rollbench_curve.csv") as f:
    header_rb = f.readline()
with open(out / "curve.csv") as f:
    header_eng = f.readline()
if header_rb != header_eng:
    failures.append("the imported curve.csv header differs from rollbench run --csv's")
res_e, res_r = json.loads((out / "result.json").read_text()), json.loads((WORK / "rollbench_result.json").read_text())
for k in ("mean_coordination", "mean_tau_over_p", "mean_pressure", "dt", "shear_rate", "particles"):
    if k not in res_e:
        failures.append(f"result.json of the import lacks key {k} of rollbench run's result")
if res_e.get("engine") != ENGINE:
    failures.append(f"result.json of the import does not state engine = {ENGINE}")
if abs(res_e["dt"] - res_r["dt"]) > 1e-12 * res_r["dt"] or abs(res_e["shear_rate"] - res_r["shear_rate"]) > 1e-9 * res_r["shear_rate"]:
    failures.append(f"dt or shear rate differ: engine {res_e['dt']}, {res_e['shear_rate']}; rollbench {res_r['dt']}, {res_r['shear_rate']}")

# step 0: the same packing, velocities and laws, before the trajectories part: the export's
# mapping itself (masses of the 2D density, the imposed flow, the contact geometry) is checked
# exactly where it can be: Z and the translational kinetic energy equal, sigma_gg within 0.1 %
# (rollbench adds the kinetic stress and its dashpot is the pair's own, the engine's g m_eff)
e0, r0 = eng[0], rb[0]
if int(e0["step"]) != 0:  # LIGGGHTS's fix print starts at the first period
    print(f"step 0: not in the {ENGINE} output (its first row is step {e0['step']}); the step-0 check is LAMMPS's")
else:
    if e0["coordination"] != r0["coordination"]:
        failures.append(f"step 0: Z {e0['coordination']} (engine) != {r0['coordination']} (rollbench)")
    if abs(float(e0["kinetic_translational_j"]) / float(r0["kinetic_translational_j"]) - 1) > 1e-6:
        failures.append(f"step 0: kinetic energy {e0['kinetic_translational_j']} (engine) != {r0['kinetic_translational_j']}")
    if abs(float(e0["normal_stress_g_pa"]) / float(r0["normal_stress_g_pa"]) - 1) > 1e-3:
        failures.append(f"step 0: sigma_gg {e0['normal_stress_g_pa']} (engine) vs {r0['normal_stress_g_pa']} beyond 0.1 %")
    print(f"step 0: Z {e0['coordination']} / {r0['coordination']}, E_kin {e0['kinetic_translational_j']} / "
          f"{r0['kinetic_translational_j']} J, sigma_gg {e0['normal_stress_g_pa']} / {r0['normal_stress_g_pa']} N/m (engine / rollbench)")

lines = [f"window gamma in [{WINDOW[0]}, {WINDOW[1]}]; rollbench: mean +- sd of {ENSEMBLE} trajectories; agree when "
         f"|diff| <= {T:.2f} sd sqrt(1 + 1/{ENSEMBLE})",
         f"{'quantity':22s} {'rollbench':>22s} {ENGINE + ' (2 ranks)':>14s} {'diff':>10s} {'diff/sd':>8s} {'bound':>10s}  verdict"]
for label, col in (("Z", "coordination"), ("sigma_gg (N/m)", "normal_stress_g_pa"), ("tau/P", "tau_over_p")):
    members = [steady(r, col) for r in ensemble]
    mr, sr = statistics.fmean(members), statistics.stdev(members)
    me = steady(eng, col)
    bound = T * sr * math.sqrt(1 + 1 / ENSEMBLE)
    ok = abs(me - mr) <= bound
    lines.append(f"{label:22s} {mr:12.5g} +- {sr:<8.2g} {me:14.5g} {me - mr:10.3g} {(me - mr) / sr:8.2f} {bound:10.3g}  "
                 f"{'agree' if ok else 'DISAGREE'}")
    if not ok:
        failures.append(f"{label}: engine {me:.5g}, rollbench {mr:.5g} +- {sr:.2g} (sd of {ENSEMBLE}): "
                        f"|diff| {abs(me - mr):.3g} > {bound:.3g}")
lines.append(f"run times: rollbench {t_rb:.1f} s per trajectory (1 thread; loop {res_r['timing']['wall_seconds']:.1f} s), "
             f"{ENGINE} {t_engine:.1f} s (mpirun -np 2; loop {res_e['timing']['wall_seconds']:.1f} s), "
             f"{res_e['timing']['steps']} steps, {res_e['particles']} disks")
report = "\n".join(lines)
print(report)
(WORK / "comparison.txt").write_text(report + "\n")
if failures:
    sys.exit("FAILED:\n  " + "\n  ".join(failures))
print("OK")
