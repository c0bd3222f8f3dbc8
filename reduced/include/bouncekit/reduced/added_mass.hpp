#pragma once
// Added-mass coefficient C_M(gap) of a sphere moving normal to a plane wall
// (gap in units of the radius a). Three forms, selected by the user:
//   fit           C_M = 1/2 {1 + 1.591 / (1.917 + h/a)^3.887}      paper eq 5.4 (default)
//   milne-thomson C_M = 1/2 {1 + 3/8 (a/(a+h))^3}                  Milne-Thomson 1968, to O((a/(a+h))^3)
//   constant      C_M = 1/2                                        unbounded fluid
//   exact         the full image series (added_mass_exact.hpp), tabulated once per process
#include <string>
#include <string_view>
#include <vector>

namespace bouncekit::reduced {

enum class AddedMassModel { fit, milne_thomson, constant, exact };

AddedMassModel parse_added_mass(std::string_view name);  // throws InputError listing the choices
std::string to_string(AddedMassModel m);
const std::vector<std::string>& added_mass_names();

struct AddedMass {
  AddedMassModel model = AddedMassModel::fit;
  double value(double gap) const;
  double slope(double gap) const;  // dC_M / d gap
  double curvature(double gap) const;  // d^2 C_M / d gap^2 (for the analytic Jacobian)
};

}  // namespace bouncekit::reduced
