// The lab record of `kolsky reduce`: any bytes as the gauge CSV that a valid description names
// (voltage channels through a half bridge, time in microseconds).
#include "fuzz_input.hpp"
#include "io/input_error.hpp"
#include "io/scene_reader.hpp"
#include "lab_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string csv = kolsky::fuzz::as_file(data, size, "lab.csv");
  static const std::string description = [&] {
    const std::string text =
        "[signals]\nfile = \"" + csv + "\"\ntime_column = \"t_us\"\nincident_column = \"ch1\"\ntransmitted_column = \"ch2\"\n"
        "time_unit = \"1 us\"\nkind = \"voltage\"\ncompression = \"negative\"\n[signals.bridge]\nexcitation_volts = 10\n"
        "gauge_factor = 2.1\nbridge_factor = 0.5\ngain = 100\n[bars]\nE = 2.1e11\ndensity = 7850\narea = 0.00196\n"
        "incident_gauge = 1.0\ntransmitted_gauge = 1.0\n[specimen]\nlength = 0.05\narea = 0.00196\n";
    return kolsky::fuzz::as_file(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "lab.toml");
  }();
  try {
    kolsky::SceneReader reader(description);
    kolsky::BarSignals signals;
    kolsky::ReductionSetup setup;
    kolsky::read_lab_record(reader, signals, setup);
  } catch (const kolsky::InputError&) {
  }
  return 0;
}
