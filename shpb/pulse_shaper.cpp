#include "pulse_shaper.hpp"

#include "engine/simulation.hpp"  // SimulationAborted

#include <stdexcept>
#include <string>

namespace kolsky {

PulseShaper::PulseShaper(const PulseShaperSpec& spec, double area) : spec_(spec), area_m2_(area) {
  if (!(spec.thickness_m > 0.0) || !(area > 0.0) || !(spec.E_Pa > 0.0) || spec.yield_Pa < 0.0 || spec.hardening_Pa < 0.0)
    throw std::invalid_argument("pulse shaper: thickness, area and E must be positive, yield and hardening >= 0");
}

double PulseShaper::elastic_energy_J() const {
  return 0.5 * area_m2_ * spec_.thickness_m * stress_Pa_ * stress_Pa_ / spec_.E_Pa;
}

double PulseShaper::step_force(const ElasticBar& a, const ElasticBar& b, double dt) {
  // End velocities after the step: v_a = 2 f_a - F / Z_a, v_b = 2 g_b + F / Z_b, so the compression
  // after the step is d* - c F with d* = d + 2 (f_a - g_b) dt and c = (1/Z_a + 1/Z_b) dt.
  const double h = spec_.thickness_m, E = spec_.E_Pa, A = area_m2_, H = spec_.hardening_Pa;
  const double c = (1.0 / a.impedance() + 1.0 / b.impedance()) * dt;
  const double d_star = compression_m_ + 2.0 * (a.arriving_at_right() - b.arriving_at_left()) * dt;
  // Elastic predictor: sigma = E ((d* - c A sigma) / h - eps_p).
  double sigma = E * (d_star / h - plastic_strain_) / (1.0 + E * c * A / h);
  double eps_p = plastic_strain_;
  if (sigma <= 0.0) {
    sigma = 0.0;  // apart (or elastically unloaded to zero): no tension in a contact
  } else if (sigma > spec_.yield_Pa + H * plastic_strain_) {
    // Plastic corrector on the hardening line sigma = sigma_y + H eps_p.
    if (H > 0.0) {
      sigma = E * (d_star / h + spec_.yield_Pa / H) / (1.0 + E * c * A / h + E / H);
      eps_p = (sigma - spec_.yield_Pa) / H;
    } else {
      sigma = spec_.yield_Pa;
      eps_p = (d_star - c * A * sigma) / h - sigma / E;
    }
  }
  const double F = A * sigma;
  const double d_new = d_star - c * F;
  // Small strains and a constant area are the model: a disc squeezed to half its thickness has left
  // it (it would flatten and widen), and the run must not go on as if it had not.
  if (d_new > 0.5 * h)
    throw SimulationAborted("the pulse shaper was squeezed to half its thickness (plastic strain " +
                             std::to_string(eps_p) +
                             "), beyond its small-strain model: use a thicker, wider or stronger disc, or a slower striker");
  work_J_ += F * (d_new - compression_m_);  // F held over the step, as the bars see it
  compression_m_ = d_new;
  plastic_strain_ = eps_p;
  stress_Pa_ = sigma;
  return F;
}

template <class Archive>
void PulseShaper::transfer_state(Archive& a) {
  typename Archive::Scope scope(a, "pulse_shaper");
  a.field("compression_m", compression_m_);
  a.field("plastic_strain", plastic_strain_);
  a.field("stress_Pa", stress_Pa_);
  a.field("work_J", work_J_);
}

void PulseShaper::save_state(StateWriter& out) const { const_cast<PulseShaper&>(*this).transfer_state(out); }
void PulseShaper::restore_state(StateReader& in) { transfer_state(in); }

}  // namespace kolsky
