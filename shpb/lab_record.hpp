#pragma once
// Recorded bar signals and the setup their reduction needs (wave_reduction.hpp), from a run file of
// an SHPB run, or from a laboratory's CSV of gauge strains or bridge voltages described by a small
// TOML file (bars, gauges, bridge, specimen; docs/scene.md, "kolsky reduce"). Errors are InputError
// naming the file, the line or key, what was expected and what was found.
#include <string>

#include "io/scene_reader.hpp"
#include "wave_reduction.hpp"

namespace kolsky {

// /shpb/gauges and the bar and specimen constants in /meta of a run.h5; gauges recorded with
// emulated dispersion are corrected, as a real lab's would be.
void read_run_signals(const std::string& run_h5_path, BarSignals& signals, ReductionSetup& setup);

// The TOML's [signals] (file, columns, units, strain or bridge voltage), [bars] and [specimen]; the
// CSV has a header line of column names, then numbers, '#' lines being comments.
void read_lab_record(SceneReader& description, BarSignals& signals, ReductionSetup& setup);

}  // namespace kolsky
