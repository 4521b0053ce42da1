// The verdict as a table (one line per stage and signature, with its figure) and the tally
// of several runs' verdicts.
#include "creep_signature/report.hpp"
#include "creep_signature/table.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <string>

using namespace rptdem::tools;

namespace {

// Two analysed stages: a hold whose primary is met, a failed stage with a dynamic collapse.
analysis_result two_stages() {
  analysis_result a;
  stage_result hold;
  hold.id = 0;
  hold.analysed = true;
  hold.primary = {true, true, 14, 1e-5, 1.2e-6, 8.5, false, -0.99, 0.68, 0.97};
  stage_result last;
  last.id = 1;
  last.analysed = true;
  last.failure = {true, failure_cause::flag, 32.2, 8.23};
  last.creep_strain = 4.87e-4;
  last.quasi_static.collapse = {true, true, 180, 1.08, 3.45e-3, 0.0056, 3.1e-3};
  last.tertiary = {true, false, 7e-6, 0.98, false};
  last.quasi_static.time = 7.15;
  last.duration = 8.23;
  a.stages = {hold, last};
  return a;
}

std::vector<requirement_result> judge(const analysis_result& a,
                                      std::initializer_list<const char*> specs) {
  std::vector<requirement_result> r;
  for (const char* s : specs) r.push_back(check(parse_requirement(s), a));
  return r;
}

}  // namespace

TEST_CASE("figures: the numbers each signature is judged on, with their thresholds") {
  const auto a = two_stages();
  CHECK(figure(signature::primary, a.stages[0], a.options) ==
        "ratio 8.5 (>= 3), rho -0.99 (<= -0.8), p 0.68 (>= 0.5)");
  CHECK(figure(signature::failure, a.stages[1], a.options) ==
        "flag at t_f = 8.23 from the stage start, quasi-static for 7.15 (creep strain "
        "0.000487), then 1.08 not quasi-static (strain 0.00345), of it 0.0056 a dynamic "
        "collapse at the kappa floor (strain 0.0031)");
  CHECK(figure(signature::tertiary, a.stages[1], a.options) ==
        "rise 0.98x eps_min (>= 10), rising at the end: no, quasi-static 7.15 of 8.23");
  CHECK(figure(signature::failure, a.stages[0], a.options) == "no failure");
  CHECK(figure(signature::stress_exponent, stress_trend_result{}, a.options) == "no stress column");
}

TEST_CASE("table: a line per stage and signature, missing stages, then the verdict") {
  const auto a = two_stages();
  std::ostringstream os;
  write_table(os, a, judge(a, {"primary:0,7", "tertiary:1", "failure:1"}));
  const std::string t = os.str();
  CHECK(t.find("0      primary                   met      ratio 8.5") != std::string::npos);
  CHECK(t.find("1      tertiary                  NOT MET  rise 0.98x") != std::string::npos);
  CHECK(t.find("1      failure                   met      flag at") != std::string::npos);
  CHECK(t.find("7      primary                   NOT MET  no such stage") != std::string::npos);
  CHECK(t.find("verdict: fail (1 of 3 requirements met)") != std::string::npos);
  // Stage by stage: stage 0's line before stage 1's.
  CHECK(t.find("0      primary") < t.find("1      tertiary"));
}

TEST_CASE("tally: each requirement counted over the runs, the runs that miss it named") {
  const auto a = two_stages();
  const report_input in{"h.csv", {}};
  const auto met = make_report(in, a.options, a, judge(a, {"primary:0", "failure:1"}));
  auto b = a;
  b.stages[0].primary.pass = false;
  const auto unmet = make_report(in, b.options, b, judge(b, {"primary:0", "failure:1"}));
  const auto rows = tally({met, unmet, met}, {"run1", "run2", "run3"});
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].spec == "primary:0");
  CHECK(rows[0].met == 2);
  CHECK(rows[0].unmet == std::vector<std::string>{"run2"});
  CHECK(rows[1].met == 3);
  std::ostringstream os;
  CHECK(write_tally(os, rows, 3, 2));
  CHECK_FALSE(write_tally(os, rows, 3, 3));
  CHECK(os.str().find("primary:0                         NOT MET  2 of 3 (>= 3); not in run2") !=
        std::string::npos);
  CHECK_THROWS_AS(tally({nlohmann::json::object()}, {"empty"}), input_error);
}
