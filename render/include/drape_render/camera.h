#pragma once
/// \file camera.h
/// Cameras of the renderer: where the eye is and what it looks at, an orbit controller for the demo,
/// and the ray under a point of the image (for grabbing cloth with the mouse). Pure math: no GL here.

#include "drape/math.h"

namespace drape {
class World;
}

namespace drape_render {

/// A perspective camera looking from position at target, y up.
struct Camera {
  drape::Vec3 position{0.0f, 2.0f, 8.0f};  ///< eye, metres
  drape::Vec3 target{0.0f, 1.5f, 0.0f};    ///< point looked at, metres; differs from position
  float fovDegrees = 45.0f;                ///< vertical field of view, degrees, in (0, 180)
};

/// A camera that frames everything in the world: cloths and cannons, seen from the front (+z) and a
/// little above. For scenes with no "camera".
Camera frameWorld(const drape::World& world);

/// A ray in world space.
struct Ray {
  drape::Vec3 origin;     ///< the eye
  drape::Vec3 direction;  ///< unit length
};

/// The ray through a point of the image. ndcX and ndcY are in [-1, 1], y up (the image's top edge is
/// ndcY = 1); aspect is width / height.
Ray cameraRay(const Camera& camera, float aspect, float ndcX, float ndcY);

/// Column-major 4x4 matrix, as OpenGL takes it.
struct Mat4 {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  ///< m[column * 4 + row]
};

/// World to eye space.
Mat4 viewMatrix(const Camera& camera);
/// Eye to clip space, depth mapped to [-1, 1] between near and far.
Mat4 projectionMatrix(const Camera& camera, float aspect, float nearPlane, float farPlane);
/// a * b.
Mat4 multiply(const Mat4& a, const Mat4& b);

/// Orbits a target: the demo's mouse camera. Angles in radians; yaw 0 looks along -z.
struct OrbitCamera {
  drape::Vec3 target{0.0f, 1.5f, 0.0f};  ///< centre of the orbit
  float yaw = 0.0f;                      ///< about +y; 0 puts the eye on +z of the target
  float pitch = 0.2f;                    ///< elevation of the eye, in (-pi/2, pi/2)
  float distance = 8.0f;                 ///< eye to target, metres, > 0
  float fovDegrees = 45.0f;              ///< vertical field of view, degrees

  /// The orbit that gives this camera (same eye, target and field of view).
  static OrbitCamera fromCamera(const Camera& camera);
  /// The camera of this orbit.
  Camera camera() const;
  /// Turns about the target (radians); pitch is kept within +-89 degrees.
  void rotate(float deltaYaw, float deltaPitch);
  /// Moves target and eye together in the view plane, by fractions of the distance.
  void pan(float right, float up);
  /// Multiplies the distance (factor < 1 moves closer), kept within [0.2, 500] metres.
  void zoom(float factor);
};

}  // namespace drape_render
