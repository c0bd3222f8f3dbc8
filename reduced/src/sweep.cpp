#include "bouncekit/reduced/sweep.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "bouncekit/error.hpp"
#include "bouncekit/number.hpp"
#include "bouncekit/reduced/brenner.hpp"

namespace bouncekit::reduced {

namespace {
double parse_number(const std::string& s, const std::string& flag, const std::string& spec) {
  std::string why;
  if (const auto v = parse_decimal(s, &why)) return *v;  // decimal only: std::stod took "0x10" and " 5"
  throw InputError(flag + " '" + spec + "': '" + s + "' is not a finite number: it " + why);
}
}  // namespace

std::vector<double> parse_range(const std::string& spec, const std::string& flag) {
  const std::string form = " (forms: 58 | 1,2,5 | 10:1000:20log | 0.1:0.9:5lin)";
  if (spec.empty()) throw InputError(flag + " is empty" + form);
  std::vector<double> out;
  if (spec.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(spec);
    for (std::string item; std::getline(ss, item, ':');) parts.push_back(item);
    if (parts.size() != 3) throw InputError(flag + " '" + spec + "': expected lo:hi:Nlog or lo:hi:Nlin" + form);
    const double lo = parse_number(parts[0], flag, spec), hi = parse_number(parts[1], flag, spec);
    const std::string& last = parts[2];
    const bool log = last.ends_with("log"), lin = last.ends_with("lin");
    if (!log && !lin) throw InputError(flag + " '" + spec + "': the count must end in 'log' or 'lin'" + form);
    const double nd = parse_number(last.substr(0, last.size() - 3), flag, spec);
    if (nd < 1 || nd > 1e6 || nd != std::floor(nd))
      throw InputError(flag + " '" + spec + "': the count must be an integer in [1, 1000000]");
    const int n = int(nd);
    if (log && !(lo > 0 && hi > 0)) throw InputError(flag + " '" + spec + "': log spacing needs lo, hi > 0");
    if (n > 1 && !(hi > lo)) throw InputError(flag + " '" + spec + "': need hi > lo");
    for (int i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : double(i) / double(n - 1);
      out.push_back(log ? std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo))) : lo + f * (hi - lo));
    }
    out.front() = lo;  // both ends exactly as written (exp(log(lo)) need not be lo)
    out.back() = n == 1 ? lo : hi;
  } else {
    if (spec.back() == ',') throw InputError(flag + " '" + spec + "': trailing comma" + form);
    std::stringstream ss(spec);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(parse_number(item, flag, spec));
  }
  return out;
}

std::vector<SweepRow> run_sweep(const std::vector<double>& St_t, const std::vector<double>& h_min,
                                const SphereWallParams& base, int jobs,
                                const std::function<void(std::size_t)>& on_progress) {
  const std::size_t total = St_t.size() * h_min.size();
  std::vector<SweepRow> rows(total);
  for (std::size_t i = 0; i < St_t.size(); ++i)
    for (std::size_t j = 0; j < h_min.size(); ++j) {
      SphereWallParams p = base;
      p.St_t = St_t[i];
      p.h_min = h_min[j];
      p.validate();  // every point before any thread starts: bad input fails fast
      rows[i * h_min.size() + j].St_t = St_t[i];
      rows[i * h_min.size() + j].h_min = h_min[j];
    }
  (void)BrennerTable::instance();  // build the shared table once, before the threads

  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  auto worker = [&] {
    SphereWallSolver solver;  // one CVODE memory per thread, re-initialised run after run
    for (std::size_t k; (k = next.fetch_add(1)) < total;) {
      try {
        SphereWallParams p = base;
        p.St_t = rows[k].St_t;
        p.h_min = rows[k].h_min;
        p.record_trajectory = false;
        const SphereWallResult r = solver.simulate(p);
        rows[k].bounce = r.bounces.front();
        rows[k].at_rest = r.at_rest;
        rows[k].steps = r.steps;
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
        next = total;  // stop handing out work
      }
      ++done;
    }
  };
  const int n_threads = std::max(1, std::min<int>(jobs, int(total)));
  std::vector<std::jthread> pool;
  for (int t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  if (on_progress) {
    // A reporter thread calls on_progress (never concurrently with itself).
    std::jthread reporter([&] {
      while (done < total && !failed) {
        on_progress(done);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
    worker();
  } else {
    worker();
  }
  pool.clear();
  if (failure) std::rethrow_exception(failure);
  if (on_progress) on_progress(total);
  return rows;
}

}  // namespace bouncekit::reduced
