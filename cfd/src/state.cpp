#include "bouncekit/cfd/state.hpp"

#include "bouncekit/error.hpp"
#include "bouncekit/format.hpp"

namespace bouncekit::cfd {

Material::Material(const Grid& g, double rho, double mu_) : rho_f(rho), mu(mu_), rho_u(g, rho), rho_v(g, rho) {
  if (!(rho > 0) || !(mu_ > 0))
    throw InputError("fluid: need density > 0 and viscosity > 0 (got rho = " + fmt_g(rho) + ", mu = " + fmt_g(mu_) + ")");
}

}  // namespace bouncekit::cfd
