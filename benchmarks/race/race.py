#!/usr/bin/env python3
"""The speed race: rollbench against LAMMPS and LIGGGHTS on the same sheared assembly.

One case, written for three engines (issue 5):
  * 3D: ~20,000 spheres, diameters uniform in [1.8, 2.2] mm, density 2500 kg/m^3, volume
    fraction 0.64; 2D: ~5,000 disks, same diameters, area fraction 0.86;
  * linear (Hooke) normal contact with mass-proportional damping, tangential history with
    Coulomb friction, rolling resistance on (or off, the second race);
  * the same cell for every engine: periodic in x (and y in 3D), flat frictional walls at
    z = 0 and z = H (y in 2D) moving at -V/2 and +V/2 along x, V = gdot * H (wall-driven simple
    shear at a fixed rate; LIGGGHTS cannot do periodic shear in a triclinic box, issue 5);
  * the same time step, the same neighbour skin and rebuild policy (rebuild when any particle
    has moved more than half the skin since the last build, checked every step);
  * the same packing: prepared ONCE with LAMMPS (random insertion at low density, frictionless
    compression of x and y between the fixed walls to the target fraction, relaxation, then the
    imposed shear profile and spins, no pre-shear: see CaseSpec) and written as one LAMMPS data file (atom_style
    sphere, Atoms + Velocities with spins) that all three engines read.

Law mapping (every engine's parameters from the one CaseSpec below; stated in the report):
  normal     LAMMPS  `hooke k_n g damping mass_velocity limit_damping`  F = k_n d + g m_eff dd/dt, F >= 0
             LIGGGHTS `model hooke/stiffness` kn, gamman (= g, multiplied by m_eff), limitForce on
             rollbench: its default normal law (the linear spring-dashpot) with k_n, e:
             gamma_n = 2 sqrt(m_eff k_n)(-ln e)/sqrt(pi^2+ln^2 e).
             g is chosen so that the engines' restitution equals e for the pair of two spheres of
             mean mass; other pairs differ (gamma/m_eff ~ m_eff^-1/2 in rollbench, constant in the
             engines): e ranges over the values printed by `describe()`.
  tangential LAMMPS `tangential linear_history k_t 0 mu` ; LIGGGHTS `tangential history`,
             tangential_damping off, kt ; rollbench: its default tangential law (the spring-
             dashpot-slider) with k_t, gamma_t = 0, mu_s = mu_d.
             Coulomb limit: engines mu |F_n(total)|, rollbench mu F_n(elastic).
  rolling    LAMMPS `rolling sds k_roll 0 mu_roll` with k_roll = k_t; LIGGGHTS `rolling_friction
             epsd2` (coefficientRollingFriction mu_r; its spring k_r = k_t R*^2, no dashpot). Each
             is raced against the rollbench law that computes it: the law whose trait
             `engine_counterparts` lists the engine's keyword (`rollbench_race --counterparts`),
             set up from the engine's mu_r and rolling stiffness k_t by its trait `for_engine`
             (laws/include/rollbench/laws/traits.hpp; the differences each law's header states).
             With k_roll = k_t the two engines' angular stiffnesses are equal (k_t R*^2), so all
             three engines have the same rolling stiffness and the same maximum rolling torque
             mu_r R* F_n.
  walls      the same laws against a flat wall (R* = R_i), no wall spin.

Usage:
  race.py prepare [--work DIR]                      build (or reuse) the packings
  race.py run --out DIR [--rollbench EXE] [--pairs 3] [--threads 1,2] [--cases ...] [--quick]
  race.py describe                                  print the case and the parameter mapping
Outputs in --out: race.csv (one row per engine, case, thread count), race_runs.csv (every run),
physics.csv (coordination number and stresses per engine), race.md (the report section).
Only the Python standard library is used.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import json
import math
import os
import random
import re
import shutil
import statistics
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1",
           OMPI_MCA_btl_vader_single_copy_mechanism="none")


# --------------------------------------------------------------------------------------------
# The case: one description, every engine's input derived from it.

@dataclass(frozen=True)
class CaseSpec:
    name: str
    dim: int
    n: int
    phi: float
    d_min: float = 1.8e-3        # m
    d_max: float = 2.2e-3        # m
    rho: float = 2500.0          # kg/m^3 (mass = rho 4/3 pi r^3 in 2D as well: LAMMPS read_data)
    k_n: float = 500.0           # N/m
    e: float = 0.7               # restitution of the mean pair
    k_t: float = 500.0 * 2 / 7   # N/m
    mu: float = 0.5
    mu_r: float = 0.1            # rolling friction (dimensionless; max torque mu_r R* F_n)
    rolling: bool = True
    dt: float = 5e-6             # s
    skin: float = 0.2e-3         # m (10 % of the mean diameter)
    gdot: float = 5.0            # 1/s, V = gdot H
    steps: int = 1000            # steps per timed run (each engine run well under a minute)
    thermo: int = 50             # sampling interval of Z and stress
    seed: int = 20261213
    # No pre-shear: the solver reads a sample only when no overlap exceeds 5 % of R_min
    # (Sample::validate); the sheared state at phi = 0.64 has overlaps up to ~18 % of R_min, the
    # frictionless compressed state stays below. Every engine starts from the same unsheared
    # packing with the imposed linear velocity profile and spins, and shears it.
    preshear_steps: int = 0
    # After the compression to phi the whole cell is scaled by this linear factor and the packing
    # relaxed again (frictionless, damped): the compressed state at phi = 0.64 has a mean overlap
    # of 0.35 % of d but a tail of pair and wall overlaps up to 5.8 % of R_min, and the solver
    # refuses a sample with an overlap above 5 % of R_min (Sample::validate). The race's volume
    # fraction is phi / expand^dim (printed by `describe`); race.py checks the largest overlap.
    expand: float = 1.002

    # mass of the mean sphere and the restitution damping of the mean pair
    def mean_mass(self) -> float:
        # <d^3> for d uniform in [a, b]: (b^4 - a^4)/(4 (b - a))
        d3 = (self.d_max ** 4 - self.d_min ** 4) / (4 * (self.d_max - self.d_min))
        return self.rho * math.pi / 6 * d3

    def damping_ratio(self) -> float:
        """c(e) = -ln e / sqrt(pi^2 + ln^2 e): gamma_n = 2 sqrt(m_eff k_n) c(e)."""
        l = math.log(self.e)
        return -l / math.sqrt(math.pi ** 2 + l * l)

    def gamma_mass(self) -> float:
        """Engines' mass-proportional damping g (1/s): gamma_n = g m_eff, matched at the mean pair."""
        m_eff = self.mean_mass() / 2
        return 2 * math.sqrt(self.k_n / m_eff) * self.damping_ratio()

    def restitution_for(self, m_eff: float) -> float:
        """Restitution the engines' damping g gives a pair of reduced mass m_eff."""
        g = self.gamma_mass()
        # gamma_n = g m_eff = 2 sqrt(m_eff k_n) c  =>  c = g sqrt(m_eff/k_n)/2,  e = exp(-pi c/sqrt(1-c^2))
        c = g * math.sqrt(m_eff / self.k_n) / 2
        return math.exp(-math.pi * c / math.sqrt(1 - c * c))

    def key(self) -> str:
        """Hash of what the packing depends on (not the race's run length or rolling switch)."""
        packing = {k: v for k, v in asdict(self).items() if k not in ("steps", "thermo", "rolling", "name")}
        if packing["expand"] == 1.0:
            del packing["expand"]
        return hashlib.sha1(json.dumps(packing, sort_keys=True).encode()).hexdigest()[:10]


CASES = {
    "3d_rolling": CaseSpec("3d_rolling", 3, 20000, 0.64),
    "3d_norolling": CaseSpec("3d_norolling", 3, 20000, 0.64, rolling=False),
    "2d_rolling": CaseSpec("2d_rolling", 2, 5000, 0.86, steps=2500, expand=1.006),
}


def describe(spec: CaseSpec) -> str:
    m = spec.mean_mass()
    m_small = spec.rho * math.pi / 6 * spec.d_min ** 3
    m_large = spec.rho * math.pi / 6 * spec.d_max ** 3
    t_c = math.pi * math.sqrt(m_small / 2 / spec.k_n)
    lines = [
        f"case {spec.name}: {spec.dim}D, N = {spec.n}, compressed to phi = {spec.phi}, then the cell scaled by {spec.expand} "
        f"and relaxed: phi = {spec.phi / spec.expand ** spec.dim:.4f}, d in [{spec.d_min*1e3:.2f}, {spec.d_max*1e3:.2f}] mm, "
        f"rho = {spec.rho:g} kg/m^3",
        f"  k_n = {spec.k_n:g} N/m, k_t = {spec.k_t:.6g} N/m, mu = {spec.mu}, rolling {'on' if spec.rolling else 'off'}"
        + (f" (mu_r = {spec.mu_r}, k_roll = k_t = {spec.k_t:.6g} N/m, angular k_t R*^2)" if spec.rolling else ""),
        f"  restitution e = {spec.e} for the mean pair: engines' g = {spec.gamma_mass():.6g} 1/s (gamma_n = g m_eff); "
        f"their e ranges {spec.restitution_for(m_small/2):.4f} (smallest pair) .. {spec.restitution_for(m_large/2):.4f} (largest)",
        f"  dt = {spec.dt:g} s = t_c/{t_c/spec.dt:.1f} (t_c of the smallest pair {t_c:.3g} s), skin = {spec.skin*1e3:g} mm, "
        f"rebuild when a particle moved > skin/2 (checked every step)",
        f"  shear rate {spec.gdot:g} 1/s by walls at -V/2, +V/2; {spec.steps} timed steps (strain {spec.gdot*spec.dt*spec.steps:.3f}) "
        + (f"after a LAMMPS pre-shear of {spec.preshear_steps} steps" if spec.preshear_steps > 0 else
         "from the frictionless compressed packing with the linear velocity profile and spins imposed"),
        f"  mean sphere mass {m:.4g} kg",
    ]
    return "\n".join(lines)


# --------------------------------------------------------------------------------------------
# Packing: lattice insertion in Python, compression and pre-shear in LAMMPS, one data file.

def box_of(spec: CaseSpec, diam: list[float]) -> tuple[float, float]:
    """(L, H): periodic length(s) and wall gap giving volume fraction phi, with L = H."""
    if spec.dim == 3:
        vol = sum(math.pi / 6 * d ** 3 for d in diam)
        side = (vol / spec.phi) ** (1 / 3)
    else:
        vol = sum(math.pi / 4 * d ** 2 for d in diam)
        side = (vol / spec.phi) ** 0.5
    return side, side


def write_insertion(spec: CaseSpec, path: Path) -> dict:
    """Random sequential insertion without overlap, at low density (3D 0.30, 2D 0.45), in a cell
    whose periodic side(s) are wider than the final L; the wall gap H is final from the start.
    Positions, diameters and initial velocities come from one seeded generator."""
    rng = random.Random(spec.seed)
    diam = [rng.uniform(spec.d_min, spec.d_max) for _ in range(spec.n)]
    diam.sort(reverse=True)  # large first: insertion succeeds quickly
    L, H = box_of(spec, diam)
    phi0 = 0.30 if spec.dim == 3 else 0.45
    L0 = L * (spec.phi / phi0) ** (1 / (spec.dim - 1))
    cell = spec.d_max
    nc = max(1, int(L0 / cell))
    grid: dict[tuple, list[int]] = {}
    pos: list[tuple] = []
    def cell_of(p):
        return (int(p[0] / L0 * nc) % nc, int(p[1] / L0 * nc) % nc if spec.dim == 3 else int(p[1] / cell),
                int(p[2] / cell) if spec.dim == 3 else 0)
    def overlaps(p, d):
        c = cell_of(p)
        rng3 = (-1, 0, 1)
        for dx in rng3:
            for dy in rng3:
                for dz in (rng3 if spec.dim == 3 else (0,)):
                    key = ((c[0] + dx) % nc, (c[1] + dy) % nc if spec.dim == 3 else c[1] + dy, c[2] + dz)
                    for k in grid.get(key, ()):
                        q = pos[k]
                        ddx = (p[0] - q[0] + L0 / 2) % L0 - L0 / 2
                        if spec.dim == 3:
                            ddy = (p[1] - q[1] + L0 / 2) % L0 - L0 / 2
                            ddz = p[2] - q[2]
                        else:
                            ddy, ddz = p[1] - q[1], 0.0
                        if ddx * ddx + ddy * ddy + ddz * ddz < (0.5 * (d + diam[k])) ** 2:
                            return True
        return False
    for idx, d in enumerate(diam):
        for _ in range(100000):
            if spec.dim == 3:
                p = (rng.uniform(0, L0), rng.uniform(0, L0), rng.uniform(d / 2, H - d / 2))
            else:
                p = (rng.uniform(0, L0), rng.uniform(d / 2, H - d / 2), 0.0)
            if not overlaps(p, d):
                break
        else:
            raise RuntimeError(f"random insertion failed at particle {idx} of {spec.n}")
        pos.append(p)
        grid.setdefault(cell_of(p), []).append(idx)
    with open(path, "w") as f:
        f.write(f"rollbench race insertion {spec.name}\n\n{spec.n} atoms\n1 atom types\n\n")
        if spec.dim == 3:
            f.write(f"0 {L0:.10g} xlo xhi\n0 {L0:.10g} ylo yhi\n0 {H:.10g} zlo zhi\n\nAtoms\n\n")
        else:
            f.write(f"0 {L0:.10g} xlo xhi\n0 {H:.10g} ylo yhi\n{-spec.d_max:.10g} {spec.d_max:.10g} zlo zhi\n\nAtoms\n\n")
        for idx, ((x, y, z), d) in enumerate(zip(pos, diam), start=1):
            f.write(f"{idx} 1 {d:.10g} {spec.rho:g} {x:.10g} {y:.10g} {z:.10g}\n")
    return {"L": L, "H": H, "L0": L0}


def lammps_contact_args(spec: CaseSpec, friction: bool, rolling: bool) -> str:
    g = spec.gamma_mass()
    if not friction:
        return f"hooke {spec.k_n:.10g} {g:.10g} tangential linear_nohistory 0 0 damping mass_velocity limit_damping"
    a = f"hooke {spec.k_n:.10g} {g:.10g} tangential linear_history {spec.k_t:.10g} 0 {spec.mu:g}"
    if rolling:
        a += f" rolling sds {spec.k_t:.10g} 0 {spec.mu_r:g}"
    return a + " damping mass_velocity limit_damping"


def lammps_walls(spec: CaseSpec, args: str, H: float, sheared: bool, contacts: bool = False) -> str:
    """Two flat walls; `contacts` keeps the per-atom wall force (columns 2-4: fx fy fz)."""
    plane = "zplane" if spec.dim == 3 else "yplane"
    V = spec.gdot * H
    c = " contacts" if contacts else ""
    lo = (f" shear x {-V/2:.10g}" if sheared else "") + c
    hi = (f" shear x {V/2:.10g}" if sheared else "") + c
    return (f"fix wlo all wall/gran granular {args} {plane} 0 NULL{lo}\n"
            f"fix whi all wall/gran granular {args} {plane} NULL {H:.10g}{hi}\n")


def lammps_header(spec: CaseSpec, data: Path) -> str:
    boundary = "p p f" if spec.dim == 3 else "p f p"
    return (f"units si\ndimension {spec.dim}\natom_style sphere\nboundary {boundary}\nnewton off\n"
            f"comm_modify vel yes\nread_data {data}\n"
            f"neighbor {spec.skin:.10g} bin\nneigh_modify delay 0 every 1 check yes\n"
            f"timestep {spec.dt:.10g}\n")


def lammps_integrator(spec: CaseSpec) -> str:
    if spec.dim == 3:
        return "fix nve all nve/sphere\n"
    return "fix nve all nve/sphere disc\nfix e2d all enforce2d\n"


def run_lammps_deck(deck: str, work: Path, name: str, product: Path, what: str) -> float:
    """Write `deck` as work/name.in, run LAMMPS on it (log work/name.log) and check that it wrote
    `product`. Returns the wall time in seconds."""
    deck_path = work / f"{name}.in"
    deck_path.write_text(deck)
    t0 = time.time()
    out = subprocess.run(["lmp", "-in", str(deck_path), "-log", str(work / f"{name}.log")],
                         cwd=work, env=ENV, capture_output=True, text=True)
    if out.returncode != 0 or not product.exists():
        raise RuntimeError(f"LAMMPS {what} failed (see {work}/{name}.log):\n{out.stdout[-2000:]}")
    return time.time() - t0


def prepare(spec: CaseSpec, work: Path, log=print) -> Path:
    """The packing of `spec` as a LAMMPS data file, built once and cached by its key."""
    work.mkdir(parents=True, exist_ok=True)
    final = work / f"packing_{spec.dim}d_{spec.key()}.data"
    if final.exists():
        return final
    lattice = work / f"insertion_{spec.dim}d_{spec.key()}.data"
    geo = write_insertion(spec, lattice)
    L, H = geo["L"], geo["H"]
    raw = work / f"prepared_{spec.dim}d_{replace(spec, expand=1.0).key()}.lmp.data"
    frictionless = lammps_contact_args(spec, friction=False, rolling=False)
    sheared = lammps_contact_args(spec, friction=True, rolling=True)
    V = spec.gdot * H
    deform = f"x final 0 {L:.10g} y final 0 {L:.10g}" if spec.dim == 3 else f"x final 0 {L:.10g}"
    shear_axis = "z" if spec.dim == 3 else "y"
    spin_axis = ("0 {w} 0" if spec.dim == 3 else "0 0 {w}").format(w=(spec.gdot / 2 if spec.dim == 3 else -spec.gdot / 2))
    deck = lammps_header(spec, lattice) + f"""
pair_style granular
pair_coeff * * {frictionless}
{lammps_walls(spec, frictionless, H, sheared=False)}{lammps_integrator(spec)}fix visc all viscous 2e-3
thermo 2000
compute c all contact/atom
compute cs all reduce sum c_c
thermo_style custom step atoms ke c_cs press
fix shrink all deform 1 {deform} remap x units box
run 16000
unfix shrink
run 8000
unfix visc
pair_coeff * * {sheared}
unfix wlo
unfix whi
{lammps_walls(spec, sheared, H, sheared=True)}velocity all ramp vx {-V/2:.10g} {V/2:.10g} {shear_axis} 0 {H:.10g} sum no units box
set group all omega {spin_axis}
{"run " + str(spec.preshear_steps) if spec.preshear_steps > 0 else ""}
write_data {raw}
"""
    if not raw.exists():
        log(f"race: preparing the {spec.dim}D packing with LAMMPS (once; cached as {final.name}) ...")
        seconds = run_lammps_deck(deck, work, f"prepare_{spec.dim}d", raw, "preparation")
        log(f"race: packing compressed in {seconds:.0f} s")
    src = raw
    if spec.expand != 1.0:
        src = work / f"expanded_{spec.dim}d_{spec.key()}.lmp.data"
        S = spec.expand
        lo_g, hi_g = H / 2 * (1 - S), H / 2 * (1 + S)
        scale = f"x scale {S} y scale {S} z scale {S}" if spec.dim == 3 else f"x scale {S} y scale {S}"
        plane = "zplane" if spec.dim == 3 else "yplane"
        deck2 = lammps_header(spec, raw) + f"""
pair_style granular
pair_coeff * * {frictionless}
velocity all set 0 0 0
set group all omega 0 0 0
change_box all {scale} remap units box
fix wlo all wall/gran granular {frictionless} {plane} {lo_g:.10g} NULL
fix whi all wall/gran granular {frictionless} {plane} NULL {hi_g:.10g}
{lammps_integrator(spec)}fix visc all viscous 2e-3
compute c all contact/atom
compute cs all reduce sum c_c
thermo_style custom step atoms ke c_cs press
thermo 2000
run 8000
velocity all ramp vx {-V/2:.10g} {V/2:.10g} {shear_axis} {lo_g:.10g} {hi_g:.10g} sum no units box
set group all omega {spin_axis}
write_data {src}
"""
        log(f"race: scaling the cell by {S} and relaxing ...")
        seconds = run_lammps_deck(deck2, work, f"expand_{spec.dim}d", src, "relaxation")
        log(f"race: relaxed in {seconds:.0f} s")
    canonical_data(src, final, spec)
    worst, rmin = largest_overlap(final, spec.dim)
    log(f"race: largest overlap {worst:.3g} m = {worst/rmin*100:.2f} % of R_min (the solver accepts <= 5 %)")
    return final


def canonical_data(src: Path, dst: Path, spec: CaseSpec) -> None:
    """Rewrite LAMMPS write_data output as a plain data file every engine reads: header, Atoms
    (id type diameter density x y z), Velocities (id vx vy vz wx wy wz); no comments, no image flags."""
    text = src.read_text().splitlines()
    box = {}
    atoms, vels = [], []
    section = None
    for line in text[1:]:
        s = line.split("#")[0].strip()
        if not s:
            continue
        if s in ("Atoms", "Velocities"):
            section = s
            continue
        if re.match(r"^[A-Z][a-z]", s):
            section = "skip"
            continue
        parts = s.split()
        if section is None:
            if len(parts) == 4 and parts[2] in ("xlo", "ylo", "zlo"):
                box[parts[2]] = (parts[0], parts[1])
        elif section == "Atoms":
            atoms.append(parts[:7])
        elif section == "Velocities":
            vels.append(parts[:7])
    atoms.sort(key=lambda p: int(p[0]))
    vels.sort(key=lambda p: int(p[0]))
    if len(atoms) != spec.n or len(vels) != spec.n:
        raise RuntimeError(f"{src}: expected {spec.n} atoms and velocities, found {len(atoms)}, {len(vels)}")
    g_axis = spec.dim - 1
    g_shift = float(box["xyz"[g_axis] + "lo"][0])
    tmp = dst.with_suffix(".tmp")
    with open(tmp, "w") as f:
        f.write(f"rollbench race packing {spec.dim}D phi={spec.phi} key={spec.key()}\n\n{spec.n} atoms\n1 atom types\n\n")
        for ax in ("x", "y", "z"):
            lo, hi = box[ax + "lo"]
            if ax == "xyz"[g_axis] and g_shift != 0.0:
                lo, hi = "0", f"{float(hi) - g_shift:.12g}"
            f.write(f"{lo} {hi} {ax}lo {ax}hi\n")
        f.write("\nAtoms\n\n")
        for p in atoms:
            # id type diameter density x y z, the wall axis shifted so that its lower wall is at 0
            if g_shift != 0.0:
                p = list(p)
                p[4 + g_axis] = f"{float(p[4 + g_axis]) - g_shift:.12g}"
            f.write(" ".join(p) + "\n")
        f.write("\nVelocities\n\n")
        for p in vels:
            f.write(" ".join(p) + "\n")
    tmp.rename(dst)


def largest_overlap(data: Path, dim: int) -> tuple[float, float]:
    """(largest pair overlap, smallest radius) of a data file: periodic in x (and y in 3D), walls
    across the last axis. Cell hash of edge 2 R_max."""
    box = read_box(data)
    text = data.read_text()
    atoms = [l.split() for l in text.split("\nAtoms\n", 1)[1].split("\nVelocities\n", 1)[0].strip().splitlines()]
    pts = [(float(a[4]), float(a[5]), float(a[6]), 0.5 * float(a[2])) for a in atoms]
    Lx = box["x"][1] - box["x"][0]
    Ly = box["y"][1] - box["y"][0]
    rmax = max(p[3] for p in pts)
    cell = 2 * rmax
    nx, ny = max(1, int(Lx / cell)), max(1, int(Ly / cell))
    def key(p):
        cx = int((p[0] - box["x"][0]) / Lx * nx) % nx
        cy = int((p[1] - box["y"][0]) / Ly * ny) % ny if dim == 3 else int((p[1] - box["y"][0]) / cell)
        cz = int((p[2] - box["z"][0]) / cell) if dim == 3 else 0
        return cx, cy, cz
    grid: dict[tuple, list[int]] = {}
    for i, p in enumerate(pts):
        grid.setdefault(key(p), []).append(i)
    worst = 0.0
    for i, p in enumerate(pts):
        c = key(p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in ((-1, 0, 1) if dim == 3 else (0,)):
                    k = ((c[0] + dx) % nx, (c[1] + dy) % ny if dim == 3 else c[1] + dy, c[2] + dz)
                    for j in grid.get(k, ()):
                        if j <= i:
                            continue
                        q = pts[j]
                        ddx = (p[0] - q[0] + Lx / 2) % Lx - Lx / 2
                        ddy = ((p[1] - q[1] + Ly / 2) % Ly - Ly / 2) if dim == 3 else p[1] - q[1]
                        ddz = p[2] - q[2] if dim == 3 else 0.0
                        worst = max(worst, p[3] + q[3] - math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz))
    # walls at the bounds of the last axis
    g, glo, ghi = (2, box["z"][0], box["z"][1]) if dim == 3 else (1, box["y"][0], box["y"][1])
    for p in pts:
        worst = max(worst, p[3] - (p[g] - glo), p[3] - (ghi - p[g]))
    return worst, min(p[3] for p in pts)


def read_box(data: Path) -> dict:
    box = {}
    with open(data) as f:
        for line in f:
            p = line.split()
            if len(p) == 4 and p[2] in ("xlo", "ylo", "zlo"):
                box[p[2][0]] = (float(p[0]), float(p[1]))
            if line.strip() == "Atoms":
                break
    return box


# --------------------------------------------------------------------------------------------
# Engine decks

def wall_contact_counter(spec: CaseSpec, H: float) -> str:
    """Number of particle-wall contacts (centre closer to a wall than its radius), both engines."""
    g = "z" if spec.dim == 3 else "y"
    return (f"compute rad all property/atom radius\n"
            f"variable wc atom ({g}<c_rad)+({g}>{H:.10g}-c_rad)\n"
            f"compute wcs all reduce sum v_wc\n")


def lammps_deck(spec: CaseSpec, data: Path) -> str:
    box = read_box(data)
    H = box["z"][1] if spec.dim == 3 else box["y"][1]
    args = lammps_contact_args(spec, friction=True, rolling=spec.rolling)
    normal_index, shear_index = (3, 5) if spec.dim == 3 else (2, 4)
    return lammps_header(spec, data) + f"""pair_style granular
pair_coeff * * {args}
{lammps_walls(spec, args, H, sheared=True, contacts=True)}{lammps_integrator(spec)}compute c all contact/atom
compute cs all reduce sum c_c
compute p all pressure NULL virial
{wall_contact_counter(spec, H)}compute wf all reduce sum f_wlo[{2 + spec.dim - 1}] f_wlo[2] f_whi[{2 + spec.dim - 1}] f_whi[2]
thermo_style custom step atoms c_cs c_p[{normal_index}] c_p[{shear_index}] c_wcs c_wf[1] c_wf[2] c_wf[3] c_wf[4]
thermo_modify norm no
thermo {spec.thermo}
run {spec.steps}
"""


def liggghts_deck(spec: CaseSpec, data: Path) -> str:
    box = read_box(data)
    H = box["z"][1] if spec.dim == 3 else box["y"][1]
    V = spec.gdot * H
    boundary = "p p f" if spec.dim == 3 else "p f p"
    plane = "zplane" if spec.dim == 3 else "yplane"
    rolling = " rolling_friction epsd2" if spec.rolling else ""
    model = f"model hooke/stiffness tangential history{rolling}"
    normal_index, shear_index = (3, 5) if spec.dim == 3 else (2, 4)
    integrator = "fix nve all nve/sphere\n" if spec.dim == 3 else "fix nve all nve/sphere\nfix e2d all enforce2d\n"
    return f"""units si
dimension {spec.dim}
atom_style sphere
atom_modify map array
boundary {boundary}
newton off
communicate single vel yes
read_data {data}
neighbor {spec.skin:.10g} bin
neigh_modify delay 0 every 1 check yes
timestep {spec.dt:.10g}
fix m1 all property/global kn peratomtypepair 1 {spec.k_n:.10g}
fix m2 all property/global kt peratomtypepair 1 {spec.k_t:.10g}
fix m3 all property/global gamman peratomtypepair 1 {spec.gamma_mass():.10g}
fix m4 all property/global gammat peratomtypepair 1 0
fix m5 all property/global coefficientFriction peratomtypepair 1 {spec.mu:g}
fix m6 all property/global coefficientRollingFriction peratomtypepair 1 {spec.mu_r:g}
pair_style gran {model} tangential_damping off limitForce on
pair_coeff * *
fix wlo all wall/gran {model} primitive type 1 {plane} 0.0 shear x {-V/2:.10g} store_force yes
fix whi all wall/gran {model} primitive type 1 {plane} {H:.10g} shear x {V/2:.10g} store_force yes
{integrator}compute c all contact/atom
compute cs all reduce sum c_c
compute p all pressure thermo_temp virial
{wall_contact_counter(spec, H)}compute wf all reduce sum f_force_wlo[{spec.dim}] f_force_wlo[1] f_force_whi[{spec.dim}] f_force_whi[1]
thermo_style custom step atoms c_cs c_p[{normal_index}] c_p[{shear_index}] c_wcs c_wf[1] c_wf[2] c_wf[3] c_wf[4]
thermo_modify norm no
thermo {spec.thermo}
run {spec.steps}
"""


LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def parse_engine_log(text: str) -> dict:
    m = LOOP_RE.search(text)
    if not m:
        raise RuntimeError("no 'Loop time' line in the engine's output:\n" + text[-3000:])
    loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    # thermo block: lines of 5 numbers between the header "Step Atoms ..." and "Loop time"
    samples = []
    head = text.rfind("Step", 0, m.start())
    for line in text[head:m.start()].splitlines()[1:]:
        p = line.split()
        if len(p) == 10:
            try:
                samples.append([float(v) for v in p])
            except ValueError:
                pass
    b = re.search(r"Neighbor list builds = (\d+)", text[m.end():])
    return {"loop_time": loop, "procs": procs, "steps": steps, "atoms": atoms, "samples": samples,
            "rebuilds": int(b.group(1)) if b else -1}


def unit_depth_data(spec: CaseSpec, data: Path) -> Path:
    """LIGGGHTS 3.8 and rollbench in 2D take a disk's mass as rho pi r^2 (per metre of depth) where
    LAMMPS reads rho 4/3 pi r^3; the same masses need the per-atom density rho 2d/3.
    (Its nve/sphere has no `disc` option: LIGGGHTS's 2D moment of inertia stays 2/5 m r^2.)"""
    if spec.dim == 3:
        return data
    dst = data.with_name(data.stem + "_liggghts2d.data")
    if dst.exists():
        return dst
    out, section = [], None
    for line in data.read_text().splitlines():
        s = line.strip()
        if s in ("Atoms", "Velocities"):
            section = s
        elif section == "Atoms" and s:
            p = s.split()
            # mass rho' pi r^2 = rho 4/3 pi r^3  =>  rho' = rho 2 d/3
            p[3] = f"{float(p[3]) * 2 * float(p[2]) / 3:.12g}"
            line = " ".join(p)
        out.append(line)
    tmp = dst.with_suffix(".tmp")
    tmp.write_text("\n".join(out) + "\n")
    tmp.rename(dst)
    return dst


def run_engine(engine: str, spec: CaseSpec, data: Path, threads: int, work: Path) -> dict:
    work.mkdir(parents=True, exist_ok=True)
    if engine == "liggghts":
        data = unit_depth_data(spec, data)
    deck = work / f"{engine}_{spec.name}.in"
    deck.write_text(lammps_deck(spec, data) if engine == "lammps" else liggghts_deck(spec, data))
    exe = "lmp" if engine == "lammps" else "liggghts"
    cmd = [exe, "-in", str(deck), "-log", "none"]
    if threads > 1:
        cmd = ["mpirun", "-np", str(threads), "--bind-to", "none"] + cmd
    t0 = time.time()
    out = subprocess.run(cmd, cwd=work, env=ENV, capture_output=True, text=True)
    wall = time.time() - t0
    (work / f"{engine}_{spec.name}_t{threads}.out").write_text(out.stdout + out.stderr)
    if out.returncode != 0:
        raise RuntimeError(f"{engine} failed on {spec.name} ({threads} ranks):\n{(out.stdout+out.stderr)[-3000:]}")
    r = parse_engine_log(out.stdout)
    r["wall_time"] = wall
    return physics_of(r, spec, cell_area(spec, read_box(data)))


def cell_area(spec: CaseSpec, box: dict) -> float:
    """Wall area (3D, m^2) or wall length (2D, m)."""
    return (box["x"][1] - box["x"][0]) * ((box["y"][1] - box["y"][0]) if spec.dim == 3 else 1.0)


def mean_sd(v: list[float]) -> tuple[float, float]:
    return (statistics.fmean(v), statistics.pstdev(v)) if v else (float("nan"), float("nan"))


def physics_of(r: dict, spec: CaseSpec, area: float) -> dict:
    """Throughput and the physics over the second half of the run. samples: step atoms
    sum_contacts P_normal P_shear wall_contacts F_n,lo F_x,lo F_n,hi F_x,hi (pair-virial pressure
    components, positive in compression; wall forces on the particles). Quantities, each as
    (mean, sd of the sampled series):
      Z_pair          2 N_pp/N
      Z_walls_once    (2 N_pp + N_wall)/N   (rollbench's definition)
      P_pair_normal, P_pair_shear   pair virial / cell volume (Pa; 2D Pa*m)
      sigma_wall      (F_n,lo - F_n,hi)/(2A): the walls' normal stress, compressive positive
      tau_wall        (F_x,hi - F_x,lo)/(2A): the walls' shear stress"""
    s = r["samples"]
    half = [row for row in s if row[0] >= s[-1][0] / 2] if s else []
    n = r["atoms"]
    col = lambda c: [row[c] for row in half]
    q = {
        "Z_pair": mean_sd([v / n for v in col(2)]),
        "Z_walls_once": mean_sd([(row[2] + row[5]) / n for row in half]),
        "P_pair_normal": mean_sd(col(3)),
        "P_pair_shear": mean_sd([-v for v in col(4)]),
        "sigma_wall": mean_sd([(row[6] - row[8]) / (2 * area) for row in half]),
        "tau_wall": mean_sd([(row[9] - row[7]) / (2 * area) for row in half]),
    }
    r["physics"] = q
    r["coordination"] = q["Z_pair"][0]
    r["contacts"] = statistics.fmean(col(2)) / 2 if half else float("nan")
    r["particle_steps_per_s"] = n * r["steps"] / r["loop_time"]
    r["ns_per_contact"] = r["loop_time"] / (r["steps"] * r["contacts"]) * 1e9 if r["contacts"] > 0 else float("nan")
    return r


# --------------------------------------------------------------------------------------------
# rollbench adapter (the assembly solver's `rollbench run`, documented in assemblies/README.md)

def rollbench_available(exe: str | None) -> str | None:
    if not exe or not Path(exe).exists():
        return "no rollbench race driver given (build target rollbench_race; race.py run --rollbench PATH)"
    out = subprocess.run([exe, "--help"], capture_output=True, text=True)
    if out.returncode != 0 or "--data" not in out.stdout:
        return f"{exe} is not the rollbench race driver"
    return None


# The engines' rolling laws as the race writes them (the decks above), and the rollbench law that
# computes each: read from the driver (each law's trait engine_counterparts), never listed here.
ENGINE_ROLLING = {"lammps": "rolling sds", "liggghts": "rolling_friction epsd2"}


def rollbench_counterparts(exe: str) -> tuple[dict, str]:
    """{engine: rollbench law} for the engines' rolling laws of the race, and the law without
    rolling resistance (`rollbench_race --counterparts`)."""
    out = subprocess.run([exe, "--counterparts"], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"{exe} --counterparts failed: {(out.stdout + out.stderr)[-1000:]}")
    j = json.loads(out.stdout.strip().splitlines()[-1])
    laws = {}
    for engine, keyword in ENGINE_ROLLING.items():
        found = [c["law"] for c in j["counterparts"] if c["engine"] == engine and c["keyword"] == keyword]
        if len(found) != 1:
            raise RuntimeError(f"rollbench has {len(found)} laws that compute {engine} `{keyword}` "
                               f"(each law's trait engine_counterparts); the race needs exactly one")
        laws[engine] = found[0]
    return laws, j["free_law"]


def run_rollbench(exe: str, spec: CaseSpec, law: str, data: Path, threads: int, work: Path,
                  from_engine: bool) -> dict:
    """The same case through rollbench_race (the solver's API). 2D: the unit-depth data file, so
    that the masses equal the other engines' (see unit_depth_data)."""
    work.mkdir(parents=True, exist_ok=True)
    if spec.dim == 2:
        data = unit_depth_data(spec, data)
    cmd = [exe, "--data", str(data), "--dim", str(spec.dim), "--law", law, "--threads", str(threads),
           "--steps", str(spec.steps), "--sample-every", str(spec.thermo), "--dt", repr(spec.dt),
           "--skin", repr(spec.skin), "--shear-rate", repr(spec.gdot), "--k-n", repr(spec.k_n), "--e", repr(spec.e),
           "--k-t", repr(spec.k_t), "--mu", repr(spec.mu)]
    if from_engine:  # the engine's rolling law: mu_r and its stiffness k_roll = k_t (see the docstring)
        cmd += ["--engine-mu-r", repr(spec.mu_r), "--engine-k-r", repr(spec.k_t)]
    env = dict(ENV, OMP_NUM_THREADS=str(threads))
    t0 = time.time()
    out = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    (work / f"rollbench_{law}_{spec.name}_t{threads}.out").write_text(" ".join(cmd) + "\n" + out.stdout + out.stderr)
    if out.returncode != 0:
        raise RuntimeError(f"rollbench ({law}) failed on {spec.name} ({threads} threads):\n{(out.stdout+out.stderr)[-3000:]}")
    j = json.loads(out.stdout.strip().splitlines()[-1])
    rows = j.get("rows", [])
    half = [row for row in rows if row["step"] >= rows[-1]["step"] / 2] if rows else []
    q = {
        "Z_walls_once": mean_sd([row["coordination"] for row in half]),
        "sigma_wall": mean_sd([row["normal"] for row in half]),
        "tau_wall": mean_sd([row["shear"] for row in half]),
    }
    r = {"loop_time": j["loop_time"], "procs": threads, "steps": j["steps"], "atoms": j["atoms"],
         "rebuilds": j["rebuilds"], "wall_time": wall, "physics": q,
         "coordination": q["Z_walls_once"][0],
         "particle_steps_per_s": j["particle_steps_per_s"], "ns_per_contact": j["ns_per_contact"],
         "contacts": j["contacts_per_particle"] * j["atoms"] / 2}
    return r


# --------------------------------------------------------------------------------------------
# The race

@dataclass
class Entry:
    engine: str          # lammps | liggghts | rollbench:<law>
    case: str
    threads: int
    runs: list = field(default_factory=list)


def engines_for(spec: CaseSpec, rollbench_laws: dict | None, free_law: str) -> list[tuple[str, str | None]]:
    """(engine, rollbench law) in the interleaving order of one pair."""
    out = []
    if rollbench_laws is not None:
        if spec.rolling:
            out += [(f"rollbench:{law}", law) for law in dict.fromkeys(rollbench_laws.values())]
        else:
            out += [(f"rollbench:{free_law}", free_law)]
    out += [("lammps", None), ("liggghts", None)]
    return out


def counterpart(engine: str, spec: CaseSpec, rollbench_laws: dict, free_law: str) -> str:
    """The rollbench run an engine is compared with."""
    if not spec.rolling:
        return f"rollbench:{free_law}"
    return f"rollbench:{rollbench_laws.get(engine, free_law)}"


def race(args) -> int:
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    work = Path(args.work).resolve() if args.work else out / "work"
    for exe in ("lmp", "liggghts", "mpirun"):
        if shutil.which(exe) is None:
            ensure_engines()
            break
    why_not = rollbench_available(args.rollbench)
    rb_laws, free_law = (rollbench_counterparts(args.rollbench) if why_not is None else (None, "none"))
    cases = [CASES[c] for c in args.cases.split(",")]
    if args.quick:
        cases = [replace(c, steps=max(c.steps // 4, 200)) for c in cases]
    threads_list = [int(t) for t in args.threads.split(",")]
    entries: dict[tuple, Entry] = {}
    failures: list[str] = []
    data_of = {}
    for spec in cases:
        data_of[spec.name] = prepare(spec, work / "packings")
        print(describe(spec), flush=True)
    # thread-count major: every case at 1 thread first; outputs rewritten after every run, so an
    # interrupted race keeps what it measured
    for threads in threads_list:
        for spec in cases:
            data = data_of[spec.name]
            plan = engines_for(spec, rb_laws, free_law)
            skip: set[str] = set()
            for pair in range(args.pairs):
                for engine, law in plan:
                    if engine in skip:
                        continue
                    key = (engine, spec.name, threads)
                    e = entries.setdefault(key, Entry(engine, spec.name, threads))
                    try:
                        if law is None:
                            r = run_engine(engine, spec, data, threads, work / "runs")
                        else:
                            r = run_rollbench(args.rollbench, spec, law, data, threads, work / "runs",
                                              from_engine=spec.rolling)
                    except RuntimeError as err:
                        failures.append(f"{engine} {spec.name} threads={threads}: {str(err).splitlines()[0]}")
                        (work / "runs" / f"FAILED_{engine.replace(':','_')}_{spec.name}_t{threads}.txt").write_text(str(err))
                        skip.add(engine)
                        continue
                    r["pair"] = pair
                    e.runs.append(r)
                    print(f"race: {spec.name} threads={threads} pair {pair+1}/{args.pairs} {engine:24s} "
                          f"{r['particle_steps_per_s']/1e6:6.3f} M particle-steps/s  Z={r['coordination']:.3f}  "
                          f"{r['ns_per_contact']:.1f} ns/contact  load {os.getloadavg()[0]:.1f}", flush=True)
                    write_outputs(out, cases, threads_list, entries, failures, why_not, args, (rb_laws or {}, free_law), quiet=True)
    write_outputs(out, cases, threads_list, entries, failures, why_not, args, (rb_laws or {}, free_law))
    return 0


def median_min_max(v):
    return (statistics.median(v), min(v), max(v)) if v else (float("nan"),) * 3


def write_outputs(out: Path, cases, threads_list, entries, failures, why_not, args, laws, quiet=False) -> None:
    rows, runs_rows, phys_rows = [], [], []
    for (engine, case, threads), e in sorted(entries.items(), key=lambda kv: (kv[0][1], kv[0][2], kv[0][0])):
        if not e.runs:
            continue
        spec = CASES[case]
        tp = [r["particle_steps_per_s"] for r in e.runs]
        med, lo, hi = median_min_max(tp)
        ns = median_min_max([r["ns_per_contact"] for r in e.runs])
        speed = sp_lo = sp_hi = ""
        if not engine.startswith("rollbench"):
            rb = entries.get((counterpart(engine, spec, *laws), case, threads))
            if rb and rb.runs:
                rb_tp = {r["pair"]: r["particle_steps_per_s"] for r in rb.runs}
                ratios = [rb_tp[r["pair"]] / r["particle_steps_per_s"] for r in e.runs if r["pair"] in rb_tp]
                speed = f"{statistics.median([r['particle_steps_per_s'] for r in rb.runs]) / med:.3f}"
                if ratios:
                    sp_lo, sp_hi = f"{min(ratios):.3f}", f"{max(ratios):.3f}"
        rows.append({"engine": engine, "case": case, "threads": threads,
                     "particle_steps_per_s_median": f"{med:.6g}", "min": f"{lo:.6g}", "max": f"{hi:.6g}",
                     "rollbench_speedup": speed, "speedup_pair_min": sp_lo, "speedup_pair_max": sp_hi,
                     "ns_per_contact_median": f"{ns[0]:.4g}", "runs": len(e.runs)})
        for r in e.runs:
            runs_rows.append({"engine": engine, "case": case, "threads": threads, "pair": r["pair"],
                              "loop_time_s": f"{r['loop_time']:.6g}", "steps": r["steps"], "atoms": r["atoms"],
                              "particle_steps_per_s": f"{r['particle_steps_per_s']:.6g}",
                              "ns_per_contact": f"{r['ns_per_contact']:.5g}", "contacts": f"{r['contacts']:.1f}"})
        r0 = e.runs[0]
        prow = {"engine": engine, "case": case, "threads": threads}
        for qn in QUANTITIES:
            m, sd = r0["physics"].get(qn, (float("nan"), float("nan")))
            prow[qn] = f"{m:.6g}" if math.isfinite(m) else ""
            prow[qn + "_sd"] = f"{sd:.3g}" if math.isfinite(sd) else ""
        phys_rows.append(prow)
    write_csv(out / "race.csv", rows)
    write_csv(out / "race_runs.csv", runs_rows)
    write_csv(out / "physics.csv", phys_rows)
    (out / "race.md").write_text(race_markdown(cases, rows, phys_rows, failures, why_not, args))
    if not quiet:
        print(f"race: wrote {out/'race.csv'}, {out/'race.md'}")


def write_csv(path: Path, rows: list[dict]) -> None:
    tmp = path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as f:
        if rows:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        else:
            f.write("engine,case,threads,particle_steps_per_s_median,min,max,rollbench_speedup\n")
    tmp.rename(path)


QUANTITIES = ("Z_pair", "Z_walls_once", "P_pair_normal", "P_pair_shear", "sigma_wall", "tau_wall")


def agreement(phys_rows: list[dict]) -> list[str]:
    """Pairwise check on every quantity both engines report: agree when |difference of means| <=
    combined fluctuation sqrt(sd_a^2 + sd_b^2) of the sampled series (1-thread runs)."""
    lines = []
    by_case: dict[str, list[dict]] = {}
    for r in phys_rows:
        if int(r["threads"]) == 1:
            by_case.setdefault(r["case"], []).append(r)
    for case, rs in by_case.items():
        for a_i in range(len(rs)):
            for b_i in range(a_i + 1, len(rs)):
                a, b = rs[a_i], rs[b_i]
                cells = []
                for q in QUANTITIES:
                    if not a[q] or not b[q]:
                        cells.append("—")
                        continue
                    ma, mb = float(a[q]), float(b[q])
                    sd = math.hypot(float(a[q + "_sd"] or 0), float(b[q + "_sd"] or 0))
                    d = abs(ma - mb)
                    rel = d / max(abs(ma), abs(mb), 1e-300)
                    ok = d <= sd
                    cells.append(f"{rel*100:.1f} % ({d/sd if sd > 0 else float('inf'):.1f} sd{'' if ok else ', OUTSIDE'})")
                lines.append(f"| {case} | {a['engine']} vs {b['engine']} | " + " | ".join(cells) + " |")
    return lines


def race_markdown(cases, rows, phys_rows, failures, why_not, args) -> str:
    md = ["## The race: rollbench, LAMMPS and LIGGGHTS on the same case", ""]
    md.append(f"Measured {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} on this machine "
              f"({os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the end), {args.pairs} interleaved "
              f"pairs per case and thread count; thread counts {args.threads} (engines: MPI ranks; rollbench: OpenMP threads). "
              "Throughput from each engine's own loop time (set-up and file reading excluded).")
    md.append("")
    md.append("### Case and law mapping")
    md.append("")
    md.append("```")
    for spec in cases:
        md.append(describe(spec))
    md.append("```")
    md.append("")
    md.append(__doc__.split("Law mapping")[1].split("Usage:")[0].strip().join(["```\nLaw mapping", "\n```"]))
    md.append("")
    md.append("### Throughput (million particle-steps per second; median, min, max over the runs)")
    md.append("")
    md.append("| engine | case | threads | median | min | max | ns/contact | rollbench speedup (ratio of medians) | per-pair min–max |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        md.append(f"| {r['engine']} | {r['case']} | {r['threads']} | {float(r['particle_steps_per_s_median'])/1e6:.3f} | "
                  f"{float(r['min'])/1e6:.3f} | {float(r['max'])/1e6:.3f} | {r['ns_per_contact_median']} | "
                  f"{r['rollbench_speedup'] or '—'} | {(r['speedup_pair_min'] + '–' + r['speedup_pair_max']) if r['speedup_pair_min'] else '—'} |")
    md.append("")
    if why_not:
        md.append(f"**rollbench is not in this race:** {why_not}. The engines' figures stand on their own; "
                  "no speedup is claimed.")
        md.append("")
    md.append("### Physics agreement (first 1-thread run of each; second half of the run)")
    md.append("")
    md.append("Z_pair = 2 N_pp/N (particle–particle contacts); Z_walls_once = (2 N_pp + N_wall)/N (rollbench's "
              "definition); P_pair_* = pair-virial stress over the cell (engines only: zz/xz in 3D, yy/xy in 2D); "
              "sigma_wall, tau_wall = the walls' normal and shear traction from the engines' wall forces, and "
              "rollbench's Love–Weber cell average (wall contacts included), which equals the wall traction in a "
              "steady state. Pa in 3D, N/m in 2D. Each value: mean ± sd of the sampled series (the fluctuation).")
    md.append("")
    md.append("| engine | case | " + " | ".join(QUANTITIES) + " |")
    md.append("|---|---|" + "---|" * len(QUANTITIES))
    for r in phys_rows:
        if int(r["threads"]) == 1:
            md.append(f"| {r['engine']} | {r['case']} | " +
                      " | ".join((f"{r[q]} ± {r[q + '_sd']}" if r[q] else "—") for q in QUANTITIES) + " |")
    md.append("")
    md.append("Read the shear column with care: rollbench reports the Love–Weber *volume* average (wall contacts "
              "included), the engines' tau_wall is the traction on the walls. In the start-up of shear measured here "
              "the wall traction lags the bulk, so rollbench's shear stress is to be compared with the engines' "
              "volume average P_pair_shear (their pair virial), listed below as well.")
    md.append("")
    md.append("Pairwise: relative difference of the means, and the difference in units of the combined "
              "fluctuation (agree when ≤ 1 sd).")
    md.append("")
    md.append("| case | engines | " + " | ".join(QUANTITIES) + " |")
    md.append("|---|---|" + "---|" * len(QUANTITIES))
    md += agreement(phys_rows)
    md.append("")
    md.append("rollbench's Love–Weber shear stress against the engines' pair-virial shear stress (both volume averages):")
    md.append("")
    md.append("| case | rollbench | engine | rollbench tau (LW) | engine P_pair_shear | difference |")
    md.append("|---|---|---|---|---|---|")
    for r in phys_rows:
        if int(r["threads"]) != 1 or not r["engine"].startswith("rollbench") or not r["tau_wall"]:
            continue
        for o in phys_rows:
            if o["case"] == r["case"] and int(o["threads"]) == 1 and o["P_pair_shear"]:
                a, b = float(r["tau_wall"]), float(o["P_pair_shear"])
                sd = math.hypot(float(r["tau_wall_sd"] or 0), float(o["P_pair_shear_sd"] or 0))
                md.append(f"| {r['case']} | {r['engine']} | {o['engine']} | {a:.4g} | {b:.4g} | "
                          f"{(a-b)/b*100:+.1f} % ({abs(a-b)/sd if sd > 0 else float('inf'):.1f} sd) |")
    md.append("")
    if failures:
        md.append("### Runs that failed")
        md.append("")
        md += [f"- {f}" for f in failures]
        md.append("")
    return "\n".join(md) + "\n"


def ensure_engines() -> None:
    """Install LAMMPS and LIGGGHTS from Debian when missing (root only)."""
    missing = [p for p, exe in (("lammps", "lmp"), ("liggghts", "liggghts"), ("openmpi-bin", "mpirun"))
               if shutil.which(exe) is None]
    if not missing:
        return
    if os.geteuid() != 0:
        raise SystemExit(f"race: missing {', '.join(missing)}; install them with: sudo apt-get install -y {' '.join(missing)}")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends"] + missing, check=True, env=env)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("prepare")
    p.add_argument("--work", default="out/bench/race/work")
    p.add_argument("--cases", default="3d_rolling,2d_rolling")
    r = sub.add_parser("run")
    r.add_argument("--out", default="out/bench/race")
    r.add_argument("--work", default=None)
    r.add_argument("--rollbench", default=None,
                   help="path of the rollbench race driver (the build's benchmarks/rollbench_race; relative to the "
                        "current folder)")
    r.add_argument("--pairs", type=int, default=3)
    r.add_argument("--threads", default="1,2")
    r.add_argument("--cases", default="3d_rolling,3d_norolling,2d_rolling")
    r.add_argument("--quick", action="store_true", help="a quarter of the steps (a smoke run, not a measurement)")
    sub.add_parser("describe")
    a = ap.parse_args(argv)
    if a.cmd == "describe":
        for spec in CASES.values():
            print(describe(spec))
        return 0
    if a.cmd == "prepare":
        ensure_engines()
        for c in a.cases.split(","):
            print(prepare(CASES[c], Path(a.work).resolve() / "packings"))
        return 0
    if a.pairs < 1:
        raise SystemExit("race: --pairs must be >= 1")
    if a.rollbench:  # the driver runs from the work folder: a relative path is taken from here
        a.rollbench = str(Path(a.rollbench).resolve())
    return race(a)


if __name__ == "__main__":
    sys.exit(main())
