// rollbench — the assembly solver's measurements: the definitions of Engine's kinetic energy,
// kinetic stress and contact set (engine.hpp declares them; the contact stress and the stored
// energy are summed by the contact loop into Engine::last). Internal to rollbench_assemblies.
// Units: SI.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine.hpp"

namespace rollbench::assemblies::detail {

// Kinetic energies (translational, rotational) at full step, block-summed.
template <int DIM, class Model>
inline void Engine<DIM, Model>::kinetic(double& ke_t, double& ke_r) const {
  const std::size_t N = n();
  const std::size_t nb = (N + kBlock - 1) / kBlock;
  std::vector<double> bt(nb, 0.0), br(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b)
    for (std::size_t p = b * kBlock; p < std::min(N, (b + 1) * kBlock); ++p) {
      bt[b] += 0.5 * m[p] * norm2(v_full(p));
      const Vec3 wf = w_full(p);
      br[b] += 0.5 * I[p] * norm2(wf);
    }
  ke_t = 0; ke_r = 0;
  for (std::size_t b = 0; b < nb; ++b) { ke_t += bt[b]; ke_r += br[b]; }
}

// Kinetic stress Σ m v' ⊗ v' with v' the velocity about the imposed flow.
template <int DIM, class Model>
inline void Engine<DIM, Model>::kinetic_stress(double s[6]) const {
  for (int c = 0; c < 6; ++c) s[c] = 0;
  for (std::size_t p = 0; p < n(); ++p) {
    Vec3 u = v_full(p);
    u.x -= flow_vx(x[p]);
    s[0] += m[p] * u.x * u.x; s[1] += m[p] * u.y * u.y; s[2] += m[p] * u.z * u.z;
    s[3] += m[p] * u.x * u.y; s[4] += m[p] * u.x * u.z; s[5] += m[p] * u.y * u.z;
  }
}

// ---------------------------------------------------------------------------------------------
// The contacts of this instant for the micro-structure measures (fabric.hpp), in pair order
// then wall order. Every touching pair and wall contact is evaluated once more by the model on
// a copy of its history, with the present positions and velocities: the state is left as it
// is (the run is the same with or without this), and the forces are those the next step
// starts from — within one step's spring increment of the last step's.
template <int DIM, class Model>
inline ContactSet Engine<DIM, Model>::contact_set() const {
  ContactSet out;
  out.dim = DIM;
  out.n_particles = n();
  out.volume = volume();
  out.shear_axis_g = G;
  const auto record = [&](const Model& mdl, std::int64_t id_i, std::int64_t id_j, const ContactKinematics& kin,
                          const Vec3& branch, const ContactOutput& o) {
    ContactRecord c;
    c.id_i = id_i;
    c.id_j = id_j;
    c.n = kin.n;
    c.branch = branch;
    c.f_n = o.normal.f;
    c.f_t = o.tangential.f;
    const double limit = mdl.tangential.static_limit(o.normal);
    c.friction_mobilisation = limit > 0 ? norm(o.tangential.f) / limit : 0.0;
    c.sliding = o.tangential.slipping;
    const double mmax = o.rolling.max_torque;
    c.rolling_mobilisation = std::isfinite(mmax) && mmax > 0 ? norm(o.rolling.torque_i) / mmax
                                                             : std::numeric_limits<double>::quiet_NaN();
    out.contacts.push_back(c);
  };
  const double V = shear_rate * L[G];
  for (std::size_t k = 0; k < pi.size(); ++k) {
    if (!touch[k]) continue;
    const std::int32_t i = pi[k], j = pj[k];
    int s = 0;
    const Vec3 d = separation(x[i], x[j], s);
    if (norm2(d) >= (R[i] + R[j]) * (R[i] + R[j])) continue;
    Vec3 vj = v[j];
    vj.x += s * V;
    const Body bi{d, v[i], w[i], R[i], m[i], I[i]};
    const Body bj{Vec3{}, vj, w[j], R[j], m[j], I[j]};
    ContactGeometry geo = sphere_sphere_geometry(bi, bj);
    const ContactKinematics kin = make_kinematics(geo, bi, bj, setup.dt);
    State h = hist[k];
    record(model, id[i], id[j], kin, d, model.evaluate(kin, h));
  }
  if (!lees()) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int wl = 0; wl < n_walls(); ++wl)
      for (const std::int32_t p : wall_near_list) {
        if (wall_gap(wl, p) >= R[p]) continue;
        const auto [pw, nw, vw] = wall_body(wl, p);
        const Body bi{x[p], v[p], w[p], R[p], m[p], I[p]};
        const Body bw{pw, vw, Vec3{}, inf, inf, inf};
        const ContactGeometry geo = sphere_wall_geometry(bi, pw, nw);
        const ContactKinematics kin = make_kinematics(geo, bi, bw, setup.dt);
        State h = wall_hist[wl][p];
        record(wall_model[wl], id[p], -1 - wl, kin, kin.a_i * nw, wall_model[wl].evaluate(kin, h));
      }
  }
  return out;
}

}  // namespace rollbench::assemblies::detail
