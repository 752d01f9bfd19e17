// rollbench — the bench report: runs the suites and the race, turns their JSON and CSV into
// Markdown tables. See include/rollbench/bench/report.hpp.
#include "rollbench/bench/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "rollbench/util/atomic_file.hpp"

// ROLLBENCH_BENCH_EXE, ROLLBENCH_RACE_EXE, ROLLBENCH_SOURCE_DIR: defined by benchmarks/CMakeLists.txt.

namespace fs = std::filesystem;
using nlohmann::json;

namespace rollbench::bench {
namespace {

std::string fmt(double v, const char* f = "%.3g") {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// This machine's memory (MemTotal of /proc/meminfo), bytes; NaN where it cannot be read.
double machine_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (in >> key >> kib) {
    if (key == "MemTotal:") return kib * 1024.0;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double num(const json& b, const char* key) {
  auto it = b.find(key);
  return (it != b.end() && it->is_number()) ? it->get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// Google Benchmark's time in ns, whatever the unit.
double time_ns(const json& b) {
  const double t = num(b, "real_time");
  const std::string u = b.value("time_unit", "ns");
  const double s = u == "s" ? 1e9 : u == "ms" ? 1e6 : u == "us" ? 1e3 : 1.0;
  return t * s;
}

std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == c) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

// Only the plain iterations (no aggregate rows).
std::vector<json> runs_of(const json& suites) {
  std::vector<json> out;
  if (!suites.contains("benchmarks")) return out;
  for (const auto& b : suites["benchmarks"])
    if (b.value("run_type", "iteration") == "iteration") out.push_back(b);
  return out;
}

std::string machine_section(const std::vector<json>& runs, double& bw1, double& bw2, double& peak1) {
  std::ostringstream md;
  bw1 = bw2 = peak1 = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, std::map<int, double>> by;
  for (const auto& b : runs) {
    const std::string name = b.value("name", "");
    for (const char* k : {"stream_copy", "stream_triad", "peak_flops"}) {
      if (name.rfind(std::string(k) + "/", 0) == 0) {
        const int threads = static_cast<int>(num(b, "threads"));
        const double v = std::string(k) == "peak_flops" ? num(b, "flops") : num(b, "bytes_per_second");
        by[k][threads] = v;
      }
    }
  }
  if (by.empty()) return "";
  md << "## The machine\n\n"
     << "STREAM-like kernels (bytes the kernel names, no write-allocate traffic; arrays of 128 MiB) and a "
        "peak double-precision kernel (16 independent multiply-add chains).\n\n"
     << "| kernel | 1 thread | 2 threads |\n|---|---|---|\n";
  for (const auto& [k, m] : by) {
    const bool flops = k == "peak_flops";
    auto cell = [&](int t) {
      auto it = m.find(t);
      return it == m.end() ? std::string("—") : fmt(it->second / 1e9, "%.1f") + (flops ? " GFlop/s" : " GB/s");
    };
    md << "| " << k << " | " << cell(1) << " | " << cell(2) << " |\n";
  }
  md << "\n";
  if (by.count("stream_triad")) {
    bw1 = by["stream_triad"].count(1) ? by["stream_triad"][1] : bw1;
    bw2 = by["stream_triad"].count(2) ? by["stream_triad"][2] : bw2;
  }
  if (by.count("peak_flops") && by["peak_flops"].count(1)) peak1 = by["peak_flops"][1];
  return md.str();
}

struct LawRow {
  double stick = NAN, slip = NAN, stick_t = NAN, stick_r = NAN, slip_t = NAN, slip_r = NAN;
};

std::string contact_section(const std::vector<json>& runs, double peak1) {
  std::ostringstream md;
  std::map<std::string, std::map<std::string, LawRow>> series;  // series -> law -> row
  std::vector<std::string> order;
  double kin = NAN;
  for (const auto& b : runs) {
    const std::string name = b.value("name", "");
    if (name == "contact/kinematics_only") kin = num(b, "ns_per_contact");
    const auto parts = split(name, '/');
    if (parts.size() != 4 || parts[0] != "contact") continue;
    if (!series.count(parts[1])) order.push_back(parts[1]);
    LawRow& r = series[parts[1]][parts[2]];
    const double ns = num(b, "ns_per_contact");
    if (parts[3] == "stick") {
      r.stick = ns;
      r.stick_t = num(b, "slip_t");
      r.stick_r = num(b, "slip_r");
    } else {
      r.slip = ns;
      r.slip_t = num(b, "slip_t");
      r.slip_r = num(b, "slip_r");
    }
  }
  if (series.empty()) return "";
  md << "## One contact evaluation per law\n\n"
     << "Geometry + kinematics + normal (linear spring–dashpot) + tangential (spring–dashpot–slider) + "
        "rolling + twisting through `ContactModel`, every law of the registry with its default "
        "parameters, over a batch of 4096 contacts (radii 0.9–1.1 mm, overlap 0.2 % of R). "
        "*stick*: small alternating velocities, the springs stay far below their limits; *slip*: steady "
        "sliding and rolling, every evaluation at the limit. The slip columns are the **measured** "
        "fractions of evaluations whose tangential / rolling law took its slip branch (a law without "
        "a static state reports 1 in both regimes).\n\n";
  if (std::isfinite(kin)) md << "Geometry and kinematics alone: **" << fmt(kin, "%.1f") << " ns** per contact.\n\n";
  for (const auto& s : order) {
    md << "### " << s << "\n\n| law | stick ns | slip ns | stick: slip_t / slip_r | slip: slip_t / slip_r |\n"
       << "|---|---|---|---|---|\n";
    for (const auto& [law, r] : series[s])
      md << "| `" << law << "` | " << fmt(r.stick, "%.1f") << " | " << fmt(r.slip, "%.1f") << " | "
         << fmt(r.stick_t, "%.2f") << " / " << fmt(r.stick_r, "%.2f") << " | " << fmt(r.slip_t, "%.2f") << " / "
         << fmt(r.slip_r, "%.2f") << " |\n";
    md << "\n";
  }
  // Roofline of the kernel alone: a hand count of the Model 5 path (benchmarks/README.md)
  // gives about 310 flops per contact in stick (sqrt and division counted as one flop).
  // The race's contact: Model 5 rolling, no twisting (series "twisting+M5", law "none").
  if (series.count("twisting+M5") && series["twisting+M5"].count("none") && std::isfinite(peak1)) {
    const double ns = series["twisting+M5"]["none"].stick;
    const double flops = 310.0;
    const double achieved = flops / (ns * 1e-9);
    md << "Arithmetic: ≈ 310 flops per contact of the race's model (linear normal, slider, Model 5 rolling, "
          "no twisting; hand count in benchmarks/README.md) at "
       << fmt(ns, "%.1f") << " ns is " << fmt(achieved / 1e9, "%.2f") << " GFlop/s, "
       << fmt(100 * achieved / peak1, "%.0f") << " % of the measured one-core peak. The batch fits in L2, "
          "so the kernel is bound by the latency of its ~14 divisions, 6 square roots and a logarithm "
          "(the restitution damping) per contact, not by memory.\n\n";
  }
  return md.str();
}

double fit_exponent_impl(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
    ++k;
  }
  const double den = k * sxx - sx * sx;
  if (k < 2 || !(std::abs(den) > 1e-12)) return std::numeric_limits<double>::quiet_NaN();
  return (k * sxy - sx * sy) / den;
}

struct AsmRow {
  double ns_step = NAN, pss = NAN, ns_contact = NAN, z = NAN, pairs = NAN, rebuild_every = NAN, bytes = NAN;
  double solver_bytes_per_particle = NAN;
};

std::string assembly_section(const std::vector<json>& runs, double bw1, double bw2) {
  std::ostringstream md;
  // dim -> threads -> N -> row
  std::map<std::string, std::map<int, std::map<long, AsmRow>>> t;
  static const std::regex re(R"(^assembly/(\w+)/N:(\d+)/threads:(\d+))");
  for (const auto& b : runs) {
    std::smatch m;
    const std::string name = b.value("name", "");
    if (!std::regex_search(name, m, re)) continue;
    AsmRow r;
    r.ns_step = time_ns(b);
    r.pss = num(b, "particle_steps_per_s");
    r.ns_contact = num(b, "ns_per_contact");
    r.z = num(b, "contacts_per_particle");
    r.pairs = num(b, "pairs_per_particle");
    r.rebuild_every = num(b, "steps_per_rebuild");
    r.bytes = num(b, "bytes_per_contact_est");
    r.solver_bytes_per_particle = num(b, "solver_bytes_per_particle");
    t[m[1]][std::stoi(m[3])][std::stol(m[2])] = r;
  }
  if (t.empty()) return "";
  md << "## One assembly step (the solver)\n\n"
     << "Dense sheared assemblies (the `assemblies` solver, wall-driven or Lees–Edwards as named), "
        "time per step including neighbour rebuilds at the solver's own rate. ns/contact = wall time per "
        "(contact · step); the exponent is the least-squares slope of log(time per step) against log N.\n\n"
     << "| case | threads | N | M particle-steps/s | ns/contact | contacts/particle | pairs/particle | steps per rebuild | speedup 2 vs 1 thread |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream fits;
  for (const auto& [dim, bythreads] : t) {
    for (const auto& [threads, byn] : bythreads) {
      std::vector<double> xs, ys, xs5, ys5;
      for (const auto& [n, r] : byn) {
        std::string sp = "—";
        if (threads == 2 && bythreads.count(1) && bythreads.at(1).count(n))
          sp = fmt(bythreads.at(1).at(n).ns_step / r.ns_step, "%.2f") + "×";
        md << "| " << dim << " | " << threads << " | " << n << " | " << fmt(r.pss / 1e6, "%.3f") << " | "
           << fmt(r.ns_contact, "%.1f") << " | " << fmt(r.z, "%.2f") << " | " << fmt(r.pairs, "%.2f") << " | "
           << fmt(r.rebuild_every, "%.0f") << " | " << sp << " |\n";
        xs.push_back(static_cast<double>(n));
        ys.push_back(r.ns_step);
        if (n <= 100000) {
          xs5.push_back(static_cast<double>(n));
          ys5.push_back(r.ns_step);
        }
      }
      fits << "| " << dim << " | " << threads << " | " << fmt(fit_exponent_impl(xs5, ys5), "%.3f") << " | "
           << fmt(fit_exponent_impl(xs, ys), "%.3f") << " | " << fmt(xs.front(), "%.0f") << "–" << fmt(xs.back(), "%.0f")
           << " |\n";
    }
  }
  md << "\nScaling exponent of cost against N (target ≤ 1.1 from 10³ to 10⁵):\n\n"
     << "| case | threads | exponent 10³–10⁵ | exponent, all N | N range |\n|---|---|---|---|---|\n"
     << fits.str() << "\n";
  // memory floor: streamed bytes per contact-step over the measured triad bandwidth
  for (const auto& [dim, bythreads] : t) {
    for (const auto& [threads, byn] : bythreads) {
      const auto& r = byn.rbegin()->second;
      const double bw = threads == 1 ? bw1 : bw2;
      if (std::isfinite(r.bytes) && std::isfinite(bw))
        md << "- " << dim << ", " << threads << " thread(s), N = " << byn.rbegin()->first << ": ≈ " << fmt(r.bytes, "%.0f")
           << " bytes streamed per contact-step (estimate, benchmarks/README.md) ÷ " << fmt(bw / 1e9, "%.1f")
           << " GB/s triad = memory floor " << fmt(r.bytes / bw * 1e9, "%.1f") << " ns/contact; measured "
           << fmt(r.ns_contact, "%.1f") << " ns/contact (roofline ratio " << fmt(r.ns_contact / (r.bytes / bw * 1e9), "%.1f")
           << "× the floor).\n";
    }
  }
  // memory: the solver's arrays per particle at the largest N, and the N that would fill this
  // machine's memory at that rate (a rebuild briefly holds a second pair list: not counted)
  const double mem_total = machine_memory_bytes();
  for (const auto& [dim, bythreads] : t) {
    if (!bythreads.count(1)) continue;
    const auto& [n, r] = *bythreads.at(1).rbegin();
    if (!std::isfinite(r.solver_bytes_per_particle)) continue;
    md << "- " << dim << ", N = " << n << ": the solver's arrays " << fmt(r.solver_bytes_per_particle, "%.0f")
       << " bytes per particle";
    if (std::isfinite(mem_total))
      md << "; this machine's " << fmt(mem_total / (1024.0 * 1024 * 1024), "%.1f") << " GiB hold N ≈ "
         << fmt(mem_total / r.solver_bytes_per_particle / 1e6, "%.0f") << " million at that rate";
    md << ".\n";
  }
  md << "\n";
  return md.str();
}

// The compared rolling laws in the solver (bench_rolling_laws.cpp): median ns per particle-step
// over the repetitions, and its ratio to Model 5's median with the same normal law and size.
std::string rolling_laws_section(const std::vector<json>& runs) {
  static const std::regex re(R"(^rolling_laws/(\w+)/N:(\d+)/normal:(\w+)/rolling:(\w+))");
  struct Law {
    std::vector<double> ns, cpu;
    double fast = NAN, z = NAN;
  };
  // (case, N, normal) -> law label -> repetitions
  std::map<std::tuple<std::string, long, std::string>, std::map<std::string, Law>> t;
  std::vector<std::string> order;
  std::map<std::string, double> rank;  // law label -> model_order
  for (const auto& b : runs) {
    std::smatch m;
    const std::string name = b.value("name", "");
    if (!std::regex_search(name, m, re)) continue;
    Law& l = t[{m[1], std::stol(m[2]), m[3]}][m[4]];
    l.ns.push_back(num(b, "ns_per_particle_step"));
    l.cpu.push_back(num(b, "cpu_ns_per_particle_step"));
    l.fast = num(b, "fast_path");
    l.z = num(b, "contacts_per_particle");
    if (std::find(order.begin(), order.end(), m[4].str()) == order.end()) order.push_back(m[4]);
    // the bench's registration order (its counter model_order; repetitions interleaved at
    // random arrive in any order); runs without the counter keep their order of arrival
    const double rank_of = num(b, "model_order");
    if (std::isfinite(rank_of)) rank.emplace(m[4], rank_of);
  }
  if (t.empty()) return "";
  auto rank_or_last = [&](const std::string& l) { return rank.count(l) ? rank.at(l) : INFINITY; };
  std::stable_sort(order.begin(), order.end(),
                   [&](const std::string& a, const std::string& b) { return rank_or_last(a) < rank_or_last(b); });
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? NAN : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
  };
  std::ostringstream md;
  md << "## The compared rolling laws in the solver\n\n"
     << "2D Lees–Edwards shear under the stress servo with the sweep's parameters (bench_rolling_laws.cpp). "
        "Median ns per particle-step over the repetitions (run with "
        "`--benchmark_repetitions=R --benchmark_enable_random_interleaving=true`, so that the laws share the "
        "machine's drift) and its ratio to Model 5 with the same normal law and N: wall time "
        "of the step loop, and CPU time of the process (on a loaded machine the wall time also counts waiting "
        "for a core). Target (issue 9): every law on the fast path, within 1.3× of M5.\n\n";
  for (const auto& [key, laws] : t) {
    const auto& [cs, n, normal] = key;
    md << "**" << cs << ", N = " << n << ", normal law `" << normal << "`**\n\n"
       << "| rolling law | fast path | wall ns/particle-step | min–max | ratio to M5 | CPU ns/particle-step | min–max | ratio to M5 | repetitions | contacts/particle |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    const double m5 = laws.count("M5") ? median(laws.at("M5").ns) : NAN;
    const double m5c = laws.count("M5") ? median(laws.at("M5").cpu) : NAN;
    for (const auto& label : order) {
      if (!laws.count(label)) continue;
      const Law& l = laws.at(label);
      const double med = median(l.ns), medc = median(l.cpu);
      md << "| " << label << " | " << (l.fast == 1.0 ? "yes" : (l.fast == 0.0 ? "no" : "?")) << " | " << fmt(med, "%.1f")
         << " | " << fmt(*std::min_element(l.ns.begin(), l.ns.end()), "%.1f") << "–"
         << fmt(*std::max_element(l.ns.begin(), l.ns.end()), "%.1f") << " | " << fmt(med / m5, "%.2f") << " | "
         << fmt(medc, "%.1f") << " | " << fmt(*std::min_element(l.cpu.begin(), l.cpu.end()), "%.1f") << "–"
         << fmt(*std::max_element(l.cpu.begin(), l.cpu.end()), "%.1f") << " | " << fmt(medc / m5c, "%.2f") << " | "
         << l.ns.size() << " | " << fmt(l.z, "%.2f") << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

std::string iso_now() {
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

}  // namespace

double fit_exponent(const std::vector<double>& x, const std::vector<double>& y) { return fit_exponent_impl(x, y); }

std::string render_report(const json& suites, const std::string& race_md, const std::string& race_note) {
  std::ostringstream md;
  md << "# rollbench bench report\n\n";
  const json ctx = suites.value("context", json::object());
  md << "Suites run " << ctx.value("date", std::string("?")) << " on " << ctx.value("host_name", std::string("?")) << " ("
     << ctx.value("num_cpus", 0) << " CPUs at " << ctx.value("mhz_per_cpu", 0) << " MHz";
  if (ctx.contains("load_avg") && ctx["load_avg"].is_array() && !ctx["load_avg"].empty())
    md << ", load average " << fmt(ctx["load_avg"][0].get<double>(), "%.2f");
  md << "). Google Benchmark library build: " << ctx.value("library_build_type", std::string("?"))
     << " (Debian's package; it does not affect the timed code, which is this project's Release build). "
        "Benchmarks measure; they assert nothing. The machine is shared and its speed drifts: compare "
        "ratios from one run, not absolute figures across runs.\n\n";
  const auto runs = runs_of(suites);
  double bw1, bw2, peak1;
  md << machine_section(runs, bw1, bw2, peak1);
  md << contact_section(runs, peak1);
  md << assembly_section(runs, bw1, bw2);
  md << rolling_laws_section(runs);
  if (!race_md.empty()) {
    md << "---\n\n*" << race_note << "*\n\n" << race_md;
  } else {
    md << "## The race\n\n" << race_note << "\n";
  }
  return md.str();
}

std::string run_bench(const BenchOptions& opt) {
  const fs::path out = fs::absolute(opt.out_dir);
  fs::create_directories(out);
  const std::string exe = opt.bench_exe.empty() ? std::string(ROLLBENCH_BENCH_EXE) : opt.bench_exe;
  if (exe.empty() || !fs::exists(exe))
    throw std::runtime_error("bench: the suites' binary '" + exe + "' does not exist (build target rollbench_benchmarks)");
  const fs::path json_path = out / "suites.json";
  std::string cmd = shell_quote(exe) + " --benchmark_out=" + shell_quote(json_path.string()) +
                    " --benchmark_out_format=json";
  std::string filter = opt.filter;
  if (opt.quick) {
    cmd += " --benchmark_min_time=0.02";
    if (filter.empty()) filter = "^(contact/|stream|peak|assembly/[a-z0-9_]+/N:1000/)";
  }
  if (!filter.empty()) cmd += " --benchmark_filter=" + shell_quote(filter);
  if (opt.repetitions > 1)
    cmd += " --benchmark_repetitions=" + std::to_string(opt.repetitions) + " --benchmark_enable_random_interleaving=true";
  std::cout << "bench: running the suites (" << (opt.quick ? "quick" : "full") << ") ..." << std::endl;
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("bench: the suites failed: " + cmd);
  const json suites = json::parse(read_text(json_path));

  std::string race_md, race_note;
  const fs::path src = ROLLBENCH_SOURCE_DIR;
  if (opt.race) {
    const std::string script = opt.race_script.empty() ? (src / "benchmarks/race/race.py").string() : opt.race_script;
    const std::string self = opt.rollbench_exe.empty() ? std::string(ROLLBENCH_RACE_EXE) : opt.rollbench_exe;
    std::string rcmd = "python3 " + shell_quote(script) + " run --out " + shell_quote((out / "race").string()) +
                       " --rollbench " + shell_quote(self) + " --pairs " + std::to_string(opt.race_pairs) +
                       " --threads " + shell_quote(opt.race_threads) + (opt.quick ? " --quick" : "");
    std::cout << "bench: running the race (LAMMPS, LIGGGHTS, rollbench) ..." << std::endl;
    if (std::system(rcmd.c_str()) != 0) throw std::runtime_error("bench: the race failed: " + rcmd);
    race_md = read_text(out / "race" / "race.md");
    race_note = std::string("Race measured now (") + iso_now() + ")" + (opt.quick ? ", quick: a smoke run, not a measurement" : "") +
                "; its CSVs are in " + (out / "race").string() + ".";
  } else {
    const fs::path committed = src / "benchmarks/results/race.md";
    if (fs::exists(committed)) {
      race_md = read_text(committed);
      race_note = "The race was not run now (`rollbench bench --race` runs it): this is the last measured race, "
                  "committed as benchmarks/results/race.md with race.csv.";
    } else {
      race_note = "Not run (`rollbench bench --race` runs it) and no committed race found.";
    }
  }
  const fs::path report = out / "report.md";
  write_file_atomic(report, render_report(suites, race_md, race_note));
  std::cout << "bench: wrote " << report.string() << std::endl;
  return report.string();
}

}  // namespace rollbench::bench
