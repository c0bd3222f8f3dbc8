#include "bouncekit/verify/convergence.hpp"

#include <cmath>
#include <stdexcept>

namespace bouncekit::verify {

void ConvergenceTable::add(double n, double value) {
  if (!n_.empty() && !(n > n_.back()))
    throw std::logic_error("ConvergenceTable: grids must be added coarse to fine");
  n_.push_back(n);
  v_.push_back(value);
}

double ConvergenceTable::error(std::size_t k) const {
  return exact_ ? std::abs(value(k) - *exact_) : value(k);
}

double ConvergenceTable::order(std::size_t k) const {
  if (k == 0 || k >= size()) throw std::logic_error("ConvergenceTable::order: needs grids k - 1 and k");
  return std::log2(error(k - 1) / error(k)) / std::log2(n(k) / n(k - 1));
}

double ConvergenceTable::order_from_three(std::size_t k) const {
  if (k < 2 || k >= size()) throw std::logic_error("ConvergenceTable::order_from_three: needs grids k - 2 .. k");
  const double target = (value(k - 1) - value(k - 2)) / (value(k) - value(k - 1));
  const double r1 = n(k - 1) / n(k - 2), r2 = n(k) / n(k - 1);
  if (r1 == r2) return std::log2(target) / std::log2(r1);  // NaN for target < 0
  const double h1 = 1.0 / n(k - 2), h2 = 1.0 / n(k - 1), h3 = 1.0 / n(k);
  auto f = [&](double q) { return (std::pow(h1, q) - std::pow(h2, q)) / (std::pow(h2, q) - std::pow(h3, q)) - target; };
  double lo = 0.1, hi = 6.0;
  if (!(f(lo) * f(hi) < 0)) return NAN;  // not monotone convergence
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

double ConvergenceTable::richardson(double p) const {
  if (size() < 2) throw std::logic_error("ConvergenceTable::richardson: needs two grids");
  const double fine = value(finest()), coarse = value(finest() - 1);
  return fine + (fine - coarse) / (std::pow(n(finest()) / n(finest() - 1), p) - 1);
}

Measurement ConvergenceTable::require_order(const std::string& name, std::size_t k, double min_order,
                                            const std::string& source) const {
  return {.name = name,
          .kind = Kind::validation,
          .measured = order(k),
          .expected = min_order,
          .compare = Compare::above,
          .source = source};
}

Measurement ConvergenceTable::report_order(const std::string& name, std::size_t k, const std::string& note) const {
  return {.name = name, .measured = order(k), .note = note};
}

}  // namespace bouncekit::verify
