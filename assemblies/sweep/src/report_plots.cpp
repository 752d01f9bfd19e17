// rollbench sweep — the report's figures (report.hpp write_plots): one gnuplot script per
// quantity against shear strain, run when gnuplot is on PATH.
#include "rollbench/sweep/report.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace rollbench::sweep {

std::vector<std::string> write_plots(const SweepAnalysis& a, const fs::path& plot_dir, const fs::path& sweep_dir) {
  fs::create_directories(plot_dir);
  struct Q {
    const char* column;
    const char* label;
  };
  const std::vector<Q> qs = {{"tau_over_p", "shear stress ratio tau/P"},
                             {"volumetric_strain", "volumetric strain ln(V/V_0)"},
                             {"coordination", "coordination number Z"},
                             {"sliding_fraction", "fraction of sliding contacts"},
                             {"rolling_mobilised_fraction", "fraction of fully mobilised rolling contacts"},
                             {"spin_over_vorticity", "mean spin / (shear rate / 2)"}};
  const auto cols = curve_columns();
  auto col_index = [&](const std::string& c) {
    return static_cast<int>(std::find(cols.begin(), cols.end(), c) - cols.begin()) + 1;
  };
  const std::vector<const char*> colours = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666"};
  const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  std::vector<std::string> pngs;
  const auto& p = a.plan;
  for (const auto& q : qs) {
    std::ostringstream g;
    g << "# " << q.label << " against shear strain: a panel per initial state and size distribution,\n"
      << "# a line per model (colour) and rate (solid: slowest, dashed: fastest). Data: the sweep's case curves.\n";
    g << "set terminal pngcairo size 1400,1000 font ',10'\nset output '" << q.column << ".png'\n";
    g << "set termoption noenhanced\nset datafile separator ','\nset key outside right top font ',8'\nset grid\n";
    g << "set multiplot layout " << p.states.size() << "," << p.psds.size() << " title '" << q.label << "'\n";
    for (const auto& st : p.states)
      for (const auto& d : p.psds) {
        g << "set title '" << st.name << ", " << d.name << " PSD'\nset xlabel 'shear strain'\nset ylabel '" << q.label << "'\n";
        std::vector<std::string> lines;
        for (std::size_t mi = 0; mi < p.models.size(); ++mi)
          for (std::size_t ri = 0; ri < p.inertial_numbers.size(); ++ri) {
            const CaseSpec c{p.models[mi], st.name, d.name, p.inertial_numbers[ri], static_cast<int>(ri)};
            const fs::path f = case_dir(sweep_dir, c) / "curve.csv";
            if (!fs::exists(f)) continue;
            const std::string rel = fs::relative(f, plot_dir).string();
            char buf[600];
            const std::string lab = (seed_label(c.model).empty() ? c.model : seed_label(c.model) + " " + c.model);
            std::snprintf(buf, sizeof buf, "'%s' every ::1 using %d:%d with lines lw 1.5 dt %d lc rgb '%s' title '%s I=%.3g'",
                          rel.c_str(), col_index("gamma"), col_index(q.column),
                          ri == 0 ? 1 : (ri + 1 == p.inertial_numbers.size() ? 2 : 3), colours[mi % colours.size()],
                          lab.c_str(), c.inertial_number);
            lines.emplace_back(buf);
          }
        if (lines.empty()) {
          g << "set label 1 'no finished case' at graph 0.4,0.5\nplot NaN notitle\nunset label 1\n";
          continue;
        }
        g << "plot ";
        for (std::size_t i = 0; i < lines.size(); ++i) g << (i ? ", \\\n     " : "") << lines[i];
        g << "\n";
      }
    g << "unset multiplot\n";
    const fs::path script = plot_dir / (std::string(q.column) + ".gp");
    write_file_atomic(script, g.str());
    if (have_gnuplot) {
      const std::string cmd = "cd '" + plot_dir.string() + "' && gnuplot '" + script.filename().string() + "' 2>/dev/null";
      if (std::system(cmd.c_str()) == 0 && fs::exists(plot_dir / (std::string(q.column) + ".png")))
        pngs.push_back(std::string(q.column) + ".png");
    }
  }
  return pngs;
}

}  // namespace rollbench::sweep
