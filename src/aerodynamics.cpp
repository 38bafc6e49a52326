#include "aerodynamics.h"

#include <cmath>

#include "gust_noise.h"

namespace drape {
namespace {

// The air's force on a triangle (triangleAirForce), and, when the step cannot take it whole, what it
// can: drag is explicit here, and a force that would change the triangle's velocity by more than the
// relative wind in one substep overshoots (quadratic drag, linearised, is stable while F dt / m <
// |v|; beyond it the cloth would swing round the wind's velocity ever wider). The triangle's mass is
// its area over areaPerMass, the cloth's mean. Reached only by light cloth in fast, dense air: a
// drag of F dt / m = 1/2 rho |v| Cd dt / (mass per area) is 0.15 |v| for a 0.2 kg/m^2 cloth in a
// 10 m/s wind at 240 substeps a second. limit = dt x areaPerMass; 0: no limit.
// Written for the loop over every triangle: two square roots and one division, and a third only
// where the limit acts.
[[gnu::always_inline]] inline Vec3 airForce(Vec3 e1, Vec3 e2, Vec3 relative, const AirDef& air, float limit) {
  // With N = e1 x e2 (|N| = 2A, N / |N| = n), s = |v| and c = cos(theta) signed:
  //   drag = 1/2 rho s^2 A Cd |c| v / s
  //   lift = 1/2 rho s^2 A Cl c (n - c v / s)      (|n - c v / s| = sin(theta), across v)
  // so F = 1/2 rho s ((Cd |c| - Cl c^2) A v + Cl c s N / 2). The lift's sign follows c: it is along
  // the side of the normal the air flows towards, whichever side of the cloth that is (two-sided).
  const Vec3 normal = cross(e1, e2);
  const float speed = std::sqrt(dot(relative, relative));
  const float doubleArea = std::sqrt(dot(normal, normal));
  const float product = doubleArea * speed;
  if (!(product > 0.0f)) return {};
  const float c = dot(normal, relative) / product;
  const float area = 0.5f * doubleArea;
  const float along = (air.dragCoefficient * std::fabs(c) - air.liftCoefficient * c * c) * area;
  const float across = air.liftCoefficient * c * speed * 0.5f;
  const Vec3 force = (relative * along + normal * across) * (0.5f * air.density * speed);
  // |F| dt / m against |v|, both times the area, squared.
  const float most = speed * area;
  const float change2 = dot(force, force) * (limit * limit);
  if (!(change2 > most * most)) return force;
  return force * (most / std::sqrt(change2));
}

// Forces of triangles [begin, end): a third of each, for each of its corners.
void triangleForces(Cloth& cloth, const AirDef& air, const WindField& wind, float dt, std::uint32_t begin,
                    std::uint32_t end) {
  const ParticleArrays& p = cloth.particles;
  const std::uint32_t* corners = cloth.topology->triangles.data();
  ClothAirflow& airflow = cloth.airflow;
  const float toVelocity = 1.0f / (3.0f * dt);  // the mean of three displacements, per second
  const float limit = dt * cloth.windPerPressure;
  GustCells cells;
  for (std::uint32_t t = begin; t < end; ++t) {
    const std::uint32_t a = corners[3 * t], b = corners[3 * t + 1], c = corners[3 * t + 2];
    const Vec3 xa = positionOf(p, a), xb = positionOf(p, b), xc = positionOf(p, c);
    const Vec3 velocity = (displacementOf(p, a) + displacementOf(p, b) + displacementOf(p, c)) * toVelocity;
    const Vec3 here = wind.isSteady() ? wind.mean() : wind.at((xa + xb + xc) * (1.0f / 3.0f), cells);
    const Vec3 share = airForce(xb - xa, xc - xa, here - velocity, air, limit) * (1.0f / 3.0f);
    airflow.forceX[t] = share.x;
    airflow.forceY[t] = share.y;
    airflow.forceZ[t] = share.z;
  }
}

// Accelerations of particles [begin, end): the shares of its triangles, in ascending order, over its
// mass (a pinned particle's are 0, and integration moves it not at all).
void particleAccelerations(Cloth& cloth, std::uint32_t begin, std::uint32_t end) {
  ClothAirflow& airflow = cloth.airflow;
  const float* inverseMass = cloth.particles.inverseMass.data();
  for (std::uint32_t k = begin; k < end; ++k) {
    float x = 0.0f, y = 0.0f, z = 0.0f;
    for (std::uint32_t e = airflow.triangleStart[k]; e < airflow.triangleStart[k + 1]; ++e) {
      const std::uint32_t t = airflow.triangleOf[e];
      x += airflow.forceX[t];
      y += airflow.forceY[t];
      z += airflow.forceZ[t];
    }
    airflow.accelerationX[k] = x * inverseMass[k];
    airflow.accelerationY[k] = y * inverseMass[k];
    airflow.accelerationZ[k] = z * inverseMass[k];
  }
}

}  // namespace

void makeAirflow(Cloth& cloth) {
  if (cloth.airflow.isMade()) return;
  const AlignedArray<std::uint32_t>& corners = cloth.topology->triangles;
  const std::size_t particles = cloth.particles.size();
  const std::size_t triangles = cloth.topology->triangleCount();
  ClothAirflow airflow;
  // A counting sort of the corners by particle, in triangle order: each particle's list ascends.
  airflow.triangleStart = AlignedArray<std::uint32_t>(particles + 1);
  for (std::size_t e = 0; e < corners.size(); ++e) ++airflow.triangleStart[corners[e] + 1];
  for (std::size_t k = 0; k < particles; ++k) airflow.triangleStart[k + 1] += airflow.triangleStart[k];
  airflow.triangleOf = AlignedArray<std::uint32_t>(corners.size());
  AlignedArray<std::uint32_t> next = airflow.triangleStart;
  for (std::size_t e = 0; e < corners.size(); ++e)
    airflow.triangleOf[next[corners[e]]++] = static_cast<std::uint32_t>(e / 3);
  airflow.forceX = AlignedArray<float>(triangles);
  airflow.forceY = AlignedArray<float>(triangles);
  airflow.forceZ = AlignedArray<float>(triangles);
  airflow.accelerationX = AlignedArray<float>(particles);
  airflow.accelerationY = AlignedArray<float>(particles);
  airflow.accelerationZ = AlignedArray<float>(particles);
  cloth.airflow = std::move(airflow);
}

Vec3 triangleAirForce(Vec3 e1, Vec3 e2, Vec3 relative, const AirDef& air) {
  return airForce(e1, e2, relative, air, 0.0f);
}

void applyAerodynamics(Cloth& cloth, const AirDef& air, double seconds, float dt, ThreadPool& pool) {
  const WindField wind(air, seconds);
  const bool split = splitsNow(cloth, pool);
  const std::uint32_t triangles = cloth.topology->triangleCount();
  parallelMax(pool, split, [&](int worker, int workers) {
    const Share share = shareOf(triangles, worker, workers, kParticleAlign);
    triangleForces(cloth, air, wind, dt, share.begin, share.end);
    return 0.0f;
  });
  parallelMaxOverRange(pool, split, static_cast<std::uint32_t>(cloth.particles.size()),
                       [&](std::uint32_t begin, std::uint32_t end) {
                         particleAccelerations(cloth, begin, end);
                         return 0.0f;
                       });
}

}  // namespace drape
