#include "fragments_command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "fragment_input.hpp"
#include "io/run_file.hpp"
#include "io/run_file_reader.hpp"
#include "run/run_summary.hpp"
#include "io/scene_reader.hpp"

namespace kolsky {

namespace {

void write_fragments_csv(const std::vector<Fragment>& fr, const std::vector<std::string>& phases, const std::string& path) {
  std::ofstream f(path);
  f << "fragment,particles,mass_kg,size_m,aspect_ratio,holds_aggregate";
  for (const auto& p : phases) f << ",mass_" << p << "_kg";
  f << "\n";
  f.precision(8);
  for (std::size_t k = 0; k < fr.size(); ++k) {
    f << k << "," << fr[k].members.size() << "," << fr[k].mass_kg << "," << fr[k].size_m << "," << fr[k].aspect_ratio
      << "," << fr[k].holds_aggregate;
    for (std::size_t p = 0; p < phases.size(); ++p) f << "," << (p < fr[k].phase_mass_kg.size() ? fr[k].phase_mass_kg[p] : 0.0);
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

void write_group(RunFile& h5, const std::string& g, const std::vector<Fragment>& fr, const PassingCurve& c,
                 const RosinRammlerFit& fit) {
  std::vector<double> mass, size, aspect, holds, count;
  for (const auto& f : fr) {
    mass.push_back(f.mass_kg);
    size.push_back(f.size_m);
    aspect.push_back(f.aspect_ratio);
    holds.push_back(f.holds_aggregate ? 1.0 : 0.0);
    count.push_back(static_cast<double>(f.members.size()));
  }
  h5.write_doubles(g + "/mass", mass, 1, "kg");
  h5.write_doubles(g + "/size", size, 1, "m");
  h5.write_doubles(g + "/aspect_ratio", aspect, 1, "");
  h5.write_doubles(g + "/holds_aggregate", holds, 1, "");
  h5.write_doubles(g + "/particles", count, 1, "");
  h5.write_doubles(g + "/sieve", c.sieve_m, 1, "m");
  h5.write_doubles(g + "/passing_by_mass", c.by_mass, 1, "");
  h5.write_doubles(g + "/passing_by_number", c.by_number, 1, "");
  h5.set_number_attribute(g + "/sieve", "rosin_rammler_x50_m", fit.valid() ? fit.x50_m : 0.0);
  h5.set_number_attribute(g + "/sieve", "rosin_rammler_n", fit.valid() ? fit.n : 0.0);
  h5.set_number_attribute(g + "/sieve", "rosin_rammler_r_squared", fit.valid() ? fit.r_squared : 0.0);
}

}  // namespace

int fragments_command(const FragmentsOptions& o) {
  try {
    if (!(o.toughness_MPa_sqrt_m > 0.0)) throw InputError("--toughness: expected a positive K_IC in MPa m^0.5");
    if (!std::filesystem::is_regular_file(o.run)) throw InputError(o.run + ": no such run file");
    const FragmentInput in = read_fragment_input(o.run, o.snapshot);
    const auto fragments = find_fragments(in);
    const auto pieces = find_aggregate_pieces(in);
    // The aggregates as built: every intra-aggregate bond intact.
    FragmentInput built = in;
    std::fill(built.bond_intact.begin(), built.bond_intact.end(), true);
    const auto aggregates = find_aggregate_pieces(built);

    const double d_min = 2.0 * *std::min_element(in.radius_m.begin(), in.radius_m.end());
    double largest = d_min;
    for (const auto* set : {&fragments, &pieces, &aggregates})  // every curve ends at 100 %
      for (const auto& f : *set) largest = std::max(largest, f.size_m);
    const auto sieve = sieve_series(d_min, largest);
    const auto curve = passing_curve(fragments, sieve), piece_curve = passing_curve(pieces, sieve),
               built_curve = passing_curve(aggregates, sieve);
    const auto fit = fit_rosin_rammler(curve), piece_fit = fit_rosin_rammler(piece_curve);

    double total = 0.0, mean = 0.0;
    std::size_t singles = 0;
    for (const auto& f : fragments) {
      total += f.mass_kg;
      mean += f.size_m;
      singles += f.members.size() == 1;
    }
    mean /= static_cast<double>(fragments.size());
    std::cout << "fragments at snapshot \"" << o.snapshot << "\" of " << o.run << ":\n  " << fragments.size()
              << " fragments of " << in.particles() << " spheres (" << singles << " single spheres); the largest holds "
              << 100.0 * fragments.front().mass_kg / total << " % of the mass, size " << fragments.front().size_m * 1e3
              << " mm\n  mean size (by number) " << mean * 1e3 << " mm; ";
    if (fit.valid())
      std::cout << "Rosin-Rammler by mass: x50 " << fit.x50_m * 1e3 << " mm, n " << fit.n << ", R^2 " << fit.r_squared
                << (fit.r_squared < 0.9 ? " (a poor fit: not one population)" : "") << "\n";
    else std::cout << "no Rosin-Rammler fit (fewer than 2 sieves between 1 % and 99 % passing)\n";
    std::cout << "  aggregates: " << aggregates.size() << " as built, " << pieces.size() << " pieces now";
    if (piece_fit.valid()) std::cout << " (x50 " << piece_fit.x50_m * 1e3 << " mm, n " << piece_fit.n << ")";
    std::cout << "\n";

    // Grady's estimate where the run's loading measured the density and wave speed.
    const RunFileReader rf(o.run);
    std::optional<double> rho, c;
    double rate = 0.0;
    try {
      const RunSummary summary = read_run_summary(o.run);
      rho = summary.density_kg_m3;
      c = summary.wave_speed_m_s;
      rate = summary.rate();
    } catch (const InputError&) {
    }
    double grady = 0.0;
    if (rho && c && *c > 0.0 && rate > 0.0) {
      grady = grady_fragment_size_m(o.toughness_MPa_sqrt_m * 1e6, *rho, *c, rate);
      std::cout << "  Grady's size (K_IC " << o.toughness_MPa_sqrt_m << " MPa m^0.5, rho " << *rho << " kg/m^3, c " << *c
                << " m/s, " << rate << " 1/s): " << grady * 1e3 << " mm; mean / Grady " << mean / grady
                << (grady < d_min ? " (below one sphere: the specimen cannot resolve it)" : "") << "\n";
    }

    std::string prefix = o.output;
    if (prefix.empty()) prefix = (std::filesystem::path(o.run).parent_path() / ("fragments-" + o.snapshot)).string();
    std::vector<std::string> phases;
    if (rf.has_dataset("/particles/phase_names")) phases = rf.strings("/particles/phase_names");
    write_fragments_csv(fragments, phases, prefix + ".csv");
    write_fragments_csv(pieces, phases, prefix + "-aggregate-pieces.csv");
    {
      std::ofstream f(prefix + "-passing.csv");
      f << "sieve_m,passing_by_mass,passing_by_number,aggregate_pieces_by_mass,aggregates_as_built_by_mass\n";
      f.precision(8);
      for (std::size_t k = 0; k < sieve.size(); ++k)
        f << sieve[k] << "," << curve.by_mass[k] << "," << curve.by_number[k] << "," << piece_curve.by_mass[k] << ","
          << built_curve.by_mass[k] << "\n";
      if (!f) throw std::runtime_error("cannot write " + prefix + "-passing.csv");
    }
    RunFile h5;
    h5.create_tables(prefix + ".h5", "fragments");
    h5.set_text_attribute("/meta", "run", o.run);
    h5.set_text_attribute("/meta", "snapshot", o.snapshot);
    h5.set_number_attribute("/meta", "grady_size_m", grady);
    h5.set_number_attribute("/meta", "toughness_Pa_sqrt_m", o.toughness_MPa_sqrt_m * 1e6);
    write_group(h5, "/fragments", fragments, curve, fit);
    write_group(h5, "/aggregate_pieces", pieces, piece_curve, piece_fit);
    write_group(h5, "/aggregates_as_built", aggregates, built_curve, fit_rosin_rammler(built_curve));
    h5.close();
    std::cout << "written: " << prefix << ".csv, " << prefix << "-aggregate-pieces.csv, " << prefix << "-passing.csv, "
              << prefix << ".h5\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
