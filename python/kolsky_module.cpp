// The Python package's compiled part (`kolsky._kolsky`, pybind11): a scene's specimen as numpy arrays,
// a run as `kolsky run` does it with its account and progress handed to Python and Ctrl-C stopping it
// as it stops the program, a sweep, and the DIF table and the codes' curves. python/kolsky/ wraps it;
// reading run files is Python's (h5py), so nothing here copies a run's arrays.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <sstream>
#include <streambuf>

#include "dif_codes.hpp"
#include "dif_table.hpp"
#include "io/input_error.hpp"
#include "run/interrupt.hpp"
#include "run/run.hpp"
#include "run/run_summary.hpp"
#include "run/scene_run.hpp"
#include "run/version.hpp"
#include "specimen/bond_csv.hpp"
#include "sweep_command.hpp"

namespace py = pybind11;
using namespace kolsky;

namespace {

// Lines written to it go to a Python callable, with the GIL held for the call (the run holds it
// released); a progress line ends in '\r' on a terminal and in '\n' elsewhere: both end a line here.
class LineToPython : public std::streambuf {
 public:
  explicit LineToPython(py::object f) : f_(std::move(f)) {}
  ~LineToPython() override { flush(); }
  void flush() {
    if (line_.empty()) return;
    py::gil_scoped_acquire gil;
    if (!f_.is_none()) f_(line_);
    line_.clear();
  }

 protected:
  int overflow(int c) override {
    if (c == '\n' || c == '\r') flush();
    else if (c != EOF) line_ += static_cast<char>(c);
    return c;
  }

 private:
  py::object f_;
  std::string line_;
};

// A scene's specimen as the run would build it, its arrays copied out (they are the specimen's, not
// a run's: a few per sphere and per bond).
template <int D>
py::dict specimen_arrays(const ParsedScene& scene) {
  const SceneRun<D> run(scene);
  const auto& P = run.sim.particles;
  const auto& B = run.sim.bonds;
  const auto n = static_cast<py::ssize_t>(P.size()), m = static_cast<py::ssize_t>(B.size());
  py::array_t<double> position({n, static_cast<py::ssize_t>(3)});
  py::array_t<double> radius(n);
  py::array_t<std::uint8_t> phase(n);
  py::array_t<std::int32_t> clump(n);
  auto pos = position.mutable_unchecked<2>();
  auto rad = radius.mutable_unchecked<1>();
  auto ph = phase.mutable_unchecked<1>();
  auto cl = clump.mutable_unchecked<1>();
  std::vector<py::ssize_t> row(P.size());
  for (std::size_t s = 0; s < P.size(); ++s) row[s] = P.id[s];  // rows in specimen order (particle ids)
  for (std::size_t s = 0; s < P.size(); ++s) {
    const auto k = row[s];
    for (int c = 0; c < 3; ++c) pos(k, c) = c < D ? P.position[s][c] : 0.0;
    rad(k) = P.radius[s];
    ph(k) = P.phase[s];
    cl(k) = P.clump[s];
  }
  py::array_t<std::int32_t> pairs({m, static_cast<py::ssize_t>(2)});
  py::array_t<std::uint8_t> interface(m);
  py::array_t<double> u0(m);
  py::array_t<std::uint8_t> failure(m);
  auto pr = pairs.mutable_unchecked<2>();
  auto it = interface.mutable_unchecked<1>();
  auto uu = u0.mutable_unchecked<1>();
  auto fm = failure.mutable_unchecked<1>();
  // The law's values of each bond (its own, or its interface's), as bonds.csv lists them.
  py::array_t<double> k_n(m), k_s(m), tensile(m), cohesion(m), tan_friction(m);
  auto kn = k_n.mutable_unchecked<1>(), ks = k_s.mutable_unchecked<1>(), ft = tensile.mutable_unchecked<1>(),
       fc = cohesion.mutable_unchecked<1>(), tf = tan_friction.mutable_unchecked<1>();
  for (py::ssize_t b = 0; b < m; ++b) {
    pr(b, 0) = P.id[B.i[b]];
    pr(b, 1) = P.id[B.j[b]];
    it(b) = B.interface_type[b];
    uu(b) = B.as_built_overlap_m.empty() ? B.initial_overlap_m[b] : B.as_built_overlap_m[b];
    fm(b) = static_cast<std::uint8_t>(B.failure[b]);
    const auto v = interface_bond_values(B.has_own_params() ? B.own_params[b] : run.sim.interfaces[B.interface_type[b]],
                                         P.radius[B.i[b]], P.radius[B.j[b]]);
    kn(b) = v.k_n_N_per_m;
    ks(b) = v.k_s_N_per_m;
    ft(b) = v.tensile_strength_N;
    fc(b) = v.cohesion_N;
    tf(b) = v.tan_friction;
  }
  std::vector<std::string> phases, interfaces;
  for (const auto& p : run.sim.interfaces.phases()) phases.push_back(p.name);
  for (const auto& i : run.sim.interfaces.interfaces()) interfaces.push_back(i.name);
  py::dict d;
  d["dimension"] = D;
  d["position"] = position;
  d["radius"] = radius;
  d["phase"] = phase;
  d["clump"] = clump;
  d["bond_pairs"] = pairs;
  d["bond_interface"] = interface;
  d["bond_initial_overlap"] = u0;
  d["bond_failure_mode"] = failure;
  d["bond_k_n"] = k_n;
  d["bond_k_s"] = k_s;
  d["bond_tensile_strength"] = tensile;
  d["bond_cohesion"] = cohesion;
  d["bond_tan_friction"] = tan_friction;
  d["phase_names"] = phases;
  d["interface_names"] = interfaces;
  d["report"] = run.specimen.text(run.sim.interfaces);
  return d;
}

py::dict specimen(const std::string& scene_path, const std::vector<std::string>& overrides) {
  const auto scene = parse_scene(scene_path, overrides);
  return scene.engine.dimension == 2 ? specimen_arrays<2>(scene) : specimen_arrays<3>(scene);
}

// `kolsky run`: the account (what the program prints on stdout) goes to `on_account` line by line,
// the header and progress (stderr) to `on_progress`; Ctrl-C and SIGTERM stop the run between steps
// with a checkpoint, as they stop the program, and the previous handlers come back after it.
// The program's handlers for SIGINT and SIGTERM while a run or sweep works, Python's again after it.
class InterruptHandlers {
 public:
  InterruptHandlers() {
    interrupt_signal().store(0);
    sigaction(SIGINT, nullptr, &old_int_);
    sigaction(SIGTERM, nullptr, &old_term_);
    install_interrupt_handlers();
  }
  ~InterruptHandlers() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// Returns the exit status and the signal that stopped the run (0: none).
std::pair<int, int> run(const RunRequest& q, py::object on_account, py::object on_progress) {
  int status;
  {
    LineToPython account(std::move(on_account)), progress(std::move(on_progress));
    std::ostream out(&account), err(&progress);
    const InterruptHandlers handlers;
    py::gil_scoped_release free;
    status = run_scene(q, out, err);
  }
  return {status, interrupt_signal().load()};
}

std::pair<int, int> sweep(const std::string& path, int parallel_runs, int threads_per_run, const std::string& program) {
  SweepOptions o;
  o.sweep_path = path;
  o.parallel_runs = parallel_runs;
  o.threads_per_run = threads_per_run;
  o.program = program;
  int status;
  {
    const InterruptHandlers handlers;
    py::gil_scoped_release free;
    status = sweep_command(o);
  }
  return {status, interrupt_signal().load()};
}

// The DIF table of run files against a reference (default: the slowest quasi-static one), as columns.
py::dict dif(const std::vector<std::string>& run_files, const std::string& reference, double f_cm_Pa) {
  std::vector<RunSummary> runs;
  for (const auto& f : run_files) runs.push_back(read_run_summary(f));
  const RunSummary* ref = nullptr;
  RunSummary named;
  if (!reference.empty()) {
    named = read_run_summary(reference);
    ref = &named;
  } else {
    ref = default_reference(runs);
    if (!ref) throw InputError("no run can be the reference (a completed run of a loading that runs quasi-statically)");
  }
  DifOptions o;
  o.f_cm_Pa = f_cm_Pa;
  const auto t = make_dif_table(runs, *ref, o);
  std::vector<std::string> path, label;
  std::vector<double> rate, strength, value, mc1990, mc2010;
  std::vector<bool> extrapolated, apparent;
  std::vector<std::string> apparent_reason;
  for (const auto& r : t.rows) {
    apparent.push_back(r.run.apparent);
    apparent_reason.push_back(r.run.apparent_reason);
    path.push_back(r.run.path);
    label.push_back(r.run.label);
    rate.push_back(r.run.rate());
    strength.push_back(r.run.strength());
    value.push_back(r.dif);
    mc1990.push_back(r.mc1990);
    mc2010.push_back(r.mc2010);
    extrapolated.push_back(r.extrapolated);
  }
  py::dict d;
  d["run"] = path;
  d["label"] = label;
  d["rate_per_s"] = rate;
  d["strength_Pa"] = strength;
  d["dif"] = value;
  d["mc1990"] = mc1990;
  d["mc2010"] = mc2010;
  d["extrapolated"] = extrapolated;
  d["apparent"] = apparent;
  d["apparent_reason"] = apparent_reason;
  d["reference"] = t.reference.path;
  d["kind"] = t.kind() == LoadKind::tension ? "tension" : "compression";
  d["left_out"] = t.left_out;
  return d;
}

double code(const std::string& name, const std::string& kind, double rate_per_s, double f_cm_Pa) {
  const DifCode c = name == "mc1990" ? DifCode::mc1990 : name == "mc2010" ? DifCode::mc2010 : name == "malvar_ross" ? DifCode::malvar_ross
                    : throw InputError("code \"" + name + "\": expected mc1990, mc2010 or malvar_ross");
  const LoadKind k = kind == "compression" ? LoadKind::compression : kind == "tension" ? LoadKind::tension
                     : throw InputError("kind \"" + kind + "\": expected compression or tension");
  return code_dif(c, k, rate_per_s, f_cm_Pa);
}

}  // namespace

PYBIND11_MODULE(_kolsky, m) {
  m.doc() = "Kolsky's engine for Python: specimens, runs, sweeps, DIF (see the kolsky package)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.def("specimen", &specimen, py::arg("scene"), py::arg("overrides") = std::vector<std::string>{});
  m.def(
      "run",
      [](const std::string& scene, const std::string& output_dir, const std::vector<std::string>& overrides, int threads,
         bool resume, bool quiet, py::object on_account, py::object on_progress) {
        RunRequest q;
        q.scene_path = scene;
        q.output_dir = output_dir;
        q.overrides = overrides;
        q.threads = threads;
        q.resume = resume;
        q.quiet = quiet;
        return run(q, std::move(on_account), std::move(on_progress));
      },
      py::arg("scene"), py::arg("output_dir"), py::arg("overrides"), py::arg("threads"), py::arg("resume"), py::arg("quiet"),
      py::arg("on_account"), py::arg("on_progress"));
  m.def("sweep", &sweep, py::arg("path"), py::arg("parallel_runs"), py::arg("threads_per_run"), py::arg("program"));
  m.def("dif", &dif, py::arg("runs"), py::arg("reference"), py::arg("f_cm_Pa"));
  m.def("code_dif", &code, py::arg("code"), py::arg("kind"), py::arg("rate_per_s"), py::arg("f_cm_Pa"));
  m.attr("version") = kVersion;
  m.attr("build_program") = KOLSKY_BUILD_PROGRAM;  // the build tree's kolsky, for sweeps run from it
}
