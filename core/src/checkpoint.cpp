#include "bouncekit/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "bouncekit/atomic_file.hpp"
#include "bouncekit/error.hpp"
#include "bouncekit/hash.hpp"

namespace bouncekit {
namespace {

constexpr char kMagic[8] = {'B', 'K', 'C', 'H', 'K', '0', '0', '1'};

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct Reader {
  const std::string& buf;
  std::size_t pos;
  const std::filesystem::path& file;
  void need(std::size_t n) const {  // written so that no n, however large, overflows
    if (n > buf.size() - pos) throw InputError(file.string() + ": checkpoint is truncated");
  }
  template <class T>
  T take() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  std::string bytes(std::size_t n) {
    need(n);
    std::string s = buf.substr(pos, n);
    pos += n;
    return s;
  }
};

}  // namespace

void Checkpoint::set(const std::string& name, double value) { entries_[name] = Entry{Kind::real, value, 0, {}, {}}; }
void Checkpoint::set(const std::string& name, std::int64_t value) {
  entries_[name] = Entry{Kind::integer, 0, value, {}, {}};
}
void Checkpoint::set(const std::string& name, const std::string& value) {
  entries_[name] = Entry{Kind::text, 0, 0, value, {}};
}
void Checkpoint::set(const std::string& name, const std::vector<double>& values) {
  entries_[name] = Entry{Kind::array, 0, 0, {}, values};
}

bool Checkpoint::has(const std::string& name) const { return entries_.count(name) != 0; }

const Checkpoint::Entry& Checkpoint::get(const std::string& name, Kind kind) const {
  const auto it = entries_.find(name);
  const std::string where = source_.empty() ? std::string("checkpoint") : source_.string();
  if (it == entries_.end()) throw InputError(where + ": no entry '" + name + "'");
  if (it->second.kind != kind) throw InputError(where + ": entry '" + name + "' is of another kind");
  return it->second;
}

double Checkpoint::real(const std::string& name) const { return get(name, Kind::real).r; }
std::int64_t Checkpoint::integer(const std::string& name) const { return get(name, Kind::integer).i; }
const std::string& Checkpoint::text(const std::string& name) const { return get(name, Kind::text).s; }
const std::vector<double>& Checkpoint::array(const std::string& name) const { return get(name, Kind::array).a; }

void Checkpoint::save(const std::filesystem::path& file) const {
  std::string out(kMagic, sizeof kMagic);
  put(out, std::uint64_t(entries_.size()));
  for (const auto& [name, e] : entries_) {
    put(out, std::uint8_t(e.kind));
    put(out, std::uint64_t(name.size()));
    out += name;
    switch (e.kind) {
      case Kind::real: put(out, e.r); break;
      case Kind::integer: put(out, e.i); break;
      case Kind::text:
        put(out, std::uint64_t(e.s.size()));
        out += e.s;
        break;
      case Kind::array:
        put(out, std::uint64_t(e.a.size()));
        out.append(reinterpret_cast<const char*>(e.a.data()), e.a.size() * sizeof(double));
        break;
    }
  }
  put(out, fnv1a(out));
  write_file_atomic(file, out);
}

std::uint64_t Checkpoint::checksum(const std::string& body) { return fnv1a(body); }

Checkpoint Checkpoint::load(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": " +
                     (std::filesystem::exists(file, ec) ? "not a regular file (a directory?), so not a checkpoint"
                                                        : "no such checkpoint"));
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > max_bytes)
    throw InputError(file.string() + ": checkpoint of " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes) + " this case's checkpoint can hold");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open checkpoint (missing or unreadable)");
  const std::string buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file.string() + ": cannot read the checkpoint");
  return parse(buf, file);
}

Checkpoint Checkpoint::parse(const std::string& buf, const std::filesystem::path& file) {
  if (buf.size() < sizeof kMagic + 16 || std::memcmp(buf.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(file.string() + ": not a bouncekit checkpoint (bad magic or too short)");
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + buf.size() - sizeof stored, sizeof stored);
  const std::string body = buf.substr(0, buf.size() - sizeof stored);
  if (fnv1a(body) != stored) throw InputError(file.string() + ": checkpoint checksum mismatch (corrupted or truncated)");
  Reader r{body, sizeof kMagic, file};
  Checkpoint c;
  c.source_ = file;
  const auto n = r.take<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto kind = Kind(r.take<std::uint8_t>());
    const auto len = r.take<std::uint64_t>();
    const std::string name = r.bytes(len);
    Entry e{kind, 0, 0, {}, {}};
    switch (kind) {
      case Kind::real: e.r = r.take<double>(); break;
      case Kind::integer: e.i = r.take<std::int64_t>(); break;
      case Kind::text: e.s = r.bytes(r.take<std::uint64_t>()); break;
      case Kind::array: {
        const auto m = r.take<std::uint64_t>();
        if (m > (body.size() - r.pos) / sizeof(double))  // before m * 8, which could wrap
          throw InputError(file.string() + ": checkpoint entry '" + name + "' claims " + std::to_string(m) +
                           " values, more than the file holds (truncated or forged)");
        const std::string raw = r.bytes(std::size_t(m) * sizeof(double));
        e.a.resize(std::size_t(m));
        if (m > 0) std::memcpy(e.a.data(), raw.data(), raw.size());  // an empty vector's data() may be null
        break;
      }
      default: throw InputError(file.string() + ": checkpoint entry '" + name + "' has an unknown kind");
    }
    c.entries_[name] = std::move(e);
  }
  if (r.pos != body.size()) throw InputError(file.string() + ": checkpoint has trailing bytes");
  return c;
}

}  // namespace bouncekit
