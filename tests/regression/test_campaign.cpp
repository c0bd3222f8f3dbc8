// `bouncekit campaign` (the built executable, BOUNCEKIT_EXE, on the files of
// tests/campaign): a reduced campaign equals the library's runs bit for bit
// and is skipped when run again; an edited axis reruns only the tasks it
// changes; a CFD task killed with SIGKILL after a checkpoint resumes and ends
// bit for bit as an uninterrupted one; a task run twice at once runs once; bad
// input exits 2 and writes nothing. The same on a real Slurm: campaign_on_slurm.sh.
#define BOOST_TEST_MODULE campaign
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <charconv>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "bouncekit/reduced/sweep.hpp"
#include "test_support.hpp"

extern char** environ;

namespace fs = std::filesystem;
using bouncekit::test::data_lines;
using bouncekit::test::read_text;
using bouncekit::test::RunResult;
using bouncekit::test::TempDir;
using bouncekit::test::write_text;
using nlohmann::json;

namespace {
const std::string kExe = BOUNCEKIT_EXE;
const fs::path kFiles = BOUNCEKIT_CAMPAIGN_FILES;

RunResult run(const std::vector<std::string>& args) {
  static TempDir io;
  return bouncekit::test::run_command(kExe, args, io.path());
}

// A copy of tests/campaign in a fresh folder (its outputs go to out/ there).
struct Files {
  TempDir dir;
  Files() {
    for (const char* f : {"bounce-coarse.toml", "cfd-bounces.toml", "reduced-sharded.toml"})
      fs::copy_file(kFiles / f, dir / f);
  }
  std::string operator()(const std::string& f) const { return (dir / f).string(); }
};

// One CFD bounce (task 0 of cfd-bounces with a single axis value).
const std::string kOneBounce =
    "[campaign]\nkind = \"cfd\"\ncase = \"bounce-coarse.toml\"\nout = \"out/one\"\ncheckpoint = 20\n"
    "[axes]\n\"collision.h_min\" = [1e-3]\n";

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<std::string> a{kExe};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  BOOST_REQUIRE_EQUAL(posix_spawn(&pid, kExe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

bool wait_for(const fs::path& file, double seconds) {
  for (int i = 0; i < int(seconds / 0.01); ++i) {
    if (fs::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

BOOST_AUTO_TEST_CASE(reduced_campaign_equals_the_library_and_is_skipped_when_run_again) {
  Files f;
  const RunResult r = run({"campaign", "run", f("reduced-sharded.toml"), "--jobs", "2", "--quiet"});
  BOOST_TEST_MESSAGE(r.out << r.err);
  BOOST_REQUIRE_EQUAL(r.status, 0);
  BOOST_TEST(r.out.find("4 completed") != std::string::npos);
  const RunResult c = run({"campaign", "collect", f("reduced-sharded.toml")});
  BOOST_REQUIRE_EQUAL(c.status, 0);
  const auto lines = data_lines(f.dir / "out/reduced-sharded/reduced-sharded.csv");
  BOOST_REQUIRE_EQUAL(lines.size(), 121u);  // header + 20 x 6 points
  // The same grid through the library: eps to the last bit (%.17g-exact text both sides).
  bouncekit::reduced::SphereWallParams base;
  base.rho_ratio = 8.342;
  base.e_dc = 0.97;
  const auto rows = bouncekit::reduced::run_sweep(bouncekit::reduced::parse_range("10:1000:20log", "St"),
                                                  bouncekit::reduced::parse_range("1e-5:1e-2:6lin", "hmin"), base, 2);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream ss(lines[k + 1]);
    for (std::string x; std::getline(ss, x, ',');) cells.push_back(x);
    BOOST_TEST_CONTEXT("row " << k) {
      BOOST_TEST(std::stod(cells[1]) == rows[k].St_t);
      BOOST_TEST(std::stod(cells[2]) == rows[k].h_min);
      BOOST_TEST(std::stod(cells[6]) == rows[k].bounce.eps);  // point, St, hmin, V_inf, V_impact, V_rebound, eps
    }
  }
  const std::string before = read_text(f.dir / "out/reduced-sharded/tasks/task-000002/summary.json");
  const RunResult again = run({"campaign", "run", f("reduced-sharded.toml"), "--quiet"});
  BOOST_TEST(again.out.find("0 completed, 4 skipped") != std::string::npos, again.out);
  BOOST_TEST(read_text(f.dir / "out/reduced-sharded/tasks/task-000002/summary.json") == before);
  // An edited axis: the shards whose points changed run again, the others not.
  // St's last value (task 3's points 90..119) moves; its other values are written as they were.
  auto St = bouncekit::reduced::parse_range("10:1000:20log", "St");
  St.back() = 999.0;
  std::string list = "[";
  for (double v : St) {
    char b[32];
    const auto e = std::to_chars(b, b + sizeof b, v);
    list += std::string(b, e.ptr) + ", ";
  }
  std::string text = read_text(f.dir / "reduced-sharded.toml");
  text.replace(text.find("\"10:1000:20log\""), 15, list + "]");
  write_text(f.dir / "reduced-sharded.toml", text);
  const RunResult edited = run({"campaign", "run", f("reduced-sharded.toml"), "--quiet"});
  BOOST_TEST(edited.out.find("1 completed, 3 skipped") != std::string::npos, edited.out);
  BOOST_TEST(read_text(f.dir / "out/reduced-sharded/tasks/task-000002/summary.json") == before);
}

BOOST_AUTO_TEST_CASE(killed_cfd_task_resumes_bit_identically) {
  Files f;
  write_text(f.dir / "one.toml", kOneBounce);
  write_text(f.dir / "ref.toml", std::string(kOneBounce).replace(kOneBounce.find("out/one"), 7, "out/ref"));
  BOOST_REQUIRE_EQUAL(run({"campaign", "run", f("ref.toml"), "--task", "0", "--quiet"}).status, 0);
  const fs::path task = f.dir / "out/one/tasks/task-000000";
  const pid_t pid = spawn({"campaign", "run", f("one.toml"), "--task", "0", "--quiet"}, f.dir / "log1.txt");
  BOOST_REQUIRE(wait_for(task / "run/checkpoint.bkc", 60));
  kill(pid, SIGKILL);
  (void)wait_exit(pid);
  BOOST_REQUIRE(!fs::exists(task / "summary.json"));  // killed before its end
  const RunResult c = run({"campaign", "collect", f("one.toml")});
  BOOST_TEST(c.status == 2);  // nothing finished: the list of what is missing
  BOOST_TEST(c.err.find("task 0: no summary.json") != std::string::npos, c.err);
  const RunResult r = run({"campaign", "run", f("one.toml"), "--task", "0"});
  BOOST_TEST_MESSAGE(r.out << r.err);
  BOOST_REQUIRE_EQUAL(r.status, 0);
  BOOST_TEST(r.err.find("resuming from its checkpoint") != std::string::npos);
  // The resumed run's time series and results equal the uninterrupted one's, bit for bit.
  const auto a = data_lines(task / "run/timeseries.csv"), b = data_lines(f.dir / "out/ref/tasks/task-000000/run/timeseries.csv");
  BOOST_TEST(a == b, boost::test_tools::per_element());
  const json ja = json::parse(read_text(task / "summary.json")), jb = json::parse(read_text(f.dir / "out/ref/tasks/task-000000/summary.json"));
  BOOST_TEST(ja["results"].dump() == jb["results"].dump());
  BOOST_TEST(ja["inputs_hash"] == jb["inputs_hash"]);  // the same task in another folder
  BOOST_TEST(ja["results"]["contacts"].get<int>() == 1);  // the case's one bounce
}

BOOST_AUTO_TEST_CASE(a_task_run_twice_at_once_runs_once) {
  Files f;
  write_text(f.dir / "one.toml", kOneBounce);
  const fs::path task = f.dir / "out/one/tasks/task-000000";
  const pid_t first = spawn({"campaign", "run", f("one.toml"), "--task", "0", "--quiet"}, f.dir / "log1.txt");
  BOOST_REQUIRE(wait_for(task / "inputs.json", 60));  // it holds the lock
  const RunResult second = run({"campaign", "run", f("one.toml"), "--task", "0", "--quiet"});
  BOOST_TEST(second.status == 0);
  BOOST_TEST(second.out.find("busy") != std::string::npos, second.out);
  BOOST_TEST(wait_exit(first) == 0);
  BOOST_TEST(json::parse(read_text(task / "summary.json"))["status"] == "completed");
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_and_writes_nothing) {
  Files f;
  const std::string reduced = "[campaign]\nkind = \"reduced\"\nout = \"out/bad\"\n[reduced]\nrho_ratio = 8.342\nedc = 0.97\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {reduced + "bogus = 1\n[axes]\nSt = [10]\nhmin = [1e-3]\n", "unknown key 'reduced.bogus'"},
      {reduced + "[axes]\nSt = []\nhmin = [1e-3]\n", "empty axis"},
      {reduced + "[axes]\nSt = \"0:100:5log\"\nhmin = [1e-3]\n", "log spacing needs lo, hi > 0"},
      {reduced + "[axes]\nSt = [10]\nhmin = [1e-3, 30]\n", "axis 'hmin' = 30: hmin/a must be in"},
      {"[campaign]\nkind = \"cfd\"\ncase = \"missing.toml\"\nout = \"out/bad\"\n[axes]\n\"collision.h_min\" = [1e-3]\n",
       "bad.toml:3:8: key 'campaign.case'"},
      {"[campaign]\nkind = \"cfd\"\ncase = \"bounce-coarse.toml\"\nout = \"out/bad\"\n[axes]\n\"collision.h_min\" = [-1]\n",
       "axis 'collision.h_min' = -1"},
      {"[campaign]\nkind = \"cfd\"\ncase = \"bounce-coarse.toml\"\nout = \"out/bad\"\n[axes]\n\"collision.h_min\" = "
       "\"1e-4:1e-3:1001lin\"\n\"collision.e_dc\" = \"0:1:1000lin\"\n",
       "1001000 CFD tasks (at most 1000000"},
  };
  for (const auto& [text, message] : cases) {
    write_text(f.dir / "bad.toml", text);
    for (const char* sub : {"plan", "run", "slurm", "collect"}) {
      const RunResult r = run({"campaign", sub, f("bad.toml")});
      BOOST_TEST_CONTEXT(sub << ": " << message) {
        BOOST_TEST(r.status == 2);
        BOOST_TEST(r.err.find(message) != std::string::npos, r.err);
        BOOST_TEST(!fs::exists(f.dir / "out"));
      }
    }
  }
  const RunResult t = run({"campaign", "run", f("reduced-sharded.toml"), "--task", "4"});
  BOOST_TEST(t.status == 2);
  BOOST_TEST(t.err.find("--task 4 outside [0, 3]") != std::string::npos, t.err);
  const RunResult c = run({"campaign", "collect", f("reduced-sharded.toml")});
  BOOST_TEST(c.status == 2);
  BOOST_TEST(c.err.find("task 3: not started") != std::string::npos, c.err);
  BOOST_TEST(!fs::exists(f.dir / "out"));
}
