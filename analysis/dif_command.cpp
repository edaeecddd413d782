#include "dif_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "dif_table.hpp"
#include "io/scene_reader.hpp"

namespace kolsky {

std::vector<std::string> find_run_files(const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(in, ec))
        if (e.is_regular_file() && e.path().filename() == "run.h5") files.push_back(e.path().string());
    } else if (fs::is_regular_file(in, ec)) {
      files.push_back(in);
    } else {
      throw InputError(in + ": no such run file or directory");
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

int dif_command(const DifCommandOptions& o) {
  try {
    const auto f_cm = parse_quantity(o.f_cm, Unit::pressure);
    if (!f_cm || *f_cm <= 0.0) throw InputError("--f-cm: expected a positive pressure such as \"45 MPa\", found \"" + o.f_cm + "\"");
    if (o.normalisation != "raw" && o.normalisation != "reference")
      throw InputError("--normalise: expected raw or reference, found \"" + o.normalisation + "\"");
    if (!(o.band > 0.0)) throw InputError("--band: expected a positive fraction such as 0.25");
    const auto files = find_run_files(o.inputs);
    if (files.empty()) throw InputError("no run.h5 found in the inputs");
    std::vector<RunSummary> runs;
    for (const auto& p : files) {
      auto s = read_run_summary(p);
      if (!s.completed()) std::cerr << "kolsky dif: " << p << " did not complete (" << s.status << "): kept, flagged\n";
      runs.push_back(std::move(s));
    }
    RunSummary ref;
    if (!o.reference.empty()) {
      ref = read_run_summary(o.reference);
    } else {
      const RunSummary* slowest = default_reference(runs);
      if (!slowest)
        throw InputError("no completed run of a loading that can run quasi-statically (at a prescribed rate) to take as "
                         "the reference: name one with --reference");
      ref = *slowest;
      std::cout << "reference (the slowest completed " << ref.title << " run): " << ref.path << "\n";
    }
    DifOptions opt;
    opt.f_cm_Pa = *f_cm;
    opt.normalisation = o.normalisation == "raw" ? DifNormalisation::raw : DifNormalisation::reference;
    opt.band = o.band;
    const auto table = make_dif_table(runs, ref, opt);
    std::cout << format_dif_table(table);
    write_dif_csv(table, o.output + ".csv");
    write_dif_h5(table, o.output + ".h5");
    std::cout << "written: " << o.output << ".csv and " << o.output << ".h5\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace kolsky
