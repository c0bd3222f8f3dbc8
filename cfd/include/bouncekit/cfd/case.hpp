#pragma once
// A CFD case file (TOML), validated on load: unknown keys, ranges and the
// units are checked, and every error names file:line:column and the key.
// Its tables: units, [grid] (case_grid.hpp), [fluid], [boundary.<side>]
// (boundary.hpp), [time], [simple], [output], [gravity], [[particle]], [dlm]
// (particles.hpp), [collision] (collision.hpp), [film] (film.hpp), [frame]
// (moving_frame.hpp). Every key with its default, range and implementing file:
// docs/input.md (tests/unit/test_input_doc.cpp keeps the two in step).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bouncekit/cfd/boundary.hpp"
#include "bouncekit/cfd/grid.hpp"
#include "bouncekit/cfd/moving_frame.hpp"
#include "bouncekit/cfd/particles.hpp"
#include "bouncekit/cfd/simple.hpp"

namespace bouncekit::cfd {

struct CfdCase {
  std::filesystem::path file;
  std::string units;
  Grid grid;
  double density = 1, viscosity = 0.01;
  Boundary boundary;
  // [time]
  std::optional<double> dt;  // fixed step, or (when empty) from the CFL number
  double cfl = 0.5, dt_max = 1.0;
  bool steady = false;
  double tol = 1e-5;                            // steady: on max |du| / dt
  double t_end = 0;                             // transient: the end time; steady: a time limit (0: none)
  long max_steps = 1000000;
  SimpleSettings simple;
  double u_ref = 1.0;                           // velocity scale of the residuals
  // [output], intervals in steps, 0 = never
  long every_timeseries = 1, every_vtk = 0, every_checkpoint = 0;
  double gravity1 = 0, gravity2 = 0;
  std::vector<ParticleSpec> particles;
  FrameSpec frame;  // [frame]: a moving computational domain (disabled by default)
  // Parsed values as (key, value) text, in a fixed order: recorded in every
  // output; the physics hash covers all but the end of the run (t_end,
  // max_steps), so a run may be extended with --resume.
  std::vector<std::pair<std::string, std::string>> parameters;
  std::string physics_hash;  // FNV-1a 64 of the parameters, hex
  // The same without collision.h_min, collision.e_dc, collision.lubrication_cutoff, collision.jump and the output
  // intervals (which do not change the solution): a run may branch
  // from another's checkpoint taken before any contact (RunOptions::branch_from).
  std::string branch_hash;

  explicit CfdCase(Grid g) : grid(std::move(g)) {}
};

CfdCase load_case(const std::filesystem::path& file);
// The same from a case file's text (`name` stands for the file in messages).
CfdCase load_case_text(const std::string& text, const std::filesystem::path& name);

// A case with another film model (film.hpp): its parameters and hashes
// follow, as if the file had said so. InputError if the model does not apply.
void set_film(CfdCase& c, const FilmSettings& film);
// The physics and branch hashes from c.parameters (after a change to them).
void rehash(CfdCase& c);

}  // namespace bouncekit::cfd
