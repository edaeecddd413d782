#include "sweep_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>


#include "case_pool.hpp"
#include "io/csv_field.hpp"
#include "dif_table.hpp"
#include "size_effect_table.hpp"
#include "run/interrupt.hpp"
#include "report_command.hpp"
#include "io/run_file.hpp"
#include "io/run_file_reader.hpp"
#include "run/run_summary.hpp"
#include "run/scene_run.hpp"
#include "sweep_plan.hpp"
#include "io/figure_python.hpp"
#include "parallel/mpi_ranks.hpp"

namespace kolsky {

namespace {

namespace fs = std::filesystem;

// The sweep's tables: one row per case with its summary and, per group, its DIF against the group's
// default reference (dif_table.hpp: the slowest completed run that can be quasi-static).
int write_tables(const SweepPlan& plan) {
  struct Row {
    const SweepCase* c = nullptr;
    std::string status = "not run";
    std::optional<RunSummary> s;
    std::optional<DifRow> dif;
    std::string reference;
  };
  std::vector<Row> rows;
  for (const auto& c : plan.cases) {
    Row r;
    r.c = &c;
    const std::string h5 = plan.output_dir + "/cases/" + c.name + "/run.h5";
    if (fs::exists(h5)) {
      try {
        r.s = read_run_summary(h5);
        r.status = r.s->status;
      } catch (const InputError& e) {
        r.status = std::string("unreadable: ") + e.what();
      }
    }
    rows.push_back(r);
  }
  const auto f_cm = parse_quantity(plan.f_cm, Unit::pressure);
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < rows.size(); ++k) groups[rows[k].c->group].push_back(k);
  std::vector<std::string> size_effect_lines;
  int dif_tables = 0;
  for (const auto& [g, members] : groups) {
    std::vector<RunSummary> runs;
    for (auto k : members)
      if (rows[k].s) runs.push_back(*rows[k].s);
    // A group of notched specimens of several sizes: Bazant's law over them.
    if (const auto se = make_size_effect_table(runs)) {
      const std::string path = plan.output_dir + "/size-effect" + (g.empty() ? "" : "-" + g) + ".csv";
      write_size_effect_csv(*se, path);
      size_effect_lines.push_back("size effect" + (g.empty() ? std::string() : " of group " + g) + " (" + path +
                                  "): " + size_effect_summary(*se));
    }
    if (const auto why = several_sizes(runs)) {  // a size series: its table is the size effect's
      size_effect_lines.push_back("no DIF" + (g.empty() ? std::string() : " for group " + g) + ": " + *why +
                                  ", and a DIF compares rates at one size");
      continue;
    }
    const RunSummary* ref = default_reference(runs);
    if (!ref) continue;
    DifOptions o;
    o.f_cm_Pa = f_cm.value_or(45e6);
    const auto table = make_dif_table(runs, *ref, o);
    const std::string stem = plan.output_dir + "/dif" + (g.empty() ? "" : "-" + g);
    write_dif_csv(table, stem + ".csv");
    ++dif_tables;
    write_dif_h5(table, stem + ".h5");
    for (auto k : members)
      for (const auto& d : table.rows)
        if (rows[k].s && d.run.path == rows[k].s->path) {
          rows[k].dif = d;
          rows[k].reference = ref->path;
        }
  }
  // CSV and HDF5 of the case table.
  std::ofstream csv(plan.output_dir + "/sweep.csv");
  csv << "case,group,scene,overrides,status,test,rate_per_s,strength_MPa,size_mm,dif,mc1990,mc2010,apparent,"
         "indicators,wall_seconds,reference\n";
  csv.precision(6);
  const auto q = csv_field;
  RunFile h5;
  h5.create_tables(plan.output_dir + "/sweep.h5", "sweep");
  h5.set_text_attribute("/meta", "sweep_file", plan.path);
  std::vector<std::string> names, statuses, groups_col, overrides_col, tests;
  std::vector<double> rate, strength, size, dif, mc90, mc10, apparent, wall;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int unfinished = 0;
  for (const auto& r : rows) {
    const std::string ov = join_overrides(r.c->overrides);
    const bool has = r.s.has_value();
    unfinished += !(has && r.s->completed());
    csv << q(r.c->name) << "," << q(r.c->group) << "," << q(r.c->scene) << "," << q(ov) << "," << q(r.status) << ","
        << (has ? r.s->test : "") << ",";
    if (has) csv << r.s->rate() << "," << r.s->strength() / 1e6;
    else csv << ",";
    csv << ",";
    if (has && r.s->size_m) csv << *r.s->size_m * 1e3;
    csv << ",";
    if (r.dif) csv << r.dif->dif << "," << r.dif->mc1990 << "," << r.dif->mc2010;
    else csv << ",,";
    csv << "," << (has ? std::to_string(r.s->apparent) : "") << "," << q(has ? r.s->indicators : "") << ","
        << (has ? r.s->wall_seconds : 0.0) << "," << q(r.reference) << "\n";
    names.push_back(r.c->name);
    statuses.push_back(r.status);
    groups_col.push_back(r.c->group);
    overrides_col.push_back(ov);
    tests.push_back(has ? r.s->test : "");
    rate.push_back(has ? r.s->rate() : nan);
    strength.push_back(has ? r.s->strength() : nan);
    size.push_back(has && r.s->size_m ? *r.s->size_m : nan);
    dif.push_back(r.dif ? r.dif->dif : nan);
    mc90.push_back(r.dif ? r.dif->mc1990 : nan);
    mc10.push_back(r.dif ? r.dif->mc2010 : nan);
    apparent.push_back(has ? (r.s->apparent ? 1.0 : 0.0) : nan);
    wall.push_back(has ? r.s->wall_seconds : nan);
  }
  h5.write_strings("/cases/name", names);
  h5.write_strings("/cases/status", statuses);
  h5.write_strings("/cases/group", groups_col);
  h5.write_strings("/cases/overrides", overrides_col);
  h5.write_strings("/cases/test", tests);
  h5.write_doubles("/cases/rate", rate, 1, "1/s");
  h5.write_doubles("/cases/strength", strength, 1, "Pa");
  h5.write_doubles("/cases/size", size, 1, "m");
  h5.write_doubles("/cases/dif", dif, 1, "");
  h5.write_doubles("/cases/mc1990", mc90, 1, "");
  h5.write_doubles("/cases/mc2010", mc10, 1, "");
  h5.write_doubles("/cases/apparent", apparent, 1, "");
  h5.write_doubles("/cases/wall_seconds", wall, 1, "s");
  h5.close();
  if (!csv) throw std::runtime_error("cannot write " + plan.output_dir + "/sweep.csv");
  // The console table.
  std::printf("%-40s %-10s %10s %9s %7s  %s\n", "case", "status", "rate[1/s]", "f[MPa]", "DIF", "indicators");
  for (const auto& r : rows) {
    if (r.s)
      std::printf("%-40s %-10s %10.4g %9.4g %7s  %s\n", r.c->name.c_str(), r.s->completed() ? "completed" : "STOPPED",
                  r.s->rate(), r.s->strength() / 1e6, r.dif ? std::to_string(r.dif->dif).substr(0, 6).c_str() : "-",
                  r.s->indicators.c_str());
    else
      std::printf("%-40s %-10s\n", r.c->name.c_str(), r.status.c_str());
  }
  std::printf("tables: %s/sweep.csv, %s/sweep.h5", plan.output_dir.c_str(), plan.output_dir.c_str());
  if (dif_tables > 0) std::printf(" and the DIF table%s %s/dif*.csv", dif_tables > 1 ? "s" : "", plan.output_dir.c_str());
  std::printf("\n");
  for (const auto& line : size_effect_lines) std::printf("%s\n", line.c_str());
  return unfinished;
}

// Every group's DIF in one figure (sweep_groups_figure.py), from the groups' own reports.
void draw_groups_figure(const std::string& report_dir, const std::map<std::string, std::vector<std::string>>& by_group) {
  const std::string python = find_figure_python();
  if (python.empty()) return;  // the reports said why already
  std::string cmd = python + " '" + std::string(KOLSKY_GROUPS_SCRIPT) + "' '" + report_dir + "'";
  for (const auto& [group, files] : by_group) cmd += " '" + group + "'";
  if (std::system(cmd.c_str()) != 0) std::cout << "the groups' DIF figure was not drawn (" << cmd << ")\n";
}

}  // namespace

int sweep_command(const SweepOptions& o) {
  LaunchedRanks ranks;
  try {
    SweepPlan plan = read_sweep_plan(o.sweep_path);
    if (o.parallel_runs > 0) plan.parallel_runs = o.parallel_runs;
    if (o.threads_per_run > 0) plan.threads_per_run = o.threads_per_run;
    if (!parse_quantity(plan.f_cm, Unit::pressure))
      throw InputError(o.sweep_path + ": sweep.f_cm: expected a pressure such as \"45 MPa\", found \"" + plan.f_cm + "\"");
    // Every case's scene and overrides are checked before anything runs.
    for (const auto& c : plan.cases) {
      try {
        parse_scene(c.scene, c.overrides);
      } catch (const InputError& e) {
        throw InputError(o.sweep_path + ": case " + c.name + ": " + e.what());
      }
    }
    ranks = start_dealt_ranks();
    install_interrupt_handlers();
    fs::create_directories(plan.output_dir);
    std::vector<const SweepCase*> mine;
    for (std::size_t k = 0; k < plan.cases.size(); ++k)
      if (static_cast<int>(k % static_cast<std::size_t>(ranks.size)) == ranks.rank) mine.push_back(&plan.cases[k]);
    if (ranks.rank == 0)
      std::cout << "sweep " << o.sweep_path << ": " << plan.cases.size() << " cases, " << ranks.size << " rank(s) x "
                << plan.parallel_runs << " run(s) at once x " << plan.threads_per_run << " thread(s); output "
                << plan.output_dir << "\n"
                << std::flush;
    PoolOptions pool;
    pool.cases_dir = plan.output_dir + "/cases";
    pool.parallel = plan.parallel_runs;
    pool.threads_per_run = plan.threads_per_run;
    pool.program = o.program;
    pool.tag = "[rank " + std::to_string(ranks.rank) + "] ";
    run_case_pool(mine, pool);
    wait_for_all(ranks);
    int unfinished = 0;
    if (ranks.rank == 0) {
      unfinished = write_tables(plan);
      if (plan.report) {
        // One report per group (each with its own DIF reference), or one for all cases.
        std::map<std::string, std::vector<std::string>> by_group;
        for (const auto& c : plan.cases)
          if (fs::exists(plan.output_dir + "/cases/" + c.name + "/run.h5"))
            by_group[c.group].push_back(plan.output_dir + "/cases/" + c.name + "/run.h5");
        for (const auto& [group, files] : by_group) {
          ReportOptions ro;
          ro.inputs = files;
          ro.output_dir = plan.output_dir + "/report" + (group.empty() ? "" : "/" + group);
          ro.f_cm = plan.f_cm;
          std::cout << "report" << (group.empty() ? " of all cases" : " of group " + group)
                    << " (DIF against its slowest completed quasi-static run): " << ro.output_dir << "\n"
                    << std::flush;
          if (report_command(ro) != 0) std::cout << "the report was not completed (see above); the tables are written\n";
        }
        if (by_group.size() > 1) draw_groups_figure(plan.output_dir + "/report", by_group);
      }
    }
    finish_dealt_ranks(ranks);
    return interrupt_signal().load() || unfinished > 0 ? 3 : 0;
  } catch (const InputError& e) {
    std::cerr << "kolsky: " << e.what() << "\n";
    finish_dealt_ranks(ranks);
    return 2;
  }
}

}  // namespace kolsky
