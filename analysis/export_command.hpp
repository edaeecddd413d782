#pragma once
// `kolsky export RUN.h5 [-o DIR]`: the run's snapshots as ParaView files (analysis/vtk_export.hpp).
#include <string>

namespace kolsky {

struct ExportOptions {
  std::string run;
  std::string output_dir;  // default: <run dir>/paraview
};

// Exit status: 0, or 2 for bad input.
int export_command(const ExportOptions& options);

}  // namespace kolsky
