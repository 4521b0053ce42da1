// Reading history CSVs: column lookup, NaN rows, malformed rows, clear errors.
#include "creep_signature/history.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace rptdem::tools;

namespace {

table parse(const std::string& text) {
  std::istringstream in(text);
  return read_csv(in, "test.csv");
}

column_names names() {
  column_names c;
  c.time = "t_s";
  c.strain = "eps";
  c.stage = "stage";
  return c;
}

std::string error_of(const table& t, const column_names& c) {
  try {
    make_history(t, c);
  } catch (const input_error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("csv: header names trimmed and unquoted, comments and blank lines skipped") {
  const auto t = parse("# a comment\n\n \"t_s\" , eps,stage\n0,0,0\n# mid comment\n1,1e-3,0\n");
  REQUIRE(t.names.size() == 3);
  CHECK(t.names[0] == "t_s");
  CHECK(t.names[1] == "eps");
  CHECK(t.rows == 2);
  CHECK(t.columns[1][1] == doctest::Approx(1e-3));
}

TEST_CASE("csv: NaN, empty and unparsable fields drop the row, and are counted") {
  const auto t = parse("t_s,eps,stage\n0,0,0\n1,nan,0\n2,,0\n3,abc,0\nnan,1,0\n5,5e-3,\n6,6e-3,1\n");
  const auto h = make_history(t, names());
  CHECK(h.rows_read == 7);
  CHECK(h.rows_dropped == 5);
  REQUIRE(h.time.size() == 2);
  CHECK(h.time[1] == 6.0);
  CHECK(h.stage[1] == 1);
}

TEST_CASE("csv: infinite strain is kept (it marks divergence), short rows are counted") {
  const auto t = parse("t_s,eps,stage\n0,0,0\n1,inf,0\n2,1\n");
  const auto h = make_history(t, names());
  CHECK(h.malformed_rows == 1);
  CHECK(h.rows_dropped == 1);  // the short row has no stage
  REQUIRE(h.strain.size() == 2);
  CHECK(std::isinf(h.strain[1]));
}

TEST_CASE("csv: a missing column is an error naming it, its option and the columns there") {
  const auto t = parse("t_s,eps,stage\n0,0,0\n");
  auto c = names();
  c.strain = "axial_strain";
  const auto msg = error_of(t, c);
  CHECK(msg.find("'axial_strain'") != std::string::npos);
  CHECK(msg.find("--strain") != std::string::npos);
  CHECK(msg.find("'eps'") != std::string::npos);
  c = names();
  c.cracks = "n_cracks";
  CHECK(error_of(t, c).find("'n_cracks'") != std::string::npos);
  c = names();
  c.stage = "step";
  CHECK(error_of(t, c).find("--stage") != std::string::npos);
}

TEST_CASE("csv: a non-integer stage id and an all-NaN history are errors") {
  CHECK(error_of(parse("t_s,eps,stage\n0,0,0.5\n"), names()).find("non-integer") !=
        std::string::npos);
  CHECK(error_of(parse("t_s,eps,stage\n0,nan,0\n"), names()).find("no usable row") !=
        std::string::npos);
  CHECK_THROWS_AS(parse(""), input_error);
  CHECK_THROWS_AS(read_csv_file("this/file/does/not/exist.csv"), input_error);
}

TEST_CASE("csv: a stage id beyond 1e15 and a directory are errors that say so") {
  const auto msg = error_of(parse("t_s,eps,stage\n0,0,1e30\n"), names());
  CHECK(msg.find("1e+30") != std::string::npos);
  CHECK(msg.find("must lie in") != std::string::npos);
  CHECK(make_history(parse("t_s,eps,stage\n0,0,-1000000000000000\n"), names()).stage[0] ==
        -1000000000000000L);
  try {
    read_csv_file(".");
    FAIL("no throw");
  } catch (const input_error& e) {
    CHECK(std::string(e.what()).find("is a directory") != std::string::npos);
  }
}

TEST_CASE("csv: no stage column means one stage 0; flags accept true/false") {
  auto c = names();
  c.stage.clear();
  c.failure_flag = "failed";
  const auto h = make_history(parse("t_s,eps,failed\n0,0,false\n1,1,true\n2,2,1\n"), c);
  REQUIRE(h.stage.size() == 3);
  CHECK(h.stage[2] == 0);
  CHECK(h.failure_flag[0] == 0.0);
  CHECK(h.failure_flag[1] == 1.0);
}
