#include "reduce_command.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/scene_reader.hpp"
#include "lab_record.hpp"
#include "wave_reduction.hpp"

namespace kolsky {

int reduce_command(const ReduceOptions& o) {
  try {
    BarSignals sig;
    ReductionSetup setup;
    const bool h5 = o.input.size() > 3 && o.input.substr(o.input.size() - 3) == ".h5";
    if (h5) {
      read_run_signals(o.input, sig, setup);
    } else {
      SceneReader r(o.input);
      read_lab_record(r, sig, setup);
      r.finish();
    }
    ReducedCurves red;
    try {
      red = reduce_shpb(sig, setup);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.input + ": " + e.what());
    }
    std::string out = o.output;
    if (out.empty()) out = o.input.substr(0, o.input.find_last_of('.')) + "-reduced.csv";
    std::ofstream csv(out);
    csv << "time [s],eps_i,eps_r,eps_t,stress_1wave [Pa],stress_2wave [Pa],rate_1wave [1/s],rate_3wave [1/s],"
           "strain_1wave,strain_3wave,R\n";
    csv.precision(10);
    for (std::size_t k = 0; k < red.time_s.size(); ++k)
      csv << red.time_s[k] << "," << red.eps_i[k] << "," << red.eps_r[k] << "," << red.eps_t[k] << "," << red.stress_1wave_Pa[k]
          << "," << red.stress_2wave_Pa[k] << "," << red.rate_1wave[k] << "," << red.rate_3wave[k] << ","
          << red.strain_1wave[k] << "," << red.strain_3wave[k] << "," << red.R[k] << "\n";
    if (!csv) {
      std::cerr << "kolsky: " << out << ": writing failed\n";
      return 1;
    }
    std::cout << "reduced " << sig.time_s.size() << " samples: plateau strain rate " << red.plateau_rate
              << " 1/s (3-wave), dynamic strength " << red.peak_stress_Pa / 1e6 << " MPa (1-wave) at "
              << red.peak_time_s * 1e6 << " us after the incident pulse reached the specimen, R = " << red.R_at_peak
              << " at the peak" << (red.R_at_peak > 0.05 ? " -- not in equilibrium (R > 0.05)" : "") << "\n"
              << "curves: " << out << "\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
