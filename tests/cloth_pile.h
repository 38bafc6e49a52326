#pragma once
// The test pile of the self-collision tests: a free square cloth dropped onto a ball collider lying
// on the ground, where it folds into a pile.

#include "test_support.h"

namespace drape::test {

/// A square cloth lying flat at `height`, free, `resolution` particles a side over 1 m.
inline ClothDef flatCloth(int resolution, float height, bool selfCollision) {
  ClothDef def = makeSheet(resolution, 1.0f, height, PinPattern::None);
  def.mass = 0.5f;
  def.bend.compliance = 1e-3f;  // soft bending, so that it folds into a pile
  def.selfCollision = selfCollision;
  return def;
}

/// A world with the ground and a ball collider of radius 0.2 m lying on it at the origin, onto which
/// a flatCloth from 0.8 m falls into a pile.
inline World pileWorld(int substeps, int iterations, int threads = 1) {
  WorldDef def = makeWorldDef(iterations, substeps, 1e-3f);
  def.ground = GroundDef{};
  def.threads = threads;
  World world(def);
  ColliderDef ball;
  ball.shape = SphereShape{0.2f};
  ball.transform.position = {0.0f, 0.2f, 0.0f};
  world.addCollider(ball);
  return world;
}

}  // namespace drape::test
