#pragma once
// assess --ehd: each bounce's e at the film height beside Davis, Serayssol &
// Hinch (1986) at the trajectory's St and elasticity (assess_ehd.cpp).
#include <string>
#include <vector>

#include "bouncekit/verify/assess.hpp"

namespace bouncekit::verify {
// theta = the summed compliances (1 - nu^2)/(pi E) of "PARTICLE[:WALL]" in
// the case's units; InputError naming an unknown material and the known ones.
double ehd_theta(const std::string& spec, reduced::Units units);
// Appends one report item per bounce whose samples bracket the film height on
// both branches, and a note for each that does not. Needs options.ehd and
// options.film_height.
void ehd_items(const AssessResult& r, std::vector<Measurement>& items, std::vector<std::string>& notes);
}  // namespace bouncekit::verify
