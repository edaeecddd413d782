#include "dif_table.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <limits>
#include <stdexcept>

#include "io/csv_field.hpp"
#include "dif_codes.hpp"
#include "io/run_file.hpp"

namespace kolsky {

std::string normalisation_name(DifNormalisation n) {
  return n == DifNormalisation::raw ? "raw (code DIF relative to its own 30e-6 1/s)"
                                    : "reference (code DIF divided by its value at the reference rate)";
}

DifTable make_dif_table(const std::vector<RunSummary>& runs, const RunSummary& ref, const DifOptions& o) {
  if (!(ref.strength_Pa > 0.0)) throw std::invalid_argument("DIF table: the reference run has no strength (" + ref.path + ")");
  if (!(o.band > 0.0)) throw std::invalid_argument("DIF table: the band must be positive");
  DifTable t{o, ref, {}};
  const double ref90 = mc1990_compression_dif(ref.rate_per_s, o.f_cm_Pa), ref10 = mc2010_compression_dif(ref.rate_per_s);
  for (const auto& r : runs) {
    if (r.test == "brazilian" || ref.test == "brazilian")
      throw std::invalid_argument("DIF table: " + (r.test == "brazilian" ? r.path : ref.path) +
                                  " is a Brazilian (tension) test; the table compares compressive strengths");
    DifRow row;
    row.run = r;
    row.dif = r.strength_Pa / ref.strength_Pa;
    row.mc1990 = mc1990_compression_dif(r.rate_per_s, o.f_cm_Pa);
    row.mc2010 = mc2010_compression_dif(r.rate_per_s);
    if (o.normalisation == DifNormalisation::reference) {
      row.mc1990 /= ref90;
      row.mc2010 /= ref10;
    }
    row.ratio_mc1990 = row.dif / row.mc1990;
    row.ratio_mc2010 = row.dif / row.mc2010;
    row.extrapolated = code_extrapolated(r.rate_per_s);
    auto outside = [&](double ratio) { return ratio > 1.0 + o.band || ratio < 1.0 / (1.0 + o.band); };
    row.outside_band = outside(row.ratio_mc1990) || outside(row.ratio_mc2010);
    t.rows.push_back(row);
  }
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const DifRow& a, const DifRow& b) {
    return a.run.loading != b.run.loading ? a.run.loading < b.run.loading : a.run.rate_per_s < b.run.rate_per_s;
  });
  return t;
}

namespace {

std::string opt(const std::optional<double>& v) {
  if (!v) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", *v);
  return b;
}

std::string header_lines(const DifTable& t) {
  std::ostringstream o;
  o << "# DIF = strength / strength of the reference run: " << t.reference.label << " (" << t.reference.loading << ", "
    << t.reference.rate_per_s << " 1/s, " << t.reference.strength_Pa / 1e6 << " MPa)\n"
    << "# codes: CEB-FIP MC1990 compression with f_cm = " << t.options.f_cm_Pa / 1e6
    << " MPa, fib MC2010 compression; normalisation " << normalisation_name(t.options.normalisation) << "\n"
    << "# outside_band: the ratio to either code is outside [1/(1+" << t.options.band << "), 1+" << t.options.band
    << "]; extrapolated: rate above the codes' 300 1/s\n";
  return o.str();
}

}  // namespace

void write_dif_csv(const DifTable& t, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << header_lines(t);
  f << "label,loading,status,rate_per_s,strength_MPa,dif,mc1990,mc2010,ratio_mc1990,ratio_mc2010,extrapolated,"
       "outside_band,apparent,transits_before_peak,wave_stress_ratio,R_at_peak,strain_at_peak,E_GPa,path\n";
  f.precision(6);
  for (const auto& r : t.rows) {
    const auto& s = r.run;
    f << csv_field(s.label) << "," << s.loading << "," << csv_field(s.status) << "," << s.rate_per_s << ","
      << s.strength_Pa / 1e6 << "," << r.dif << "," << r.mc1990 << "," << r.mc2010 << "," << r.ratio_mc1990 << ","
      << r.ratio_mc2010 << "," << r.extrapolated << "," << r.outside_band << "," << s.apparent() << ","
      << opt(s.transits_before_peak) << "," << opt(s.wave_stress_ratio) << "," << opt(s.R_at_peak) << ","
      << opt(s.strain_at_peak) << "," << (s.E_Pa ? opt(*s.E_Pa / 1e9) : "") << "," << csv_field(s.path) << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void write_dif_h5(const DifTable& t, const std::string& path) {
  RunFile f;
  f.create_tables(path, "dif table");
  auto col = [&](auto get) {
    std::vector<double> v;
    for (const auto& r : t.rows) v.push_back(get(r));
    return v;
  };
  auto nan_if = [](const std::optional<double>& v) { return v.value_or(std::numeric_limits<double>::quiet_NaN()); };
  f.write_doubles("/dif/rate", col([](const DifRow& r) { return r.run.rate_per_s; }), 1, "1/s");
  f.write_doubles("/dif/strength", col([](const DifRow& r) { return r.run.strength_Pa; }), 1, "Pa");
  f.write_doubles("/dif/dif", col([](const DifRow& r) { return r.dif; }), 1, "");
  f.write_doubles("/dif/mc1990", col([](const DifRow& r) { return r.mc1990; }), 1, "");
  f.write_doubles("/dif/mc2010", col([](const DifRow& r) { return r.mc2010; }), 1, "");
  f.write_doubles("/dif/ratio_mc1990", col([](const DifRow& r) { return r.ratio_mc1990; }), 1, "");
  f.write_doubles("/dif/ratio_mc2010", col([](const DifRow& r) { return r.ratio_mc2010; }), 1, "");
  f.write_doubles("/dif/extrapolated", col([](const DifRow& r) { return r.extrapolated ? 1.0 : 0.0; }), 1, "");
  f.write_doubles("/dif/outside_band", col([](const DifRow& r) { return r.outside_band ? 1.0 : 0.0; }), 1, "");
  f.write_doubles("/dif/apparent", col([](const DifRow& r) { return r.run.apparent() ? 1.0 : 0.0; }), 1, "");
  f.write_doubles("/dif/transits_before_peak", col([&](const DifRow& r) { return nan_if(r.run.transits_before_peak); }), 1, "");
  f.write_doubles("/dif/wave_stress_ratio", col([&](const DifRow& r) { return nan_if(r.run.wave_stress_ratio); }), 1, "");
  f.write_doubles("/dif/R_at_peak", col([&](const DifRow& r) { return nan_if(r.run.R_at_peak); }), 1, "");
  std::vector<std::string> labels, loadings, paths;
  for (const auto& r : t.rows) {
    labels.push_back(r.run.label);
    loadings.push_back(r.run.loading);
    paths.push_back(r.run.path);
  }
  f.write_strings("/dif/label", labels);
  f.write_strings("/dif/loading", loadings);
  f.write_strings("/dif/path", paths);
  f.set_text_attribute("/meta", "reference", t.reference.path);
  f.set_number_attribute("/meta", "reference_rate_per_s", t.reference.rate_per_s);
  f.set_number_attribute("/meta", "reference_strength_Pa", t.reference.strength_Pa);
  f.set_number_attribute("/meta", "f_cm_Pa", t.options.f_cm_Pa);
  f.set_number_attribute("/meta", "band", t.options.band);
  f.set_text_attribute("/meta", "normalisation", t.options.normalisation == DifNormalisation::raw ? "raw" : "reference");
  f.close();
}

std::string format_dif_table(const DifTable& t) {
  std::ostringstream o;
  o << header_lines(t);
  char line[400];
  std::snprintf(line, sizeof line, "%-7s %10s %9s %7s %7s %7s %8s %8s  %s\n", "loading", "rate[1/s]", "f[MPa]", "DIF",
                "MC1990", "MC2010", "/MC1990", "/MC2010", "flags, indicators");
  o << line;
  for (const auto& r : t.rows) {
    std::string flags;
    if (r.extrapolated) flags += "extrapolated (>300 1/s); ";
    if (r.outside_band) flags += "outside band; ";
    if (!r.run.completed()) flags += "run " + r.run.status + "; ";
    std::snprintf(line, sizeof line, "%-7s %10.4g %9.4g %7.3f %7.3f %7.3f %8.3f %8.3f  %s%s\n", r.run.loading.c_str(),
                  r.run.rate_per_s, r.run.strength_Pa / 1e6, r.dif, r.mc1990, r.mc2010, r.ratio_mc1990, r.ratio_mc2010,
                  flags.c_str(), r.run.indicators().c_str());
    o << line;
  }
  return o.str();
}

}  // namespace kolsky
