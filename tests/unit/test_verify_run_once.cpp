// verify's RunOnce (verify/src/run_once.hpp): the checks that share a CFD run
// (the two bounce sweeps, the two low-Re sweeps) must get one run and the same
// result, whichever worker asks first, and a failure must reach every asker.
#define BOOST_TEST_MODULE verify_run_once
#include <boost/test/unit_test.hpp>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "run_once.hpp"

using bouncekit::verify::RunOnce;

BOOST_AUTO_TEST_CASE(one_run_per_key_and_every_asker_gets_its_result) {
  RunOnce<int> once;
  std::atomic<int> runs{0};
  auto slow = [&] {
    ++runs;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the others ask while it runs
    return 42;
  };
  std::vector<int> got(4, 0), ran(4, 0);
  {
    std::vector<std::jthread> pool;
    for (int k = 0; k < 4; ++k)
      pool.emplace_back([&, k] {
        bool r = false;
        got[k] = once.get("same", slow, &r);
        ran[k] = r;
      });
  }
  BOOST_TEST(runs == 1);
  int ran_total = 0;
  for (int k = 0; k < 4; ++k) {
    BOOST_TEST(got[k] == 42);
    ran_total += ran[k];
  }
  BOOST_TEST(ran_total == 1);  // exactly one caller is told it ran it
  // Another key is another run.
  BOOST_TEST(once.get("other", [&] { ++runs; return 7; }) == 7);
  BOOST_TEST(runs == 2);
}

BOOST_AUTO_TEST_CASE(a_failure_reaches_every_asker_and_is_not_rerun) {
  RunOnce<double> once;
  int runs = 0;
  auto failing = [&]() -> double {
    ++runs;
    throw std::runtime_error("diverged at step 3");
  };
  BOOST_CHECK_THROW(once.get("k", failing), std::runtime_error);
  BOOST_CHECK_THROW(once.get("k", failing), std::runtime_error);
  BOOST_TEST(runs == 1);
}
