#pragma once
// The report workflow: one self-contained HTML file of a study directory
// (docs/report.md), made by the Python package's module raisc.report from
// the directory's tables and sidecars. `raisc report` and a study's
// `kind: report` stage run it; the C++ side finds the interpreter and the
// package this build made (or installed) and runs the module.
#include <string>

namespace raisc {

/// "" when this build can make reports, else why not (a build without the
/// Python package, or its files missing).
std::string report_unavailable();

/// Runs `python3 -m raisc.report DIR --out OUT` with the package on
/// PYTHONPATH and waits for it: its exit code (0 written; 2 nothing to
/// report, nothing written; 1 the environment failed). Its messages go to
/// this process's stderr. Throws ConfigError when report_unavailable().
int run_report(const std::string& dir, const std::string& out);

}  // namespace raisc
