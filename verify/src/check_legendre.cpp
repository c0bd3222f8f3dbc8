#include "bouncekit/verify/check.hpp"
namespace bouncekit::verify {
CheckResult check_legendre(const CheckContext&) { return {}; }
}
