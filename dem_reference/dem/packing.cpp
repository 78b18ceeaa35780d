// Sample generation by radius expansion (thesis method, docs/theory.md section 8).
#include "dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace aspi::dem {

int place_on_lattice(Simulation& sim, int n, double r_min, double r_max, const Vec3& lo,
                     const Vec3& hi, int material, std::uint64_t seed) {
  if (n <= 0 || !(r_min > 0.0) || r_max < r_min)
    throw std::invalid_argument("packing: need n > 0 and 0 < r_min <= r_max");
  const Vec3 span = hi - lo;
  const double cell = std::cbrt(span.x * span.y * span.z / n);  // [m] lattice spacing guess
  int nx = std::max(1, static_cast<int>(std::floor(span.x / cell)));
  int ny = std::max(1, static_cast<int>(std::floor(span.y / cell)));
  int nz = std::max(1, static_cast<int>(std::ceil(static_cast<double>(n) / (nx * ny))));
  while (static_cast<long>(nx) * ny * nz < n) ++nz;
  const Vec3 a{span.x / nx, span.y / ny, span.z / nz};
  const double a_min = std::min(a.x, std::min(a.y, a.z));
  // Radii are scaled so the largest fits its lattice cell; expansion restores the ratio.
  const double scale = std::min(1.0, 0.45 * a_min / r_max);
  std::mt19937_64 rng(seed);
  auto uniform = [&]() { return (rng() >> 11) * 0x1.0p-53; };
  const int first = static_cast<int>(sim.particles.size());
  const double density = sim.materials.at(material).density;
  for (int q = 0; q < n; ++q) {
    const int ix = q % nx;
    const int iy = (q / nx) % ny;
    const int iz = q / (nx * ny);
    const double r = (r_min + (r_max - r_min) * uniform()) * scale;
    const double jitter = 0.5 * a_min - r;  // [m] keeps spheres inside their cell
    const Vec3 c{lo.x + (ix + 0.5) * a.x + jitter * (2 * uniform() - 1),
                 lo.y + (iy + 0.5) * a.y + jitter * (2 * uniform() - 1),
                 lo.z + (iz + 0.5) * a.z + jitter * (2 * uniform() - 1)};
    sim.particles.add(c, r, material, density);
  }
  return first;
}

namespace {

constexpr int kSub = 64;  // sub-intervals per gradation segment for the number distribution

/// Cumulative number weights of the sub-intervals of a gradation (diameters at their ends).
void number_cdf(const SizeDistribution& g, std::vector<double>& d_end, std::vector<double>& cdf) {
  d_end.clear();
  cdf.clear();
  double acc = 0.0;
  for (std::size_t i = 0; i + 1 < g.diameters.size(); ++i) {
    const double d0 = g.diameters[i];
    const double d1 = g.diameters[i + 1];
    const double dp = (g.passing[i + 1] - g.passing[i]) / kSub;
    for (int k = 0; k < kSub; ++k) {
      const double a = d0 + (d1 - d0) * k / kSub;
      const double b = d0 + (d1 - d0) * (k + 1) / kSub;
      const double mid = 0.5 * (a + b);
      acc += dp / (mid * mid * mid);
      d_end.push_back(b);
      cdf.push_back(acc);
    }
  }
  for (double& c : cdf) c /= acc;
}

}  // namespace

void SizeDistribution::validate() const {
  if (diameters.size() < 2 || passing.size() != diameters.size())
    throw std::invalid_argument("gradation: need at least two (diameter, passing) points");
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    if (!(diameters[i] > 0.0)) throw std::invalid_argument("gradation: diameters must be > 0");
    if (i > 0 && !(diameters[i] > diameters[i - 1]))
      throw std::invalid_argument("gradation: diameters must increase");
    if (i > 0 && !(passing[i] >= passing[i - 1]))
      throw std::invalid_argument("gradation: passing fractions must not decrease");
  }
  if (passing.front() != 0.0 || passing.back() != 1.0)
    throw std::invalid_argument("gradation: passing fractions must run from 0 to 1");
}

double SizeDistribution::diameter_at(double u) const {
  std::vector<double> d_end, cdf;
  number_cdf(*this, d_end, cdf);
  const std::size_t k = std::lower_bound(cdf.begin(), cdf.end(), u) - cdf.begin();
  const std::size_t q = std::min(k, cdf.size() - 1);
  const double c0 = q == 0 ? 0.0 : cdf[q - 1];
  const double seg = static_cast<double>(q % kSub);
  const std::size_t i = q / kSub;
  const double d_lo = diameters[i] + (diameters[i + 1] - diameters[i]) * seg / kSub;
  const double w = cdf[q] > c0 ? (u - c0) / (cdf[q] - c0) : 0.0;
  return d_lo + std::clamp(w, 0.0, 1.0) * (d_end[q] - d_lo);
}

double SizeDistribution::mean_d3() const {
  // By number, d^3 weights cancel the 1/d^3 density: mean d^3 = 1 / sum(dp / d^3).
  double acc = 0.0;
  for (std::size_t i = 0; i + 1 < diameters.size(); ++i) {
    const double dp = (passing[i + 1] - passing[i]) / kSub;
    for (int k = 0; k < kSub; ++k) {
      const double mid = diameters[i] + (diameters[i + 1] - diameters[i]) * (k + 0.5) / kSub;
      acc += dp / (mid * mid * mid);
    }
  }
  return 1.0 / acc;
}

int place_graded(Simulation& sim, int n, const SizeDistribution& dist, double f_s, const Vec3& lo,
                 const Vec3& hi, int material, std::uint64_t seed, int zone) {
  dist.validate();
  if (n <= 0 || !(f_s > 0.0)) throw std::invalid_argument("packing: need n > 0 and f_s > 0");
  std::vector<double> d_end, cdf;
  number_cdf(dist, d_end, cdf);
  const Vec3 span = hi - lo;
  const double cell = std::cbrt(span.x * span.y * span.z / n);  // [m] lattice spacing guess
  int nx = std::max(1, static_cast<int>(std::floor(span.x / cell)));
  int ny = std::max(1, static_cast<int>(std::floor(span.y / cell)));
  int nz = std::max(1, static_cast<int>(std::ceil(static_cast<double>(n) / (nx * ny))));
  while (static_cast<long>(nx) * ny * nz < n) ++nz;
  const Vec3 a{span.x / nx, span.y / ny, span.z / nz};
  const double a_min = std::min(a.x, std::min(a.y, a.z));
  const double r_max = 0.5 * f_s * dist.d_max();
  const double scale = std::min(1.0, 0.45 * a_min / r_max);
  std::mt19937_64 rng(seed);
  auto uniform = [&]() { return (rng() >> 11) * 0x1.0p-53; };
  const int first = static_cast<int>(sim.particles.size());
  const double density = sim.materials.at(material).density;
  for (int q = 0; q < n; ++q) {
    const int ix = q % nx;
    const int iy = (q / nx) % ny;
    const int iz = q / (nx * ny);
    const double r = 0.5 * f_s * dist.diameter_at(uniform()) * scale;
    const double jitter = 0.5 * a_min - r;  // [m] keeps spheres inside their cell
    const Vec3 c{lo.x + (ix + 0.5) * a.x + jitter * (2 * uniform() - 1),
                 lo.y + (iy + 0.5) * a.y + jitter * (2 * uniform() - 1),
                 lo.z + (iz + 0.5) * a.z + jitter * (2 * uniform() - 1)};
    const int id = sim.particles.add(c, r, material, density);
    sim.particles.zone[id] = zone;
  }
  return first;
}

double porosity(const Simulation& sim, double volume) {
  double vs = 0.0;
  for (std::size_t a = 0; a < sim.particles.size(); ++a)
    if (sim.particles.motion[a] == Motion::free)
      vs += 4.0 / 3.0 * M_PI * std::pow(sim.particles.r[a], 3);
  return 1.0 - vs / volume;
}

bool expand_radii(Simulation& sim, double volume, const ExpansionOptions& opt) {
  std::vector<double> phi;
  for (auto& m : sim.materials) {
    phi.push_back(m.friction_angle);
    m.friction_angle = opt.generation_friction;
  }
  sim.initialise();
  bool reached = false;
  long s = 0;
  for (; s < opt.max_steps; ++s) {
    if (porosity(sim, volume) <= opt.target_porosity) {
      reached = true;
      break;
    }
    for (std::size_t a = 0; a < sim.particles.size(); ++a)
      if (sim.particles.motion[a] == Motion::free) sim.particles.r[a] *= 1.0 + opt.growth_per_step;
    sim.refresh_masses();
    // Radii outgrow the Verlet skin: rebuild the pair list (no history to keep: no friction).
    if (s % 20 == 0) sim.initialise();
    sim.step();
  }
  for (; s < opt.max_steps; ++s) {
    sim.step();
    if (s % 100 == 0 && sim.unbalanced_force_ratio() < opt.unbalanced_limit) break;
  }
  for (std::size_t k = 0; k < phi.size(); ++k) sim.materials[k].friction_angle = phi[k];
  for (std::size_t a = 0; a < sim.particles.size(); ++a) {
    sim.particles.v[a] = {};
    sim.particles.w[a] = {};
  }
  sim.initialise();
  return reached;
}

}  // namespace aspi::dem
