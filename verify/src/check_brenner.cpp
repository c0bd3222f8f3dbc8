#include "bouncekit/verify/check.hpp"
namespace bouncekit::verify {
CheckResult check_brenner(const CheckContext&) { return {}; }
}
