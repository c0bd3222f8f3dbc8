#include "bouncekit/reduced/added_mass.hpp"

#include <cmath>

#include "bouncekit/error.hpp"
#include "bouncekit/reduced/added_mass_exact.hpp"

namespace bouncekit::reduced {

const std::vector<std::string>& added_mass_names() {
  static const std::vector<std::string> names{"fit", "milne-thomson", "constant", "exact"};
  return names;
}

AddedMassModel parse_added_mass(std::string_view name) {
  if (name == "fit") return AddedMassModel::fit;
  if (name == "milne-thomson") return AddedMassModel::milne_thomson;
  if (name == "constant") return AddedMassModel::constant;
  if (name == "exact") return AddedMassModel::exact;
  throw InputError("added mass '" + std::string(name) + "' is not one of fit, milne-thomson, constant, exact");
}

std::string to_string(AddedMassModel m) {
  switch (m) {
    case AddedMassModel::fit: return "fit";
    case AddedMassModel::milne_thomson: return "milne-thomson";
    case AddedMassModel::constant: return "constant";
    case AddedMassModel::exact: return "exact";
  }
  return "?";
}

double AddedMass::value(double gap) const {
  switch (model) {
    case AddedMassModel::fit: return 0.5 * (1.0 + 1.591 * std::pow(1.917 + gap, -3.887));  // eq 5.4
    case AddedMassModel::milne_thomson: {
      const double r = 1.0 / (1.0 + gap);
      return 0.5 * (1.0 + 0.375 * r * r * r);
    }
    case AddedMassModel::constant: return 0.5;
    case AddedMassModel::exact: return ExactAddedMassTable::instance().value(gap);
  }
  return 0.5;
}

double AddedMass::slope(double gap) const {
  switch (model) {
    case AddedMassModel::fit: return -0.5 * 1.591 * 3.887 * std::pow(1.917 + gap, -4.887);
    case AddedMassModel::milne_thomson: {
      const double r = 1.0 / (1.0 + gap);
      return -0.5 * 0.375 * 3.0 * r * r * r * r;
    }
    case AddedMassModel::constant: return 0.0;
    case AddedMassModel::exact: return ExactAddedMassTable::instance().slope(gap);
  }
  return 0.0;
}

double AddedMass::curvature(double gap) const {
  switch (model) {
    case AddedMassModel::fit: return 0.5 * 1.591 * 3.887 * 4.887 * std::pow(1.917 + gap, -5.887);
    case AddedMassModel::milne_thomson: {
      const double r = 1.0 / (1.0 + gap);
      return 0.5 * 0.375 * 12.0 * r * r * r * r * r;
    }
    case AddedMassModel::constant: return 0.0;
    case AddedMassModel::exact: return ExactAddedMassTable::instance().curvature(gap);
  }
  return 0.0;
}

}  // namespace bouncekit::reduced
