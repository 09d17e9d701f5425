// raisc run / raisc check: YAML studies (docs/studies.md).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

#include "core/config/work_limits.hpp"
#include "core/io/atomic_file.hpp"
#include "core/parallel/ranks.hpp"
#include "studies/cli/commands.hpp"
#include "studies/cli/progress_line.hpp"
#include "studies/runner/study_runner.hpp"

namespace raisc::cli {

namespace {

/// Ctrl-C during raisc run: the journal already holds every finished case
/// (each is flushed as it ends); say so and how to go on, then stop.
char interrupt_message[1024] = "raisc run: interrupted\n";

extern "C" void on_interrupt(int) {
  const ssize_t n = ::write(2, interrupt_message, std::strlen(interrupt_message));
  (void)n;
  std::_Exit(130);
}

}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  struct Options {
    std::string study, out, profile, timings;
    int threads = 0;
    bool resume = false;
    bool force = false;
    std::vector<std::string> only;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a YAML study: stages in dependency order, sweeps, cached stages skipped, finished cases\n"
      "journaled so that --resume continues an interrupted run with identical tables. Exit code 3\n"
      "when any case failed (its row says why).");
  cmd->add_option("study", opt->study, "study YAML file")->required();
  cmd->add_option("--out", opt->out, "output directory (default results/STUDY_NAME)");
  cmd->add_option("--threads", opt->threads, "OpenMP threads (default all cores)")->check(CLI::Range(0, kMaxThreads));
  cmd->add_flag("--resume", opt->resume, "skip the cases an interrupted run already finished");
  cmd->add_option("--profile", opt->profile, "named profile of the study, e.g. quick (default: the full study)");
  cmd->add_flag("--force", opt->force, "recompute every stage that runs, even when its outputs are up to date");
  cmd->add_option("--timings", opt->timings,
                  "write each stage's wall time and every distributed task's time (rank, seconds) to this "
                  "CSV, for scripts/scaling/predict_scaling.py (docs/scaling.md)");
  cmd->add_option("--only", opt->only, "run these stages (comma-separated or repeated) and the stages they need")
      ->delimiter(',');
  cmd->callback([opt, &exit_code] {
    const StudySpec s = load_study(opt->study, opt->profile);
    // Refused before the run, not after it (exit 2, nothing written).
    if (!opt->timings.empty() && std::filesystem::is_directory(opt->timings))
      throw ConfigError("--timings " + opt->timings + ": is a directory, expected a file to write");
    const Ranks& world = Ranks::world();
    if (world.root()) {
      const std::string dir = opt->out.empty() ? "results/" + s.name : opt->out;
      std::string again = "raisc run " + opt->study + (opt->out.empty() ? "" : " --out " + opt->out) +
                          (opt->profile.empty() ? "" : " --profile " + opt->profile) + " --resume";
      const std::string m = "\nraisc run: interrupted; the cases finished so far are kept in " + dir +
                            "/.journal; continue with\n  " + again + "\n";
      std::snprintf(interrupt_message, sizeof interrupt_message, "%s", m.c_str());
      std::signal(SIGINT, on_interrupt);
      std::signal(SIGTERM, on_interrupt);
    }
    ProgressLine progress;
    auto t0 = std::chrono::steady_clock::now();  // the current stage's start
    std::string current;
    StudyRunOptions ro;
    ro.out_dir = opt->out;
    ro.threads = opt->threads;
    ro.resume = opt->resume;
    ro.force = opt->force;
    ro.ranks = &world;
    if (!opt->only.empty()) ro.only = stages_with_needs(s, opt->only);
    if (world.root()) ro.progress = [&](const std::string& stage, std::size_t done, std::size_t total) {
      if (stage != current) {
        current = stage;
        t0 = std::chrono::steady_clock::now();
      }
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::ostringstream os;
      os << "[" << s.name << "/" << stage << "] " << done << "/" << total << " cases  elapsed " << format_seconds(el);
      if (done > 0 && done < total) os << "  remaining " << format_seconds(el * (total - done) / done);
      progress.show(os.str());
    };
    const StudyOutcome r = run_study(s, ro);
    progress.finish();
    if (r.any_failed) exit_code = kExitRunFailed;
    if (!world.root()) return;
    if (!opt->timings.empty()) {
      std::ostringstream t;
      // record "stage": the stage's wall time (batch, task, rank empty);
      // "batch": one batch's wall time (task, rank empty); "task": one task
      // of a batch, where it ran.
      t << "stage,kind,record,batch,task,rank,seconds\n" << std::setprecision(9);
      for (const auto& st : r.stages) {
        if (st.cached || st.skipped) continue;
        t << st.name << ',' << st.kind << ",stage,,,," << st.wall_s << '\n';
        for (std::size_t b = 0; b < st.load.batch_wall_s.size(); ++b)
          t << st.name << ',' << st.kind << ",batch," << b << ",,," << st.load.batch_wall_s[b] << '\n';
        for (const auto& x : st.load.tasks)
          t << st.name << ',' << st.kind << ",task," << x.batch << ',' << x.task << ',' << x.rank << ',' << x.seconds << '\n';
      }
      write_file_atomically(opt->timings, [&](std::ostream& o) { o << t.str(); });
    }
    for (const auto& st : r.stages) {
      std::cerr << "raisc run: stage " << st.name << " [" << st.kind << "] ";
      if (st.skipped) std::cerr << "not asked for (--only), not run";
      else if (st.cached) std::cerr << "unchanged, not recomputed";
      else
        std::cerr << st.cases << " cases" << (st.resumed ? " (" + std::to_string(st.resumed) + " from the journal)" : "")
                  << ", " << st.failed << " failed";
      for (const auto& f : st.files) std::cerr << "\n  " << f;
      std::cerr << "\n";
    }
  });
}

void add_check(CLI::App& app, int& /*exit_code*/) {
  auto study = std::make_shared<std::string>();
  auto profile = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a YAML study without running it and print the plan (stages, cases, simulations).");
  cmd->add_option("study", *study, "study YAML file")->required();
  cmd->add_option("--profile", *profile, "named profile");
  cmd->callback([study, profile] { std::cout << describe_study_plan(load_study(*study, *profile)); });
}

}  // namespace raisc::cli
