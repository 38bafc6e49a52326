#include "drape_scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <utility>

#include "drape_mesh/mesh_file.h"

namespace drape_scene {
namespace {

using Json = nlohmann::json;

/// Largest scene file read.
constexpr std::size_t kMostSceneBytes = std::size_t{64} << 20;

using drape::kMaxContactsLimit;
using drape::kMaxSolverCount;
using drape::kMaxSpheresLimit;

/// What went wrong at one field. Thrown inside this file only; parseScene turns it into a message.
struct FieldError {
  std::string fieldPath;  ///< "cloths[0].resolution"; empty for the document as a whole
  std::string expected;   ///< "expected two integers >= 2, got [1,30]"
};

[[noreturn]] void fail(const std::string& fieldPath, std::string expected) {
  throw FieldError{fieldPath, std::move(expected)};
}

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string elementPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

/// A short description of a value for the "got ..." part of a message.
std::string describe(const Json& value) {
  constexpr std::size_t kLongest = 40;
  if (value.is_object()) return "an object";
  std::string text = value.dump();
  if (text.size() <= kLongest) return text;
  if (value.is_array()) return "an array of " + std::to_string(value.size()) + " elements";
  return text.substr(0, kLongest) + "...";
}

[[noreturn]] void failWithValue(const std::string& fieldPath, const std::string& expected, const Json& value) {
  fail(fieldPath, expected + ", got " + describe(value));
}

// ----- single values -----

/// A condition on a number, with the words that say what it accepts.
struct NumberRule {
  const char* expected;
  bool (*accepts)(float);
};

constexpr NumberRule kAnyNumber{"expected a finite number", [](float) { return true; }};
constexpr NumberRule kNonNegative{"expected a number >= 0", [](float v) { return v >= 0.0f; }};
constexpr NumberRule kFriction{"expected a Coulomb coefficient from 0 to 100",
                               [](float v) { return v >= 0.0f && v <= drape::kMaxFriction; }};
constexpr NumberRule kStiffness{"expected a number in (0, 1]", [](float v) { return v > 0.0f && v <= 1.0f; }};
constexpr NumberRule kFieldOfView{"expected an angle in degrees in (0, 180)",
                                  [](float v) { return v > 0.0f && v < 180.0f; }};
// The library's limits (drape/limits.h), in words; SceneFileHostile tests that the words match them.
constexpr NumberRule kTimestep{"expected a number of seconds from 1e-05 to 0.1",
                               [](float v) { return v >= drape::kMinTimestep && v <= drape::kMaxTimestep; }};
constexpr NumberRule kMass{"expected a mass in kg from 1e-06 to 1e+06",
                           [](float v) { return v >= drape::kMinMass && v <= drape::kMaxMass; }};
constexpr NumberRule kCompliance{"expected a compliance in m/N from 0 to 1000",
                                 [](float v) { return v >= 0.0f && v <= drape::kMaxCompliance; }};
constexpr NumberRule kTearStrain{"expected a relative stretch from 0 to 100",
                                 [](float v) { return v >= 0.0f && v <= drape::kMaxTearStrain; }};
constexpr NumberRule kRadius{"expected a radius in metres in (0, 100]",
                             [](float v) { return v > 0.0f && v <= drape::kMaxRadius; }};
constexpr NumberRule kSpeed{"expected a speed in m/s from 0 to 10000",
                            [](float v) { return v >= 0.0f && v <= drape::kMaxSpeed; }};
constexpr NumberRule kDamping{"expected a rate in 1/s from 0 to 1000",
                              [](float v) { return v >= 0.0f && v <= drape::kMaxDamping; }};
constexpr NumberRule kAirDensity{"expected a density in kg/m^3 from 0 to 10000",
                                 [](float v) { return v >= 0.0f && v <= drape::kMaxAirDensity; }};
constexpr NumberRule kAeroCoefficient{"expected a coefficient from 0 to 100",
                                      [](float v) { return v >= 0.0f && v <= drape::kMaxAeroCoefficient; }};
constexpr NumberRule kSleepSpeed{"expected a speed in m/s in (0, 10000]",
                                 [](float v) { return v > 0.0f && v <= drape::kMaxSpeed; }};
constexpr NumberRule kSleepSeconds{"expected a number of seconds from 0 to 10000",
                                   [](float v) { return v >= 0.0f && v <= drape::kMaxSleepSeconds; }};
constexpr NumberRule kGustAmplitude{"expected a fraction of the mean wind speed from 0 to 10",
                                    [](float v) { return v >= 0.0f && v <= drape::kMaxGustAmplitude; }};
constexpr NumberRule kGustLength{"expected a length in metres from 0.001 to 1e+06",
                                 [](float v) { return v >= drape::kMinGustScale && v <= drape::kMaxGustScale; }};
constexpr NumberRule kGustPeriod{"expected a time in seconds from 0.001 to 1e+06",
                                 [](float v) { return v >= drape::kMinGustScale && v <= drape::kMaxGustScale; }};

/// A JSON number as a finite float. A double beyond the float range (1e39) is rejected rather than
/// silently becoming infinity.
/// On failure the message shows shown (the whole vector when value is one component of it).
float readFloat(const Json& value, const std::string& path, const NumberRule& rule, const Json& shown) {
  if (!value.is_number()) failWithValue(path, rule.expected, shown);
  const double wide = value.get<double>();
  if (!std::isfinite(wide) || std::fabs(wide) > double{std::numeric_limits<float>::max()})
    fail(path, std::string(rule.expected) + ", got " + describe(shown) +
                   (&shown == &value ? ", which" : ", and " + describe(value)) + " does not fit in a float");
  const float number = static_cast<float>(wide);
  if (!rule.accepts(number)) failWithValue(path, rule.expected, shown);
  return number;
}

float readFloat(const Json& value, const std::string& path, const NumberRule& rule) {
  return readFloat(value, path, rule, value);
}

std::string integerExpectation(std::int64_t min, std::int64_t max) {
  if (max >= std::numeric_limits<int>::max()) return "expected an integer >= " + std::to_string(min);
  return "expected an integer from " + std::to_string(min) + " to " + std::to_string(max);
}

/// A JSON integer in [min, max], or nothing. 2.0 is not an integer here: a fraction where a count
/// belongs is more likely a mistake than a style.
std::optional<std::int64_t> integerIn(const Json& value, std::int64_t min, std::int64_t max) {
  if (!value.is_number_integer()) return std::nullopt;
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) return std::nullopt;
  const std::int64_t number = value.get<std::int64_t>();
  if (number < min || number > max) return std::nullopt;
  return number;
}

/// A JSON integer in [min, max]; on failure the message shows shown (the whole pair when value is
/// one element of it).
std::int64_t readInteger(const Json& value, const std::string& path, std::int64_t min, std::int64_t max,
                         const std::string& expected, const Json& shown) {
  const std::optional<std::int64_t> number = integerIn(value, min, max);
  if (!number) failWithValue(path, expected, shown);
  return *number;
}

int readInt(const Json& value, const std::string& path, int min, int max) {
  return static_cast<int>(readInteger(value, path, min, max, integerExpectation(min, max), value));
}

bool readBool(const Json& value, const std::string& path) {
  if (!value.is_boolean()) failWithValue(path, "expected true or false", value);
  return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
  if (!value.is_string()) failWithValue(path, "expected a string", value);
  return value.get<std::string>();
}

drape::Vec3 readVec3(const Json& value, const std::string& path) {
  constexpr const char* kExpected = "expected three finite numbers [x, y, z]";
  if (!value.is_array() || value.size() != 3) failWithValue(path, kExpected, value);
  const NumberRule rule{kExpected, kAnyNumber.accepts};
  return {readFloat(value[0], path, rule, value), readFloat(value[1], path, rule, value),
          readFloat(value[2], path, rule, value)};
}

/// A vector no longer than `longest`: expected says so in words.
drape::Vec3 readVec3AtMost(const Json& value, const std::string& path, float longest, const char* expected) {
  const drape::Vec3 vector = readVec3(value, path);
  if (!(drape::length(vector) <= longest)) failWithValue(path, expected, value);
  return vector;
}

drape::Vec3 readNonZeroVec3(const Json& value, const std::string& path) {
  const drape::Vec3 vector = readVec3(value, path);
  if (!(drape::lengthSquared(vector) > 0.0f)) failWithValue(path, "expected a non-zero vector [x, y, z]", value);
  return vector;
}

// ----- objects -----

/// Reads the fields of one JSON object. Rejects fields it does not know on construction, so a typo
/// ("radus") is reported as such instead of silently falling back to a default.
class ObjectReader {
 public:
  ObjectReader(const Json& value, std::string path, std::initializer_list<std::string_view> fields)
      : ObjectReader(value, std::move(path), std::span<const std::string_view>(fields.begin(), fields.size())) {}

  /// The same with a list made at run time (a collider's fields depend on its shape).
  ObjectReader(const Json& value, std::string path, std::span<const std::string_view> fields)
      : object_(value), path_(std::move(path)) {
    if (!object_.is_object()) {
      if (path_.empty()) fail("", "expected a JSON object at the top level, got " + describe(object_));
      failWithValue(path_, "expected an object", object_);
    }
    rejectUnknownFields(fields);
  }

  /// The field's value, or nullptr when it is absent.
  const Json* find(std::string_view key) const {
    const auto found = object_.find(key);
    return found == object_.end() ? nullptr : &*found;
  }

  /// The field's value; fails when it is absent.
  const Json& require(std::string_view key) const {
    const Json* value = find(key);
    if (value == nullptr) fail(path(key), "missing required field");
    return *value;
  }

  /// Field path of a field of this object.
  std::string path(std::string_view key) const { return childPath(path_, key); }

  /// Overwrites target when the field is present; target keeps its default otherwise.
  void number(std::string_view key, float& target, const NumberRule& rule) const {
    if (const Json* value = find(key)) target = readFloat(*value, path(key), rule);
  }
  void integer(std::string_view key, int& target, int min, int max) const {
    if (const Json* value = find(key)) target = readInt(*value, path(key), min, max);
  }
  void boolean(std::string_view key, bool& target) const {
    if (const Json* value = find(key)) target = readBool(*value, path(key));
  }
  void vector(std::string_view key, drape::Vec3& target) const {
    if (const Json* value = find(key)) target = readVec3(*value, path(key));
  }
  void nonZeroVector(std::string_view key, drape::Vec3& target) const {
    if (const Json* value = find(key)) target = readNonZeroVec3(*value, path(key));
  }

 private:
  void rejectUnknownFields(std::span<const std::string_view> fields) const {
    for (const auto& [key, value] : object_.items()) {
      bool known = false;
      for (std::string_view field : fields) known = known || field == key;
      if (known) continue;
      std::string list;
      for (std::string_view field : fields) list += (list.empty() ? "" : ", ") + std::string(field);
      fail(path(key), "unknown field (expected one of: " + list + ")");
    }
  }

  const Json& object_;
  std::string path_;
};

/// Calls read(element, path) for each element of an optional array field.
template <class Read>
void forEachElement(const ObjectReader& reader, std::string_view key, Read read) {
  const Json* list = reader.find(key);
  if (list == nullptr) return;
  if (!list->is_array()) failWithValue(reader.path(key), "expected an array", *list);
  for (std::size_t i = 0; i < list->size(); ++i) read((*list)[i], elementPath(reader.path(key), i));
}

/// Object names: required, non-empty, free of '#' (it separates a cannon's name from the shot
/// number in dumps) and unique across cloths, spheres and cannons.
class NameRegistry {
 public:
  std::string claim(const ObjectReader& reader) {
    const std::string path = reader.path("name");
    const Json& value = reader.require("name");
    constexpr const char* kExpected = "expected a non-empty string without '#'";
    if (!value.is_string()) failWithValue(path, kExpected, value);
    std::string name = value.get<std::string>();
    if (name.empty() || name.find('#') != std::string::npos) failWithValue(path, kExpected, value);
    const auto [existing, inserted] = owners_.emplace(name, path);
    if (!inserted) fail(path, "expected a unique name, but \"" + name + "\" is also " + existing->second);
    return name;
  }

 private:
  std::map<std::string, std::string> owners_;  // name -> field path of its first use
};

// ----- world settings -----

drape::GroundDef readGround(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"height", "friction"});
  drape::GroundDef ground;
  reader.number("height", ground.height, kAnyNumber);
  reader.number("friction", ground.friction, kNonNegative);
  return ground;
}

drape::Aabb readBounds(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"min", "max"});
  drape::Aabb bounds{readVec3(reader.require("min"), reader.path("min")),
                     readVec3(reader.require("max"), reader.path("max"))};
  if (bounds.min.x > bounds.max.x || bounds.min.y > bounds.max.y || bounds.min.z > bounds.max.z)
    failWithValue(reader.path("max"), "expected every component >= the one of bounds.min", *reader.find("max"));
  return bounds;
}

drape::GustDef readGust(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"amplitude", "length_scale", "period", "seed"});
  drape::GustDef gust;
  reader.number("amplitude", gust.amplitude, kGustAmplitude);
  reader.number("length_scale", gust.lengthScale, kGustLength);
  reader.number("period", gust.period, kGustPeriod);
  if (const Json* seed = reader.find("seed")) {
    constexpr std::int64_t kMostSeed = std::numeric_limits<std::uint32_t>::max();
    gust.seed = static_cast<std::uint32_t>(
        readInteger(*seed, reader.path("seed"), 0, kMostSeed, "expected an integer from 0 to 4294967295", *seed));
  }
  return gust;
}

/// "air": the wind's velocity and the air's drag and lift on cloth (drape::AirDef).
drape::AirDef readAir(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"wind", "density", "drag_coefficient", "lift_coefficient", "gust"});
  drape::AirDef air;
  if (const Json* wind = reader.find("wind"))
    air.wind = readVec3AtMost(*wind, reader.path("wind"), drape::kMaxSpeed,
                              "expected a velocity [x, y, z] of at most 10000 m/s");
  reader.number("density", air.density, kAirDensity);
  reader.number("drag_coefficient", air.dragCoefficient, kAeroCoefficient);
  reader.number("lift_coefficient", air.liftCoefficient, kAeroCoefficient);
  if (const Json* gust = reader.find("gust")) air.gust = readGust(*gust, reader.path("gust"));
  return air;
}

/// "sleep": true or false, or an object {"enabled", "speed", "seconds"} (enabled unless it says
/// false) (drape::SleepDef).
drape::SleepDef readSleep(const Json& value, const std::string& path) {
  drape::SleepDef sleep;
  if (value.is_boolean()) {
    sleep.enabled = value.get<bool>();
    return sleep;
  }
  if (!value.is_object()) failWithValue(path, "expected true, false or an object {enabled, speed, seconds}", value);
  const ObjectReader reader(value, path, {"enabled", "speed", "seconds"});
  sleep.enabled = true;
  reader.boolean("enabled", sleep.enabled);
  reader.number("speed", sleep.speed, kSleepSpeed);
  reader.number("seconds", sleep.seconds, kSleepSeconds);
  return sleep;
}

// A time in seconds as a short number ("1e-05", "0.016"), for messages.
std::string secondsText(float seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(seconds));
  return text;
}

drape::WorldDef readWorld(const ObjectReader& top) {
  drape::WorldDef world;
  top.number("timestep", world.timestep, kTimestep);
  top.integer("substeps", world.solver.substeps, 1, kMaxSolverCount);
  if (world.timestep < drape::kMinSubstep * static_cast<float>(world.solver.substeps)) {
    const auto most = static_cast<long long>(std::floor(world.timestep / drape::kMinSubstep * (1.0f + 1e-6f)));
    fail(top.path("substeps"),
         "expected at most " + std::to_string(most) + " substeps for a timestep of " + secondsText(world.timestep) +
             " s (a substep, timestep / substeps, is at least 1e-6 s), got " + std::to_string(world.solver.substeps));
  }
  top.integer("iterations", world.solver.iterations, 1, kMaxSolverCount);
  top.number("tolerance", world.solver.tolerance, kNonNegative);
  top.boolean("sqrt_approximation", world.solver.sqrtApproximation);
  if (const Json* gravity = top.find("gravity"))
    world.gravity = readVec3AtMost(*gravity, top.path("gravity"), drape::kMaxAcceleration,
                                   "expected an acceleration [x, y, z] of at most 1000 m/s^2");
  if (const Json* wind = top.find("wind"))
    world.wind = readVec3AtMost(*wind, top.path("wind"), drape::kMaxWindPressure,
                                "expected a pressure [x, y, z] of at most 10000 N/m^2");
  if (const Json* air = top.find("air")) world.air = readAir(*air, top.path("air"));
  top.number("damping", world.damping, kDamping);
  if (const Json* ground = top.find("ground")) world.ground = readGround(*ground, top.path("ground"));
  if (const Json* bounds = top.find("bounds")) world.bounds = readBounds(*bounds, top.path("bounds"));
  top.integer("max_spheres", world.maxSpheres, 0, kMaxSpheresLimit);
  top.integer("max_contacts", world.maxContacts, 0, kMaxContactsLimit);
  top.number("rest_speed", world.restSpeed, kNonNegative);
  top.number("cull_rest_seconds", world.cullRestSeconds, kNonNegative);
  if (const Json* sleep = top.find("sleep")) world.sleep = readSleep(*sleep, top.path("sleep"));
  return world;
}

SceneCamera readCamera(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"position", "target", "fov"});
  SceneCamera camera;
  camera.position = readVec3(reader.require("position"), reader.path("position"));
  camera.target = readVec3(reader.require("target"), reader.path("target"));
  reader.number("fov", camera.fov, kFieldOfView);
  if (camera.target == camera.position)
    failWithValue(reader.path("target"), "expected a point different from camera.position", *reader.find("target"));
  return camera;
}

// ----- cloths -----

void readSize(const Json& value, const std::string& path, drape::ClothDef& cloth) {
  constexpr NumberRule kRule{"expected two numbers in (0, 10000] [u, v] in metres",
                             [](float v) { return v > 0.0f && v <= drape::kMaxClothSize; }};
  if (!value.is_array() || value.size() != 2) failWithValue(path, kRule.expected, value);
  cloth.sizeU = readFloat(value[0], path, kRule, value);
  cloth.sizeV = readFloat(value[1], path, kRule, value);
}

void readResolution(const Json& value, const std::string& path, drape::ClothDef& cloth) {
  const std::string expected = "expected two integers >= 2";
  if (!value.is_array() || value.size() != 2) failWithValue(path, expected, value);
  const std::int64_t u = readInteger(value[0], path, 2, drape::kMaxClothParticles, expected, value);
  const std::int64_t v = readInteger(value[1], path, 2, drape::kMaxClothParticles, expected, value);
  if (u * v > drape::kMaxClothParticles)
    fail(path, "expected at most " + std::to_string(drape::kMaxClothParticles) + " particles (u * v), got " +
                   std::to_string(u) + " * " + std::to_string(v) + " = " + std::to_string(u * v));
  cloth.resolutionU = static_cast<int>(u);
  cloth.resolutionV = static_cast<int>(v);
}

drape::GridIndex readPinnedParticle(const Json& value, const std::string& path, const drape::ClothDef& cloth) {
  const std::string expected = "expected [i, j] with 0 <= i < " + std::to_string(cloth.resolutionU) + " and 0 <= j < " +
                               std::to_string(cloth.resolutionV);
  if (!value.is_array() || value.size() != 2) failWithValue(path, expected, value);
  const auto i = readInteger(value[0], path, 0, cloth.resolutionU - 1, expected, value);
  const auto j = readInteger(value[1], path, 0, cloth.resolutionV - 1, expected, value);
  return {static_cast<int>(i), static_cast<int>(j)};
}

std::vector<drape::GridIndex> readPinned(const Json& value, const std::string& path, const drape::ClothDef& cloth) {
  if (value.is_array()) {
    std::vector<drape::GridIndex> pinned;
    for (std::size_t k = 0; k < value.size(); ++k)
      pinned.push_back(readPinnedParticle(value[k], elementPath(path, k), cloth));
    return pinned;
  }
  static const std::pair<const char*, drape::PinPattern> kPatterns[] = {
      {"none", drape::PinPattern::None},
      {"corners", drape::PinPattern::Corners},
      {"first-row", drape::PinPattern::FirstRow},
      {"first-row-ends", drape::PinPattern::FirstRowEnds},
  };
  if (value.is_string()) {
    for (const auto& [name, pattern] : kPatterns) {
      if (value.get<std::string>() == name)
        return drape::pinnedParticles(pattern, cloth.resolutionU, cloth.resolutionV);
    }
  }
  failWithValue(path, R"(expected "none", "corners", "first-row", "first-row-ends" or a list of [i, j] pairs)", value);
}

void readConstraintParams(const ObjectReader& cloth, std::string_view key, drape::ConstraintParams& params) {
  const Json* value = cloth.find(key);
  if (value == nullptr) return;
  const ObjectReader reader(*value, cloth.path(key),
                            {"enabled", "stiffness", "compliance", "tear_strain", "tear_force"});
  reader.boolean("enabled", params.enabled);
  reader.number("stiffness", params.stiffness, kStiffness);
  reader.number("compliance", params.compliance, kCompliance);
  reader.number("tear_strain", params.tearStrain, kTearStrain);
  reader.number("tear_force", params.tearForce, kNonNegative);
  // A rigid link keeps no force to compare (its XPBD multiplier is not kept).
  if (params.tearForce > 0.0f && params.compliance == 0.0f)
    failWithValue(reader.path("tear_force"), "expected 0 while compliance is 0 (a rigid family keeps no force)",
                  *reader.find("tear_force"));
}

void checkAxesNotParallel(const ObjectReader& reader, const drape::ClothDef& cloth) {
  // The same threshold as the library: the sine of the angle between the axes above 1e-3.
  const drape::Vec3 normal = drape::cross(drape::normalize(cloth.axisU), drape::normalize(cloth.axisV));
  if (drape::lengthSquared(normal) < 1e-6f) {
    const Json* axisV = reader.find("axis_v");
    const std::string got = axisV == nullptr ? "the default [0, -1, 0]" : describe(*axisV);
    fail(reader.path("axis_v"), "expected a direction not parallel to axis_u, got " + got);
  }
}

/// Default squares of a checker along each side of the UV square, and the most accepted.
constexpr int kDefaultCheckerSquares = 8;
constexpr int kMostCheckerSquares = 1024;

/// "pattern" and "checker_squares" of a cloth: how a renderer paints it (NamedCloth::checkerSquares).
/// A checker needs UVs: a grid has its own; a mesh cloth needs them from its file (meshFile, hasUvs).
int readPattern(const ObjectReader& reader, bool hasUvs, const std::string& meshFile) {
  bool checker = false;
  if (const Json* pattern = reader.find("pattern")) {
    constexpr const char* kExpected = R"(expected "plain" or "checker")";
    if (!pattern->is_string()) failWithValue(reader.path("pattern"), kExpected, *pattern);
    const std::string name = pattern->get<std::string>();
    if (name != "plain" && name != "checker") failWithValue(reader.path("pattern"), kExpected, *pattern);
    checker = name == "checker";
    if (checker && !hasUvs)
      fail(reader.path("pattern"), "expected \"plain\": a checker is drawn over UVs, and " + meshFile + " has none");
  }
  int squares = kDefaultCheckerSquares;
  if (const Json* value = reader.find("checker_squares")) {
    if (!checker)
      failWithValue(reader.path("checker_squares"), "expected no checker_squares without \"pattern\": \"checker\"",
                    *value);
    squares = readInt(*value, reader.path("checker_squares"), 1, kMostCheckerSquares);
  }
  return checker ? squares : 0;
}

// ----- mesh cloths -----

// "bend_model": "links" (the default) or "dihedral" (BendModel).
drape::BendModel readBendModel(const ObjectReader& reader) {
  const Json* value = reader.find("bend_model");
  if (value == nullptr) return drape::BendModel::Links;
  constexpr const char* kExpected = R"(expected "links" or "dihedral")";
  if (!value->is_string()) failWithValue(reader.path("bend_model"), kExpected, *value);
  const std::string name = value->get<std::string>();
  if (name == "links") return drape::BendModel::Links;
  if (name == "dihedral") return drape::BendModel::Dihedral;
  failWithValue(reader.path("bend_model"), kExpected, *value);
}

constexpr NumberRule kPositive{"expected a number > 0", [](float v) { return v > 0.0f; }};
constexpr NumberRule kWeldDistance{"expected a distance in metres from 0 to 10000",
                                   [](float v) { return v >= 0.0f && v <= drape::kMaxClothSize; }};

/// translation + rotation (degrees about x, then y, then z) of scale times a point.
struct MeshTransform {
  drape::Vec3 translation;
  drape::Vec3 rotationDegrees;
  drape::Vec3 scale{1.0f, 1.0f, 1.0f};

  drape::Vec3 apply(drape::Vec3 p) const {
    constexpr double kRadians = 3.14159265358979323846 / 180.0;
    double v[3] = {double{p.x} * scale.x, double{p.y} * scale.y, double{p.z} * scale.z};
    const double angles[3] = {rotationDegrees.x * kRadians, rotationDegrees.y * kRadians, rotationDegrees.z * kRadians};
    for (int axis = 0; axis < 3; ++axis) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // the plane the rotation about `axis` turns
      const double c = std::cos(angles[axis]), s = std::sin(angles[axis]);
      const double va = v[a] * c - v[b] * s, vb = v[a] * s + v[b] * c;
      v[a] = va;
      v[b] = vb;
    }
    return {static_cast<float>(v[0] + translation.x), static_cast<float>(v[1] + translation.y),
            static_cast<float>(v[2] + translation.z)};
  }
};

MeshTransform readMeshTransform(const Json& value, const std::string& path) {
  const ObjectReader reader(value, path, {"translation", "rotation", "scale"});
  MeshTransform transform;
  reader.vector("translation", transform.translation);
  reader.vector("rotation", transform.rotationDegrees);
  if (const Json* scale = reader.find("scale")) {
    constexpr const char* kExpected = "expected a number > 0 or three numbers [x, y, z] > 0";
    const NumberRule rule{kExpected, kPositive.accepts};
    if (scale->is_array() && scale->size() == 3) {
      transform.scale = {readFloat((*scale)[0], reader.path("scale"), rule, *scale),
                         readFloat((*scale)[1], reader.path("scale"), rule, *scale),
                         readFloat((*scale)[2], reader.path("scale"), rule, *scale)};
    } else {
      const float uniform = readFloat(*scale, reader.path("scale"), rule);
      transform.scale = {uniform, uniform, uniform};
    }
  }
  return transform;
}

/// "pinned" of a mesh cloth: vertex indices, a box (in the scene, after the transform) or "weights"
/// (the file's per-vertex pin weights, >= 0.5 pins).
std::vector<std::uint32_t> readMeshPins(const Json& value, const std::string& path, const drape_mesh::MeshData& mesh,
                                        const std::vector<drape::Vec3>& positions) {
  const auto count = static_cast<std::int64_t>(positions.size());
  std::vector<std::uint32_t> pins;
  if (value.is_array()) {
    const std::string expected = "expected a vertex index from 0 to " + std::to_string(count - 1);
    for (std::size_t k = 0; k < value.size(); ++k)
      pins.push_back(
          static_cast<std::uint32_t>(readInteger(value[k], elementPath(path, k), 0, count - 1, expected, value[k])));
    return pins;
  }
  if (value.is_string() && value.get<std::string>() == "weights") {
    if (mesh.pinWeights.empty())
      fail(path, "expected pin weights in the mesh file (a glTF _PIN or COLOR_0 attribute), but it has none");
    for (std::uint32_t v = 0; v < mesh.pinWeights.size(); ++v)
      if (mesh.pinWeights[v] >= 0.5f) pins.push_back(v);
    if (pins.empty()) fail(path, "expected some vertex with a pin weight >= 0.5, but none has");
    return pins;
  }
  if (!value.is_object()) failWithValue(path, "expected vertex indices, {\"box\": {...}} or \"weights\"", value);
  const ObjectReader reader(value, path, {"box"});
  const drape::Aabb box = readBounds(reader.require("box"), reader.path("box"));
  for (std::uint32_t v = 0; v < positions.size(); ++v)
    if (box.contains(positions[v])) pins.push_back(v);
  if (pins.empty()) fail(reader.path("box"), "expected a box that holds some vertex of the mesh, but it holds none");
  return pins;
}

NamedCloth readMeshCloth(const ObjectReader& reader, NameRegistry& names, const std::filesystem::path& folder) {
  NamedCloth named;
  named.name = names.claim(reader);
  auto mesh = std::make_shared<ClothMesh>();
  const std::filesystem::path file(readString(reader.require("mesh"), reader.path("mesh")));
  mesh->file = (file.is_absolute() ? file : folder / file).string();
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(mesh->file);
  if (!load.ok()) fail(reader.path("mesh"), load.error);
  drape::MeshClothDef& def = mesh->def;
  MeshTransform transform;
  if (const Json* value = reader.find("transform")) transform = readMeshTransform(*value, reader.path("transform"));
  for (const drape::Vec3& p : load.mesh->positions) def.positions.push_back(transform.apply(p));
  def.triangles = load.mesh->triangles;
  mesh->cornerUvs = load.mesh->cornerUvs;
  if (const Json* pinned = reader.find("pinned"))
    def.pinned = readMeshPins(*pinned, reader.path("pinned"), *load.mesh, def.positions);
  reader.number("mass", def.mass, kMass);
  reader.number("thickness", def.thickness, kNonNegative);
  reader.number("friction", def.friction, kNonNegative);
  reader.number("static_friction", def.staticFriction, kFriction);
  reader.number("weld_distance", def.weldDistance, kWeldDistance);
  readConstraintParams(reader, "structural", def.structural);
  readConstraintParams(reader, "shear", def.shear);
  readConstraintParams(reader, "bend", def.bend);
  def.bendModel = readBendModel(reader);
  reader.boolean("tethers", def.tethers);
  reader.boolean("self_collision", def.selfCollision);
  named.checkerSquares = readPattern(reader, !mesh->cornerUvs.empty(), mesh->file);
  // What only the whole mesh can tell (its extent, whether any triangle has an area, its size).
  if (const char* problem = drape::checkMeshClothDef(def); *problem != '\0')
    fail(reader.path("mesh"), mesh->file + ": " + problem);
  named.mesh = std::move(mesh);
  return named;
}

NamedCloth readCloth(const Json& value, const std::string& path, NameRegistry& names,
                     const std::filesystem::path& folder) {
  if (value.is_object() && value.contains("mesh")) {
    const ObjectReader reader(value, path,
                              {"name", "mesh", "transform", "pinned", "attach_to", "mass", "thickness", "friction",
                               "static_friction", "weld_distance", "structural", "shear", "bend", "bend_model",
                               "tethers", "self_collision", "pattern", "checker_squares"});
    return readMeshCloth(reader, names, folder);
  }
  const ObjectReader reader(value, path,
                            {"name", "origin", "axis_u", "axis_v", "size", "resolution", "mass", "thickness",
                             "friction", "static_friction", "pinned", "attach_to", "structural", "shear", "bend",
                             "tethers", "self_collision", "pattern", "checker_squares"});
  NamedCloth named;
  named.name = names.claim(reader);
  drape::ClothDef& cloth = named.cloth;
  cloth.origin = readVec3(reader.require("origin"), reader.path("origin"));
  reader.nonZeroVector("axis_u", cloth.axisU);
  reader.nonZeroVector("axis_v", cloth.axisV);
  checkAxesNotParallel(reader, cloth);
  if (const Json* size = reader.find("size")) readSize(*size, reader.path("size"), cloth);
  if (const Json* resolution = reader.find("resolution")) readResolution(*resolution, reader.path("resolution"), cloth);
  reader.number("mass", cloth.mass, kMass);
  reader.number("thickness", cloth.thickness, kNonNegative);
  reader.number("friction", cloth.friction, kNonNegative);
  reader.number("static_friction", cloth.staticFriction, kFriction);
  if (const Json* pinned = reader.find("pinned")) cloth.pinned = readPinned(*pinned, reader.path("pinned"), cloth);
  readConstraintParams(reader, "structural", cloth.structural);
  readConstraintParams(reader, "shear", cloth.shear);
  readConstraintParams(reader, "bend", cloth.bend);
  reader.boolean("tethers", cloth.tethers);
  reader.boolean("self_collision", cloth.selfCollision);
  named.checkerSquares = readPattern(reader, /*hasUvs=*/true, "");
  return named;
}

// ----- spheres and cannons -----

NamedSphere readSphere(const Json& value, const std::string& path, NameRegistry& names) {
  const ObjectReader reader(value, path, {"name", "position", "velocity", "radius", "mass"});
  NamedSphere named;
  named.name = names.claim(reader);
  drape::SphereDef& sphere = named.sphere;
  sphere.position = readVec3(reader.require("position"), reader.path("position"));
  if (const Json* velocity = reader.find("velocity"))
    sphere.velocity = readVec3AtMost(*velocity, reader.path("velocity"), drape::kMaxSpeed,
                                     "expected a velocity [x, y, z] of at most 10000 m/s");
  reader.number("radius", sphere.radius, kRadius);
  reader.number("mass", sphere.mass, kMass);
  return named;
}

std::vector<float> readFireTimes(const Json& value, const std::string& path) {
  if (!value.is_array()) failWithValue(path, "expected an array of times in seconds", value);
  std::vector<float> times;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const std::string elementAt = elementPath(path, k);
    const float time = readFloat(value[k], elementAt, {"expected a time >= 0 in seconds", kNonNegative.accepts});
    if (!times.empty() && time < times.back())
      failWithValue(elementAt, "expected times in ascending order (>= " + value[k - 1].dump() + ")", value[k]);
    times.push_back(time);
  }
  return times;
}

NamedCannon readCannon(const Json& value, const std::string& path, NameRegistry& names) {
  const ObjectReader reader(value, path, {"name", "position", "direction", "speed", "radius", "mass", "fire_at"});
  NamedCannon named;
  named.name = names.claim(reader);
  drape::CannonDef& cannon = named.cannon;
  cannon.position = readVec3(reader.require("position"), reader.path("position"));
  reader.nonZeroVector("direction", cannon.direction);
  reader.number("speed", cannon.launch.speed, kSpeed);
  reader.number("radius", cannon.launch.radius, kRadius);
  reader.number("mass", cannon.launch.mass, kMass);
  if (const Json* times = reader.find("fire_at")) cannon.fireTimes = readFireTimes(*times, reader.path("fire_at"));
  return named;
}

// ----- colliders -----

constexpr NumberRule kColliderRadius{"expected a radius in metres in (0, 10000]",
                                     [](float v) { return v > 0.0f && v <= drape::kMaxColliderSize; }};
constexpr NumberRule kColliderLength{"expected a length in metres from 0 to 10000",
                                     [](float v) { return v >= 0.0f && v <= drape::kMaxColliderSize; }};
constexpr NumberRule kPeriod{"expected a period in seconds > 0", [](float v) { return v > 0.0f; }};

/// Fields every collider may have, whatever its shape.
constexpr std::string_view kColliderFields[] = {"name",     "shape",           "position",
                                                "rotation", "velocity",        "angular_velocity",
                                                "friction", "static_friction", "oscillation"};

/// A collider's shape names, each with the fields of its own.
struct ShapeKind {
  std::string_view name;
  std::vector<std::string_view> fields;
};

const std::vector<ShapeKind>& shapeKinds() {
  static const std::vector<ShapeKind> kinds = {
      {"plane", {}},
      {"sphere", {"radius"}},
      {"capsule", {"radius", "half_height"}},
      {"box", {"half_extents"}},
      {"mesh", {"mesh", "scale", "thickness"}},
  };
  return kinds;
}

/// The shape named by a collider's "shape" field, or nullptr when it has none (ObjectReader then
/// reports it missing). Read before the other fields: which of them are known depends on it.
const ShapeKind* findShapeKind(const Json& value, const std::string& path) {
  if (!value.is_object()) failWithValue(path, "expected an object", value);
  const auto shape = value.find("shape");
  if (shape == value.end()) return nullptr;
  constexpr const char* kExpected = R"(expected "plane", "sphere", "capsule", "box" or "mesh")";
  if (!shape->is_string()) failWithValue(childPath(path, "shape"), kExpected, *shape);
  for (const ShapeKind& kind : shapeKinds())
    if (kind.name == shape->get<std::string>()) return &kind;
  failWithValue(childPath(path, "shape"), kExpected, *shape);
}

/// A point no farther than kMaxColliderSize from the origin along any axis.
drape::Vec3 readColliderPoint(const Json& value, const std::string& path) {
  const drape::Vec3 p = readVec3(value, path);
  const float most = drape::kMaxColliderSize;
  if (!(std::fabs(p.x) <= most && std::fabs(p.y) <= most && std::fabs(p.z) <= most))
    failWithValue(path, "expected a position [x, y, z] with every coordinate from -10000 to 10000 m", value);
  return p;
}

/// "rotation": {"axis": [x, y, z], "degrees": a}, or a unit quaternion [x, y, z, w].
drape::Quat readRotation(const Json& value, const std::string& path) {
  constexpr const char* kExpected = R"(expected {"axis": [x, y, z], "degrees": a} or a unit quaternion [x, y, z, w])";
  if (!value.is_array() && !value.is_object()) failWithValue(path, kExpected, value);
  if (value.is_array()) {
    if (value.size() != 4) failWithValue(path, kExpected, value);
    const NumberRule rule{kExpected, kAnyNumber.accepts};
    const drape::Quat q{readFloat(value[0], path, rule, value), readFloat(value[1], path, rule, value),
                        readFloat(value[2], path, rule, value), readFloat(value[3], path, rule, value)};
    if (!drape::isUnitQuat(q)) failWithValue(path, "expected a quaternion [x, y, z, w] of length 1", value);
    return drape::normalize(q);
  }
  const ObjectReader reader(value, path, {"axis", "degrees"});
  const drape::Vec3 axis = readNonZeroVec3(reader.require("axis"), reader.path("axis"));
  if (!drape::isDirection(axis))
    failWithValue(reader.path("axis"), "expected a direction [x, y, z]", *reader.find("axis"));
  const float degrees = readFloat(reader.require("degrees"), reader.path("degrees"),
                                  {"expected an angle in degrees", kAnyNumber.accepts});
  constexpr double kRadians = 3.14159265358979323846 / 180.0;
  // The angle is reduced in double first: sin and cos of a float angle of thousands of degrees lose digits.
  return drape::axisAngle(axis, static_cast<float>(std::remainder(double{degrees}, 360.0) * kRadians));
}

/// Three numbers, each in (0, kMaxColliderSize].
drape::Vec3 readHalfExtents(const Json& value, const std::string& path) {
  constexpr const char* kExpected = "expected three half sides [x, y, z] in metres, each in (0, 10000]";
  if (!value.is_array() || value.size() != 3) failWithValue(path, kExpected, value);
  const NumberRule rule{kExpected, kColliderRadius.accepts};
  return {readFloat(value[0], path, rule, value), readFloat(value[1], path, rule, value),
          readFloat(value[2], path, rule, value)};
}

/// "scale" of a mesh collider: one number or three, each > 0.
drape::Vec3 readScale(const Json& value, const std::string& path) {
  constexpr const char* kExpected = "expected a number > 0 or three numbers [x, y, z] > 0";
  const NumberRule rule{kExpected, kPositive.accepts};
  if (value.is_array() && value.size() == 3)
    return {readFloat(value[0], path, rule, value), readFloat(value[1], path, rule, value),
            readFloat(value[2], path, rule, value)};
  const float uniform = readFloat(value, path, rule);
  return {uniform, uniform, uniform};
}

/// A mesh collider: the file's triangles, scaled, in the collider's frame.
drape::TriangleMeshShape readMeshShape(const ObjectReader& reader, const std::filesystem::path& folder,
                                       std::string& meshFile) {
  const std::filesystem::path file(readString(reader.require("mesh"), reader.path("mesh")));
  meshFile = (file.is_absolute() ? file : folder / file).string();
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(meshFile);
  if (!load.ok()) fail(reader.path("mesh"), load.error);
  const std::size_t triangles = load.mesh->triangles.size() / 3;
  if (triangles == 0) fail(reader.path("mesh"), meshFile + ": expected a mesh with triangles, got none");
  if (triangles > static_cast<std::size_t>(drape::kMaxColliderTriangles))
    fail(reader.path("mesh"), meshFile + ": expected at most " + std::to_string(drape::kMaxColliderTriangles) +
                                  " triangles, got " + std::to_string(triangles));
  drape::TriangleMeshShape shape;
  drape::Vec3 scale{1.0f, 1.0f, 1.0f};
  if (const Json* value = reader.find("scale")) scale = readScale(*value, reader.path("scale"));
  for (const drape::Vec3& p : load.mesh->positions) {
    const drape::Vec3 scaled{p.x * scale.x, p.y * scale.y, p.z * scale.z};
    const float most = drape::kMaxColliderSize;
    if (!(std::fabs(scaled.x) <= most && std::fabs(scaled.y) <= most && std::fabs(scaled.z) <= most))
      fail(reader.find("scale") != nullptr ? reader.path("scale") : reader.path("mesh"),
           "expected every vertex of " + meshFile + " within 10000 m of the collider's origin once scaled");
    shape.vertices.push_back(scaled);
  }
  shape.triangles = load.mesh->triangles;
  reader.number("thickness", shape.thickness, kColliderLength);
  return shape;
}

drape::ColliderShape readShape(const ShapeKind& kind, const ObjectReader& reader, const std::filesystem::path& folder,
                               std::string& meshFile) {
  if (kind.name == "sphere")
    return drape::SphereShape{readFloat(reader.require("radius"), reader.path("radius"), kColliderRadius)};
  if (kind.name == "capsule")
    return drape::CapsuleShape{readFloat(reader.require("radius"), reader.path("radius"), kColliderRadius),
                               readFloat(reader.require("half_height"), reader.path("half_height"), kColliderLength)};
  if (kind.name == "box")
    return drape::BoxShape{readHalfExtents(reader.require("half_extents"), reader.path("half_extents"))};
  if (kind.name == "mesh") return readMeshShape(reader, folder, meshFile);
  return drape::PlaneShape{};
}

/// "oscillation": {"amplitude", "period"}, which must keep the collider within the library's reach and
/// speed (its fastest speed, at the middle of a swing, is |amplitude| 2 pi / period).
ColliderOscillation readOscillation(const Json& value, const std::string& path, drape::Vec3 position) {
  const ObjectReader reader(value, path, {"amplitude", "period"});
  ColliderOscillation oscillation;
  oscillation.amplitude = readVec3(reader.require("amplitude"), reader.path("amplitude"));
  oscillation.period = readFloat(reader.require("period"), reader.path("period"), kPeriod);
  const drape::Vec3 a = oscillation.amplitude;
  const float most = drape::kMaxColliderSize;
  if (!(std::fabs(position.x) + std::fabs(a.x) <= most && std::fabs(position.y) + std::fabs(a.y) <= most &&
        std::fabs(position.z) + std::fabs(a.z) <= most))
    failWithValue(reader.path("amplitude"),
                  "expected an amplitude that keeps the collider within 10000 m of the origin along every axis",
                  *reader.find("amplitude"));
  const double peakSpeed = double{drape::length(a)} * 2.0 * 3.14159265358979323846 / oscillation.period;
  if (!(peakSpeed <= double{drape::kMaxSpeed}))
    fail(reader.path("period"),
         "expected a period that keeps the fastest speed, |amplitude| * 2 pi / period, at "
         "most 10000 m/s, got " +
             secondsText(static_cast<float>(peakSpeed)) + " m/s");
  return oscillation;
}

/// The fields of a collider's shape kind after the common ones, for ObjectReader.
std::vector<std::string_view> colliderFields(const ShapeKind* kind) {
  std::vector<std::string_view> fields(std::begin(kColliderFields), std::end(kColliderFields));
  if (kind != nullptr) {
    fields.insert(fields.end(), kind->fields.begin(), kind->fields.end());
  } else {  // no shape yet: every shape's fields are known, and the message says the shape is missing
    for (const ShapeKind& each : shapeKinds()) fields.insert(fields.end(), each.fields.begin(), each.fields.end());
  }
  return fields;
}

NamedCollider readCollider(const Json& value, const std::string& path, NameRegistry& names,
                           const std::filesystem::path& folder) {
  const ShapeKind* kind = findShapeKind(value, path);
  const ObjectReader reader(value, path, colliderFields(kind));
  NamedCollider named;
  if (reader.find("name") != nullptr) named.name = names.claim(reader);
  reader.require("shape");
  drape::ColliderDef& def = named.collider;
  def.shape = readShape(*kind, reader, folder, named.meshFile);
  if (const Json* position = reader.find("position"))
    def.transform.position = readColliderPoint(*position, reader.path("position"));
  if (const Json* rotation = reader.find("rotation"))
    def.transform.rotation = readRotation(*rotation, reader.path("rotation"));
  if (const Json* velocity = reader.find("velocity"))
    def.linearVelocity = readVec3AtMost(*velocity, reader.path("velocity"), drape::kMaxSpeed,
                                        "expected a velocity [x, y, z] of at most 10000 m/s");
  if (const Json* angular = reader.find("angular_velocity"))
    def.angularVelocity = readVec3AtMost(*angular, reader.path("angular_velocity"), drape::kMaxAngularSpeed,
                                         "expected an angular velocity [x, y, z] of at most 1000 rad/s");
  reader.number("friction", def.friction, kFriction);
  reader.number("static_friction", def.staticFriction, kFriction);
  if (const Json* oscillation = reader.find("oscillation")) {
    if (const Json* velocity = reader.find("velocity"))
      failWithValue(reader.path("velocity"), "expected no velocity beside an oscillation, which sets it", *velocity);
    named.oscillation = readOscillation(*oscillation, reader.path("oscillation"), def.transform.position);
  }
  return named;
}

// ----- attachments -----

/// Whether a cloth pins any particle (grid pins by (i, j), mesh pins by vertex).
bool pinsAny(const NamedCloth& cloth) {
  return cloth.mesh ? !cloth.mesh->def.pinned.empty() : !cloth.cloth.pinned.empty();
}

/// A cloth's "attach_to": the index of the named collider its pins follow, or -1 without the field.
int readAttachment(const Json& cloth, const std::string& path, const NamedCloth& named,
                   const std::vector<NamedCollider>& colliders) {
  const auto value = cloth.find("attach_to");
  if (value == cloth.end()) return -1;
  constexpr const char* kExpected = "expected the name of a collider of the scene";
  if (!value->is_string()) failWithValue(path, kExpected, *value);
  const std::string name = value->get<std::string>();
  int found = -1;
  for (std::size_t k = 0; k < colliders.size() && !name.empty(); ++k)
    if (colliders[k].name == name) found = static_cast<int>(k);
  if (found < 0) failWithValue(path, kExpected, *value);
  if (!pinsAny(named)) fail(path, "expected pinned particles to attach, but the cloth pins none");
  return found;
}

// ----- the document -----

/// The library's own checks, as a safety net: the reader above should already have rejected
/// everything they reject, with a more precise field path.
void checkWithLibrary(const Scene& scene) {
  const auto check = [](const char* problem, const std::string& path) {
    if (*problem != '\0') fail(path, std::string("rejected by the library: ") + problem);
  };
  check(drape::checkWorldDef(scene.world), "");
  // A mesh cloth was checked by the library already (readMeshCloth, the only check that can tell
  // whether anything is left of the mesh once it is cleaned); checking it again would weld it again.
  for (std::size_t i = 0; i < scene.cloths.size(); ++i) {
    if (!scene.cloths[i].mesh) check(drape::checkClothDef(scene.cloths[i].cloth), elementPath("cloths", i));
  }
  for (std::size_t i = 0; i < scene.spheres.size(); ++i)
    check(drape::checkSphereDef(scene.spheres[i].sphere), elementPath("spheres", i));
  for (std::size_t i = 0; i < scene.cannons.size(); ++i)
    check(drape::checkCannonDef(scene.cannons[i].cannon), elementPath("cannons", i));
  for (std::size_t i = 0; i < scene.colliders.size(); ++i)
    check(drape::checkColliderDef(scene.colliders[i].collider), elementPath("colliders", i));
}

Scene readScene(const Json& document, const std::filesystem::path& folder) {
  const ObjectReader top(
      document, "",
      {"description", "timestep",     "substeps",   "iterations",        "tolerance", "sqrt_approximation",
       "gravity",     "wind",         "air",        "damping",           "ground",    "bounds",
       "max_spheres", "max_contacts", "rest_speed", "cull_rest_seconds", "sleep",     "camera",
       "cloths",      "spheres",      "cannons",    "colliders"});
  Scene scene;
  if (const Json* description = top.find("description")) scene.description = readString(*description, "description");
  scene.world = readWorld(top);
  if (const Json* camera = top.find("camera")) scene.camera = readCamera(*camera, "camera");
  NameRegistry names;
  forEachElement(top, "cloths", [&](const Json& value, const std::string& path) {
    scene.cloths.push_back(readCloth(value, path, names, folder));
  });
  forEachElement(top, "spheres", [&](const Json& value, const std::string& path) {
    scene.spheres.push_back(readSphere(value, path, names));
  });
  forEachElement(top, "cannons", [&](const Json& value, const std::string& path) {
    scene.cannons.push_back(readCannon(value, path, names));
  });
  forEachElement(top, "colliders", [&](const Json& value, const std::string& path) {
    scene.colliders.push_back(readCollider(value, path, names, folder));
  });
  // Colliders come after cloths in a file, so a cloth's "attach_to" is resolved once all are read.
  for (std::size_t i = 0; i < scene.cloths.size(); ++i) {
    const std::string path = childPath(elementPath(top.path("cloths"), i), "attach_to");
    scene.cloths[i].attachedTo = readAttachment(top.require("cloths")[i], path, scene.cloths[i], scene.colliders);
  }
  if (scene.spheres.size() > static_cast<std::size_t>(scene.world.maxSpheres))
    fail("spheres", "expected at most max_spheres = " + std::to_string(scene.world.maxSpheres) + " spheres, got " +
                        std::to_string(scene.spheres.size()));
  checkWithLibrary(scene);
  return scene;
}

/// Rejects a field given twice in one object: nlohmann keeps the last one silently, which hides
/// copy-and-paste mistakes. Tracks the field path of the value being parsed from parser events.
class DuplicateFieldDetector {
 public:
  static constexpr std::size_t kMostNesting = 32;
  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        countElement();
        // No scene nests more than a few levels; a value nested 100,000 deep overflowed the stack
        // when its message printed it.
        if (frames_.size() >= kMostNesting)
          fail(currentPath(), "expected at most " + std::to_string(kMostNesting) +
                                  " levels of arrays and objects, got a value nested deeper than that");
        frames_.push_back({event == Json::parse_event_t::array_start, {}, {}, 0});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        frames_.pop_back();
        break;
      case Json::parse_event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) fail(currentPath(), "field given twice");
        break;
      }
      case Json::parse_event_t::value:
        countElement();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool isArray = false;
    std::string key;             // the field being parsed, in an object
    std::set<std::string> keys;  // fields seen so far, in an object
    std::size_t elements = 0;    // elements seen so far, in an array
  };

  void countElement() {
    if (!frames_.empty() && frames_.back().isArray) ++frames_.back().elements;
  }

  std::string currentPath() const {
    std::string path;
    for (const Frame& frame : frames_)
      path = frame.isArray ? elementPath(path, frame.elements - 1) : childPath(path, frame.key);
    return path;
  }

  std::vector<Frame> frames_;
};

/// "line 3, column 4: syntax error ..." from nlohmann's "[json.exception.parse_error.101] parse error
/// at line 3, column 4: syntax error ...".
std::string describeJsonError(const Json::exception& error) {
  std::string text = error.what();
  const std::size_t prefixEnd = text.find("] ");
  if (prefixEnd != std::string::npos) text.erase(0, prefixEnd + 2);
  constexpr std::string_view kParseError = "parse error at ";
  if (text.starts_with(kParseError)) text.erase(0, kParseError.size());
  return "invalid JSON: " + text;
}

std::string formatError(const std::string& file, const std::string& fieldPath, const std::string& expected) {
  return fieldPath.empty() ? file + ": " + expected : file + ": " + fieldPath + ": " + expected;
}

SceneResult failure(std::string message) { return SceneResult{std::nullopt, std::move(message)}; }

}  // namespace

SceneResult parseScene(std::string_view jsonText, const std::string& pathForMessages) {
  try {
    const Json document = Json::parse(jsonText.begin(), jsonText.end(), DuplicateFieldDetector{});
    // Mesh files are found relative to the scene file's folder.
    Scene scene = readScene(document, std::filesystem::path(pathForMessages).parent_path());
    scene.path = pathForMessages;
    return SceneResult{std::move(scene), {}};
  } catch (const FieldError& error) {
    return failure(formatError(pathForMessages, error.fieldPath, error.expected));
  } catch (const Json::exception& error) {
    return failure(formatError(pathForMessages, "", describeJsonError(error)));
  } catch (const std::exception& error) {
    return failure(formatError(pathForMessages, "", error.what()));
  }
}

namespace {

bool isMeshFile(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".obj" || extension == ".gltf" || extension == ".glb";
}

/// A mesh file as a scene of its own: the mesh as a cloth (1 kg, its highest 2 % of vertices pinned),
/// moved so that it stands centred over a ground, with a camera in front of it and a cannon there.
SceneResult meshScene(const std::string& path) {
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(path);
  if (!load.ok()) return failure(load.error);
  const drape_mesh::MeshData& data = *load.mesh;
  drape::Aabb box{data.positions[0], data.positions[0]};
  for (const drape::Vec3& p : data.positions) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
  }
  const drape::Vec3 extent = box.max - box.min;
  const float size = std::max({extent.x, extent.y, extent.z, 1e-3f});
  const drape::Vec3 shift{-(box.min.x + box.max.x) / 2, size * 0.25f - box.min.y, -(box.min.z + box.max.z) / 2};
  auto mesh = std::make_shared<ClothMesh>();
  mesh->file = path;
  mesh->cornerUvs = data.cornerUvs;
  for (const drape::Vec3& p : data.positions) mesh->def.positions.push_back(p + shift);
  mesh->def.triangles = data.triangles;
  std::vector<std::uint32_t> byHeight(data.positions.size());
  for (std::uint32_t v = 0; v < byHeight.size(); ++v) byHeight[v] = v;
  std::stable_sort(byHeight.begin(), byHeight.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return data.positions[a].y > data.positions[b].y; });
  byHeight.resize(std::max<std::size_t>(1, (byHeight.size() * 2 + 99) / 100));
  std::sort(byHeight.begin(), byHeight.end());
  mesh->def.pinned = byHeight;
  if (const char* problem = drape::checkMeshClothDef(mesh->def); *problem != '\0')
    return failure(path + ": " + problem);
  Scene scene;
  scene.path = path;
  scene.description = "The mesh " + path + " as a cloth, its highest 2 % of vertices pinned.";
  scene.world.solver = {4, 4, 1e-3f, false};
  scene.world.damping = 0.05f;
  scene.world.ground = drape::GroundDef{0.0f, 0.5f};
  const float half = std::max(size, 1.0f) * 60.0f;  // room for the cannon's balls
  scene.world.bounds = {{-half, -half, -half}, {half, half, half}};
  const drape::Vec3 centre{0.0f, size * 0.25f + extent.y / 2, 0.0f};
  const drape::Vec3 eye = centre + drape::Vec3{0.0f, size * 0.3f, size * 2.2f + 0.5f};
  scene.camera = SceneCamera{eye, centre, 45.0f};
  NamedCannon cannon;
  cannon.name = "cannon";
  cannon.cannon.position = eye + drape::Vec3{0.0f, -size * 0.3f, 0.0f};
  cannon.cannon.direction = drape::normalize(centre - cannon.cannon.position);
  cannon.cannon.launch = {std::clamp(size * 6.0f, 1.0f, 60.0f), std::clamp(size * 0.05f, 0.01f, 1.0f), 0.2f};
  scene.cannons.push_back(cannon);
  NamedCloth cloth;
  cloth.name = std::filesystem::path(path).stem().string();
  if (cloth.name.empty() || cloth.name.find('#') != std::string::npos) cloth.name = "mesh";
  // Drawn with a checker over its UVs when the file has them, so that their layout shows.
  if (!mesh->cornerUvs.empty()) cloth.checkerSquares = kDefaultCheckerSquares;
  cloth.mesh = std::move(mesh);
  scene.cloths.push_back(std::move(cloth));
  return SceneResult{std::move(scene), {}};
}

}  // namespace

SceneResult loadSceneFile(const std::string& path) {
  if (isMeshFile(path)) return meshScene(path);
  try {
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return failure(formatError(path, "", std::string("cannot read the file: ") + std::strerror(errno)));
    std::string text;
    char buffer[1 << 16];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
      // A scene is a few kilobytes; /dev/zero or a wrong path to a huge file would be read until
      // memory ran out.
      if (text.size() + count > kMostSceneBytes)
        return failure(formatError(
            path, "",
            "expected a scene file of at most " + std::to_string(kMostSceneBytes >> 20) + " MiB, got a larger one"));
      text.append(buffer, count);
    }
    // fread sets errno on Linux (for example EISDIR when the path is a directory).
    if (std::ferror(file.get()))
      return failure(formatError(path, "", std::string("cannot read the file: ") + std::strerror(errno)));
    return parseScene(text, path);
  } catch (const std::exception& error) {
    return failure(formatError(path, "", error.what()));
  }
}

const drape::ConstraintParams& NamedCloth::params(drape::ConstraintKind kind) const {
  switch (kind) {
    case drape::ConstraintKind::Structural:
      return mesh ? mesh->def.structural : cloth.structural;
    case drape::ConstraintKind::Shear:
      return mesh ? mesh->def.shear : cloth.shear;
    case drape::ConstraintKind::Bend:
      break;
  }
  return mesh ? mesh->def.bend : cloth.bend;
}

}  // namespace drape_scene
