#pragma once
// Dihedral-angle bending (Mueller et al. 2007, "Position Based Dynamics", section 4.2, in its XPBD
// form): for every pair of triangles sharing an edge, the signed angle between their planes is kept
// at its rest angle. Unlike a bend link between the two opposite corners, it resists folding only:
// stretching the cloth in its plane leaves every angle as it is, so it adds no stiffness there.
//
// A hinge is the shared edge a -> b and the opposite corners c (of triangle a, b, c) and d (of the
// other). With e = x_b - x_a, n1 = (x_c - x_a) x e and n2 = e x (x_d - x_a) (the normals both
// triangles have when flat, whatever their winding), the angle is
//   theta = atan2((n1 x n2) . e / |e|, n1 . n2)
// and its gradients (Bridson et al. 2003, "Simulation of clothing with folds and wrinkles") are
//   d theta / d x_c = |e| n1 / |n1|^2,   d theta / d x_d = |e| n2 / |n2|^2,
//   d theta / d x_a = ((x_c - x_b) . e / |e|) n1 / |n1|^2 + ((x_d - x_b) . e / |e|) n2 / |n2|^2,
//   d theta / d x_b = -((x_c - x_a) . e / |e|) n1 / |n1|^2 - ((x_d - x_a) . e / |e|) n2 / |n2|^2,
// which add up to zero (moving the hinge whole changes no angle; tests/dihedral_bend_test.cpp checks
// them against finite differences). The projection is XPBD's with C = theta - rest (wrapped to
// (-pi, pi]): dlambda = -(C + alphaTilde lambda) stiffness / (sum w_i |grad_i|^2 + alphaTilde).

#include <cstdint>

#include "drape/math.h"

namespace drape {

// The signed angle of a hinge at these positions, radians in (-pi, pi]; 0 when flat.
double hingeAngle(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// The signed angle of a hinge (float) and its gradients with respect to its corners; valid is false
// for a sliver (a triangle whose height is under 1e-6 of the edge: its plane has no direction).
struct HingeGradients {
  float angle = 0.0f;
  Vec3 a, b, c, d;
  bool valid = false;
};
HingeGradients hingeGradients(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// What the projection of hinges reads and moves. Positions are either in separate arrays (x, y,
// z, inverseMass) or interleaved (4 floats a particle, `interleaved` not null), as the cloth's sweep
// keeps them; both give the same bytes.
struct HingeArrays {
  float* x;
  float* y;
  float* z;
  const float* inverseMass;
  float* interleaved;            // x, y, z, inverse mass of particle k at 4k, or null
  const std::uint32_t* corners;  // a, b, c, d of each hinge
  const float* restAngle;        // of each hinge, radians
  float* lambda;                 // XPBD multipliers, one per hinge (compliant), or null
  float stiffness;
  float alphaTilde;  // compliance / dt^2
};

// Projects hinges [begin, end) of one batch (no two share a particle), in order.
void projectHinges(const HingeArrays& arrays, std::uint32_t begin, std::uint32_t end);

}  // namespace drape
