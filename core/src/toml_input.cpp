#include "bouncekit/toml_input.hpp"

#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "bouncekit/error.hpp"
#include "bouncekit/number.hpp"

namespace bouncekit {
namespace fs = std::filesystem;

namespace {
std::string position(const fs::path& file, const toml::source_region& src) {
  std::ostringstream s;
  s << file.string();
  if (src.begin.line > 0) s << ':' << src.begin.line << ':' << src.begin.column;
  return s.str();
}

// Two places where toml++ 3.3 parses on with a broken precondition (an
// assertion in debug builds, an unchecked assumption in optimised clang
// builds; both found by fuzz/fuzz_case_reader): a table header without a key
// ("[&a]", "[[[1]]]", "[[="; fixed upstream, marzer/tomlplusplus PR 301), and
// a '}' where an array's next element should start ("a = [}]"). Both are
// refused here first. A header is a '[' that starts a line outside any value
// (a multi-line array's lines start with '[' too), so strings, comments and
// the brackets of values are followed on the way.
void check_brackets(const std::string& text, const fs::path& path) {
  auto key_start = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '"' || c == '\'' || c == ']';
  };
  auto blank = [](char c) { return c == ' ' || c == '\t'; };
  std::vector<char> open;   // brackets and braces open in values, innermost last
  bool line_start = true;   // only blanks so far on this line
  bool in_header = false;   // between a header's '[' and its ']'
  unsigned line = 1;
  std::size_t line_begin = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line, line_begin = i + 1, line_start = true, in_header = false;
      continue;
    }
    if (blank(c) || c == '\r') continue;
    const bool first = line_start;
    line_start = false;
    if (c == '#') {  // a comment, to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {  // a string: basic (with escapes) or literal, one line or three quotes
      const bool triple = text.compare(i, 3, std::string(3, c)) == 0;
      const std::string end = triple ? std::string(3, c) : std::string(1, c);
      for (i += end.size(); i < text.size(); ++i) {
        if (c == '"' && text[i] == '\\') { ++i; continue; }
        if (text[i] == '\n') {
          if (!triple) break;  // unterminated: toml++ reports it
          ++line, line_begin = i + 1;
        }
        if (text.compare(i, end.size(), end) == 0) { i += end.size() - 1; break; }
      }
    } else if (c == '[' && first && open.empty()) {  // where toml++ reads a table header
      std::size_t j = i + 1;
      while (j < text.size() && blank(text[j])) ++j;
      if (j < text.size() && text[j] == '[' && j == i + 1)
        for (++j; j < text.size() && blank(text[j]);) ++j;
      if (j < text.size() && !key_start(text[j])) {
        std::ostringstream m;
        m << path.string() << ':' << line << ':' << (j - line_begin + 1)
          << ": a table header must start with a key, as in [grid] or [[particle]]";
        throw InputError(m.str());
      }
      i = j - 1;
      in_header = true;
    } else if (c == ']' && in_header) {
      in_header = false;
    } else if (c == '[' || c == '{') {
      open.push_back(c);
    } else if ((c == ']' || c == '}') && !open.empty()) {
      if (c == '}' && open.back() == '[') {
        std::ostringstream m;
        m << path.string() << ':' << line << ':' << (i - line_begin + 1) << ": '}' inside an array (close it with ']')";
        throw InputError(m.str());
      }
      open.pop_back();
    }
  }
}

// toml++ reads a float literal below the smallest double as 0 or a subnormal
// without a word ("h_f = 1e-400" would become 0, a default), and reads
// hexadecimal, octal and binary integers. A case file's numbers follow the
// command line's rules (number.hpp): each such literal is refused with its
// file:line:column and key. Infinities and NaN are left to the range checks.
class NumberCheck {
 public:
  NumberCheck(const std::string& text, const fs::path& path) : text_(text), path_(path) {
    line_begin_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_begin_.push_back(i + 1);
  }

  void walk(const toml::node& n, const std::string& key) const {
    if (const toml::table* t = n.as_table()) {
      for (const auto& [k, v] : *t) walk(v, (key.empty() ? "" : key + ".") + std::string(k.str()));
    } else if (const toml::array* a = n.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) walk((*a)[i], key + "[" + std::to_string(i + 1) + "]");
    } else if (const auto d = n.value_exact<double>(); d && std::isfinite(*d) && std::abs(*d) < DBL_MIN) {
      std::string lit = literal(n), why;
      std::erase(lit, '_');  // TOML's digit separators
      if (!parse_decimal(lit, &why)) fail(n, key, "'" + lit + "' " + why);
    } else if (n.is_integer()) {
      const std::string lit = literal(n);
      const std::size_t i = !lit.empty() && (lit[0] == '+' || lit[0] == '-') ? 1 : 0;
      if (lit.size() > i + 1 && lit[i] == '0' && std::isalpha(static_cast<unsigned char>(lit[i + 1])))
        fail(n, key, "'" + lit + "' is not a decimal integer (no hexadecimal, octal or binary)");
    }
  }

 private:
  // The literal at the node's position: up to the next space, comma, bracket or comment.
  std::string literal(const toml::node& n) const {
    const auto& b = n.source().begin;
    if (b.line == 0 || b.line > line_begin_.size()) return {};
    std::size_t i = line_begin_[b.line - 1] + (b.column > 0 ? b.column - 1 : 0), j = i;
    while (j < text_.size() && !std::strchr(" \t\r\n,]}#", text_[j])) ++j;
    return i < text_.size() ? text_.substr(i, j - i) : std::string();
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& what) const {
    throw InputError(position(path_, n.source()) + ": key '" + key + "': " + what);
  }
  const std::string& text_;
  const fs::path& path_;
  std::vector<std::size_t> line_begin_;
};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

toml::table load_toml_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a directory, not a case file");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(path.string() + ": not a regular file, so not a case file");
  if (const auto size = fs::file_size(path, ec); !ec && size > kMaxCaseFileBytes)
    throw InputError(path.string() + ": " + std::to_string(size) + " bytes, larger than a case file can be (" +
                     std::to_string(kMaxCaseFileBytes) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open case file (missing or unreadable)");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_toml_text(buf.str(), path);
}

toml::table parse_toml_text(const std::string& text, const fs::path& path) {
  if (text.size() > kMaxCaseFileBytes)
    throw InputError(path.string() + ": " + std::to_string(text.size()) + " bytes, larger than a case file can be (" +
                     std::to_string(kMaxCaseFileBytes) + " bytes)");

  // toml++ 3.3 has undefined behaviour on some non-ASCII and control bytes
  // (upstream #190, #295); refuse them before the parser sees them.
  unsigned line = 1, col = 1;
  for (unsigned char c : text) {
    const bool control = c < 0x20 && c != '\t' && c != '\n' && c != '\r';
    if (c >= 0x80 || control || c == 0x7f) {
      std::ostringstream s;
      s << path.string() << ':' << line << ':' << col << ": byte 0x" << std::hex << int(c)
        << " not accepted (case files are plain ASCII: no control characters, no non-ASCII bytes)";
      throw InputError(s.str());
    }
    if (c == '\n') { ++line; col = 1; } else { ++col; }
  }
  check_brackets(text, path);
  toml::table doc;
  try {
    doc = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(position(path, e.source()) + ": malformed TOML: " + std::string(e.description()));
  }
  NumberCheck(text, path).walk(doc, "");
  return doc;
}

namespace {
thread_local AcceptedKeyObserver accepted_key_observer;

// "particle[2].radius" -> "particle.radius"
std::string without_indices(const std::string& path) {
  std::string out;
  bool in_index = false;
  for (char ch : path) {
    if (ch == '[') in_index = true;
    if (!in_index) out += ch;
    if (ch == ']') in_index = false;
  }
  return out;
}
}  // namespace

void set_accepted_key_observer(AcceptedKeyObserver observer) { accepted_key_observer = std::move(observer); }

TomlReader::TomlReader(const toml::table& table, fs::path file, std::string prefix)
    : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

const toml::node* TomlReader::lookup(const std::string& key) const {
  used_.insert(key);
  return table_.get(key);
}

bool TomlReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  auto b = n->value_exact<bool>();
  if (!b) throw InputError(where(key) + ": expected true or false");
  return *b;
}

bool TomlReader::has(const std::string& key) const { return table_.contains(key); }

std::string TomlReader::where(const std::string& key) const {
  const toml::node* n = table_.get(key);
  const std::string pos = n ? position(file_, n->source()) : file_.string();
  return pos + ": key '" + prefix_ + key + "'";
}

double TomlReader::real(const std::string& key, double lo, double hi) {
  const toml::node* n = lookup(key);
  if (!n) throw InputError(file_.string() + ": missing required key '" + prefix_ + key + "' (accepted range [" +
                           fmt(lo) + ", " + fmt(hi) + "])");
  double v;
  if (auto d = n->value_exact<double>()) v = *d;
  else if (auto i = n->value_exact<int64_t>()) v = double(*i);
  else throw InputError(where(key) + ": expected a number");
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(where(key) + ": value " + fmt(v) + " outside accepted range [" + fmt(lo) + ", " + fmt(hi) + "]");
  return v;
}

double TomlReader::real(const std::string& key, double lo, double hi, double fallback) {
  if (!has(key)) { used_.insert(key); return fallback; }
  return real(key, lo, hi);
}

long long TomlReader::integer(const std::string& key, long long lo, long long hi, long long fallback) {
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  auto i = n->value_exact<int64_t>();
  if (!i) throw InputError(where(key) + ": expected an integer");
  if (*i < lo || *i > hi)
    throw InputError(where(key) + ": value " + std::to_string(*i) + " outside accepted range [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]");
  return *i;
}

long long TomlReader::integer(const std::string& key, long long lo, long long hi) {
  if (!has(key))
    throw InputError(file_.string() + ": missing required key '" + prefix_ + key + "' (an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "])");
  return integer(key, lo, hi, 0);
}

TomlReader TomlReader::table(const std::string& key) {
  auto t = optional_table(key);
  if (!t) throw InputError(file_.string() + ": missing required table [" + prefix_ + key + "]");
  return *t;
}

std::optional<TomlReader> TomlReader::optional_table(const std::string& key) {
  const toml::node* n = lookup(key);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) throw InputError(where(key) + ": expected a table");
  return TomlReader(*t, file_, prefix_ + key + ".");
}

std::vector<TomlReader> TomlReader::tables(const std::string& key) {
  const toml::node* n = lookup(key);
  std::vector<TomlReader> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw InputError(where(key) + ": expected an array of tables, e.g. " + key + " = [{...}, {...}]");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (!t) throw InputError(where(key) + ": element " + std::to_string(i + 1) + " is not a table");
    out.emplace_back(*t, file_, prefix_ + key + "[" + std::to_string(i + 1) + "].");
  }
  return out;
}

std::string TomlReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                               std::optional<std::string> fallback) {
  const toml::node* n = lookup(key);
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  if (!n) {
    if (fallback) return *fallback;
    throw InputError(file_.string() + ": missing required key '" + prefix_ + key + "' (one of " + list + ")");
  }
  auto s = n->value_exact<std::string>();
  if (!s) throw InputError(where(key) + ": expected a string, one of " + list);
  for (const auto& a : allowed)
    if (*s == a) return *s;
  throw InputError(where(key) + ": \"" + *s + "\" is not one of " + list);
}

std::string TomlReader::text(const std::string& key) {
  const toml::node* n = lookup(key);
  if (!n) throw InputError(file_.string() + ": missing required key '" + prefix_ + key + "' (a string)");
  auto s = n->value_exact<std::string>();
  if (!s || s->empty()) throw InputError(where(key) + ": expected a non-empty string");
  return *s;
}

void TomlReader::reject_unknown_keys() const {
  if (accepted_key_observer)
    for (const std::string& key : used_) accepted_key_observer(without_indices(prefix_ + key));
  for (const auto& [k, node] : table_) {
    const std::string key(k.str());
    if (!used_.count(key))
      throw InputError(position(file_, node.source()) + ": unknown key '" + prefix_ + key + "'");
  }
}

}  // namespace bouncekit
