// rollbench law fuzzer: every registered normal × tangential × rolling × twisting law, evaluated
// on random contacts with random parameters, carried over random step sequences.
//
// What it asserts of every evaluation (a violation is a finding, printed with everything needed
// to reproduce it, and the exit code is 1):
//   - every output is finite (forces, torques, powers, stored energies, the stated limit unless
//     the law states it as +inf, e.g. a viscous torque), and so is the state the law leaves;
//   - the energies stored in the tangential, rolling and twisting springs are ≥ 0 (a normal law
//     with adhesion may store a negative energy: its attractive branch);
//   - |torque_i| ≤ max_torque (the law's own stated limit, law.hpp `TorqueOutput`), to 1e-9
//     relative;
// so every parameter set the law's own validation accepts must be usable on every contact.
//
// Inputs, all finite: parameters drawn per field inside the field's allowed range (params.hpp),
// log-uniform over 18 decades around the field's default (with exact 0 where allowed, the range
// ends where finite, and 1e±9 of the default), switches 0 or 1; the law's cross-field check may
// reject a draw (counted, not a finding). Contacts: radii from 1 µm to 1 m, overlaps from 1e-12 R
// to 0.9 R, a wall with probability 1/4, velocities and spins over 12 decades with exact zeros,
// spin along n and along a tangent only, time steps from 1e-12 to 1e-2 s; each contact is
// stepped 1–40 times with new random velocities (history carried, the normal turned by a small
// random rotation), so that springs build up, slip and reverse.
//
// usage: fuzz_laws [--iterations N] [--seed S]   (ctest runs a fixed N; longer runs on demand)
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <variant>

#include "rollbench/laws/contact_model.hpp"
#include "rollbench/util/particle.hpp"

namespace {

using namespace rollbench;
using Rng = std::mt19937_64;

double uniform01(Rng& rng) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
bool coin(Rng& rng, double p) { return uniform01(rng) < p; }
double log_uniform(Rng& rng, double lo, double hi) {
  return std::exp(std::log(lo) + uniform01(rng) * (std::log(hi) - std::log(lo)));
}
Vec3 random_direction(Rng& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (norm(v) > 1e-3) return unit_or_zero(v);
  }
}
// A vector of magnitude log-uniform in [lo, hi], or zero with probability p_zero.
Vec3 random_vector(Rng& rng, double lo, double hi, double p_zero) {
  if (coin(rng, p_zero)) return {};
  return log_uniform(rng, lo, hi) * random_direction(rng);
}

// One parameter value inside the field's range.
template <class P>
double draw_field(Rng& rng, const Field<P>& f, double def) {
  if (f.flag) return coin(rng, 0.5) ? 1.0 : 0.0;
  const double lo = f.lo, hi = f.hi;
  const auto inside = [&](double v) { return std::isfinite(v) && (f.lo_open ? v > lo : v >= lo) && v <= hi; };
  const double scale = def != 0.0 && std::isfinite(def) ? std::abs(def) : 1.0;
  const double pick = uniform01(rng);
  double v = NAN;
  if (pick < 0.08) v = 0.0;
  else if (pick < 0.14) v = lo;
  else if (pick < 0.20) v = hi;
  else if (pick < 0.25) v = scale * 1e-9;
  else if (pick < 0.30) v = scale * 1e9;
  else if (pick < 0.40) v = def;
  else v = (coin(rng, 0.9) ? 1.0 : -1.0) * scale * log_uniform(rng, 1e-9, 1e9);
  if (inside(v)) return v;
  // out of range: a log-uniform draw inside it (the default, when the range is a point)
  for (int tries = 0; tries < 20; ++tries) {
    const double a = std::isfinite(lo) ? lo : -1e9 * scale, b = std::isfinite(hi) ? hi : 1e9 * scale;
    const double w = a + uniform01(rng) * (b - a);
    if (inside(w)) return w;
  }
  return def;
}

template <class L>
bool draw_law(Rng& rng, L& out, long& rejected) {
  using P = typename L::Params;
  for (int attempt = 0; attempt < 100; ++attempt) {
    P p{};
    if constexpr (P::fields().size() > 0) {
      const P def{};
      for (const auto& f : P::fields()) p.*(f.member) = draw_field(rng, f, def.*(f.member));
    }
    try {
      out = L(p);
      return true;
    } catch (const ParameterError&) {
      ++rejected;  // the law's own (cross-field) validation refused the draw: not a finding; draw again
    }
  }
  return false;
}

Body sphere_body(double R, double rho) {
  Body b;
  b.R = R;
  const MassInertia mi = particle_mass_inertia(3, R, rho);
  b.m = mi.mass;
  b.I = mi.inertia;
  return b;
}

struct Contact {
  Body i, j;
  bool wall = false;
  Vec3 wall_point, wall_n;
  ContactKinematics kinematics(double dt) const {
    if (wall) {
      Body w;
      w.R = w.m = w.I = kInf;
      return make_kinematics(sphere_wall_geometry(i, wall_point, wall_n), i, w, dt);
    }
    return make_kinematics(sphere_sphere_geometry(i, j), i, j, dt);
  }
};

void randomise_motion(Rng& rng, Contact& c) {
  const double vs = log_uniform(rng, 1e-6, 1e6);
  c.i.v = random_vector(rng, 1e-6 * vs, vs, 0.1);
  c.j.v = c.wall ? Vec3{} : random_vector(rng, 1e-6 * vs, vs, 0.1);
  const double ws = vs / c.i.R;
  const double mode = uniform01(rng);
  const Vec3 n = c.wall ? c.wall_n : unit_or_zero(c.i.x - c.j.x);
  if (mode < 0.1) {  // spin about n only (pure twist)
    c.i.w = log_uniform(rng, 1e-6 * ws, ws) * n;
  } else if (mode < 0.2) {  // spin about a tangent only (pure rolling)
    c.i.w = log_uniform(rng, 1e-6 * ws, ws) * unit_or_zero(tangential_part(random_direction(rng), n));
  } else {
    c.i.w = random_vector(rng, 1e-6 * ws, ws, 0.1);
  }
  c.j.w = c.wall ? Vec3{} : random_vector(rng, 1e-6 * ws, ws, 0.2);
}

Contact random_contact(Rng& rng) {
  Contact c;
  const double R_i = log_uniform(rng, 1e-6, 1.0);
  const double rho = log_uniform(rng, 1.0, 2e4);
  c.i = sphere_body(R_i, rho);
  c.wall = coin(rng, 0.25);
  const Vec3 n = random_direction(rng);
  if (c.wall) {
    const double delta = R_i * log_uniform(rng, 1e-12, 0.9);
    c.wall_point = Vec3{};
    c.wall_n = n;
    c.i.x = (R_i - delta) * n;
  } else {
    const double R_j = R_i * log_uniform(rng, 0.1, 10.0);
    c.j = sphere_body(R_j, rho * log_uniform(rng, 0.5, 2.0));
    const double delta = std::min(R_i, R_j) * log_uniform(rng, 1e-12, 0.9);
    c.i.x = (R_i + R_j - delta) * n;
  }
  randomise_motion(rng, c);
  return c;
}

// Keep the contact in touch: turn i about the contact (a small rotation of n) at a fixed overlap.
void turn_normal(Rng& rng, Contact& c) {
  const Vec3 centre = c.wall ? Vec3{} : c.j.x;
  const Vec3 d = c.i.x - centre;
  const double len = norm(d);
  const Vec3 n = unit_or_zero(d);
  const Vec3 t = unit_or_zero(tangential_part(random_direction(rng), n));
  const double a = log_uniform(rng, 1e-9, 0.2);
  const Vec3 n_new = unit_or_zero(std::cos(a) * n + std::sin(a) * t);
  if (c.wall) {
    // a wall keeps its normal; move the sphere along the wall instead
    c.i.x += log_uniform(rng, 1e-9, 1.0) * c.i.R * t;
    c.i.x += (dot(d, c.wall_n) - dot(c.i.x, c.wall_n)) * c.wall_n;
  } else {
    c.i.x = centre + len * n_new;
  }
}

bool finite_vec(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

template <class S>
bool finite_state(const S& s) {
  static_assert(std::is_trivially_copyable_v<S>);
  // every member of every law state is a double or a Vec3 of doubles (law.hpp); read them as doubles
  if constexpr (sizeof(S) % sizeof(double) == 0 && sizeof(S) > 0 && !std::is_empty_v<S>) {
    double d[sizeof(S) / sizeof(double)];
    std::memcpy(d, &s, sizeof(S));
    for (double x : d)
      if (!std::isfinite(x)) return false;
  }
  return true;
}

struct Tally {
  long contacts = 0, evaluations = 0, rejected = 0, findings = 0;
};

template <class Model>
void report(const char* what, const Model&, long iteration, std::uint64_t seed, int step, Tally& t) {
  ++t.findings;
  if (t.findings <= 20)
    std::printf("FINDING: %s — laws %s + %s + %s + %s, seed %llu, iteration %ld, step %d\n", what,
                std::string(Model::Normal::info.name).c_str(), std::string(Model::Tangential::info.name).c_str(),
                std::string(Model::Rolling::info.name).c_str(), std::string(Model::Twisting::info.name).c_str(),
                static_cast<unsigned long long>(seed), iteration, step);
}

bool torque_ok(const TorqueOutput& o) {
  if (!finite_vec(o.torque_i) || !finite_vec(o.torque_j) || !std::isfinite(o.power_dissipated) ||
      !std::isfinite(o.stored_energy) || std::isnan(o.max_torque))
    return false;
  return o.stored_energy >= 0.0;
}

// One random contact through one combination of laws, stepped a random number of times.
template <class N, class T, class R, class W>
void fuzz_one(Rng& rng, std::uint64_t seed, long iteration, Tally& t) {
  using Model = ContactModel<N, T, R, W>;
  N n{};
  T tg{};
  R r{};
  W w{};
  if (!draw_law(rng, n, t.rejected) || !draw_law(rng, tg, t.rejected) || !draw_law(rng, r, t.rejected) ||
      !draw_law(rng, w, t.rejected))
    return;
  const Model model{n, tg, r, w};
  Contact c = random_contact(rng);
  typename Model::State s{};
  const double dt = log_uniform(rng, 1e-12, 1e-2);
  const int steps = 1 + static_cast<int>(uniform01(rng) * 40);
  ++t.contacts;
  for (int step = 0; step < steps; ++step) {
    const ContactKinematics k = c.kinematics(dt);
    if (!(k.delta > 0.0)) break;  // left the contact (a large turn on a tiny overlap)
    const ContactOutput out = model.evaluate(k, s);
    ++t.evaluations;
    const NormalOutput& fn = out.normal;
    if (!std::isfinite(fn.f) || !std::isfinite(fn.f_elastic) || !std::isfinite(fn.f_limit) || !std::isfinite(fn.k_n) ||
        !std::isfinite(fn.k_t) || !std::isfinite(fn.power_dissipated) || !std::isfinite(fn.stored_energy))
      return report("normal output not finite", model, iteration, seed, step, t);
    if (!finite_vec(out.tangential.f) || !std::isfinite(out.tangential.power_dissipated) ||
        !std::isfinite(out.tangential.stored_energy) || out.tangential.stored_energy < 0.0)
      return report("tangential output not finite or negative energy", model, iteration, seed, step, t);
    if (!torque_ok(out.rolling)) return report("rolling output not finite or negative energy", model, iteration, seed, step, t);
    if (!torque_ok(out.twisting))
      return report("twisting output not finite or negative energy", model, iteration, seed, step, t);
    for (const TorqueOutput* o : {&out.rolling, &out.twisting}) {
      const double m = norm(o->torque_i);
      if (m > o->max_torque * (1.0 + 1e-9) + 1e-300)
        return report(o == &out.rolling ? "|rolling torque_i| > its stated max_torque"
                                        : "|twisting torque_i| > its stated max_torque",
                      model, iteration, seed, step, t);
    }
    if (!finite_vec(out.force_i) || !finite_vec(out.torque_i) || !finite_vec(out.torque_j))
      return report("contact force or torque not finite", model, iteration, seed, step, t);
    if (!finite_state(s.normal) || !finite_state(s.tangential) || !finite_state(s.rolling) || !finite_state(s.twisting))
      return report("state not finite after the step", model, iteration, seed, step, t);
    randomise_motion(rng, c);
    if (coin(rng, 0.5)) turn_normal(rng, c);
  }
}

// Every combination of the registry's variants, visited by index.
template <class V>
struct Alternatives;
template <class... L>
struct Alternatives<std::variant<L...>> {
  static constexpr std::size_t size = sizeof...(L);
  template <std::size_t I>
  using at = std::variant_alternative_t<I, std::variant<L...>>;
};

template <class F, std::size_t... I>
void for_each_index(F&& f, std::index_sequence<I...>) {
  (f(std::integral_constant<std::size_t, I>{}), ...);
}

template <class N, class T, class R>
void run_twisting(Rng& rng, std::uint64_t seed, long it, Tally& t, std::size_t w) {
  using TW = Alternatives<TwistingLaw>;
  for_each_index([&](auto wi) { if (wi() == w) fuzz_one<N, T, R, typename TW::template at<wi()>>(rng, seed, it, t); },
                 std::make_index_sequence<TW::size>{});
}
template <class N, class T>
void run_rolling(Rng& rng, std::uint64_t seed, long it, Tally& t, std::size_t r, std::size_t w) {
  using RL = Alternatives<RollingLaw>;
  for_each_index([&](auto ri) { if (ri() == r) run_twisting<N, T, typename RL::template at<ri()>>(rng, seed, it, t, w); },
                 std::make_index_sequence<RL::size>{});
}
template <class N>
void run_tangential(Rng& rng, std::uint64_t seed, long it, Tally& t, std::size_t tg, std::size_t r, std::size_t w) {
  using TL = Alternatives<TangentialLaw>;
  for_each_index([&](auto ti) { if (ti() == tg) run_rolling<N, typename TL::template at<ti()>>(rng, seed, it, t, r, w); },
                 std::make_index_sequence<TL::size>{});
}
void run_normal(Rng& rng, std::uint64_t seed, long it, Tally& t, std::size_t nl, std::size_t tg, std::size_t r,
                std::size_t w) {
  using NL = Alternatives<NormalLaw>;
  for_each_index([&](auto ni) { if (ni() == nl) run_tangential<typename NL::template at<ni()>>(rng, seed, it, t, tg, r, w); },
                 std::make_index_sequence<NL::size>{});
}

long parse_long(const char* flag, const char* text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi) {
    std::fprintf(stderr, "fuzz_laws: %s = '%s' is not allowed; allowed: a whole number in [%ld, %ld]\n", flag, text, lo, hi);
    std::exit(2);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  long iterations = 20000;
  std::uint64_t seed = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--iterations" || arg == "--seed") && a + 1 < argc) {
      const long v = parse_long(argv[a], argv[a + 1], arg == "--seed" ? 0 : 1, 2'000'000'000L);
      if (arg == "--iterations") iterations = v;
      else seed = static_cast<std::uint64_t>(v);
      ++a;
    } else {
      std::fprintf(stderr, "fuzz_laws: unknown argument '%s'; usage: fuzz_laws [--iterations N] [--seed S]\n", argv[a]);
      return 2;
    }
  }
  const std::size_t n_normal = Alternatives<NormalLaw>::size, n_tang = Alternatives<TangentialLaw>::size,
                    n_roll = Alternatives<RollingLaw>::size, n_twist = Alternatives<TwistingLaw>::size;
  Tally t;
  for (long it = 0; it < iterations; ++it) {
    // one generator per iteration, so that a finding reproduces from (seed, iteration) alone
    Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(it));
    // every combination equally often: iteration it picks combination it mod (number of combinations)
    const std::size_t combo = static_cast<std::size_t>(it) % (n_normal * n_tang * n_roll * n_twist);
    const std::size_t w = combo % n_twist, r = (combo / n_twist) % n_roll, tg = (combo / (n_twist * n_roll)) % n_tang,
                      nl = combo / (n_twist * n_roll * n_tang);
    run_normal(rng, seed, it, t, nl, tg, r, w);
  }
  std::printf("fuzz_laws: seed %llu, %ld iterations over %zu law combinations: %ld contacts, %ld evaluations, "
              "%ld parameter draws refused by the laws' own checks (drawn again), %ld findings\n",
              static_cast<unsigned long long>(seed), iterations, n_normal * n_tang * n_roll * n_twist, t.contacts,
              t.evaluations, t.rejected, t.findings);
  return t.findings == 0 ? 0 : 1;
}
