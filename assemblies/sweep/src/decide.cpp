// rollbench sweep — the decision on seed 000's question: per-packing statistics and verdicts
// (decide.hpp). The pictures and the prose are in decide_report.cpp.
#include "rollbench/laws/registry.hpp"
#include "rollbench/sweep/decide.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "report_detail.hpp"

namespace rollbench::sweep {
namespace {

using report_detail::column;

// Window means of one usable case whose servo held.
struct CaseMeans {
  double mu = 0, ev = 0;
};

// (model, psd, packing, inertial number, Δt fraction) → means
using Key = std::tuple<std::string, std::string, int, double, double>;

std::map<Key, CaseMeans> case_means(const SweepAnalysis& a) {
  std::map<Key, CaseMeans> out;
  const Preset& p = a.plan;
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const CaseData& c = a.cases[i];
    const SteadyRow& s = a.steady[i];
    if (!s.usable || !s.servo_ok || c.status == CaseStatus::failed) continue;
    const auto g = column(c.curve, &CurveRow::gamma);
    const double hi = std::min(p.strain_max, g.back());
    CaseMeans m;
    m.mu = window_mean(g, column(c.curve, &CurveRow::tau_over_p), p.steady_from, hi);
    m.ev = window_mean(g, column(c.curve, &CurveRow::volumetric_strain), p.steady_from, hi);
    const double dtf = c.spec.dt_fraction > 0 ? c.spec.dt_fraction : p.dt_fraction;
    out[{c.spec.model, c.spec.psd, c.spec.packing, c.spec.inertial_number, dtf}] = m;
  }
  return out;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

const CaseMeans* find(const std::map<Key, CaseMeans>& m, const std::string& model, const std::string& psd, int k,
                      double I, double dtf) {
  for (const auto& [key, v] : m)
    if (std::get<0>(key) == model && std::get<1>(key) == psd && std::get<2>(key) == k && same(std::get<3>(key), I) &&
        same(std::get<4>(key), dtf))
      return &v;
  return nullptr;
}

// Least-squares slope of y against ln x.
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]);
    sx += lx, sy += y[i], sxx += lx * lx, sxy += lx * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Which normal force enters the model's torque limit (the law's trait `limit_force`; the switch
// use_elastic_force, "+elastic_force", makes it the elastic one).
std::string force_in_limit(const std::string& entry) {
  const ModelEntry e = parse_model(entry);
  const LimitForce f = RollingLaws::traits_of(e.law).limit_force;
  return to_string(e.elastic_force && f != LimitForce::none ? LimitForce::elastic : f);
}

bool significant(const Replicates& r, double k) { return r.n() >= 3 && std::abs(r.mean) > k * r.se; }

}  // namespace

Replicates replicates(std::vector<double> values) {
  Replicates r;
  r.values = std::move(values);
  const double n = static_cast<double>(r.values.size());
  if (r.values.empty()) {
    r.mean = r.sd = r.se = std::nan("");
    return r;
  }
  for (double v : r.values) r.mean += v / n;
  if (r.values.size() < 2) {
    r.sd = r.se = std::nan("");
    return r;
  }
  double ss = 0;
  for (double v : r.values) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / (n - 1));
  r.se = r.sd / std::sqrt(n);
  return r;
}

Verdict verdict_of(const Replicates& d) {
  if (d.n() < 3 || !std::isfinite(d.se)) return Verdict::undecided;
  if (std::abs(d.mean) > 3 * d.se && std::abs(d.mean) > kMinEffect) return Verdict::rate_dependent;
  if (std::abs(d.mean) + 2 * d.se < kEquivalenceMargin) return Verdict::rate_independent;
  return Verdict::undecided;
}

std::vector<DidRow> decide(const SweepAnalysis& a) {
  const Preset& p = a.plan;
  std::vector<DidRow> rows;
  if (p.inertial_numbers.size() < 2) return rows;
  const auto means = case_means(a);
  const double I_s = p.inertial_numbers.front(), I_f = p.inertial_numbers.back();
  const double dt0 = p.dt_fraction;
  auto has = [&](const std::string& m) { return std::find(p.models.begin(), p.models.end(), m) != p.models.end(); };
  // probes of the plan: (I, Δt fraction) at the fastest rate (same I) and at the same chatter number
  std::vector<std::pair<double, double>> same_I, same_chatter;
  for (const auto& pr : p.dt_probes) {
    if (same(pr.inertial_number, I_f)) same_I.push_back({pr.inertial_number, pr.dt_fraction});
    else if (same(pr.dt_fraction / pr.inertial_number, dt0 / I_f)) same_chatter.push_back({pr.inertial_number, pr.dt_fraction});
  }
  for (const auto& d : p.psds) {
    for (const std::string& ref : reference_models()) {
      if (!has(ref)) continue;
      for (const auto& m : p.models) {
        if (m == ref || (ref != reference_models().front() && m == reference_models().front())) continue;
        DidRow r;
        r.model = m;
        r.label = seed_label(m);
        r.psd = d.name;
        r.normal_law = p.normal_law;
        r.force_in_limit = force_in_limit(m);
        r.reference = ref;
        std::vector<double> delta, did, did_ev, did_slope, dt_eff, chat_eff;
        for (int k = 0; k < p.n_packings; ++k) {
          const auto* ms = find(means, m, d.name, k, I_s, dt0);
          const auto* mf = find(means, m, d.name, k, I_f, dt0);
          const auto* rs = find(means, ref, d.name, k, I_s, dt0);
          const auto* rf = find(means, ref, d.name, k, I_f, dt0);
          if (!ms || !mf || !rs || !rf) continue;
          delta.push_back(mf->mu - ms->mu);
          did.push_back((mf->mu - ms->mu) - (rf->mu - rs->mu));
          did_ev.push_back((mf->ev - ms->ev) - (rf->ev - rs->ev));
          // slope over every rate, when all rates of both are there
          std::vector<double> I, ym, yr;
          for (double x : p.inertial_numbers) {
            const auto* a1 = find(means, m, d.name, k, x, dt0);
            const auto* a2 = find(means, ref, d.name, k, x, dt0);
            if (a1 && a2) I.push_back(x), ym.push_back(a1->mu), yr.push_back(a2->mu);
          }
          if (I.size() == p.inertial_numbers.size()) did_slope.push_back(log_slope(I, ym) - log_slope(I, yr));
          for (const auto& [Ip, dtp] : same_I) {
            const auto* a1 = find(means, m, d.name, k, Ip, dtp);
            const auto* a2 = find(means, ref, d.name, k, Ip, dtp);
            if (a1 && a2) dt_eff.push_back((a1->mu - mf->mu) - (a2->mu - rf->mu));
          }
          for (const auto& [Ip, dtp] : same_chatter) {
            const auto* a1 = find(means, m, d.name, k, Ip, dtp);
            const auto* a2 = find(means, ref, d.name, k, Ip, dtp);
            if (a1 && a2) chat_eff.push_back((a1->mu - mf->mu) - (a2->mu - rf->mu));
          }
        }
        r.delta = replicates(delta);
        r.did = replicates(did);
        r.did_ev = replicates(did_ev);
        r.did_slope = replicates(did_slope);
        r.dt_effect = replicates(dt_eff);
        r.chatter_effect = replicates(chat_eff);
        r.verdict = verdict_of(r.did);
        r.power = std::isfinite(r.did.se) ? std::max(3 * r.did.se, kMinEffect) : std::nan("");
        rows.push_back(std::move(r));
      }
    }
  }
  // mechanisms (need the verdicts of the elastic-force variants). "law" is a conclusion by
  // elimination: it needs the evidence that would have named another mechanism — the Δt probes
  // of the plan for this model, and its elastic-force variant's verdict where the plan has one;
  // while they are not finished the mechanism is "undetermined". An elastic-force variant the
  // plan does not probe takes its base law's Δt evidence (the same sign law at the same Δt: only
  // the force in its limit differs). A model the plan probes neither itself nor through its base
  // (a spring law: no chatter to regularise) has no Δt mechanism to eliminate.
  auto probed = [&](const std::string& m) {
    for (const auto& pr : p.dt_probes)
      if (std::find(pr.models.begin(), pr.models.end(), m) != pr.models.end()) return true;
    return false;
  };
  for (auto& r : rows) {
    r.mechanism = Mechanism::none;
    if (r.verdict != Verdict::rate_dependent) continue;
    const ModelEntry e = parse_model(r.model);
    const DidRow* dt_evidence = &r;
    if (!probed(r.model) && e.elastic_force && probed(e.law))
      for (const auto& b : rows)
        if (b.model == e.law && b.psd == r.psd && b.reference == r.reference) dt_evidence = &b;
    if (significant(dt_evidence->dt_effect, 2) && !significant(dt_evidence->chatter_effect, 2)) {
      r.mechanism = Mechanism::dt_regularisation;
      continue;
    }
    bool evidence_missing = (probed(r.model) || dt_evidence != &r) &&
                            (dt_evidence->dt_effect.n() == 0 || dt_evidence->chatter_effect.n() == 0);
    if (!e.elastic_force) {
      for (const auto& v : rows)
        if (v.model == r.model + "+elastic_force" && v.psd == r.psd && v.reference == r.reference) {
          if (v.verdict == Verdict::rate_independent) r.mechanism = Mechanism::dashpot_in_limit;
          if (v.did.n() == 0) evidence_missing = true;
        }
    }
    if (r.mechanism == Mechanism::none) r.mechanism = evidence_missing ? Mechanism::undetermined : Mechanism::law;
  }
  return rows;
}

std::vector<HoldRow> hold_rows(const SweepAnalysis& a, const fs::path& sweep_dir) {
  const Preset& p = a.plan;
  // (model, psd, I, Δt fraction) in plan order → per-packing values
  std::vector<HoldRow> rows;
  std::vector<std::vector<double>> ev, tau, ke, dur;
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const CaseData& c = a.cases[i];
    if (!c.spec.hold || c.status == CaseStatus::missing || c.status == CaseStatus::failed || !a.steady[i].servo_ok) continue;
    const fs::path f = case_dir(sweep_dir, c.spec) / "hold.csv";
    if (!fs::exists(f)) continue;
    const fs::path rf = case_dir(sweep_dir, c.spec) / "result.json";
    const auto h = curve_rows(parse_csv(read_checked_curve(f, read_result_json(rf), "hold_checksum", rf), f.string()));
    if (h.size() < 3) continue;
    const double dtf = c.spec.dt_fraction > 0 ? c.spec.dt_fraction : p.dt_fraction;
    std::size_t k = 0;
    while (k < rows.size() && !(rows[k].model == c.spec.model && rows[k].psd == c.spec.psd &&
                                same(rows[k].inertial_number, c.spec.inertial_number) && same(rows[k].dt_fraction, dtf)))
      ++k;
    if (k == rows.size()) {
      HoldRow r;
      r.model = c.spec.model;
      r.label = seed_label(c.spec.model);
      r.psd = c.spec.psd;
      r.inertial_number = c.spec.inertial_number;
      r.dt_fraction = dtf;
      rows.push_back(r);
      ev.emplace_back(); tau.emplace_back(); ke.emplace_back(); dur.emplace_back();
    }
    const CurveRow& first = h.front();
    const CurveRow& mid = h[h.size() / 2];
    const CurveRow& last = h.back();
    ev[k].push_back(last.volumetric_strain - mid.volumetric_strain);
    tau[k].push_back(last.tau_over_p - mid.tau_over_p);
    ke[k].push_back(first.kinetic_energy > 0 ? last.kinetic_energy / first.kinetic_energy : std::nan(""));
    dur[k].push_back(last.time - first.time);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].creep_ev = replicates(ev[k]);
    rows[k].relax_tau = replicates(tau[k]);
    rows[k].ke_end = replicates(ke[k]);
    rows[k].duration_s = replicates(dur[k]).mean;
  }
  return rows;
}

std::vector<DecorrelationRow> decorrelation_rows(const SweepAnalysis& a) {
  const Preset& p = a.plan;
  std::vector<DecorrelationRow> rows;
  if (p.inertial_numbers.size() < 2) return rows;
  const double I_s = p.inertial_numbers.front(), I_f = p.inertial_numbers.back(), dt0 = p.dt_fraction;
  auto usable_case = [&](const std::string& m, const std::string& psd, int k, double I, double dtf) -> const CaseData* {
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
      const CaseData& c = a.cases[i];
      const double f = c.spec.dt_fraction > 0 ? c.spec.dt_fraction : dt0;
      if (c.spec.model == m && c.spec.psd == psd && c.spec.packing == k && same(c.spec.inertial_number, I) && same(f, dtf))
        return a.steady[i].usable && a.steady[i].servo_ok ? &c : nullptr;
    }
    return nullptr;
  };
  double dt_probe = 0;  // the smaller Δt at the fastest rate, if the plan probes one
  for (const auto& pr : p.dt_probes)
    if (same(pr.inertial_number, I_f)) dt_probe = pr.dt_fraction;
  for (const auto& d : p.psds)
    for (const auto& m : p.models)
      for (const std::string pair : {"dt", "rate"}) {
        if (pair == "dt" && dt_probe == 0) continue;
        DecorrelationRow r;
        r.model = m;
        r.label = seed_label(m);
        r.psd = d.name;
        r.pair = pair;
        std::vector<double> strains, thresholds;
        for (int k = 0; k < p.n_packings; ++k) {
          const CaseData* ca = pair == "dt" ? usable_case(m, d.name, k, I_f, dt0) : usable_case(m, d.name, k, I_s, dt0);
          const CaseData* cb = pair == "dt" ? usable_case(m, d.name, k, I_f, dt_probe) : usable_case(m, d.name, k, I_f, dt0);
          if (!ca || !cb) continue;
          const auto ga = column(ca->curve, &CurveRow::gamma), ya = column(ca->curve, &CurveRow::tau_over_p);
          std::vector<double> steady;
          for (std::size_t q = 0; q < ga.size(); ++q)
            if (ga[q] >= p.steady_from) steady.push_back(ya[q]);
          const double thr = replicates(steady).sd;
          if (!(thr > 0)) continue;
          const double g = decorrelation_strain(ga, ya, column(cb->curve, &CurveRow::gamma), column(cb->curve, &CurveRow::tau_over_p), thr);
          thresholds.push_back(thr);
          if (std::isfinite(g)) strains.push_back(g);
          else ++r.n_never;
        }
        if (thresholds.empty()) continue;
        r.strain = replicates(strains);
        r.threshold = replicates(thresholds);
        rows.push_back(std::move(r));
      }
  return rows;
}

void write_decision_tables(const SweepAnalysis& a, const std::vector<DidRow>& rows, const fs::path& dir) {
  {
    CsvTable t;
    t.columns = {"model", "label", "psd", "normal_law", "force_in_limit", "reference", "did", "se", "n_packings",
                 "verdict", "mechanism", "power", "delta", "delta_se", "did_volumetric_strain", "did_volumetric_strain_se",
                 "did_slope_dmu_dlnI", "did_slope_se", "dt_effect", "dt_effect_se", "chatter_effect", "chatter_effect_se"};
    for (const auto& r : rows)
      t.add({r.model, r.label, r.psd, r.normal_law, r.force_in_limit, r.reference, num(r.did.mean), num(r.did.se),
             std::to_string(r.did.n()), to_string(r.verdict), to_string(r.mechanism), num(r.power), num(r.delta.mean), num(r.delta.se),
             num(r.did_ev.mean), num(r.did_ev.se), num(r.did_slope.mean), num(r.did_slope.se), num(r.dt_effect.mean),
             num(r.dt_effect.se), num(r.chatter_effect.mean), num(r.chatter_effect.se)});
    write_file_atomic(dir / "verdict.csv", t.to_string());
  }
  {
    // every per-packing value behind verdict.csv (the packings in the order they were usable)
    CsvTable t;
    t.columns = {"model", "psd", "reference", "quantity", "replicate", "value"};
    for (const auto& r : rows) {
      auto put = [&](const char* q, const Replicates& x) {
        for (std::size_t k = 0; k < x.values.size(); ++k)
          t.add({r.model, r.psd, r.reference, q, std::to_string(k), num(x.values[k])});
      };
      put("delta", r.delta);
      put("did", r.did);
      put("did_volumetric_strain", r.did_ev);
      put("did_slope_dmu_dlnI", r.did_slope);
      put("dt_effect", r.dt_effect);
      put("chatter_effect", r.chatter_effect);
    }
    write_file_atomic(dir / "did_packings.csv", t.to_string());
  }
  {
    CsvTable t;
    t.columns = {"psd", "claim", "status", "reason"};
    for (const auto& c : seed_000_claims(rows)) {
      std::string reason = c.reason;
      std::replace(reason.begin(), reason.end(), ',', ';');
      t.add({c.psd, c.claim, to_string(c.status), reason});
    }
    write_file_atomic(dir / "seed_000_claims.csv", t.to_string());
  }
  {
    // the static state (hold phase): creep over the hold's second half
    CsvTable t;
    t.columns = {"model", "label", "psd", "inertial_number", "dt_fraction", "hold_s", "n_packings", "creep_volumetric_strain",
                 "creep_volumetric_strain_se", "relax_tau_over_p", "relax_tau_over_p_se", "kinetic_end_over_start",
                 "kinetic_end_over_start_se"};
    for (const auto& h : hold_rows(a, dir))
      t.add({h.model, h.label, h.psd, num(h.inertial_number), num(h.dt_fraction), num(h.duration_s),
             std::to_string(h.creep_ev.n()), num(h.creep_ev.mean), num(h.creep_ev.se), num(h.relax_tau.mean),
             num(h.relax_tau.se), num(h.ke_end.mean), num(h.ke_end.se)});
    write_file_atomic(dir / "hold_creep.csv", t.to_string());
  }
  {
    // paired curves: the strain up to which two curves of one packing are one trajectory
    CsvTable t;
    t.columns = {"model", "label", "psd", "pair", "n_packings", "decorrelation_strain", "decorrelation_strain_se",
                 "threshold_tau_over_p", "n_never"};
    for (const auto& r : decorrelation_rows(a))
      t.add({r.model, r.label, r.psd, r.pair, std::to_string(r.strain.n() + r.n_never), num(r.strain.mean),
             num(r.strain.se), num(r.threshold.mean), std::to_string(r.n_never)});
    write_file_atomic(dir / "decorrelation.csv", t.to_string());
  }
}

std::vector<SeedClaim> seed_000_claims(const std::vector<DidRow>& rows) {
  // a model's verdict, or none if the decision has no row for it (its text: "missing")
  auto verdict = [&](const std::string& model, const std::string& psd, const std::string& ref) -> std::optional<Verdict> {
    for (const auto& r : rows)
      if (r.model == model && r.psd == psd && r.reference == ref) return r.verdict;
    return std::nullopt;
  };
  auto text = [](const std::optional<Verdict>& v) { return v ? to_string(*v) : std::string("missing"); };
  std::vector<SeedClaim> out;
  // A model "separates with shear speed" when its DiD against free rolling (`none`) is
  // rate_dependent; M5 is compared with `none`, M1–M4 with `none` (the seed compared raw curves,
  // so inertia common to all laws is what the reference removes).
  const std::string none = RollingLaws::free_law();
  const std::vector<std::string> sign = {RollingLaws::name_with_label("M1"), RollingLaws::name_with_label("M2"),
                                         RollingLaws::name_with_label("M3")};
  auto judge = [&](const std::string& psd, const std::vector<std::string>& dependent,
                   const std::vector<std::string>& independent, const std::string& claim_text) {
    SeedClaim c{psd, claim_text, ClaimStatus::confirmed, ""};
    bool refuted = false, undecided = false;
    for (const auto& m : dependent) {
      const auto v = verdict(m, psd, none);
      c.reason += seed_label(m) + " " + text(v) + "; ";
      if (v == Verdict::rate_independent) refuted = true;
      else if (v != Verdict::rate_dependent) undecided = true;
    }
    for (const auto& m : independent) {
      const auto v = verdict(m, psd, none);
      c.reason += seed_label(m) + " " + text(v) + "; ";
      if (v == Verdict::rate_dependent) refuted = true;
      else if (v != Verdict::rate_independent) undecided = true;
    }
    c.status = refuted ? ClaimStatus::refuted : undecided ? ClaimStatus::undecided : ClaimStatus::confirmed;
    c.reason += "(DiD against none; rule in decide.hpp)";
    out.push_back(c);
  };
  const std::string m4 = RollingLaws::name_with_label("M4"), m5 = RollingLaws::name_with_label("M5");
  judge("narrow", sign, {m4, m5}, "narrow PSD: M1-M3 curves separate with shear speed, M4 and M5 do not");
  std::vector<std::string> m1to4 = sign;
  m1to4.push_back(m4);
  judge("wide", m1to4, {m5}, "wide PSD: only M5 stays rate independent");
  return out;
}

}  // namespace rollbench::sweep
