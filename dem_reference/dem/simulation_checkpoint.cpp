// Bitwise checkpoint and restart of a DEM simulation (all state that the next step reads).
#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "dem/checkpoint_file.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

namespace {

// "AEMDCKP3": version 3 writes each wall as a plane (normal and point); version 2 wrote
// axis-aligned walls (axis, side, coordinate). Both write Settings and Domain field by field;
// version 1 wrote them as raw structs, padding bytes included, so equal states could give
// different files. Older versions are refused: rerun their case.
constexpr std::uint64_t kMagic = 0x33504b43444d4541ULL;
constexpr std::uint64_t kMagicV2 = 0x32504b43444d4541ULL;

template <class T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_vec(std::ostream& out, const std::vector<T>& v) {
  put<std::uint64_t>(out, v.size());
  if (!v.empty()) out.write(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
}
void put_str(std::ostream& out, const std::string& s) {
  put<std::uint64_t>(out, s.size());
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}
template <class T>
void get(std::istream& in, T& v) {
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw std::runtime_error("checkpoint: truncated file");
}
template <class T>
void get_vec(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(in, n);
  // No array is longer than what is left to read.
  const std::uint64_t left = bytes_left(in);
  if (n > left / sizeof(T)) throw std::runtime_error("checkpoint: corrupt array size");
  v.resize(n);
  if (n) in.read(reinterpret_cast<char*>(v.data()), sizeof(T) * n);
  if (!in) throw std::runtime_error("checkpoint: truncated file");
}
std::string get_str(std::istream& in) {
  std::uint64_t n = 0;
  get(in, n);
  if (n > 4096) throw std::runtime_error("checkpoint: corrupt string");
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  if (!in) throw std::runtime_error("checkpoint: truncated file");
  return s;
}
[[noreturn]] void inconsistent(const std::string& what) {
  throw std::runtime_error("checkpoint: inconsistent content (" + what + ")");
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The checksum shows that aspi-dem wrote a checkpoint, not that its content is one specimen:
/// before anything indexes it, every per-sphere, per-clump, per-wall and per-pair array must
/// have its count, every index must point inside its table and every state must be finite.
void check_layout(const Particles& P, const Clumps& C, const std::vector<double>& q,
                  const std::vector<Wall>& walls, const PairList& pl, std::size_t materials,
                  std::size_t wall_history) {
  const std::size_t n = P.size();
  for (const std::size_t size :
       {P.v.size(), P.w.size(), P.f.size(), P.t.size(), P.r.size(), P.m.size(), P.inertia.size(),
        P.material.size(), P.clump.size(), P.motion.size(), P.zone.size()})
    if (size != n) inconsistent("per-sphere arrays of different lengths");
  const std::size_t nc = C.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (P.material[a] < 0 || static_cast<std::size_t>(P.material[a]) >= materials)
      inconsistent("a sphere of an unknown material");
    if (P.clump[a] < -1 || P.clump[a] >= static_cast<int>(nc)) inconsistent("an unknown clump");
    if (static_cast<int>(P.motion[a]) > static_cast<int>(Motion::member))
      inconsistent("an unknown motion");
    if (!finite(P.x[a]) || !finite(P.v[a]) || !finite(P.w[a]) || !(P.r[a] > 0.0) ||
        !std::isfinite(P.r[a]) || !(P.m[a] >= 0.0) || !std::isfinite(P.m[a]) ||
        !(P.inertia[a] >= 0.0) || !std::isfinite(P.inertia[a]))
      inconsistent("a sphere state that is not finite or a radius that is not positive");
  }
  for (const std::size_t size :
       {C.v.size(), C.w.size(), C.L.size(), C.m.size(), C.inertia.size(), C.motion.size()})
    if (size != nc) inconsistent("per-clump arrays of different lengths");
  if (q.size() != 4 * nc) inconsistent("clump orientations");
  const bool first_size = nc == 0 ? C.member_first.size() <= 1 : C.member_first.size() == nc + 1;
  if (!first_size || C.offset.size() != C.members.size()) inconsistent("clump member tables");
  int previous = 0;
  for (const int k : C.member_first) {
    if (k < previous || static_cast<std::size_t>(k) > C.members.size())
      inconsistent("clump member tables");
    previous = k;
  }
  if (nc > 0 && (C.member_first.front() != 0 ||
                 static_cast<std::size_t>(C.member_first.back()) != C.members.size()))
    inconsistent("clump member tables");
  for (const int a : C.members)
    if (a < 0 || static_cast<std::size_t>(a) >= n) inconsistent("a clump member out of range");
  for (std::size_t c = 0; c < nc; ++c)
    if (!finite(C.x[c]) || !finite(C.v[c]) || !finite(C.w[c]) || !finite(C.L[c]) ||
        !std::isfinite(C.m[c]) || !finite(C.inertia[c]) ||
        static_cast<int>(C.motion[c]) > static_cast<int>(Motion::member))
      inconsistent("a clump state that is not finite");
  for (const double v : q)
    if (!std::isfinite(v)) inconsistent("a clump orientation that is not finite");
  for (const Wall& w : walls) {
    if (w.material < 0 || static_cast<std::size_t>(w.material) >= materials)
      inconsistent("a wall of an unknown material");
    if (static_cast<int>(w.control) < 0 || static_cast<int>(w.control) > 2)
      inconsistent("an unknown wall control");
    if (!finite(w.n) || norm(w.n) == 0.0 || !finite(w.point) || !finite(w.velocity))
      inconsistent("a wall that is not finite");
  }
  const std::size_t np = pl.i.size();
  if (pl.j.size() != np || pl.shift.size() != np || pl.stride < 0 ||
      pl.history.size() != np * static_cast<std::size_t>(pl.stride))
    inconsistent("pair arrays of different lengths");
  for (std::size_t k = 0; k < np; ++k)
    if (pl.i[k] < 0 || pl.j[k] < 0 || static_cast<std::size_t>(pl.i[k]) >= n ||
        static_cast<std::size_t>(pl.j[k]) >= n)
      inconsistent("a pair of unknown spheres");
  if (!pl.first.empty() && pl.first.size() != n + 1) inconsistent("the pair gather table");
  previous = 0;
  for (const int k : pl.first) {
    if (k < previous || static_cast<std::size_t>(k) > pl.gather.size())
      inconsistent("the pair gather table");
    previous = k;
  }
  for (const int g : pl.gather)
    if (g < 0 || static_cast<std::size_t>(g) >= 2 * np) inconsistent("the pair gather table");
  if (!pl.x_build.empty() && pl.x_build.size() != n) inconsistent("the pair list's positions");
  if (wall_history != 0 && wall_history != n * walls.size() * static_cast<std::size_t>(pl.stride))
    inconsistent("the wall contact history");
}

std::string law_signature(const ContactLawSpec& s) {
  return s.normal + "/" + s.tangential + "/" + s.rolling + "/" + s.capillary;
}

}  // namespace

void Simulation::save(std::ostream& out) const {
  put(out, kMagic);
  put_str(out, law_signature(law_->spec()));
  put<std::uint64_t>(out, materials.size());
  put(out, time_);
  put(out, steps_);
  put(out, ledger_);
  put(out, settings.dt);
  put(out, settings.gravity);
  put(out, settings.local_damping);
  put(out, settings.skin);
  put(out, settings.skin_ratio);
  put(out, settings.threads);
  put(out, settings.track_energy);
  put(out, domain.lo);
  put(out, domain.hi);
  for (bool p : domain.periodic) put(out, p);
  const Particles& P = particles;
  put_vec(out, P.x);
  put_vec(out, P.v);
  put_vec(out, P.w);
  put_vec(out, P.f);
  put_vec(out, P.t);
  put_vec(out, P.r);
  put_vec(out, P.m);
  put_vec(out, P.inertia);
  put_vec(out, P.material);
  put_vec(out, P.clump);
  put_vec(out, P.motion);
  put_vec(out, P.zone);
  const Clumps& C = clumps;
  put_vec(out, C.x);
  put_vec(out, C.v);
  put_vec(out, C.w);
  put_vec(out, C.L);
  std::vector<double> q;
  for (const auto& qq : C.q) {
    q.push_back(qq.w());
    q.push_back(qq.x());
    q.push_back(qq.y());
    q.push_back(qq.z());
  }
  put_vec(out, q);
  put_vec(out, C.m);
  put_vec(out, C.inertia);
  put_vec(out, C.motion);
  put_vec(out, C.member_first);
  put_vec(out, C.members);
  put_vec(out, C.offset);
  put<std::uint64_t>(out, walls.size());
  for (const Wall& w : walls) {
    put_str(out, w.name);
    put(out, w.n);
    put(out, w.point);
    put(out, w.velocity);
    put(out, w.material);
    put(out, w.control);
    put(out, w.sigma_0);
    put(out, w.k_cns);
    put(out, w.gain);
    put(out, w.max_speed);
    put(out, w.point_0);
    put(out, w.area);
    put(out, w.force);
    put(out, w.sigma);
  }
  put_vec(out, pairs_.i);
  put_vec(out, pairs_.j);
  put_vec(out, pairs_.shift);
  put_vec(out, pairs_.history);
  put(out, pairs_.stride);
  put_vec(out, pairs_.first);
  put_vec(out, pairs_.gather);
  put_vec(out, pairs_.x_build);
  put(out, pairs_.skin);
  put(out, pairs_.builds);
  put_vec(out, wall_history_);
  if (!out) throw std::runtime_error("checkpoint: write failed");
}

void Simulation::load(std::istream& in) {
  std::uint64_t magic = 0;
  get(in, magic);
  if (magic == kMagicV2)
    throw std::runtime_error(
        "checkpoint: written by an older aspi-dem (format 2, axis-aligned walls); rerun its case");
  if (magic != kMagic) throw std::runtime_error("checkpoint: not an aspi-dem checkpoint");
  if (get_str(in) != law_signature(law_->spec()))
    throw std::runtime_error("checkpoint: written with another contact law");
  std::uint64_t nm = 0;
  get(in, nm);
  if (nm != materials.size()) throw std::runtime_error("checkpoint: material count differs");
  get(in, time_);
  get(in, steps_);
  get(in, ledger_);
  get(in, settings.dt);
  get(in, settings.gravity);
  get(in, settings.local_damping);
  get(in, settings.skin);
  get(in, settings.skin_ratio);
  int threads_written = 0;  // the thread count stays the caller's choice
  get(in, threads_written);
  get(in, settings.track_energy);
  get(in, domain.lo);
  get(in, domain.hi);
  for (bool& p : domain.periodic) get(in, p);
  Particles& P = particles;
  get_vec(in, P.x);
  get_vec(in, P.v);
  get_vec(in, P.w);
  get_vec(in, P.f);
  get_vec(in, P.t);
  get_vec(in, P.r);
  get_vec(in, P.m);
  get_vec(in, P.inertia);
  get_vec(in, P.material);
  get_vec(in, P.clump);
  get_vec(in, P.motion);
  get_vec(in, P.zone);
  Clumps& C = clumps;
  get_vec(in, C.x);
  get_vec(in, C.v);
  get_vec(in, C.w);
  get_vec(in, C.L);
  std::vector<double> q;
  get_vec(in, q);
  C.q.clear();
  for (std::size_t k = 0; k + 3 < q.size(); k += 4)
    C.q.emplace_back(q[k], q[k + 1], q[k + 2], q[k + 3]);
  get_vec(in, C.m);
  get_vec(in, C.inertia);
  get_vec(in, C.motion);
  get_vec(in, C.member_first);
  get_vec(in, C.members);
  get_vec(in, C.offset);
  C.f.assign(C.x.size(), {});
  C.t.assign(C.x.size(), {});
  std::uint64_t nw = 0;
  get(in, nw);
  if (nw > 64) throw std::runtime_error("checkpoint: corrupt wall count");
  walls.assign(nw, Wall{});
  for (Wall& w : walls) {
    w.name = get_str(in);
    get(in, w.n);
    get(in, w.point);
    get(in, w.velocity);
    get(in, w.material);
    get(in, w.control);
    get(in, w.sigma_0);
    get(in, w.k_cns);
    get(in, w.gain);
    get(in, w.max_speed);
    get(in, w.point_0);
    get(in, w.area);
    get(in, w.force);
    get(in, w.sigma);
  }
  PairList pl;
  get_vec(in, pl.i);
  get_vec(in, pl.j);
  get_vec(in, pl.shift);
  get_vec(in, pl.history);
  get(in, pl.stride);
  get_vec(in, pl.first);
  get_vec(in, pl.gather);
  get_vec(in, pl.x_build);
  get(in, pl.skin);
  get(in, pl.builds);
  std::vector<double> wh;
  get_vec(in, wh);
  check_layout(P, C, q, walls, pl, materials.size(), wh.size());
  if (!std::isfinite(time_) || !std::isfinite(settings.dt)) inconsistent("time or time step");
  const Energy ledger = ledger_;
  initialise();  // mixing tables and checks on the restored setup (resets pairs and ledger)
  ledger_ = ledger;
  pairs_ = std::move(pl);
  wall_history_ = std::move(wh);
  if (pairs_.stride != law_->history_size())
    throw std::runtime_error("checkpoint: history layout differs");
  n_contacts_.assign(P.size(), 0);
  slices_.clear();  // the thread slices of the loaded pair list are made at the next step
}

}  // namespace aspi::dem
