// docs/input.md lists every case-file key the parsers accept, and no other.
// The accepted keys come from the parsers themselves (TomlReader's accepted-
// key observer, core/toml_input.hpp) while they read every case file of
// verify/cases and the cases below, which reach the optional branches no
// shipped case takes (cfl, a moving frame, the ehd film, ...). A key behind a
// branch none of them reaches is not seen: give such a key a case here.
#define BOOST_TEST_MODULE input_doc
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "bouncekit/cfd/case.hpp"
#include "bouncekit/reduced/dimensional.hpp"
#include "bouncekit/toml_input.hpp"

using namespace bouncekit;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = BOUNCEKIT_SOURCE_DIR;

// The backticked keys in the first column of the tables of one "## " section.
std::set<std::string> documented_keys(const std::string& heading_start) {
  std::ifstream in(kSource / "docs" / "input.md");
  BOOST_REQUIRE(in);
  std::set<std::string> keys;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line.rfind("## " + heading_start, 0) == 0;
    if (!inside || line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find(" |", 1) - 1);
    for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', cell.find('`', a + 1) + 1)) {
      const std::size_t b = cell.find('`', a + 1);
      keys.insert(cell.substr(a + 1, b - a - 1));
      if (cell.find('`', b + 1) == std::string::npos) break;
    }
  }
  return keys;
}

// Whether the page lists `path` or, for a table, a key inside it.
bool listed(const std::set<std::string>& doc, const std::string& path) {
  if (doc.count(path)) return true;
  const auto it = doc.lower_bound(path + ".");
  return it != doc.end() && it->rfind(path + ".", 0) == 0;
}

void compare(const std::set<std::string>& doc, const std::set<std::string>& accepted, const std::string& what) {
  for (const std::string& key : accepted)
    BOOST_TEST(listed(doc, key), what << " parser accepts '" << key << "', which docs/input.md does not list");
  for (const std::string& key : doc)
    BOOST_TEST(accepted.count(key) == 1, "docs/input.md lists '" << key << "', which no " << what
                                                                 << " case accepted (stale, or give it a case here)");
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "bouncekit-test-input-doc";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kBoundaryAxi = R"(
[boundary.west]
kind = "wall"
[boundary.east]
kind = "wall"
[boundary.south]
kind = "symmetry_axis"
[boundary.north]
kind = "wall"
)";

// A planar channel with every [simple], [dlm], [output] and particle key, a
// CFL step, a steady march, segments with an origin, and a moving frame.
const std::string kPlanar = R"(units = "CGS"
[grid]
geometry = "planar"
max_cells = 1000
[grid.x]
origin = 0.0
segments = [{length = 1.0, cells = 8, ratio = 1.0}]
[grid.y]
segments = [{length = 4.0, cells = 32}]
[fluid]
density = 1.0
viscosity = 0.1
[boundary.west]
kind = "wall"
tangential = 0.0
[boundary.east]
kind = "wall"
[boundary.south]
kind = "inflow"
normal = 1.0
tangential = 0.0
[boundary.north]
kind = "outflow"
[time]
cfl = 0.5
dt_max = 0.01
steady = true
tol = 1e-5
t_end = 1.0
max_steps = 10
[simple]
alpha_u = 0.8
alpha_p = 0.8
max_outer = 5
max_sweeps = 6
sweep_reduction = 0.01
tol_mass = 1e-6
tol_velocity = 1e-6
simplec = true
viscous_pressure = false
anderson = 0
theta = 1.0
u_ref = 1.0
[output]
timeseries = 1
vtk = 0
checkpoint = 0
[gravity]
x = 0.0
y = -981.0
[[particle]]
radius = 0.2
density = 1.5
x = 0.5
y = 2.0
motion = "free"
u = 0.0
v = 0.0
omega = 0.0
moves = true
[[particle]]
radius = 0.2
density = 1.5
x = 0.5
y = 3.0
motion = "prescribed"
moves = false
stop_time = 1.0
[dlm]
relaxation = 0.5
tol = 1e-6
min_fraction = 0.0
rim = "blended"
rim_resistance = 10.0
inertia = "rigid"
[frame]
follow = 1
axis = "y"
relaxation = 20.0
)";

// A sphere above a wall: every [collision] key, the sub-grid lubrication.
const std::string kCollision = std::string(R"(units = "CGS"
[grid]
geometry = "axisymmetric"
[grid.z]
refined = {lo = 0.0, hi = 4.0, focus = 0.0, band = 1.0, fine = 0.05, coarse = 0.5, growth = 1.2}
[grid.r]
refined = {lo = 0.0, hi = 2.0, focus = 0.0, band = 0.5, fine = 0.05, coarse = 0.5, growth = 1.2}
[fluid]
density = 0.935
viscosity = 0.1
[time]
dt = 1e-4
t_end = 0.01
[[particle]]
radius = 0.15
density = 7.8
z = 1.0
r = 0.0
[collision]
h_min = 1e-4
e_dc = 0.97
catch_fraction = 0.01
drain_wall_layer = true
jump = "held"
lubrication_cutoff = 1e-3
[film]
model = "none"
)") + kBoundaryAxi;

// The ehd film: one solid a material, the other E and nu, and h_f.
std::string ehd_case(bool particle_material) {
  std::string film = particle_material ? "particle = \"steel\"\nwall_E = 6.3e11\nwall_nu = 0.23\n"
                                       : "particle_E = 2.0e12\nparticle_nu = 0.3\nwall = \"glass\"\n";
  return std::string(R"(units = "CGS"
[grid]
geometry = "axisymmetric"
[grid.z]
refined = {lo = 0.0, hi = 4.0, focus = 0.0, band = 1.0, fine = 0.05, coarse = 0.5, growth = 1.2}
[grid.r]
refined = {lo = 0.0, hi = 2.0, focus = 0.0, band = 0.5, fine = 0.05, coarse = 0.5, growth = 1.2}
[fluid]
density = 0.935
viscosity = 0.1
[time]
dt = 1e-4
t_end = 0.01
[[particle]]
radius = 0.15
density = 7.8
z = 1.0
[collision]
h_min = 1e-4
e_dc = 0.97
[film]
model = "ehd"
h_f = 0.0
)") + film + kBoundaryAxi;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_key_the_cfd_parser_accepts_is_in_docs_input_md) {
  std::set<std::string> accepted;
  set_accepted_key_observer([&](const std::string& path) { accepted.insert(path); });
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kSource / "verify" / "cases")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".toml" || name.rfind("reduced-", 0) == 0) continue;
    cfd::load_case(e.path());
    ++files;
  }
  for (const auto& [name, text] : {std::pair{"planar.toml", kPlanar}, std::pair{"collision.toml", kCollision},
                                   std::pair{"ehd1.toml", ehd_case(true)}, std::pair{"ehd2.toml", ehd_case(false)}})
    cfd::load_case(write(name, text));
  set_accepted_key_observer({});
  BOOST_TEST(files >= 20);  // the shipped cases were read (28 when written)
  compare(documented_keys("CFD case files"), accepted, "the CFD");
}

BOOST_AUTO_TEST_CASE(every_key_the_reduced_parser_accepts_is_in_docs_input_md) {
  std::set<std::string> accepted;
  set_accepted_key_observer([&](const std::string& path) { accepted.insert(path); });
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(kSource / "verify" / "cases"))
    if (e.path().filename().string().rfind("reduced-", 0) == 0) {
      reduced::load_case(e.path());
      ++files;
    }
  set_accepted_key_observer({});
  BOOST_TEST(files >= 1);
  compare(documented_keys("Reduced-model case files"), accepted, "the reduced-model");
}
