// The one CSV dialect raisc writes and reads: RFC 4180 quoting, seeds as
// hex text, undefined numbers empty, column names without dots.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/io/csv_reader.hpp"
#include "core/io/csv_row.hpp"
#include "core/stats/sample_summary.hpp"

using namespace raisc;

TEST_CASE("a field with a comma or a quote is quoted and reads back whole", "[csv]") {
  const std::vector<std::string> fields = {"plain", "a,b", "say \"hi\"", "line\nbreak", ""};
  CsvRow row;
  for (const auto& f : fields) row << f;
  const std::string line = row.str();
  CHECK(line == "plain,\"a,b\",\"say \"\"hi\"\"\",line break,");
  const auto back = split_csv_line(line);
  REQUIRE(back.size() == fields.size());
  CHECK(back[1] == "a,b");
  CHECK(back[2] == "say \"hi\"");
  CHECK(back[3] == "line break");
  CHECK(back[4].empty());
}

TEST_CASE("seeds are hex text that keeps all 64 bits, undefined numbers are empty", "[csv]") {
  CHECK(seed_text(0) == "0x0000000000000000");
  CHECK(seed_text(18446744073709551615ull) == "0xffffffffffffffff");
  CHECK(std::stoull(seed_text(12334289100455444304ull), nullptr, 16) == 12334289100455444304ull);
  CsvRow row;
  row << 1.5 << std::numeric_limits<double>::quiet_NaN() << 2;
  CHECK(row.str() == "1.5,,2");
  CHECK(csv_number(std::numeric_limits<double>::infinity(), 6).empty());
  CHECK(column_name("sensors.stroke.noise") == "sensors_stroke_noise");
}

TEST_CASE("a summary of fewer than two samples has no spread and no interval", "[stats]") {
  const auto one = summarize({0.5});
  CHECK(one.mean == 0.5);
  CHECK(std::isnan(one.ci95_half));
  CHECK(std::isnan(summarize({}).mean));
  // Boost.Math's quantile against the textbook values.
  CHECK(student_t975(1) == Approx(12.7062).epsilon(1e-5));
  CHECK(student_t975(4) == Approx(2.7764).epsilon(1e-4));
  CHECK(student_t975(1000) == Approx(1.96234).epsilon(1e-5));
}
