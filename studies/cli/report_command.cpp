// raisc report: one self-contained HTML file of a study directory
// (studies/workflow/report_workflow.hpp, docs/report.md).
#include <memory>
#include <string>

#include "studies/cli/commands.hpp"
#include "studies/workflow/report_workflow.hpp"

namespace raisc::cli {

void add_report(CLI::App& app, int& exit_code) {
  struct Options {
    std::string dir, out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write one self-contained HTML report of a study's output directory (no network, no external file):\n"
      "the plan and timings, every figure as SVG, every table sortable and filterable with units, broken\n"
      "constraints and failed runs marked, the paper's numbers beside ours, each stage's provenance.\n"
      "Built from the tables and sidecars alone. Exit code 2 when the directory holds no study.");
  cmd->add_option("dir", opt->dir, "the study's output directory (raisc run STUDY --out DIR)")->required();
  cmd->add_option("--out", opt->out, "the HTML file (default DIR/report.html)");
  cmd->callback([opt, &exit_code] { exit_code = run_report(opt->dir, opt->out); });
}

}  // namespace raisc::cli
