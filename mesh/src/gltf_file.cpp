// glTF 2.0 through Debian's tinygltf (a shared library there: no implementation is compiled here).
// The default scene's nodes are walked with their transforms (matrix, or translation, rotation and
// scale); each triangle primitive of a node's mesh adds its vertices and triangles. Every accessor
// is checked against its buffer before it is read, so a hostile file cannot make it read outside.

#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>

#include "drape/cloth_def.h"
#include "mesh_reading.h"

namespace drape_mesh {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

constexpr Matrix kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

Matrix localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix m{};
    for (int k = 0; k < 16; ++k) m[k] = node.matrix[k];
    return m;
  }
  Matrix m = kIdentity;
  if (node.scale.size() == 3) {
    Matrix s = kIdentity;
    s[0] = node.scale[0];
    s[5] = node.scale[1];
    s[10] = node.scale[2];
    m = s;
  }
  if (node.rotation.size() == 4) {
    const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const Matrix r{1 - 2 * (y * y + z * z),
                   2 * (x * y + z * w),
                   2 * (x * z - y * w),
                   0,
                   2 * (x * y - z * w),
                   1 - 2 * (x * x + z * z),
                   2 * (y * z + x * w),
                   0,
                   2 * (x * z + y * w),
                   2 * (y * z - x * w),
                   1 - 2 * (x * x + y * y),
                   0,
                   0,
                   0,
                   0,
                   1};
    m = multiply(r, m);
  }
  if (node.translation.size() == 3) {
    Matrix t = kIdentity;
    t[12] = node.translation[0];
    t[13] = node.translation[1];
    t[14] = node.translation[2];
    m = multiply(t, m);
  }
  return m;
}

// Reads `components` numbers of every element of an accessor as floats (normalised integers scaled
// to [0, 1]; integers as they are), after checking that every byte read lies in its buffer view.
std::string readAccessor(const tinygltf::Model& model, int index, int components, std::vector<double>& out) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    return "an accessor index is out of range";
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  if (accessor.sparse.isSparse) return "sparse accessors are not supported";
  if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type)) != components)
    return "accessor " + std::to_string(index) + " has the wrong type";
  if (accessor.bufferView < 0 || static_cast<std::size_t>(accessor.bufferView) >= model.bufferViews.size())
    return "accessor " + std::to_string(index) + " has no buffer view";
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    return "a buffer view names no buffer";
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
  const int stride = accessor.ByteStride(view);
  if (size <= 0 || stride <= 0) return "accessor " + std::to_string(index) + " has a bad component type or stride";
  const std::size_t element = static_cast<std::size_t>(size) * static_cast<std::size_t>(components);
  if (accessor.count == 0) return "";
  // The last byte read, in the view and in the buffer (in 64 bits: nothing here can overflow them).
  const unsigned long long last =
      accessor.byteOffset + (accessor.count - 1) * static_cast<unsigned long long>(stride) + element;
  if (last > view.byteLength || view.byteOffset + view.byteLength > buffer.size())
    return "accessor " + std::to_string(index) + " reaches past the end of its buffer";
  const unsigned char* base = buffer.data() + view.byteOffset + accessor.byteOffset;
  out.resize(accessor.count * static_cast<std::size_t>(components));
  for (std::size_t e = 0; e < accessor.count; ++e) {
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = base + e * static_cast<std::size_t>(stride) + static_cast<std::size_t>(c * size);
      double value = 0.0;
      switch (accessor.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f = 0.0f;
          std::memcpy(&f, p, sizeof f);
          value = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          value = *p / (accessor.normalized ? 255.0 : 1.0);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u = 0;
          std::memcpy(&u, p, sizeof u);
          value = u / (accessor.normalized ? 65535.0 : 1.0);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u = 0;
          std::memcpy(&u, p, sizeof u);
          value = u;
          break;
        }
        default:
          return "accessor " + std::to_string(index) + " has a component type this reader does not take";
      }
      out[e * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = value;
    }
  }
  return "";
}

std::string addPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const Matrix& transform,
                         MeshData& mesh, bool& everyCornerHasUv) {
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1) return "";  // points and lines: no cloth
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return "a triangle primitive has no POSITION";
  std::vector<double> positions, indices, uvs, pins;
  if (std::string e = readAccessor(model, position->second, 3, positions); !e.empty()) return e;
  const std::size_t first = mesh.positions.size(), count = positions.size() / 3;
  // Nodes may instance one mesh many times: the sum is bounded by what a cloth may have.
  if (first + count > 4 * static_cast<std::size_t>(drape::kMaxClothParticles))
    return "the scene has more vertices than a cloth may have";
  if (primitive.indices >= 0) {
    if (std::string e = readAccessor(model, primitive.indices, 1, indices); !e.empty()) return e;
  } else {
    for (std::size_t k = 0; k < count; ++k) indices.push_back(static_cast<double>(k));
  }
  if (indices.size() % 3 != 0) return "a triangle primitive has a number of indices that is not a multiple of 3";
  for (std::size_t v = 0; v < count; ++v) {
    const double x = positions[3 * v], y = positions[3 * v + 1], z = positions[3 * v + 2];
    const double p[3] = {transform[0] * x + transform[4] * y + transform[8] * z + transform[12],
                         transform[1] * x + transform[5] * y + transform[9] * z + transform[13],
                         transform[2] * x + transform[6] * y + transform[10] * z + transform[14]};
    mesh.positions.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
  }
  for (double i : indices) {
    if (!(i >= 0.0 && i < static_cast<double>(count))) return "a triangle names a vertex its primitive does not have";
    mesh.triangles.push_back(static_cast<std::uint32_t>(first + static_cast<std::size_t>(i)));
  }
  // Pin weights: _PIN, else COLOR_0's red (3 or 4 components); 0 where the primitive has neither.
  const auto pin = primitive.attributes.find("_PIN");
  const auto colour = primitive.attributes.find("COLOR_0");
  if (pin != primitive.attributes.end()) {
    if (std::string e = readAccessor(model, pin->second, 1, pins); !e.empty()) return e;
  } else if (colour != primitive.attributes.end()) {
    const bool known = colour->second >= 0 && static_cast<std::size_t>(colour->second) < model.accessors.size();
    const int components =
        known && model.accessors[static_cast<std::size_t>(colour->second)].type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    std::vector<double> colours;
    if (std::string e = readAccessor(model, colour->second, components, colours); !e.empty()) return e;
    for (std::size_t v = 0; v < colours.size() / static_cast<std::size_t>(components); ++v)
      pins.push_back(colours[v * static_cast<std::size_t>(components)]);
  }
  if (!pins.empty() || !mesh.pinWeights.empty()) {
    mesh.pinWeights.resize(first, 0.0f);
    for (std::size_t v = 0; v < count; ++v)
      mesh.pinWeights.push_back(v < pins.size() ? static_cast<float>(pins[v]) : 0.0f);
  }
  const auto uv = primitive.attributes.find("TEXCOORD_0");
  everyCornerHasUv = everyCornerHasUv && uv != primitive.attributes.end();
  if (everyCornerHasUv) {
    if (std::string e = readAccessor(model, uv->second, 2, uvs); !e.empty()) return e;
    for (double i : indices) {
      const auto k = static_cast<std::size_t>(i);
      if (2 * k + 1 >= uvs.size()) return "TEXCOORD_0 has fewer elements than POSITION";
      mesh.cornerUvs.push_back(static_cast<float>(uvs[2 * k]));
      mesh.cornerUvs.push_back(static_cast<float>(uvs[2 * k + 1]));
    }
  }
  return "";
}

// Images are not needed for cloth: none is decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// Files a glTF document names (external buffers): read from its folder, none when it has none.
bool readNamedFile(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* folder) {
  const auto* base = static_cast<const std::string*>(folder);
  if (base->empty()) {
    *error = "this glTF document names an external file, " + path + ", and has no folder to read it from";
    return false;
  }
  return tinygltf::ReadWholeFile(out, error, path, nullptr);
}

bool fileExists(const std::string& path, void* folder) {
  return !static_cast<const std::string*>(folder)->empty() && tinygltf::FileExists(path, nullptr);
}

std::string keepPath(const std::string& path, void*) { return path; }

bool writeNothing(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

}  // namespace

std::string readGltf(std::string_view bytes, bool binary, const std::string& folder, MeshData& mesh) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  std::string base = folder;
  loader.SetFsCallbacks({fileExists, keepPath, readNamedFile, writeNothing, &base});
  tinygltf::Model model;
  std::string error, warning;
  const bool read = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         static_cast<unsigned int>(bytes.size()), folder)
                           : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                                        static_cast<unsigned int>(bytes.size()), folder);
  if (!read) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return "not a readable glTF file" + (error.empty() ? std::string() : " (" + error + ")");
  }
  std::vector<int> roots;
  const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (static_cast<std::size_t>(sceneIndex) < model.scenes.size()) {
    roots = model.scenes[static_cast<std::size_t>(sceneIndex)].nodes;
  } else {
    for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) roots.push_back(n);
  }
  bool everyCornerHasUv = true;
  // Depth first. glTF's nodes are disjoint trees: a node reached twice (a hostile cycle, or a shared
  // child) is refused rather than walked again.
  std::vector<std::pair<int, Matrix>> stack;
  std::vector<bool> visited(model.nodes.size(), false);
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, kIdentity});
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size()) return "a node index is out of range";
    if (visited[static_cast<std::size_t>(node)])
      return "node " + std::to_string(node) + " is reached twice (the nodes must be trees)";
    visited[static_cast<std::size_t>(node)] = true;
    const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(node)];
    const Matrix transform = multiply(parent, localTransform(n));
    if (n.mesh >= 0) {
      if (static_cast<std::size_t>(n.mesh) >= model.meshes.size()) return "a node names a mesh the file does not have";
      for (const tinygltf::Primitive& primitive : model.meshes[static_cast<std::size_t>(n.mesh)].primitives) {
        if (std::string e = addPrimitive(model, primitive, transform, mesh, everyCornerHasUv); !e.empty()) return e;
      }
    }
    for (auto child = n.children.rbegin(); child != n.children.rend(); ++child) stack.push_back({*child, transform});
  }
  if (!everyCornerHasUv) mesh.cornerUvs.clear();
  if (!mesh.pinWeights.empty()) mesh.pinWeights.resize(mesh.positions.size(), 0.0f);
  return "";
}

}  // namespace drape_mesh
