#include "bouncekit/verify/check.hpp"
namespace bouncekit::verify {
CheckResult check_roughness_log(const CheckContext&) { return {}; }
}
