#pragma once
// Case-file reading: every error names file:line:column and the key, and gives
// the accepted range. Unknown keys are errors too (a typo must not be ignored).
#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace bouncekit {

// Parses a TOML file. Throws InputError for a missing file, a directory, a
// file larger than kMaxCaseFileBytes (checked before reading), for bytes that
// toml++ 3.3 mishandles (>= 0x80, control characters), and for syntax errors.
toml::table load_toml_file(const std::filesystem::path& path);
// The same from the text of a file (`name` for messages).
toml::table parse_toml_text(const std::string& text, const std::filesystem::path& name);

// Case files are a few kB; a larger one is not a case file (and would bound
// nothing that is read from it, e.g. the number of [[particle]] tables).
inline constexpr std::uintmax_t kMaxCaseFileBytes = 1 << 20;

// Every key a reader accepts, reported when its table is closed by
// reject_unknown_keys: the dotted path without array indices
// ("particle.radius", "grid.z.refined.fine"), tables included ("grid.z").
// For the test that docs/input.md lists every key the parsers accept
// (tests/unit/test_input_doc.cpp); set per thread, empty: none.
using AcceptedKeyObserver = std::function<void(const std::string& path)>;
void set_accepted_key_observer(AcceptedKeyObserver observer);

// A view on one table of a case file that remembers which keys were read.
class TomlReader {
 public:
  TomlReader(const toml::table& table, std::filesystem::path file, std::string prefix = "");

  // A real number in [lo, hi]. Integers are accepted. Missing -> InputError
  // (required) or the default.
  double real(const std::string& key, double lo, double hi);
  double real(const std::string& key, double lo, double hi, double fallback);
  long long integer(const std::string& key, long long lo, long long hi, long long fallback);
  long long integer(const std::string& key, long long lo, long long hi);  // required
  // A sub-table (required), an optional one, or an array of tables; the readers
  // they return refer into this reader's document, which must outlive them.
  TomlReader table(const std::string& key);
  std::optional<TomlReader> optional_table(const std::string& key);
  std::vector<TomlReader> tables(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt);
  std::string text(const std::string& key);  // a required non-empty string
  bool boolean(const std::string& key, bool fallback);  // true/false, or the default when missing
  bool has(const std::string& key) const;

  // Throws InputError naming the first key that was never read.
  void reject_unknown_keys() const;

  // "file:line:col: key 'name'" for messages.
  std::string where(const std::string& key) const;

 private:
  const toml::node* lookup(const std::string& key) const;
  const toml::table& table_;
  std::filesystem::path file_;
  std::string prefix_;
  mutable std::set<std::string> used_;
};

}  // namespace bouncekit
