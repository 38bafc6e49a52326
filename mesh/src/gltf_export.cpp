// The glTF export (animation_export.h) through Debian's tinygltf, which writes the document and its
// binary chunk; the model is built here.

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "drape_mesh/animation_export.h"

namespace drape_mesh {
namespace {

// One buffer, grown view by view (each 4-byte aligned), and accessors over the views.
class ModelBuilder {
 public:
  tinygltf::Model model;

  ModelBuilder() {
    model.asset.version = "2.0";
    model.asset.generator = "drape export";
    model.buffers.emplace_back();
  }

  // An accessor of `count` elements of `components` floats; min and max given for those that need them.
  // vertex: the data of a vertex attribute (its view's target is the array buffer).
  int floats(const std::vector<float>& values, int type, int components, bool bounds, bool vertex = false) {
    const int view = addView(values.data(), values.size() * sizeof(float));
    if (vertex) model.bufferViews[static_cast<std::size_t>(view)].target = TINYGLTF_TARGET_ARRAY_BUFFER;
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    accessor.type = type;
    if (bounds) {
      accessor.minValues.assign(static_cast<std::size_t>(components), INFINITY);
      accessor.maxValues.assign(static_cast<std::size_t>(components), -INFINITY);
      for (std::size_t k = 0; k < values.size(); ++k) {
        const std::size_t c = k % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], double{values[k]});
        accessor.maxValues[c] = std::max(accessor.maxValues[c], double{values[k]});
      }
    }
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int indices(const std::vector<std::uint32_t>& values) {
    const int view = addView(values.data(), values.size() * sizeof(std::uint32_t));
    model.bufferViews[static_cast<std::size_t>(view)].target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = values.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int material(const std::string& name, std::vector<double> colour, bool doubleSided) {
    tinygltf::Material material;
    material.name = name;
    material.pbrMetallicRoughness.baseColorFactor = std::move(colour);
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    material.doubleSided = doubleSided;
    model.materials.push_back(material);
    return static_cast<int>(model.materials.size() - 1);
  }

  int node(const std::string& name, int mesh) {
    tinygltf::Node node;
    node.name = name;
    node.mesh = mesh;
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size() - 1);
  }

 private:
  int addView(const void* data, std::size_t bytes) {
    std::vector<unsigned char>& buffer = model.buffers[0].data;
    while (buffer.size() % 4 != 0) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
  }
};

int addPrimitiveMesh(ModelBuilder& b, const std::string& name, const std::vector<float>& positions,
                     const std::vector<std::uint32_t>& triangles, int material) {
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = b.floats(positions, TINYGLTF_TYPE_VEC3, 3, true, true);
  primitive.indices = b.indices(triangles);
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = material;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  b.model.meshes.push_back(mesh);
  return static_cast<int>(b.model.meshes.size() - 1);
}

// A sphere of radius 1: rings of latitude by longitude.
void unitSphere(std::vector<float>& positions, std::vector<std::uint32_t>& triangles) {
  constexpr int kRings = 10, kSegments = 16;
  constexpr double kPi = 3.14159265358979323846;
  for (int r = 0; r <= kRings; ++r) {
    const double polar = kPi * r / kRings;
    for (int s = 0; s <= kSegments; ++s) {
      const double around = 2.0 * kPi * s / kSegments;
      positions.insert(positions.end(),
                       {static_cast<float>(std::sin(polar) * std::cos(around)), static_cast<float>(std::cos(polar)),
                        static_cast<float>(std::sin(polar) * std::sin(around))});
    }
  }
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const auto a = static_cast<std::uint32_t>(r * (kSegments + 1) + s), b = a + kSegments + 1;
      if (r > 0) triangles.insert(triangles.end(), {a, a + 1, b});
      if (r + 1 < kRings) triangles.insert(triangles.end(), {a + 1, b + 1, b});
    }
  }
}

void addChannel(tinygltf::Animation& animation, int node, const char* path, int input, int output,
                const char* interpolation) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = interpolation;
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size() - 1);
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

}  // namespace

std::string glbBytes(const AnimationScene& scene) {
  ModelBuilder b;
  tinygltf::Scene root;
  tinygltf::Animation animation;
  animation.name = "simulation";
  const std::size_t frames = scene.frames.size();
  const int times = b.floats(scene.times, TINYGLTF_TYPE_SCALAR, 1, true);  // samplers' inputs need min and max
  const int clothMaterial = b.material("cloth", {0.75, 0.12, 0.12, 1.0}, true);
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    const std::vector<float>& base = scene.frames[0][s];
    const int mesh = addPrimitiveMesh(b, surface.name, base, surface.triangles, clothMaterial);
    // Morph target k - 1 is frame k, as displacements from frame 0.
    tinygltf::Primitive& primitive = b.model.meshes[static_cast<std::size_t>(mesh)].primitives[0];
    for (std::size_t k = 1; k < frames; ++k) {
      std::vector<float> delta(base.size());
      for (std::size_t c = 0; c < base.size(); ++c) delta[c] = scene.frames[k][s][c] - base[c];
      primitive.targets.push_back({{"POSITION", b.floats(delta, TINYGLTF_TYPE_VEC3, 3, true, true)}});
    }
    b.model.meshes[static_cast<std::size_t>(mesh)].weights.assign(frames - 1, 0.0);
    const int node = b.node(surface.name, mesh);
    root.nodes.push_back(node);
    if (frames > 1) {
      // At frame k, target k - 1 has weight 1 and the others 0.
      std::vector<float> weights(frames * (frames - 1), 0.0f);
      for (std::size_t k = 1; k < frames; ++k) weights[k * (frames - 1) + (k - 1)] = 1.0f;
      addChannel(animation, node, "weights", times, b.floats(weights, TINYGLTF_TYPE_SCALAR, 1, false),
                 scene.stepped ? "STEP" : "LINEAR");
    }
  }
  if (!scene.spheres.empty()) {
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    unitSphere(positions, triangles);
    const int sphereMesh =
        addPrimitiveMesh(b, "sphere", positions, triangles, b.material("sphere", {0.9, 0.55, 0.1, 1.0}, false));
    for (std::size_t t = 0; t < scene.spheres.size(); ++t) {
      const SphereTrack& track = scene.spheres[t];
      const int node = b.node("sphere " + std::to_string(t), sphereMesh);
      root.nodes.push_back(node);
      std::vector<float> scales;
      for (std::size_t k = 0; k < frames; ++k) {
        const float r = track.present[k] ? track.radius : 0.0f;
        scales.insert(scales.end(), {r, r, r});
      }
      addChannel(animation, node, "translation", times, b.floats(track.positions, TINYGLTF_TYPE_VEC3, 3, false),
                 scene.stepped ? "STEP" : "LINEAR");
      addChannel(animation, node, "scale", times, b.floats(scales, TINYGLTF_TYPE_VEC3, 3, false), "STEP");
    }
  }
  if (scene.hasGround) {
    const float h = scene.groundHeight;
    const std::vector<float> corners{-50, h, -50, 50, h, -50, 50, h, 50, -50, h, 50};
    const int ground = addPrimitiveMesh(b, "ground", corners, {0, 2, 1, 0, 3, 2},
                                        b.material("ground", {0.55, 0.58, 0.55, 1.0}, false));
    root.nodes.push_back(b.node("ground", ground));
  }
  if (!animation.channels.empty()) b.model.animations.push_back(animation);
  b.model.scenes.push_back(root);
  b.model.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  writer.WriteGltfSceneToStream(&b.model, out, false, true);
  return out.str();
}

}  // namespace drape_mesh
