#pragma once
// Rigid particles of the DLM method (paper §2-3): the rigidity force of
// eqs 3.3-3.8 and the particles' motion.
//
// Every particle is a disc (planar runs) or a sphere on the axis
// (axisymmetric runs), with its exact volume fractions phi on the u- and
// v-control volumes (volume_fraction.hpp). Inside the SIMPLE loop, after the
// pressure correction, rigidify() does one rigidity iteration:
//   U_P, omega from the phi-weighted momentum of the current u (eq 3.7),
//   u_P = U_P + omega x r (eq 3.6), u_R = (1 - phi) u + phi u_P (eq 3.5),
//   F = F* + C rho_P (u_R - u) on every face the particle covers (eqs 3.3-3.4).
// The paper writes C rho_P A (u - u_R) for a force per cell with its sign
// convention; here F is a force per unit volume added to the momentum source,
// so it pushes u towards u_R. C (1/time) is one constant per particle and
// iteration, the mean a_P / (rho V) of the momentum equations on its faces
// times `relaxation`: then one iteration moves u most of the way to u_R
// whether inertia or viscosity dominates a_P.
// Convergence: u_R - u = phi (u_P - u), so the fixed point u = u_R is u = u_P
// on every face with phi > 0, but a rim face with small phi would approach it
// only by a factor (1 - relaxation phi) per iteration (measured ~0.98 per
// outer iteration on a settling disc). The increment used is therefore eq
// 3.3's divided by phi, C rho (u_P - u) with rho the face density: the same
// fixed point, reached at one rate on every face. For a free particle its
// rho dV-weighted rigid part is removed, so each increment still has zero net
// force and torque (eq 3.8) to round-off.
//
// Eq 3.7 discretely: U_P and omega are the least-squares rigid fit of the
// face velocities with weights w = phi dV (rho_P is uniform in a particle),
//   min sum_u-faces w (u - U1 + omega dy)^2 + sum_v-faces w (v - U2 - omega dx)^2,
// a 3x3 system in planar runs (U1, U2, omega) and the weighted mean of u in
// axisymmetric runs (a sphere on the axis has U2 = 0 and omega = 0). At
// convergence u = u_R, i.e. u = u_P on every face with phi > 0.
//
// Motions: `free` (eq 3.7), `prescribed` (u_P given: a body held still or
// towed at a fixed velocity; then sum F dV is the force holding it).
// `moves` = false freezes the position (quasi-steady runs: the drag of a
// sphere at a given distance from a wall).
//
// Density: rho = rho_f + sum_k (rho_Pk - rho_f) phi_k on each face (eq 2.17
// through phi), refreshed whenever the particles move. Gravity acts through
// (rho - rho_f) g with the hydrostatic pressure rho_f g.x taken out of p.
//
// The hydrodynamic force reported is the fluid's force on the particle
// without the hydrostatic buoyancy (drag, lift, added mass, history):
//   F_h = M dU/dt - (M - rho_f V) g - sum F dV,
// from the integrated momentum equation over the particle (the last term is
// zero for a free particle out of contact, and the contact force in contact).
//
// Collisions (paper §4, collision.hpp): with [collision] enabled, a free
// particle whose gap to a wall or another particle reaches h_min while they
// approach is in contact from the next step on. Inside the SIMPLE loop the
// rigidity iteration then reads
//   rigidity (eq 3.7) -> collision (eqs 4.1-4.5 or 4.9-4.14) -> force (eqs 3.3-3.5),
// and the time step is cut so that the gap lands within the catch window of
// h_min (contact_time_step); a step that overshoots is reported (overshoot())
// and redone by the caller with a shorter step (retry_time_step).
#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/collision.hpp"
#include "bouncekit/cfd/film.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/momentum.hpp"
#include "bouncekit/cfd/state.hpp"
#include "bouncekit/cfd/wall_gaps.hpp"
#include "bouncekit/reduced/ehd.hpp"

namespace bouncekit::cfd {

enum class Motion { free, prescribed };
std::string to_string(Motion m);

struct ParticleSpec {
  double radius = 0, density = 0;
  double c1 = 0, c2 = 0;      // centre (axis 1, axis 2); c2 = 0 in axisymmetric runs
  double u1 = 0, u2 = 0;      // initial (free) or prescribed (prescribed) velocity
  double omega = 0;           // initial or prescribed angular velocity (planar only)
  Motion motion = Motion::free;
  bool moves = true;          // false: the position stays (quasi-steady runs)
  // prescribed only: the body stops (u, v, omega = 0) at this time and stays;
  // a step ends on it (a body driven onto a wall, paper §5.4). Infinite: never.
  double stop_time = std::numeric_limits<double>::infinity();
};

// One particle's state and its diagnostics of the last step.
struct ParticleState {
  ParticleSpec spec;
  double c1 = 0, c2 = 0, angle = 0;  // centre and rotation angle
  double u1 = 0, u2 = 0, omega = 0;  // U_P, omega (eq 3.7)
  double f1 = 0, f2 = 0, torque = 0; // hydrodynamic force and torque (see the header)
  double hold1 = 0, hold2 = 0, hold_torque = 0;  // sum F dV, sum r x F dV (the holding force)
  double mass = 0, volume = 0, inertia = 0;       // of the discrete particle (per radian in axisymmetric runs)
  double gap = 0;                    // to the nearest wall or particle surface
  double contact_force = 0;          // sum of N over its active contacts (> 0: pushed away), eq 4.6
  // Sub-grid lubrication (CollisionSettings::lubrication_cutoff): the gap to
  // the nearest axial wall its film integral has reached (it stays put while
  // in contact, so the integral after a rebound starts at the contact's gap).
  double lub_gap = 0;
};

// The rigidity iteration of the outer loop (eq 3.8, §3) and how it forces a
// body's cover. The measurements behind each default are in docs/validation.md
// ("DLM rigidity settings").
struct RigiditySettings {
  double relaxation = 0.5;  // the factor on C, in (0, 2): 1 limit-cycles in a Stokes tube, 0.5 converges
  double tol = 1e-6;        // max phi |u - u_P| / U_ref at convergence of the outer loop
  // Faces with phi below it are not forced. 0 (default): every face with
  // phi > 0, the paper's fixed point, whose rigid region is up to half a cell
  // larger than the body; 0.5 makes it about the body's size. The two bracket
  // the grid-converged answer.
  double min_fraction = 0;
  // How a partly covered face (0 < phi < 1) is forced. rigid: to u_P, the
  // paper's fixed point; the body grows by up to half a cell and its cover
  // jumps a face at a time as it moves, so a free disc between close walls
  // rocks and falls slower than a held one is dragged. blended (default): a
  // Brinkman resistance kappa = s phi / (1 - phi) a_P / (rho dV),
  // F = kappa rho (u_P - u) at the fixed point, so a face the body just
  // touches feels little and phi -> 1 is rigid; free and held then agree.
  enum class Rim { rigid, blended };
  Rim rim = Rim::blended;
  // s of the blended rim, chosen by measurement (the grid sequences of the
  // held disc become smooth and first order). Its cost: a partly covered face
  // whose velocity its neighbours hold moves towards its Brinkman force by
  // only C / (C + kappa) per outer iteration, so with the blended rim a step
  // often ends at max_outer; in a sustained contact that leaves N short of
  // converged, which Anderson mixing (SimpleSettings::anderson) recovers.
  // The Brinkman force implicit in the predictor was tried and rejected (the
  // p' step then fights the stiff rim); a cure would give the rim faces their
  // own mobility in the p' equation.
  double rim_resistance = 10.0;
  // The excess inertia (rho_P - rho_f) phi of eq 2.14's rho Du/Dt.
  // rigid (default): it moves with the body: rho_f Du/Dt + (rho - rho_f)
  // (u^{n+1} - u_R^n) / dt, u_R^n the body's rigid velocity on its cover at
  // the start of the step, and convection by rho_f. For a rigid body the two
  // terms dropped, (rho_P - rho_f)(u . grad) u and the fluid's u^n on the
  // faces the body has just covered, vanish or integrate to zero in the
  // continuum; discretely, the stencils across the rim see the fluid's
  // non-rigid velocity and the excess density turns it into a net force.
  // mixture: rho Du/Dt as written, rho the face's blend.
  enum class Inertia { rigid, mixture };
  Inertia inertia = Inertia::rigid;
  void validate() const;
};

class ParticleSystem {
 public:
  ParticleSystem() = default;
  // gravity: only for the contacts' prediction of the approach (contact_time_step).
  ParticleSystem(const Grid& g, const Boundary& bc, double rho_f, std::vector<ParticleSpec> specs, RigiditySettings set,
                 CollisionSettings collision = {}, double gravity1 = 0, double gravity2 = 0);

  bool empty() const { return p_.empty(); }
  std::size_t size() const { return p_.size(); }
  const std::vector<ParticleState>& particles() const { return p_; }
  // Replaces the dynamic state (from a checkpoint); recomputes phi.
  void restore(const Grid& g, const std::vector<ParticleState>& states, std::vector<Contact> contacts = {});

  // The sub-grid film (film.hpp): with a model other than none and the
  // table of particle 1, its film force is added in every rigidity iteration.
  // wall_cell: the wall-normal width of the first cell at the wall the sphere approaches (h_f's default).
  void set_film(const FilmSettings& film, std::shared_ptr<const FilmTable> table, double wall_cell);
  const FilmSettings& film() const { return film_; }
  // The "ehd" film's state for a checkpoint (empty when the film is not engaged).
  std::vector<double> film_state() const;
  void restore_film_state(const std::vector<double>& state);
  // The "ehd" film's thinnest film now (NaN when not engaged): the dry contact's criterion.
  double film_thickness() const;

  // Collisions (§4). Every contact of the run so far, the active ones flagged.
  const CollisionSettings& collision() const { return col_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  // The longest step <= dt after which no approaching gap passes h_min plus
  // half the catch window (predicted from the velocities and accelerations).
  double contact_time_step(double dt) const;
  // The longest step <= dt from t that does not pass a prescribed body's stop_time.
  double stop_time_step(double t, double dt) const;
  // Whether a gap could reach the catch window within 2 dt (the caller keeps a snapshot to redo the step).
  bool contact_near(double dt) const;
  // After end_step: a gap went below the window (the step must be redone).
  bool overshoot() const { return overshoot_ > 0; }
  // A contact's jump changes the flow at once: its step and the next two take
  // more SIMPLE iterations (SimpleSolver::step). Measured, sphere-wall-bounce:
  // mass residual 353 U_ref after the jump step with 20 outer iterations and
  // the sphere kicked up by 26% the step after; 0.85 with 200, a smooth decay.
  bool tight_iteration() const;
  // The flat indices of fx and fy that rigidify() may change within a step:
  // the covers' faces, with their periodic images, as indices into s.fx.data()
  // and s.fy.data() (AndersonMixer).
  void force_faces(const FlowState& s, std::vector<std::size_t>& fx, std::vector<std::size_t>& fy) const;
  // The step to retry with after an overshoot of a step of length dt.
  double retry_time_step(double dt) const { return overshoot_ * dt; }

  // The density fields of eq 2.17 through phi.
  void fill_density(const Grid& g, Material& m) const;
  // Sets u = u_P on the faces the particles cover (a rigid initial state).
  void impose_rigid_velocity(const Grid& g, FlowState& s) const;
  // Start of a time step of length dt: remembers U^n, omega^n for the force and the position update.
  void begin_step(double dt);
  // A Galilean change of frame: adds du to every particle's velocity along
  // axis 1 or 2 (and to the remembered U^n, so that M dU/dt is unchanged).
  void shift_velocity(int axis, double du);
  // One rigidity iteration on s.fx, s.fy: the particles' velocities (eq 3.7),
  // the contacts' constraint on them (eqs 4.1-4.14), the force (eqs 3.3-3.5).
  // Returns the rigidity residual max phi |u - u_P| / u_ref before the update.
  double rigidify(const Grid& g, const MomentumResult& mr, const Material& m, double u_ref, FlowState& s);
  // End of a converged time step: the diagnostics, the new positions (CN:
  // the mean of U^n and U^{n+1}), phi at the new positions; the contacts'
  // normal force, their end (N <= 0, or after the jump), new contacts.
  // NumericalError if a particle touches a body without [collision].
  void end_step(const Grid& g, const Material& m, const FlowState& s, double dt, double t);

  // After the particles moved: the rigidity force carried to the next step as
  // its first F* is cut to the faces the particles now cover (a face the
  // particle left must not keep forcing the fluid), and for a free particle
  // the net force and torque the cut left are removed (the rigid fit of
  // F / (rho_P phi), subtracted), so eq 3.8 still holds; in contact all but
  // the contact forces (equal and opposite on a pair) are removed.
  void carry_force(const Grid& g, FlowState& s) const;
  // The jump with CollisionSettings::Jump::free, after begin_step: a contact
  // caught in the last step sets the bodies' normal velocities (eqs 4.9-4.10) and
  // adds their change to the fluid they cover (phi-weighted, the bodies'
  // momentum), and ends; the next step's flow solve takes the fluid's
  // reaction out of them. Its impulse is the momentum change of body a.
  void jump_free(const Grid& g, FlowState& s);

  const CellField& cell_fraction() const { return phi_cell_; }  // sum over particles (output)

 private:
  struct Entry {  // one face a particle covers
    int i, j;
    double w;     // phi dV
    double phi;
    double d1, d2;  // face node minus particle centre
    double share = 1.0;  // phi over the sum of phi of the covers forcing this face (share_faces)
  };
  struct Cover {
    std::vector<Entry> u, v;      // the faces the rigidity force acts on
    std::vector<Entry> all_u, all_v;  // every face with phi > 0 (the density)
  };
  void compute_cover(const Grid& g, std::size_t k);
  // Eq 3.7's moments of the face values fu(e), fv(e) over particle k's cover:
  // the 3x3 normal matrix A and right-hand side b (weights phi dV, or rho dV).
  template <class FU, class FV>
  void moments(std::size_t k, FU&& fu, FV&& fv, const Material* by_density, Eigen::Matrix3d& A,
               Eigen::Vector3d& b) const;
  // §4: the rows of the active contacts (target: the jump's w or 0).
  std::vector<ContactRow> contact_rows(bool velocities) const;
  // (U1, U2, omega) of every particle with the active contacts' constraint applied.
  std::vector<Eigen::Vector3d> contact_velocities() const;
  void constrain_contact_velocities();
  double update_rigidity_force(const Grid& g, const MomentumResult& mr, const Material& m, double u_ref, FlowState& s);
  // The parts of end_step, in its order: the velocities of the converged
  // iterate, the holds and hydrodynamic forces, the contacts' N and ends,
  // the position update, the gaps and the domain, the new contacts.
  void fit_final_velocities(const FlowState& s);
  void measure_forces(const Grid& g, const Material& m, const FlowState& s, double dt, double t);
  void update_contacts(double t, double dt);
  void move(double dt, double t);
  void check_positions(double t);
  void detect_contacts(double t, double dt);
  // A possible contact of particle a: with a wall side (b < 0) or particle b.
  struct Approach {
    int a, b;
    Eigen::Vector2d n;   // unit normal from a to b
    double gap, w, acc;  // gap, relative normal velocity n.(U_b - U_a), its rate
  };
  std::vector<Approach> approaches() const;
  bool in_contact(int a, int b) const;  // a with body b (a wall when b < 0)
  bool in_any_contact(int k) const;
  std::vector<std::size_t> active_contacts() const;  // indices into contacts_
  // N of the contacts act (eq 4.6) from the particles' net forces: the
  // least-squares split of the free particles' nets along the normals.
  Eigen::VectorXd split_contact_forces(const std::vector<Eigen::Vector2d>& net, const std::vector<std::size_t>& act) const;
  // After the particles moved: their covers, the films drained, the shares and phi_cell.
  void refresh_covers(const Grid& g, bool all);
  void drain_films(const Grid& g);
  // A face two covers force counts for each in proportion to its phi: the
  // particles' sums of the rigidity force then add up to the sum over the faces.
  void share_faces(const Grid& g);
  void refresh_cell_fraction(const Grid& g);
  // Eq 3.7's fit of the face values a(i, j) (x-faces), b(i, j) (y-faces), divided by `scale` face-wise if given.
  // Weights phi dV (eq 3.7), or rho dV of the whole face (by_density: the zero-sum projection of an increment).
  void rigid_fit(const XFaceField& a, const YFaceField& b, std::size_t k, double& U1, double& U2, double& W,
                 const Material* by_density = nullptr) const;
  void rigid_fit(const FlowState& s, std::size_t k, double& U1, double& U2, double& W) const {
    rigid_fit(s.u, s.v, k, U1, U2, W);
  }
  double gap_of(std::size_t k) const;
  // Sub-grid lubrication (collision.hpp): the nearest axial wall of particle
  // k, s = +1 below it (h = c1 - R - lo1) or -1 above it, and the gap h.
  void axial_wall(std::size_t k, double& s, double& h) const;
  // The film force the grid misses over this step (whole body, along axis 1),
  // from the gap reached so far to the one at the end of the step.
  double lubrication_force(std::size_t k, double mu) const;
  // The film model's force (film.hpp) over this step, the same way, were the
  // body's velocity U1 at the end of the step (elastic: with the ehd part).
  double film_force(std::size_t k, double mu, double U1, bool elastic) const;
  // That force solved together with the body's response (film.cpp).
  double solve_film_force(const Grid& g, std::size_t k, double mu) const;
  double film_floor() const;  // the smallest gap the film integral takes
  double film_end_gap(std::size_t k, double side, double h, double U1) const;  // the CN end gap, above the floor
  // The "ehd" film's elastic part of that impulse (F_elastic - F_rigid) dt.
  double ehd_impulse(double H0, double H1, double mu) const;
  // End of a step: the elastic film takes the step's path, engages below h_f, and lets go above it.
  void advance_ehd(double mu);
  // Adds the change of that force to the particle's cover (a uniform
  // acceleration, like gravity), so that it acts on the body.
  void lubricate(const Grid& g, const Material& m, FlowState& s);
  void add_axial_force(const Grid& g, const Cover& c, double rho_p, double F, XFaceField& fx) const;
  double cover_mass(const Grid& g, const Cover& c, double rho_p) const;  // sum rho_P phi dV over the u-faces

  Geometry geometry_ = Geometry::planar;
  Boundary bc_;
  double lo1_ = 0, hi1_ = 0, lo2_ = 0, hi2_ = 0;
  WallGaps walls_;  // every particle-wall gap (wall_gaps.hpp)
  double rho_f_ = 1, gravity1_ = 0, gravity2_ = 0;
  RigiditySettings set_;
  std::vector<ParticleState> p_;
  std::vector<Cover> cover_;
  std::vector<double> u1_old_, u2_old_, om_old_;  // U^n: the momentum balance (F_h)
  std::vector<double> u1_pos_, u2_pos_;           // U^n after a contact's jump: the position update
  CollisionSettings col_;
  FilmSettings film_;
  std::shared_ptr<const FilmTable> film_table_;  // lambda_grid of particle 1 (film models other than none)
  // "ehd": the film solver below h_f (engaged: ehd_ set), in its units x0 = h_f, V0 the approach speed then.
  std::optional<reduced::EhdFilm> ehd_;
  double ehd_hf_ = 0, ehd_V0_ = 0;
  mutable reduced::EhdFilm::Step ehd_trial_;  // the last step tried (film_force), accepted by advance_ehd
  mutable double ehd_trial_H1_ = -1, ehd_trial_dt_ = -1;
  double window_ = 0;                             // the catch window (collision.hpp)
  std::vector<Contact> contacts_;
  std::vector<double> gap0_;  // approaches()' gaps at the start of the step
  double dt_ = 0;                                  // this step's length (begin_step)
  std::vector<double> lub_force_;                  // the film force applied in this step (on the cover)
  std::vector<char> lub_active_;                   // free and not in contact at the start of the step
  double overshoot_ = 0;  // > 0 after a step that went past the window: the factor for dt
  std::vector<std::vector<double>> qu_, qv_;      // scratch: each particle's increments on its cover
  CellField phi_cell_;
};

}  // namespace bouncekit::cfd
