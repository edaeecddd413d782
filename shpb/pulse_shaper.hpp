#pragma once
// Pulse shaper (docs/model.md section 6): a thin elastic-plastic disc between striker and incident bar that
// ramps the incident pulse, so that a brittle specimen reaches equilibrium before it fails. The disc is
// massless (thin: its own transit is instantaneous on the bars' scale), of fixed area, with linear
// elastic modulus E and linear isotropic hardening: yield stress sigma_y + H eps_p. Each bar step its
// force is found implicitly from the waves arriving at the two bar ends, so a disc much stiffer than
// the bars' impedance allows stays stable at Courant number 1. It takes compression only. Small
// strains at constant area: squeezed to half its thickness, it stops the run with a message.
#include "bars/elastic_bar.hpp"
#include "io/state_archive.hpp"

namespace kolsky {

struct PulseShaperSpec {
  double diameter_m = 0.0, thickness_m = 0.0;
  // Annealed OFHC copper by default: E 117 GPa and the secant of its Johnson-Cook curve
  // sigma = 90 MPa + 292 MPa eps_p^0.31 (Johnson & Cook 1985) from yield to eps_p = 0.4.
  double E_Pa = 117e9;
  double yield_Pa = 90e6;
  double hardening_Pa = 550e6;  // H = d sigma / d eps_p
};

class PulseShaper {
 public:
  explicit PulseShaper(const PulseShaperSpec& spec, double area_m2);
  // Force between a's right end (striker) and b's left end (incident bar) over the next step of dt.
  double step_force(const ElasticBar& a, const ElasticBar& b, double dt_s);
  double compression_m() const { return compression_m_; }
  double plastic_strain() const { return plastic_strain_; }
  double stress_Pa() const { return stress_Pa_; }
  double work_J() const { return work_J_; }  // done on the disc by the bars
  double elastic_energy_J() const;           // stored in it now
  double area_m2() const { return area_m2_; }
  // Its deformation and work, for checkpoints.
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

 private:
  template <class Archive>
  void transfer_state(Archive& a);
  PulseShaperSpec spec_;
  double area_m2_;
  double compression_m_ = 0.0, plastic_strain_ = 0.0, stress_Pa_ = 0.0, work_J_ = 0.0;
};

}  // namespace kolsky
