#include "checkpoint.hpp"

#include <cstdint>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

#include "flexfly/core/error.hpp"

namespace flexfly::fluid {
namespace {

// Version 2 adds the pressure of the previous level (the extrapolated first guess needs it),
// version 3 the length of the last step (variable-step BDF2); older files are still read, with
// that pressure taken equal to the current one and the step unknown (0).
constexpr std::uint64_t kMagicV1 = 0x31504b4344554c46ull;  // "FLUDCKP1"
constexpr std::uint64_t kMagicV2 = 0x32504b4344554c46ull;  // "FLUDCKP2"
constexpr std::uint64_t kMagic = 0x33504b4344554c46ull;    // "FLUDCKP3"

template <class T>
void put(std::ofstream& f, const T& v) {
  f.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
void put_vec(std::ofstream& f, const std::vector<double>& v) {
  put(f, std::uint64_t(v.size()));
  f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(double)));
}
void put_vec(std::ofstream& f, const std::vector<Vec3>& v) {
  put(f, std::uint64_t(v.size()));
  f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(Vec3)));
}

template <class T>
void get(std::ifstream& f, T& v, const std::string& path) {
  f.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!f) throw InputError(fmt::format("{}: truncated fluid checkpoint", path));
}
template <class V>
void get_vec(std::ifstream& f, V& v, const std::string& path, const std::string& what) {
  std::uint64_t n = 0;
  get(f, n, path);
  if (n != v.size())
    throw InputError(fmt::format("{}: fluid checkpoint field {}: expected {} values, found {}", path, what,
                                 v.size(), n));
  f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(typename V::value_type)));
  if (!f) throw InputError(fmt::format("{}: truncated fluid checkpoint", path));
}

}  // namespace

void write_checkpoint_file(const std::string& path, const std::vector<Block>& blocks, double time, int step,
                           double dt_last, bool last_good) {
  // Written beside the target and renamed over it at the end: a run killed while writing
  // keeps its previous checkpoint whole.
  const std::string part = path + ".part";
  std::ofstream f(part, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", part));
  put(f, kMagic);
  put(f, time);
  put(f, std::int64_t(step));
  put(f, dt_last);
  put(f, std::uint64_t(blocks.size()));
  for (const auto& b : blocks) {
    put(f, std::int32_t(b.ni));
    put(f, std::int32_t(b.nj));
    put(f, std::int32_t(b.nk));
    // The last good state is the one of the last completed step, its previous level the one before.
    put_vec(f, last_good ? b.x_n : b.x);
    put_vec(f, last_good ? b.x_nm1 : b.x_n);
    put_vec(f, last_good ? b.vol_n : b.vol);
    put_vec(f, last_good ? b.vol_nm1 : b.vol_n);
    for (const auto& a : last_good ? b.q_n : b.q) put_vec(f, a);
    for (const auto& a : last_good ? b.q_nm1 : b.q_n) put_vec(f, a);
  }
  f.close();
  if (!f) throw InputError(fmt::format("{}: write failed", part));
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot rename to {}: {}", part, path, ec.message()));
}

void read_checkpoint_file(const std::string& path, std::vector<Block>& blocks, double& time, int& step,
                          double& dt_last) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot open fluid checkpoint", path));
  std::uint64_t magic = 0, nb = 0;
  std::int64_t st = 0;
  get(f, magic, path);
  if (magic != kMagic && magic != kMagicV2 && magic != kMagicV1)
    throw InputError(fmt::format("{}: not a flexfly fluid checkpoint", path));
  get(f, time, path);
  get(f, st, path);
  step = int(st);
  dt_last = 0;
  if (magic == kMagic) get(f, dt_last, path);
  get(f, nb, path);
  if (nb != blocks.size())
    throw InputError(fmt::format("{}: expected {} blocks, found {}", path, blocks.size(), nb));
  for (auto& b : blocks) {
    std::int32_t n[3];
    for (auto& v : n) get(f, v, path);
    if (n[0] != b.ni || n[1] != b.nj || n[2] != b.nk)
      throw InputError(fmt::format("{}: block '{}': expected {} x {} x {} cells, found {} x {} x {}", path, b.name,
                                   b.ni, b.nj, b.nk, n[0], n[1], n[2]));
    get_vec(f, b.x, path, "x");
    get_vec(f, b.x_n, path, "x_n");
    get_vec(f, b.vol, path, "vol");
    get_vec(f, b.vol_n, path, "vol_n");
    for (int a = 0; a < kVars; ++a) get_vec(f, b.q[a], path, kVarNames[a]);
    for (int a = 0; a < kVars; ++a) {
      if (a == kP && magic == kMagicV1) b.q_n[kP] = b.q[kP];
      else get_vec(f, b.q_n[a], path, fmt::format("{}_n", kVarNames[a]));
    }
    b.x_nm1 = b.x_n;
    b.vol_nm1 = b.vol_n;
    b.q_nm1 = b.q_n;
  }
}

}  // namespace flexfly::fluid
