#include "gust_noise.h"

#include <cmath>

namespace drape {
namespace {

// The finaliser of SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", 2014): every input bit changes about half of the output bits.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

// The vector of lattice point (i, j, k) at period n: three 21-bit fields of one hash, each mapped
// onto [-1, 1] (both ends included, so the amplitude is reached where a field is extreme).
Vec3 latticeVector(std::uint32_t seed, std::int64_t i, std::int64_t j, std::int64_t k, std::int64_t n) {
  std::uint64_t h = mix(std::uint64_t{seed} + 0x9e3779b97f4a7c15ull);
  for (const std::int64_t coordinate : {i, j, k, n}) h = mix(h ^ static_cast<std::uint64_t>(coordinate));
  constexpr std::uint64_t kField = (1u << 21) - 1;
  constexpr float kScale = 2.0f / static_cast<float>(kField);
  const auto component = [&](int shift) { return static_cast<float>((h >> shift) & kField) * kScale - 1.0f; };
  return {component(0), component(21), component(42)};
}

float smoothstep(float t) { return t * t * (3.0f - 2.0f * t); }

// The lattice cell of one coordinate (already divided by the spacing) and the smoothstep weight of
// the far side. A coordinate beyond what a cell index holds (a state gone non-finite, which the step
// flags) is taken as 0 rather than converted with undefined behaviour. The floor by truncation
// (exact below 2^63) instead of std::floor, which without SSE 4.1 is a call into libm, three per
// triangle.
std::int64_t cellOf(float coordinate, float& weight) {
  if (!(std::fabs(coordinate) < 1e15f)) coordinate = 0.0f;
  std::int64_t cell = static_cast<std::int64_t>(coordinate);
  if (static_cast<float>(cell) > coordinate) --cell;
  weight = smoothstep(coordinate - static_cast<float>(cell));
  return cell;
}

Vec3 blend(Vec3 a, Vec3 b, float weight) { return a + (b - a) * weight; }

}  // namespace

WindField::WindField(const AirDef& air, double seconds) : mean_(air.wind) {
  scale_ = air.gust.amplitude * length(air.wind);
  if (scale_ == 0.0f) return;
  inverseLength_ = 1.0f / air.gust.lengthScale;
  seed_ = air.gust.seed;
  // In double: after hours of simulated time a float would lose the fraction of a short period.
  const double periods = seconds / static_cast<double>(air.gust.period);
  const double whole = std::floor(periods);
  period_ = static_cast<std::int64_t>(whole);
  timeWeight_ = smoothstep(static_cast<float>(periods - whole));
}

void WindField::fill(GustCell& cell, std::int64_t i, std::int64_t j, std::int64_t k) const {
  for (int c = 0; c < 8; ++c) {
    const std::int64_t ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
    cell.corner[c] =
        blend(latticeVector(seed_, ci, cj, ck, period_), latticeVector(seed_, ci, cj, ck, period_ + 1), timeWeight_);
  }
  cell.filled = true;
  cell.i = i;
  cell.j = j;
  cell.k = k;
}

Vec3 WindField::at(Vec3 position, GustCells& cells) const {
  if (isSteady()) return mean_;
  float wx = 0.0f, wy = 0.0f, wz = 0.0f;
  const std::int64_t i = cellOf(position.x * inverseLength_, wx);
  const std::int64_t j = cellOf(position.y * inverseLength_, wy);
  const std::int64_t k = cellOf(position.z * inverseLength_, wz);
  GustCell& cell = cells.slot[(i & 1) + 2 * (j & 1) + 4 * (k & 1)];
  if (!cell.filled || cell.i != i || cell.j != j || cell.k != k) fill(cell, i, j, k);
  const Vec3* c = cell.corner;
  const Vec3 low = blend(blend(c[0], c[1], wx), blend(c[2], c[3], wx), wy);
  const Vec3 high = blend(blend(c[4], c[5], wx), blend(c[6], c[7], wx), wy);
  return mean_ + blend(low, high, wz) * scale_;
}

Vec3 windVelocityAt(const AirDef& air, Vec3 position, double seconds) {
  GustCells cells;
  return WindField(air, seconds).at(position, cells);
}

}  // namespace drape
