#include "dihedral_bend.h"

#include <array>
#include <cmath>
#include <cstddef>

namespace drape {
namespace {

constexpr float kPi = 3.14159265358979f;

// Particles in separate arrays.
struct SeparateParticles {
  float* x;
  float* y;
  float* z;
  const float* w;
  Vec3 position(std::uint32_t k) const { return {x[k], y[k], z[k]}; }
  float inverseMass(std::uint32_t k) const { return w[k]; }
  void move(std::uint32_t k, Vec3 delta) const {
    x[k] += delta.x;
    y[k] += delta.y;
    z[k] += delta.z;
  }
};

// Particles interleaved, four floats each.
struct InterleavedParticles {
  float* p;
  Vec3 position(std::uint32_t k) const {
    const float* q = p + 4 * std::size_t{k};
    return {q[0], q[1], q[2]};
  }
  float inverseMass(std::uint32_t k) const { return p[4 * std::size_t{k} + 3]; }
  void move(std::uint32_t k, Vec3 delta) const {
    float* q = p + 4 * std::size_t{k};
    q[0] += delta.x;
    q[1] += delta.y;
    q[2] += delta.z;
  }
};

// Where the projection gives up on a hinge: a triangle whose squared normal is below this share of
// |e|^4 is a sliver (its height under 1e-6 of the edge), whose plane, and so angle, has no direction.
constexpr float kSliver = 1e-12f;

template <class Particles>
void projectWith(const HingeArrays& h, const Particles& particles, std::uint32_t begin, std::uint32_t end) {
  for (std::uint32_t q = begin; q < end; ++q) {
    const std::uint32_t* corner = h.corners + 4 * std::size_t{q};
    const HingeGradients g = hingeGradients(particles.position(corner[0]), particles.position(corner[1]),
                                            particles.position(corner[2]), particles.position(corner[3]));
    if (!g.valid) continue;
    float violation = g.angle - h.restAngle[q];
    if (violation > kPi) violation -= 2.0f * kPi;
    if (violation < -kPi) violation += 2.0f * kPi;
    const float wa = particles.inverseMass(corner[0]), wb = particles.inverseMass(corner[1]);
    const float wc = particles.inverseMass(corner[2]), wd = particles.inverseMass(corner[3]);
    const float weight =
        wa * dot(g.a, g.a) + wb * dot(g.b, g.b) + wc * dot(g.c, g.c) + wd * dot(g.d, g.d) + h.alphaTilde;
    if (!(weight > 0.0f)) continue;  // every corner pinned
    const float multiplier = h.lambda != nullptr ? h.lambda[q] : 0.0f;
    const float step = -(violation + h.alphaTilde * multiplier) * h.stiffness / weight;
    if (h.lambda != nullptr) h.lambda[q] = multiplier + step;
    particles.move(corner[0], g.a * (wa * step));
    particles.move(corner[1], g.b * (wb * step));
    particles.move(corner[2], g.c * (wc * step));
    particles.move(corner[3], g.d * (wd * step));
  }
}

}  // namespace

HingeGradients hingeGradients(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  HingeGradients g;
  const Vec3 e = b - a;
  const float edgeSq = dot(e, e);
  const Vec3 n1 = cross(c - a, e), n2 = cross(e, d - a);
  const float n1Sq = dot(n1, n1), n2Sq = dot(n2, n2);
  if (!(n1Sq > kSliver * edgeSq * edgeSq) || !(n2Sq > kSliver * edgeSq * edgeSq)) return g;
  const float edge = std::sqrt(edgeSq);
  g.angle = std::atan2(dot(cross(n1, n2), e) / edge, dot(n1, n2));
  const Vec3 u1 = n1 * (1.0f / n1Sq), u2 = n2 * (1.0f / n2Sq);
  g.c = u1 * edge;
  g.d = u2 * edge;
  g.a = u1 * (dot(c - b, e) / edge) + u2 * (dot(d - b, e) / edge);
  g.b = u1 * (-dot(c - a, e) / edge) - u2 * (dot(d - a, e) / edge);
  g.valid = true;
  return g;
}

double hingeAngle(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  auto sub = [](Vec3 p, Vec3 q) {
    return std::array<double, 3>{double{p.x} - q.x, double{p.y} - q.y, double{p.z} - q.z};
  };
  auto crossOf = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return std::array<double, 3>{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  };
  auto dotOf = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  };
  const std::array<double, 3> e = sub(b, a);
  const std::array<double, 3> n1 = crossOf(sub(c, a), e), n2 = crossOf(e, sub(d, a));
  const double edge = std::sqrt(dotOf(e, e));
  if (!(edge > 0.0)) return 0.0;
  return std::atan2(dotOf(crossOf(n1, n2), e) / edge, dotOf(n1, n2));
}

void projectHinges(const HingeArrays& arrays, std::uint32_t begin, std::uint32_t end) {
  if (arrays.interleaved != nullptr) {
    projectWith(arrays, InterleavedParticles{arrays.interleaved}, begin, end);
  } else {
    projectWith(arrays, SeparateParticles{arrays.x, arrays.y, arrays.z, arrays.inverseMass}, begin, end);
  }
}

}  // namespace drape
