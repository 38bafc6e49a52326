#include "drape_mesh/animation_export.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace drape_mesh {
namespace {

void appendFloat(std::string& out, float value) {
  char text[32];
  std::snprintf(text, sizeof text, " %.9g", static_cast<double>(value));
  out += text;
}

// Area-weighted vertex normals: each triangle adds its cross product to its corners.
std::vector<float> vertexNormals(const Surface& surface, const std::vector<float>& p) {
  std::vector<float> n(3 * static_cast<std::size_t>(surface.vertexCount), 0.0f);
  for (std::size_t t = 0; t + 2 < surface.triangles.size(); t += 3) {
    const std::uint32_t a = surface.triangles[t], b = surface.triangles[t + 1], c = surface.triangles[t + 2];
    float e1[3], e2[3];
    for (int k = 0; k < 3; ++k) {
      e1[k] = p[3 * b + k] - p[3 * a + k];
      e2[k] = p[3 * c + k] - p[3 * a + k];
    }
    const float cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                            e1[0] * e2[1] - e1[1] * e2[0]};
    for (std::uint32_t v : {a, b, c})
      for (int k = 0; k < 3; ++k) n[3 * v + k] += cross[k];
  }
  for (std::size_t v = 0; v < surface.vertexCount; ++v) {
    const float length = std::sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
    for (int k = 0; k < 3; ++k) n[3 * v + k] = length > 0.0f ? n[3 * v + k] / length : (k == 1 ? 1.0f : 0.0f);
  }
  return n;
}

template <class T>
void appendBinary(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::string objText(const std::vector<Surface>& surfaces, const Frame& frame, const std::string& comment) {
  std::string out = "# " + comment + "\n";
  // OBJ indices count across the whole file, from 1.
  std::size_t vertexBase = 1, uvBase = 1;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const Surface& surface = surfaces[s];
    const std::vector<float>& p = frame[s];
    out += "o " + surface.name + "\n";
    for (std::size_t v = 0; v < surface.vertexCount; ++v) {
      out += "v";
      for (int k = 0; k < 3; ++k) appendFloat(out, p[3 * v + k]);
      out += "\n";
    }
    const std::vector<float> normals = vertexNormals(surface, p);
    for (std::size_t v = 0; v < surface.vertexCount; ++v) {
      out += "vn";
      for (int k = 0; k < 3; ++k) appendFloat(out, normals[3 * v + k]);
      out += "\n";
    }
    const bool uvs = surface.cornerUvs.size() == surface.triangles.size() * 2;
    if (uvs) {
      for (std::size_t c = 0; c < surface.triangles.size(); ++c) {
        out += "vt";
        appendFloat(out, surface.cornerUvs[2 * c]);
        appendFloat(out, surface.cornerUvs[2 * c + 1]);
        out += "\n";
      }
    }
    for (std::size_t t = 0; t + 2 < surface.triangles.size(); t += 3) {
      out += "f";
      for (std::size_t c = t; c < t + 3; ++c) {
        const std::string v = std::to_string(vertexBase + surface.triangles[c]);
        out += " " + v + "/" + (uvs ? std::to_string(uvBase + c) : std::string()) + "/" + v;
      }
      out += "\n";
    }
    vertexBase += surface.vertexCount;
    if (uvs) uvBase += surface.triangles.size();
  }
  return out;
}

std::string pc2Bytes(const std::vector<Frame>& frames, float startFrame) {
  std::uint32_t points = 0;
  if (!frames.empty())
    for (const std::vector<float>& surface : frames[0]) points += static_cast<std::uint32_t>(surface.size() / 3);
  std::string out("POINTCACHE2\0", 12);
  appendBinary<std::int32_t>(out, 1);
  appendBinary<std::int32_t>(out, static_cast<std::int32_t>(points));
  appendBinary<float>(out, startFrame);
  appendBinary<float>(out, 1.0f);
  appendBinary<std::int32_t>(out, static_cast<std::int32_t>(frames.size()));
  for (const Frame& frame : frames)
    for (const std::vector<float>& surface : frame)
      for (float value : surface) appendBinary<float>(out, value);
  return out;
}

PointCache readPc2(const std::string& bytes) {
  PointCache cache;
  constexpr std::size_t kHeader = 12 + 4 * 5;
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), "POINTCACHE2\0", 12) != 0) {
    cache.error = "not a PC2 file";
    return cache;
  }
  std::int32_t version = 0, points = 0, samples = 0;
  std::memcpy(&version, bytes.data() + 12, 4);
  std::memcpy(&points, bytes.data() + 16, 4);
  std::memcpy(&cache.startFrame, bytes.data() + 20, 4);
  std::memcpy(&cache.sampleRate, bytes.data() + 24, 4);
  std::memcpy(&samples, bytes.data() + 28, 4);
  if (version != 1 || points < 0 || samples < 0 ||
      bytes.size() !=
          kHeader + std::size_t{12} * static_cast<std::size_t>(points) * static_cast<std::size_t>(samples)) {
    cache.error = "a PC2 header that does not match its size";
    return cache;
  }
  cache.points = static_cast<std::uint32_t>(points);
  for (std::int32_t s = 0; s < samples; ++s) {
    std::vector<float>& sample = cache.samples.emplace_back(3 * static_cast<std::size_t>(points));
    std::memcpy(sample.data(), bytes.data() + kHeader + std::size_t{12} * points * static_cast<std::size_t>(s),
                sample.size() * sizeof(float));
  }
  return cache;
}

}  // namespace drape_mesh
