#include "bouncekit/reduced/sweep.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"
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

Shard parse_shard(const std::string& spec, const std::string& flag) {
  const auto slash = spec.find('/');
  auto integer = [&](const std::string& s) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size()) throw InputError(flag + " '" + spec + "': expected K/N with integers 0 <= K < N");
    return v;
  };
  if (slash == std::string::npos) throw InputError(flag + " '" + spec + "': expected K/N with integers 0 <= K < N");
  const long long k = integer(spec.substr(0, slash)), n = integer(spec.substr(slash + 1));
  if (n < 1 || n > 100'000'000 || k < 0 || k >= n)
    throw InputError(flag + " '" + spec + "': need 1 <= N <= 100000000 and 0 <= K < N (K counts from 0)");
  return {std::size_t(k), std::size_t(n)};
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t total, Shard shard) {
  // floor(total i / count) without overflow: (q count + r) i / count with r, i <= count <= 1e8.
  const std::size_t q = total / shard.count, r = total % shard.count;
  auto edge = [&](std::size_t i) { return q * i + r * i / shard.count; };
  return {edge(shard.index), edge(shard.index + 1)};
}

void check_sweep_size(std::size_t n_St, std::size_t n_hmin, Shard shard, long long max_runs) {
  const auto [first, last] = shard_range(n_St * n_hmin, shard);
  const double runs = double(last - first);
  if (runs <= double(max_runs)) return;
  const std::string part = shard.count > 1 ? ", shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + ": " : " = ";
  throw InputError("sweep: --St x --hmin = " + std::to_string(n_St) + " x " + std::to_string(n_hmin) + part +
                   fmt_g(runs, 3) + " runs (a " + std::to_string(sizeof(SweepRow)) + "-byte row each, " +
                   fmt_g(runs * double(sizeof(SweepRow)) * 1e-9, 3) + " GB), above the limit of " +
                   std::to_string(max_runs) + "; set --max-runs to raise it, or split it with --shard K/N");
}

std::vector<SweepRow> run_points(const std::vector<SphereWallParams>& points, int jobs,
                                 const std::function<void(std::size_t)>& on_progress) {
  const std::size_t total = points.size();
  std::vector<SweepRow> rows(total);
  for (std::size_t k = 0; k < total; ++k) {
    points[k].validate();  // every point before any thread starts: bad input fails fast
    rows[k].St_t = points[k].St_t;
    rows[k].h_min = points[k].h_min;
  }
  (void)BrennerTable::instance();  // build the shared table once, before the threads

  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  auto worker = [&] {
    // One CVODE memory per thread, re-initialised run after run, and kept for the
    // calling thread's next call (a campaign's tasks of a few runs each).
    thread_local SphereWallSolver solver;
    for (std::size_t k; (k = next.fetch_add(1)) < total;) {
      try {
        SphereWallParams p = points[k];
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
  const int n_threads = std::max(1, std::min<int>(jobs, int(std::max<std::size_t>(total, 1))));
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

std::vector<SweepRow> run_sweep(const std::vector<double>& St_t, const std::vector<double>& h_min,
                                const SphereWallParams& base, int jobs,
                                const std::function<void(std::size_t)>& on_progress, Shard shard) {
  const auto [begin, end] = shard_range(St_t.size() * h_min.size(), shard);
  std::vector<SphereWallParams> points;
  points.reserve(end - begin);
  for (std::size_t k = begin; k < end; ++k) {
    SphereWallParams p = base;
    p.St_t = St_t[k / h_min.size()];
    p.h_min = h_min[k % h_min.size()];
    points.push_back(p);
  }
  return run_points(points, jobs, on_progress);
}

}  // namespace bouncekit::reduced
