#pragma once
/// \file drape.h
/// Everything a user of the drape library needs: include this one header.

#include "drape/assert.h"
#include "drape/cloth_def.h"
#include "drape/collider_def.h"
#include "drape/ids.h"
#include "drape/limits.h"
#include "drape/math.h"
#include "drape/mesh_cloth_def.h"
#include "drape/projectile.h"
#include "drape/simd.h"
#include "drape/world.h"
#include "drape/world_def.h"
