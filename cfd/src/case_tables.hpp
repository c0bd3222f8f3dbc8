#pragma once
// The readers of a CFD case file's tables after [grid] (case_tables.cpp), in
// the order load_case (case.cpp) calls them. Each appends its entries to
// c.parameters, whose order is the physics hash's.
#include <string>
#include <vector>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/toml_input.hpp"

namespace bouncekit::cfd::detail {

// Where the particles' tables and [collision] h_min are, for the errors of
// the checks made after every table is read.
struct CaseWhere {
  std::vector<std::string> particle;
  std::string h_min;
};

std::string exact(double v);  // %.17g: the parameters' text, and so the hash's

void read_fluid(TomlReader& root, CfdCase& c);
double read_boundaries(TomlReader& root, CfdCase& c);  // the largest boundary speed
void read_time(TomlReader& root, CfdCase& c);
void read_simple(TomlReader& root, double u_bc, CfdCase& c);
void read_output(TomlReader& root, CfdCase& c);
void read_gravity(TomlReader& root, CfdCase& c);
void read_particles(TomlReader& root, CfdCase& c, CaseWhere& at);
void read_dlm(TomlReader& root, CfdCase& c);
void read_collision(TomlReader& root, CfdCase& c, CaseWhere& at);
// Particles may not overlap, nor (with [collision]) start closer than h_min to each other or a wall.
void check_initial_gaps(const CfdCase& c, const CaseWhere& at);
void read_frame(TomlReader& root, CfdCase& c);

}  // namespace bouncekit::cfd::detail
