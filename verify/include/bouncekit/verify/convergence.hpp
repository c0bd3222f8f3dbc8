#pragma once
// A grid-convergence table: one value per grid, coarse to fine, and what a
// grid study derives from it (Roache 1998, ch. 5): the observed order of
// accuracy, from errors against an exact answer or from three grids without
// one, and the Richardson extrapolation. Every check that reports an observed
// order takes it from here, so the definition is written once.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bouncekit/verify/check.hpp"

namespace bouncekit::verify {

class ConvergenceTable {
 public:
  // n is the grid's resolution (cells per length: n, d/h, a/h), increasing
  // from row to row, so that grid ratios are exact; `value` the quantity on
  // that grid (an error norm, a drag, e).
  void add(double n, double value);
  // The exact answer: errors are then |value - exact|. Without one the values
  // themselves are the errors (a table of error norms).
  void set_exact(double exact) { exact_ = exact; }

  std::size_t size() const { return n_.size(); }
  double n(std::size_t k) const { return n_.at(k); }
  double value(std::size_t k) const { return v_.at(k); }
  double error(std::size_t k) const;   // |value - exact|, or the value itself
  std::size_t finest() const { return size() - 1; }

  // The order between grids k - 1 and k from their errors:
  // p = log2(e_{k-1} / e_k) / log2(n_k / n_{k-1}).
  double order(std::size_t k) const;
  // The order from grids k - 2, k - 1, k without the exact answer: with a
  // constant ratio r, p = log2(d1 / d2) / log2 r (d1, d2 the successive
  // changes); otherwise (h1^p - h2^p) / (h2^p - h3^p) = d1 / d2 (h = 1/n)
  // solved for p in [0.1, 6] by bisection. NaN unless the changes have one sign (monotone
  // convergence: no order can be fitted to an oscillating sequence).
  double order_from_three(std::size_t k) const;
  // The two finest values extrapolated to h = 0 assuming order p:
  // v_f + (v_f - v_c) / (r^p - 1), r = n_f / n_c.
  double richardson(double p) const;

  // The observed order between grids k - 1 and k as a validation item: at
  // least `min_order`, `source` the reference for the bar.
  Measurement require_order(const std::string& name, std::size_t k, double min_order, const std::string& source) const;
  // The same order as a report item (a coarser pair, or an order not judged).
  Measurement report_order(const std::string& name, std::size_t k, const std::string& note) const;

 private:
  std::vector<double> n_, v_;
  std::optional<double> exact_;
};

}  // namespace bouncekit::verify
