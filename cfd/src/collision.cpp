#include "bouncekit/cfd/collision.hpp"

#include <cmath>
#include <cstdio>

#include "bouncekit/error.hpp"

namespace bouncekit::cfd {

void CollisionSettings::validate() const {
  if (!(h_min >= 0)) throw InputError("collision: h_min must be >= 0");
  if (!(e_dc >= 0 && e_dc <= 1)) throw InputError("collision: e_dc must be in [0, 1]");
  if (!(catch_fraction > 0 && catch_fraction <= 0.5)) throw InputError("collision: catch_fraction must be in (0, 0.5]");
  if (!(lubrication_cutoff >= 0)) throw InputError("collision: lubrication_cutoff must be >= 0");
  if (lubrication_cutoff > 0 && !(h_min > 0 && lubrication_cutoff > h_min))
    throw InputError("collision: lubrication_cutoff needs 0 < h_min < lubrication_cutoff (the film law diverges at h = 0)");
}

std::vector<double> solve_contacts(std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Matrix3d>& kinv,
                                   const std::vector<ContactRow>& rows) {
  const auto m = long(rows.size());
  if (m == 0) return {};
  auto lin = [](const Eigen::Vector2d& n) { return Eigen::Vector3d(n[0], n[1], 0.0); };
  // w_c = n_c . (x_b - x_a): the relative normal velocity of row c.
  auto relative = [&](const ContactRow& r, const std::vector<Eigen::Vector3d>& v) {
    const Eigen::Vector3d xa = v[std::size_t(r.a)];
    const Eigen::Vector3d xb = is_wall(r.b) ? Eigen::Vector3d::Zero() : v[std::size_t(r.b)];
    return lin(r.n).dot(xb - xa);
  };
  // The change of x_k for a unit impulse of row c.
  auto response = [&](const ContactRow& r, int k) -> Eigen::Vector3d {
    if (k == r.a) return -(kinv[std::size_t(k)] * lin(r.n));
    if (k == r.b) return kinv[std::size_t(k)] * lin(r.n);
    return Eigen::Vector3d::Zero();
  };
  Eigen::MatrixXd D(m, m);
  Eigen::VectorXd rhs(m);
  for (long c = 0; c < m; ++c) {
    const ContactRow& rc = rows[std::size_t(c)];
    rhs[c] = rc.target - relative(rc, x);
    for (long d = 0; d < m; ++d) {
      const ContactRow& rd = rows[std::size_t(d)];
      Eigen::Vector3d db = is_wall(rc.b) ? Eigen::Vector3d::Zero() : response(rd, rc.b);
      D(c, d) = lin(rc.n).dot(db - response(rd, rc.a));
    }
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(D);
  if (lu.rank() < m)
    throw NumericalError("collision: " + std::to_string(m) + " contacts with dependent normals (a particle touching "
                         "two bodies along one line, or two bodies of infinite mass)");
  const Eigen::VectorXd J = lu.solve(rhs);
  for (long c = 0; c < m; ++c) {
    const ContactRow& r = rows[std::size_t(c)];
    x[std::size_t(r.a)] += J[c] * response(r, r.a);
    if (!is_wall(r.b)) x[std::size_t(r.b)] += J[c] * response(r, r.b);
  }
  return std::vector<double>(J.data(), J.data() + m);
}

std::string contacts_csv(const std::vector<Contact>& all, const std::vector<std::string>& wall_names,
                         const std::vector<std::string>& comments) {
  std::string o;
  for (const auto& c : comments) o += "# " + c + "\n";
  o += "particle,other,t_start,t_end,gap_start,w_pre,w_jump,w_post,w_end,N_max,impulse,n1,n2,active\n";
  char b[512];
  for (const Contact& c : all) {
    std::string other = is_wall(c.b) ? "wall_" : "p";  // appended piecewise: GCC 12 PR 105329 warns on operator+
    other += is_wall(c.b) ? wall_names.at(std::size_t(wall_side(c.b))) : std::to_string(c.b + 1);
    std::snprintf(b, sizeof b, "p%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                  c.a + 1, other.c_str(), c.t_start, c.t_end, c.gap_start, c.w_pre, c.w_jump, c.w_post, c.w_end,
                  c.N_max, c.impulse, c.n1, c.n2, c.active ? 1 : 0);
    o += b;
  }
  return o;
}

namespace {
constexpr std::size_t kContactFields = 17;
}

std::vector<double> pack_contacts(const std::vector<Contact>& all) {
  std::vector<double> a;
  a.reserve(all.size() * kContactFields);
  for (const Contact& c : all)
    a.insert(a.end(), {double(c.a), double(c.b), c.n1, c.n2, c.t_start, c.t_end, c.gap_start, c.w_pre, c.w_jump,
                       c.w_post, c.w_end, c.N, c.N_max, c.impulse, c.active ? 1.0 : 0.0, c.jump ? 1.0 : 0.0, double(c.settle)});
  return a;
}

std::vector<Contact> unpack_contacts(const std::vector<double>& a) {
  if (a.size() % kContactFields != 0) throw InputError("checkpoint: contact records of the wrong size");
  std::vector<Contact> all;
  for (std::size_t k = 0; k < a.size(); k += kContactFields) {
    const double* v = a.data() + k;
    Contact c;
    c.a = int(v[0]);
    c.b = int(v[1]);
    c.n1 = v[2];
    c.n2 = v[3];
    c.t_start = v[4];
    c.t_end = v[5];
    c.gap_start = v[6];
    c.w_pre = v[7];
    c.w_jump = v[8];
    c.w_post = v[9];
    c.w_end = v[10];
    c.N = v[11];
    c.N_max = v[12];
    c.impulse = v[13];
    c.active = v[14] != 0;
    c.jump = v[15] != 0;
    c.settle = int(v[16]);
    all.push_back(c);
  }
  return all;
}

}  // namespace bouncekit::cfd
