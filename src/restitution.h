#pragma once
// Restitution of spheres, after a substep's relaxation. Position-based contacts are perfectly
// inelastic: the sweeps take out the normal speed a body came in with. Each touching contact whose
// bodies were closing faster than a threshold (before the relaxation, from where integration put
// them) gets its normal speed set to -e times that closing speed, e the larger of the two bodies'
// coefficients (as Mueller, Macklin, Chentanez, Jeschke and Kim, "Detailed Rigid Body Simulation
// with Extended Position Based Dynamics", 2020, 3.5). Between spheres the change is shared by inverse
// mass, so momentum is kept. The threshold, twice what gravity adds in a substep, keeps a resting
// ball at rest instead of hopping on every substep's fall.

#include <span>

#include "colliders/collider.h"
#include "colliders/collider_contact.h"
#include "contacts.h"
#include "sphere_pool.h"

namespace drape {

void bounceSpheres(SpherePool& spheres, const ContactSet& contacts, const ColliderContactList& colliderContacts,
                   std::span<const Collider> colliders, Vec3 gravity, float dt);

}  // namespace drape
