#include "bouncekit/verify/check.hpp"
namespace bouncekit::verify {
CheckResult check_added_mass(const CheckContext&) { return {}; }
}
