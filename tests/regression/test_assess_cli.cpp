// `bouncekit assess` as a user runs it (build/bouncekit, BOUNCEKIT_EXE): exit
// status 0 or 1 by the verdicts, 2 with a message for what it cannot judge,
// --json, --report DIR. Inputs: verify/examples/assess/.
#define BOOST_TEST_MODULE assess_cli
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fs = std::filesystem;
using bouncekit::test::RunResult;
using bouncekit::test::TempDir;

namespace {

const std::string kExe = BOUNCEKIT_EXE;
const fs::path kExamples = fs::path(BOUNCEKIT_SOURCE_DIR) / "verify/examples/assess";
const std::string kCsv = (kExamples / "bouncekit-cfd/timeseries.csv").string();
const std::string kCase = (kExamples / "sphere-wall-bounce.toml").string();

RunResult run(const std::vector<std::string>& args) {
  static TempDir io;
  std::vector<std::string> a{"assess"};
  a.insert(a.end(), args.begin(), args.end());
  return bouncekit::test::run_command(kExe, a, io.path());
}

void refused(const std::vector<std::string>& args, const std::string& says) {
  const RunResult r = run(args);
  BOOST_TEST_INFO("stderr: " << r.err);
  BOOST_TEST(r.status == 2);
  BOOST_TEST(r.err.find(says) != std::string::npos);
  BOOST_TEST(r.out.empty());
}

}  // namespace

// The CFD bounce: e_out/e_dc 0.92 against Legendre's 0.57 at St* 61 misses
// (the film below a cell is not resolved, issue 24), so the verdict is 1 and
// the JSON says why.
BOOST_AUTO_TEST_CASE(the_cfd_bounce_is_judged) {
  const RunResult r = run({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap,u=p1_u", "--json"});
  BOOST_TEST_INFO(r.err);
  BOOST_TEST(r.status == 1);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["measures"]["bounces"].size() == 2u);
  BOOST_TEST(j["measures"]["bounces"][0]["eps"]["value"].get<double>() > 0.9);
  bool legendre_failed = false, invariant_held = false;
  for (const auto& m : j["check"]["measurements"]) {
    const std::string name = m["name"];
    if (name.find("Legendre") != std::string::npos && m["kind"] == "validation")
      legendre_failed = legendre_failed || m["verdict"] == "FAILED";
    if (m["kind"] == "invariant") invariant_held = m["verdict"] == "held";
  }
  BOOST_TEST(legendre_failed);
  BOOST_TEST(invariant_held);  // the velocity column is d gap/dt
}

BOOST_AUTO_TEST_CASE(a_report_directory_is_written) {
  TempDir dir;
  const RunResult r = run({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap", "--report", (dir / "rep").string()});
  BOOST_TEST(r.status == 1);
  for (const char* f : {"index.md", "index.html", "summary.json", "figures/assess_trajectory.dat",
                        "figures/assess_legendre.dat", "figures/assess_legendre.gp"})
    BOOST_TEST(fs::exists(dir / "rep" / f), f);
  const auto j = nlohmann::json::parse(bouncekit::test::read_text(dir / "rep/summary.json"));
  BOOST_TEST(j["code_version"].get<std::string>().size() > 0u);
  BOOST_TEST(j["case"]["h_min"].get<double>() == 3.02e-5);
}

// What it cannot judge: exit 2, one message that says what and where.
BOOST_AUTO_TEST_CASE(bad_inputs_exit_2_with_a_message) {
  TempDir dir;
  auto file = [&](const std::string& name, const std::string& text) {
    bouncekit::test::write_text(dir / name, text);
    return (dir / name).string();
  };
  std::string few = "t,gap\n", far = "t,gap\n", back = "t,gap\n";
  for (int i = 0; i < 12; ++i) few += std::to_string(0.01 * i) + "," + std::to_string(0.3 * std::abs(i - 6)) + "\n";
  for (int i = 0; i < 200; ++i) far += std::to_string(1e-3 * i) + "," + std::to_string(1 + 0.1 * std::cos(0.05 * i)) + "\n";
  for (int i = 0; i < 50; ++i) back += std::to_string(i == 30 ? 0.0 : 1e-3 * i) + ",0.1\n";
  refused({file("few.csv", few), "--case", kCase}, "too few samples");
  refused({file("far.csv", far), "--case", kCase}, "the gap never approaches the wall");
  refused({file("back.csv", back), "--case", kCase}, "back.csv:32: time 0.000000 is not after the previous row's 0.029");
  refused({kCsv, "--case", kCase, "--columns", "t=t,gap=p9_gap"}, "no column 'p9_gap' (columns: t, dt, outer");
  refused({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap,w=3"}, "--columns: unknown key 'w'");
  refused({kCsv, "--case", (dir / "none.toml").string()}, "none.toml");
  refused({kCsv, "--case", kCase, "--units", "furlongs"}, "--units");
  refused({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap", "--scale", "gap=0"}, "--scale: gap=0 is not a finite non-zero number");
  refused({kCsv}, "--case is required");
  refused({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap", "--ehd", "steel"}, "--ehd needs --film-height");
  refused({kCsv, "--case", kCase, "--columns", "t=t,gap=p1_gap", "--ehd", "steel:unobtainium", "--film-height", "0.01"},
          "unobtainium");
}
