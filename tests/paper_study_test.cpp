// The paper study's quick profile runs end to end and writes every table
// and figure with the columns the paper's tables need.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

TEST_CASE("studies/paper.yaml --profile quick writes every table and figure", "[paper]") {
  const std::string out = (raisc::test::scratch("paper_quick") / "out").string();
  fs::remove_all(out);
  const std::string cmd = std::string(RAISC_BINARY) + " run " + RAISC_SOURCE_DIR + "/studies/paper.yaml --profile quick --out " +
                          out + " > " + out + ".log 2>&1";
  const int st = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 0);
  auto head = [&](const std::string& f) {
    std::ifstream in(out + "/" + f);
    std::string line;
    std::getline(in, line);
    return line;
  };
  CHECK(head("table2.csv") == "road,parameter,range_lo,range_hi,ours,paper");
  CHECK_THAT(head("table4.csv"),
             Catch::StartsWith("controller,road,replicates,rms_body_acc_m_s2,rms_body_acc_m_s2_ci95,decrease_pct") &&
                 Catch::Contains("max_abs_stroke_m,max_abs_force_N,max_tire_load_ratio,constraints_ok,"
                                 "paper_rms_body_acc_m_s2,paper_decrease_pct"));
  CHECK(head("classifier.csv") == "dataset,method,f_score,macro_f1,paper_f_score,note");
  CHECK_THAT(head("table5.csv"), Catch::Contains("decrease_pct_ci95") && Catch::Contains("paper_decrease_pct"));
  for (const char* f : {"classifier.csv", "fig6a_insensitive_index.csv", "fig6b_roc.csv", "fig9a_interval.csv",
                        "fig9b_features.csv", "fig10_psd.csv", "fig7_8_traces.csv", "table4.csv.json"})
    CHECK_FALSE(head(f).empty());
  // Table 4 has the six designs on A, B, C and All.
  std::ifstream t4(out + "/table4.csv");
  std::stringstream ss;
  ss << t4.rdbuf();
  for (const char* row : {"\npassive,All,", "\nann,A,", "\nihosm,B,", "\nraisc,C,", "\nskyhook,All,", "\nlqr,A,",
                          "\nraisc_iso_psd,All,"})
    CHECK_THAT(ss.str(), Catch::Contains(row));
}
