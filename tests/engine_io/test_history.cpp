// CSV history: exact round trip, flushing, killed-run tolerance, resume.
#include "io/files.hpp"
#include "io/history.hpp"

#include "test_support.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <random>

using namespace rptdem::io;
using io_test::scratch_dir;
using io_test::slurp;

namespace {
bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
}  // namespace

TEST_CASE("format_double/parse_double: shortest text that reads back to the same bits") {
  std::mt19937_64 rng(12345);
  int mismatches = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = std::bit_cast<double>(rng());  // every exponent, NaNs included
    double back = 0;
    REQUIRE(parse_double(format_double(v), back));
    if (!same_bits(v, back)) ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(1e6) == "1000000");
  CHECK(format_double(-42) == "-42");
  CHECK(format_double(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(format_double(-std::numeric_limits<double>::infinity()) == "-inf");
  double x = 0;
  CHECK_FALSE(parse_double("1.5x", x));
  CHECK_FALSE(parse_double("", x));
  CHECK_FALSE(parse_double("+-1", x));
  CHECK(parse_double("+2.5", x));
  CHECK(x == 2.5);
}

TEST_CASE("history: round trip with full precision, units in column names") {
  scratch_dir d;
  const std::vector<std::string> cols{"step", "t_dem_s", "axial_stress_Pa", "axial_strain"};
  const std::vector<std::vector<double>> rows{
      {0, 0.0, 0.0, -0.0},
      {1000, 5.1e-5, 1.0e8 / 3.0, 0.1 + 0.2},
      {2000, 1.0 / 7.0, std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()},
      {9007199254740992.0, std::nan(""), std::numeric_limits<double>::infinity(), -1e-300},
  };
  {
    history_writer h(d / "sub" / "history.csv", cols);  // parent directory created
    for (const auto& r : rows) h.row(r);
    CHECK(h.rows_written() == rows.size());
  }
  const auto t = read_history(d / "sub" / "history.csv");
  CHECK(t.columns == cols);
  REQUIRE(t.rows.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) {
      CAPTURE(i);
      CAPTURE(j);
      CHECK(same_bits(t.rows[i][j], rows[i][j]));
    }
  CHECK(t.column("step") == std::vector<double>{0, 1000, 2000, 9007199254740992.0});
  CHECK_THROWS_AS(t.column("nope"), io_error);
  const std::string text = slurp(d / "sub" / "history.csv");
  CHECK(text.rfind("step,t_dem_s,axial_stress_Pa,axial_strain\n0,0,0,-0\n1000,", 0) == 0);
}

TEST_CASE("history: every row is on disk as soon as row() returns") {
  scratch_dir d;
  history_writer h(d / "h.csv", {"a", "b"});
  h.row({1, 2});
  CHECK(read_history(d / "h.csv").rows.size() == 1);  // writer still open: flushed, not closed
  h.row({3, 4});
  CHECK(read_history(d / "h.csv").rows.size() == 2);
}

TEST_CASE("history: a killed run's unfinished last line is dropped, other junk is an error") {
  scratch_dir d;
  io_test::spit(d / "k.csv", "a,b\n1,2\n3,4\n5,");  // killed mid-write
  const auto t = read_history(d / "k.csv");
  CHECK(t.rows.size() == 2);
  io_test::spit(d / "k2.csv", "a,b\n1,2\n3,4");  // complete last row without its newline
  CHECK(read_history(d / "k2.csv").rows.size() == 2);
  io_test::spit(d / "bad.csv", "a,b\n1,2\n3,x\n5,6\n");
  try {
    read_history(d / "bad.csv");
    FAIL("no error");
  } catch (const io_error& e) {
    const std::string w = e.what();
    CHECK(w.find("bad.csv") != std::string::npos);
    CHECK(w.find("line 3") != std::string::npos);
  }
  io_test::spit(d / "short.csv", "a,b\n1\n2,3\n");
  CHECK_THROWS_AS(read_history(d / "short.csv"), io_error);
  io_test::spit(d / "empty.csv", "");
  CHECK_THROWS_AS(read_history(d / "empty.csv"), io_error);
  CHECK_THROWS_AS(read_history(d / "missing.csv"), io_error);
}

TEST_CASE("history: bad columns and rows are refused") {
  scratch_dir d;
  CHECK_THROWS_AS(history_writer(d / "x.csv", {}), std::invalid_argument);
  CHECK_THROWS_AS(history_writer(d / "x.csv", {"a", "a"}), std::invalid_argument);
  CHECK_THROWS_AS(history_writer(d / "x.csv", {"a,b"}), std::invalid_argument);
  CHECK_THROWS_AS(history_writer(d / "x.csv", {""}), std::invalid_argument);
  history_writer h(d / "x.csv", {"a", "b"});
  CHECK_THROWS_AS(h.row({1.0}), std::invalid_argument);
  CHECK_THROWS_AS(h.row({1.0, 2.0, 3.0}), std::invalid_argument);
  CHECK_THROWS_AS(history_writer(d.path, {"a"}), io_error);  // a directory, not a file
}

TEST_CASE("history: resume keeps the rows before the checkpoint and appends") {
  scratch_dir d;
  const std::vector<std::string> cols{"step", "x"};
  {
    history_writer h(d / "h.csv", cols);
    for (int i = 0; i < 5; ++i) h.row({double(i), 10.0 * i});
  }
  {
    // The checkpoint was taken after 3 rows; rows 3 and 4 are re-computed after restart.
    auto h = history_writer::resume(d / "h.csv", cols, 3);
    CHECK(h.rows_written() == 3);
    h.row({3, -30});
    h.row({4, -40});
    CHECK(h.rows_written() == 5);
  }
  const auto t = read_history(d / "h.csv");
  REQUIRE(t.rows.size() == 5);
  CHECK(t.rows[2] == std::vector<double>{2, 20});
  CHECK(t.rows[3] == std::vector<double>{3, -30});
  CHECK(t.rows[4] == std::vector<double>{4, -40});
  CHECK_THROWS_AS(history_writer::resume(d / "h.csv", {"step", "y"}, 1), io_error);
  CHECK_THROWS_AS(history_writer::resume(d / "h.csv", cols, 6), io_error);
  CHECK_THROWS_AS(history_writer::resume(d / "none.csv", cols, 0), io_error);
  CHECK(read_history_columns(d / "h.csv") == cols);
}
