// core: atomic output files and the case-file reader.
#define BOOST_TEST_MODULE core
#include <boost/test/unit_test.hpp>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/toml_input.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using bouncekit::test::read_text;
using bouncekit::test::TempDir;
using bouncekit::test::write_text;

BOOST_AUTO_TEST_SUITE(atomic_file)

BOOST_AUTO_TEST_CASE(uncommitted_leaves_nothing) {
  TempDir dir;
  {
    bouncekit::AtomicFile f(dir / "out.csv");
    f.stream() << "half a line";
    // While open, only the hidden temporary exists, never the target.
    BOOST_TEST(!fs::exists(dir / "out.csv"));
    BOOST_TEST(dir.entries().size() == 1u);
  }
  BOOST_TEST(dir.entries().empty());  // no file, no temporary
}

BOOST_AUTO_TEST_CASE(commit_writes_target_only) {
  TempDir dir;
  {
    bouncekit::AtomicFile f(dir / "out.csv");
    f.stream() << "a,b\n1,2\n";
    f.commit();
    BOOST_TEST(f.target() == dir / "out.csv");
  }
  BOOST_TEST(read_text(dir / "out.csv") == "a,b\n1,2\n");
  BOOST_TEST(dir.entries() == std::vector<std::string>{"out.csv"}, boost::test_tools::per_element());
}

// Replacing an existing file: readers see the old content until commit, the
// new one after it, and never a mixture.
BOOST_AUTO_TEST_CASE(replace_is_all_or_nothing) {
  TempDir dir;
  const auto target = dir / "result.json";
  write_text(target, "old");
  {
    bouncekit::AtomicFile f(target);
    f.stream() << std::string(100000, 'x');
    f.stream().flush();
    BOOST_TEST(read_text(target) == "old");
  }  // abandoned
  BOOST_TEST(read_text(target) == "old");
  BOOST_TEST(dir.entries().size() == 1u);
  {
    bouncekit::AtomicFile f(target);
    f.stream() << "new";
    BOOST_TEST(read_text(target) == "old");
    f.commit();
    BOOST_TEST(read_text(target) == "new");
  }
  BOOST_TEST(dir.entries() == std::vector<std::string>{"result.json"}, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(write_file_atomic_and_parent_directories) {
  TempDir dir;
  const auto target = dir / "a" / "b" / "c.txt";
  bouncekit::write_file_atomic(target, "content");
  BOOST_TEST(read_text(target) == "content");
  BOOST_TEST(fs::is_directory(dir / "a" / "b"));
  BOOST_TEST(std::distance(fs::directory_iterator(dir / "a" / "b"), fs::directory_iterator()) == 1);
}

BOOST_AUTO_TEST_CASE(unwritable_locations_throw_io_error) {
  TempDir dir;
  write_text(dir / "plain", "x");
  // A parent that is a regular file cannot become a directory.
  BOOST_CHECK_THROW(bouncekit::AtomicFile(dir / "plain" / "out.csv"), bouncekit::IoError);
  BOOST_CHECK_THROW(bouncekit::ensure_directory(dir / "plain"), bouncekit::IoError);
  BOOST_CHECK_THROW(bouncekit::write_file_atomic(dir / "plain" / "x" / "y.txt", "z"), bouncekit::IoError);
  try {
    bouncekit::AtomicFile f(dir / "plain" / "out.csv");
  } catch (const bouncekit::IoError& e) {
    BOOST_TEST(std::string(e.what()).find("plain") != std::string::npos);  // names the path
  }
  BOOST_TEST(dir.entries() == std::vector<std::string>{"plain"}, boost::test_tools::per_element());
  BOOST_TEST(read_text(dir / "plain") == "x");
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(toml_reader)

namespace {
struct Doc {
  TempDir dir;
  fs::path file;
  toml::table table;
  explicit Doc(const std::string& text) : file(dir / "case.toml") {
    write_text(file, text);
    table = bouncekit::load_toml_file(file);
  }
};
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const bouncekit::InputError& e) {
    return e.what();
  }
  return "";
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

BOOST_AUTO_TEST_CASE(reads_values_and_defaults) {
  Doc d("x = 1.5\nn = 3\nname = \"fit\"\nwhole = 2\n");
  bouncekit::TomlReader r(d.table, d.file);
  BOOST_TEST(r.real("x", 0.0, 2.0) == 1.5);
  BOOST_TEST(r.real("whole", 0.0, 5.0) == 2.0);  // an integer is accepted as a real
  BOOST_TEST(r.integer("n", 1, 10, 7) == 3);
  BOOST_TEST(r.choice("name", {"fit", "constant"}) == "fit");
  BOOST_TEST(r.real("absent", 0.0, 1.0, 0.25) == 0.25);
  BOOST_TEST(r.integer("absent_int", 1, 10, 7) == 7);
  BOOST_TEST(r.choice("absent_choice", {"a", "b"}, std::string("b")) == "b");
  BOOST_TEST(r.has("x"));
  BOOST_TEST(!r.has("absent"));
  BOOST_CHECK_NO_THROW(r.reject_unknown_keys());  // every key was read
}

BOOST_AUTO_TEST_CASE(reject_unknown_keys_names_key_and_position) {
  Doc d("x = 1.5\n\ntypo_key = 2\n");
  bouncekit::TomlReader r(d.table, d.file);
  (void)r.real("x", 0.0, 2.0);
  const std::string msg = message_of([&] { r.reject_unknown_keys(); });
  BOOST_TEST(contains(msg, d.file.string() + ":3:"), msg);
  BOOST_TEST(contains(msg, "typo_key"), msg);
  // The prefix names nested tables.
  bouncekit::TomlReader nested(d.table, d.file, "solver.");
  (void)nested.real("x", 0.0, 2.0);
  (void)nested.real("typo_key", 0.0, 5.0);
  BOOST_CHECK_NO_THROW(nested.reject_unknown_keys());
  bouncekit::TomlReader nested2(d.table, d.file, "solver.");
  (void)nested2.real("x", 0.0, 2.0);
  const std::string m2 = message_of([&] { nested2.reject_unknown_keys(); });
  BOOST_TEST(contains(m2, "'solver.typo_key'"), m2);
}

BOOST_AUTO_TEST_CASE(range_and_type_errors) {
  Doc d("x = 1.5\nn = 2.5\ns = 3\nbig = 12\ninfinite = inf\n");
  bouncekit::TomlReader r(d.table, d.file);
  std::string m = message_of([&] { (void)r.real("x", 0.0, 1.0); });
  BOOST_TEST(contains(m, ":1:"), m);
  BOOST_TEST(contains(m, "'x'"), m);
  BOOST_TEST(contains(m, "1.5"), m);
  BOOST_TEST(contains(m, "[0, 1]"), m);
  m = message_of([&] { (void)r.integer("n", 1, 10, 1); });
  BOOST_TEST(contains(m, ":2:"), m);
  BOOST_TEST(contains(m, "integer"), m);
  m = message_of([&] { (void)r.choice("s", {"a", "b"}); });
  BOOST_TEST(contains(m, "'s'"), m);
  BOOST_TEST(contains(m, "string"), m);
  m = message_of([&] { (void)r.integer("big", 1, 10, 1); });
  BOOST_TEST(contains(m, ":4:"), m);
  BOOST_TEST(contains(m, "12"), m);
  m = message_of([&] { (void)r.real("infinite", -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()); });
  BOOST_TEST(contains(m, "'infinite'"), m);  // a non-finite value is never accepted
  m = message_of([&] { (void)r.real("missing", 0.0, 1.0); });
  BOOST_TEST(contains(m, "missing"), m);
  BOOST_TEST(contains(m, d.file.string()), m);
  BOOST_TEST(r.where("x") == d.file.string() + ":1:5: key 'x'");  // the position of the value
}

BOOST_AUTO_TEST_CASE(load_rejects_bytes_and_syntax) {
  TempDir dir;
  const auto f = dir / "bad.toml";
  write_text(f, "a = 1\nb = \"\xe2\x82\xac\"\n");
  std::string m = message_of([&] { (void)bouncekit::load_toml_file(f); });
  BOOST_TEST(contains(m, f.string() + ":2:6:"), m);
  BOOST_TEST(contains(m, "0xe2"), m);
  write_text(f, "a = 1\x7f\n");
  m = message_of([&] { (void)bouncekit::load_toml_file(f); });
  BOOST_TEST(contains(m, ":1:6:"), m);
  write_text(f, "a = 1\n[b\nc = 2\n");
  m = message_of([&] { (void)bouncekit::load_toml_file(f); });
  BOOST_TEST(contains(m, f.string() + ":2:"), m);
  write_text(f, "a =\t1\r\nb = 2\r\n");  // tab, CR LF are fine
  BOOST_CHECK_NO_THROW(bouncekit::load_toml_file(f));
  m = message_of([&] { (void)bouncekit::load_toml_file(dir / "absent.toml"); });
  BOOST_TEST(contains(m, "absent.toml"), m);
}

BOOST_AUTO_TEST_SUITE_END()
