#include "lab_record.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/input_file.hpp"
#include "io/run_file_reader.hpp"

namespace kolsky {

void read_run_signals(const std::string& path, BarSignals& sig, ReductionSetup& setup) {
  const RunFileReader f(path);
  if (!f.has_dataset("/shpb/gauges/time"))
    throw InputError(path + ": no dataset /shpb/gauges/time (not an SHPB run of kolsky?)");
  sig.time_s = f.doubles("/shpb/gauges/time");
  sig.incident_strain = f.doubles("/shpb/gauges/incident_strain");
  sig.transmitted_strain = f.doubles("/shpb/gauges/transmitted_strain");
  sig.incident_gauge_m = f.number("/shpb/gauges/time", "incident_gauge_from_face_m");
  sig.transmitted_gauge_m = f.number("/shpb/gauges/time", "transmitted_gauge_from_face_m");
  setup.bar_E_Pa = f.number("/meta", "shpb_bar_E_Pa");
  setup.bar_wave_speed_m_s = f.number("/meta", "shpb_bar_wave_speed_m_s");
  setup.bar_area_m2 = f.number("/meta", "shpb_bar_area_m2");
  setup.specimen_area_m2 = f.number("/meta", "shpb_specimen_area_m2");
  setup.specimen_length_m = f.number("/meta", "shpb_specimen_length_m");
  // Gauges recorded with emulated dispersion are corrected, as a real lab's would be.
  if (f.number_if("/meta", "shpb_gauges_dispersive").value_or(0.0) != 0.0) {
    setup.correct_dispersion = true;
    setup.bar_diameter_m = f.number("/meta", "shpb_bar_diameter_m");
    setup.bar_poisson = f.number("/meta", "shpb_bar_poisson");
  }
}

void read_lab_record(SceneReader& r, BarSignals& sig, ReductionSetup& setup) {
  const std::string file = r.path_value("signals.file");
  const std::string c_time = r.text_value("signals.time_column", {}, std::string("time"));
  const std::string c_in = r.text_value("signals.incident_column", {}, std::string("incident"));
  const std::string c_tr = r.text_value("signals.transmitted_column", {}, std::string("transmitted"));
  const double time_unit = r.quantity("signals.time_unit", Unit::time, {0.0, 1e6, true}, 1.0);
  const std::string kind = r.text_value("signals.kind", {"strain", "voltage"}, std::string("strain"));
  const std::string compression = r.text_value("signals.compression", {"negative", "positive"}, std::string("negative"));
  double per_volt = 1.0;  // strain per volt
  if (kind == "voltage") {
    // Wheatstone bridge: strain = V_out / (gain x V_excitation x gauge factor x bridge factor), with
    // the bridge factor 1/4 for a quarter bridge, 1/2 for a half, 1 for a full (active arms).
    const double v_exc = r.quantity("signals.bridge.excitation_volts", Unit::none, {0.0, 1e4, true});
    const double gf = r.quantity("signals.bridge.gauge_factor", Unit::none, {0.0, 100.0, true});
    const double bf = r.quantity("signals.bridge.bridge_factor", Unit::none, {0.0, 10.0, true});
    const double gain = r.quantity("signals.bridge.gain", Unit::none, {0.0, 1e9, true}, 1.0);
    per_volt = 1.0 / (gain * v_exc * gf * bf);
  }
  const double sign = compression == "negative" ? -1.0 : 1.0;
  require_input_file(file, "a CSV of gauge signals");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the signal file");
  std::string line;
  int ln = 0;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
      names.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    break;
  }
  auto column = [&](const std::string& n) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return k;
    throw InputError(file + ":" + std::to_string(ln) + ": expected a column \"" + n + "\" in the header, found \"" + line + "\"");
  };
  const std::size_t kt = column(c_time), ki = column(c_in), ktr = column(c_tr);
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      while (end && (*end == ' ' || *end == '\r' || *end == '\t')) ++end;
      if (end == cell.c_str() || (end && *end != '\0') || !std::isfinite(x))
        throw InputError(file + ":" + std::to_string(ln) + ": expected a number, found \"" + cell + "\"");
      v.push_back(x);
    }
    if (v.size() < names.size())
      throw InputError(file + ":" + std::to_string(ln) + ": expected " + std::to_string(names.size()) + " values, found " +
                       std::to_string(v.size()));
    if (!sig.time_s.empty() && v[kt] * time_unit <= sig.time_s.back())
      throw InputError(file + ":" + std::to_string(ln) + ": time must increase");
    sig.time_s.push_back(v[kt] * time_unit);
    sig.incident_strain.push_back(sign * per_volt * v[ki]);
    sig.transmitted_strain.push_back(sign * per_volt * v[ktr]);
  }
  if (sig.time_s.size() < 2) throw InputError(file + ": fewer than two samples");
  // Equal sampling intervals are what the reduction assumes.
  const double dt = sig.time_s[1] - sig.time_s[0];
  for (std::size_t k = 2; k < sig.time_s.size(); ++k)
    if (std::abs(sig.time_s[k] - sig.time_s[k - 1] - dt) > 1e-3 * dt)
      throw InputError(file + ": samples must be equally spaced in time (row " + std::to_string(k + 1) + " is not)");
  const Range positive{0.0, 1e300, true};
  setup.bar_E_Pa = r.quantity("bars.E", Unit::pressure, {0.0, 1e13, true});
  const double rho = r.quantity("bars.density", Unit::density, {1.0, 1e5});
  setup.bar_wave_speed_m_s = std::sqrt(setup.bar_E_Pa / rho);
  // A diameter (round bars and specimens), or the area itself (e.g. a 2D emulation's D x depth).
  auto area = [&](const std::string& k) {
    if (r.has(k + ".area")) {
      if (r.has(k + ".diameter")) r.fail(k + ".area", "either " + k + ".area or " + k + ".diameter", "both");
      return r.quantity(k + ".area", Unit::none, {0.0, 1e3, true});  // m^2
    }
    const double d = r.quantity(k + ".diameter", Unit::length, positive);
    return M_PI * 0.25 * d * d;
  };
  setup.bar_area_m2 = area("bars");
  // Pochhammer-Chree correction of the gauges to the faces (needs the bar's diameter and Poisson ratio).
  setup.correct_dispersion = r.boolean("signals.correct_dispersion", false);
  if (setup.correct_dispersion) {
    setup.bar_diameter_m = r.quantity("bars.diameter", Unit::length, positive);
    setup.bar_poisson = r.quantity("bars.poisson", Unit::none, {0.0, 0.5, true}, 0.29);
  }
  sig.incident_gauge_m = r.quantity("bars.incident_gauge", Unit::length, positive);
  sig.transmitted_gauge_m = r.quantity("bars.transmitted_gauge", Unit::length, positive);
  setup.specimen_length_m = r.quantity("specimen.length", Unit::length, positive);
  setup.specimen_area_m2 = area("specimen");
}

}  // namespace kolsky
