#include "cloth_topology.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>

#include "drape/assert.h"

namespace drape {
namespace {

struct ConstraintList {
  std::vector<std::uint32_t> first, second;
  std::uint32_t size() const { return static_cast<std::uint32_t>(first.size()); }
};

void addConstraint(ConstraintList& list, const ClothDef& def, int i0, int j0, int i1, int j1) {
  list.first.push_back(static_cast<std::uint32_t>(j0 * def.resolutionU + i0));
  list.second.push_back(static_cast<std::uint32_t>(j1 * def.resolutionU + i1));
}

// The rest length of a link from particle (i, j) to (i + di, j + dj): the distance of the two in
// the flat grid, in double and rounded once, so that it is the same for every such link.
float restLength(const ClothDef& def, int di, int dj) {
  const Vec3 au = normalize(def.axisU), av = normalize(def.axisV);
  const double u = def.sizeU * static_cast<double>(di) / (def.resolutionU - 1);
  const double v = def.sizeV * static_cast<double>(dj) / (def.resolutionV - 1);
  const double x = au.x * u + av.x * v, y = au.y * u + av.y * v, z = au.z * u + av.z * v;
  return static_cast<float>(std::sqrt(x * x + y * y + z * z));
}

// Each family is emitted as batches of constraints that share no particle (a colouring of the
// grid): horizontal links of even columns, then of odd columns, and so on. Within a batch no
// projection waits for the one before it, so vector kernels take many at once (and threads could);
// across batches the sweep is still Gauss-Seidel.
using Batches = std::vector<ConstraintRange>;

template <typename Emit>
void addBatch(ConstraintList& list, Batches& batches, Emit&& emit) {
  const std::uint32_t begin = list.size();
  emit();
  const std::uint32_t end = list.size();
  if (end > begin) batches.push_back({begin, end});
}

// The rows of one batch, in the order it visits them. Tile by tile: the wavefront sweep
// (distance_solver.cpp) takes a batch one tile at a time, so each tile's constraints must be
// consecutive. Within a tile, every kRowSpacing-th row first, then the ones after them, and so on:
// within a batch any order gives the same result, and this one keeps consecutive vector chunks away
// from the rows the previous chunks have just written, whose masked stores (rows are not whole
// vectors long) a load of a neighbouring address would otherwise wait for.
constexpr int kRowSpacing = 8;

// Calls emitRows(rows) for each tile of rows 0 .. count - 1, with the rows of the tile whose
// colourOf(j) is colour (every row when colourOf is null), spaced.
template <typename EmitRows>
void forEachTile(int count, int tileRows, int colour, int (*colourOf)(int), EmitRows&& emitRows) {
  for (int tile = 0; tile < count; tile += tileRows) {
    std::vector<int> rows;
    for (int j = tile; j < std::min(count, tile + tileRows); ++j) {
      if (colourOf == nullptr || colourOf(j) == colour) rows.push_back(j);
    }
    std::vector<int> order;
    for (int offset = 0; offset < kRowSpacing; ++offset) {
      for (std::size_t k = offset; k < rows.size(); k += kRowSpacing) order.push_back(rows[k]);
    }
    emitRows(order);
  }
}

// Links (i, j)-(i + 1, j) of columns i of one parity, row by row: a stride-2 sequence.
void addStructuralAlongU(ConstraintList& list, Batches& batches, const ClothDef& def, int tileRows, int colour) {
  addBatch(list, batches, [&] {
    forEachTile(def.resolutionV, tileRows, 0, nullptr, [&](const std::vector<int>& rows) {
      for (int j : rows) {
        for (int i = colour; i + 1 < def.resolutionU; i += 2) addConstraint(list, def, i, j, i + 1, j);
      }
    });
  });
}

// Links (i, j)-(i, j + step) of rows j with colourOf(j) == colour: whole rows, stride 1.
void addAlongV(ConstraintList& list, Batches& batches, const ClothDef& def, int tileRows, int step, int colour,
               int (*colourOf)(int)) {
  addBatch(list, batches, [&] {
    forEachTile(def.resolutionV - step, tileRows, colour, colourOf, [&](const std::vector<int>& rows) {
      for (int j : rows) {
        for (int i = 0; i < def.resolutionU; ++i) addConstraint(list, def, i, j, i, j + step);
      }
    });
  });
}

int parity(int k) { return k & 1; }             // neighbours one apart differ
int pairParity(int k) { return (k >> 1) & 1; }  // neighbours two apart differ

void addStructural(ConstraintList& list, Batches& batches, const ClothDef& def, int tileRows) {
  for (int colour = 0; colour < 2; ++colour) addStructuralAlongU(list, batches, def, tileRows, colour);
  for (int colour = 0; colour < 2; ++colour) addAlongV(list, batches, def, tileRows, 1, colour, parity);
}

void addShear(ConstraintList& list, Batches& batches, const ClothDef& def, int tileRows) {
  // A diagonal of cell (i, j) shares particles only with diagonals of cells (i +- 1, ...): colour by
  // column parity, one batch per direction and colour. A diagonal's first end is on its top row j.
  for (int direction = 0; direction < 2; ++direction) {
    for (int colour = 0; colour < 2; ++colour) {
      addBatch(list, batches, [&] {
        forEachTile(def.resolutionV - 1, tileRows, 0, nullptr, [&](const std::vector<int>& rows) {
          for (int j : rows) {
            for (int i = colour; i + 1 < def.resolutionU; i += 2) {
              if (direction == 0) {
                addConstraint(list, def, i, j, i + 1, j + 1);
              } else {
                addConstraint(list, def, i + 1, j, i, j + 1);
              }
            }
          }
        });
      });
    }
  }
}

void addBend(ConstraintList& list, Batches& batches, const ClothDef& def, int tileRows) {
  // Links (i, j)-(i + 2, j) chain through i, i + 2, i + 4: colour by (i / 2) % 2. Each colour's row
  // is emitted in pairs of neighbours, i = 4m + 2 colour and 4m + 2 colour + 1 (kPairedSkips), whose
  // ends a vector kernel loads with two contiguous loads per 16 links.
  for (int colour = 0; colour < 2; ++colour) {
    addBatch(list, batches, [&] {
      forEachTile(def.resolutionV, tileRows, 0, nullptr, [&](const std::vector<int>& rows) {
        for (int j : rows) {
          for (int i = 2 * colour; i + 2 < def.resolutionU; i += (i - 2 * colour) % 4 == 0 ? 1 : 3) {
            addConstraint(list, def, i, j, i + 2, j);
          }
        }
      });
    });
  }
  for (int colour = 0; colour < 2; ++colour) addAlongV(list, batches, def, tileRows, 2, colour, pairParity);
}

// Two triangles per cell; the diagonal alternates like a checkerboard so the cloth has no preferred
// folding direction. Every triangle winds counter-clockwise in (u, v).
AlignedArray<std::uint32_t> buildTriangles(const ClothDef& def) {
  const int cellsU = def.resolutionU - 1;
  const int cellsV = def.resolutionV - 1;
  AlignedArray<std::uint32_t> triangles(static_cast<std::size_t>(cellsU) * cellsV * 6);
  std::size_t t = 0;
  for (int j = 0; j < cellsV; ++j) {
    for (int i = 0; i < cellsU; ++i) {
      const auto p00 = static_cast<std::uint32_t>(j * def.resolutionU + i);
      const std::uint32_t p10 = p00 + 1;
      const std::uint32_t p01 = p00 + static_cast<std::uint32_t>(def.resolutionU);
      const std::uint32_t p11 = p01 + 1;
      const std::uint32_t corners[2][6] = {{p00, p10, p11, p00, p11, p01}, {p00, p10, p01, p10, p11, p01}};
      for (std::uint32_t corner : corners[(i + j) % 2]) triangles[t++] = corner;
    }
  }
  return triangles;
}

// The pinned particles in connected groups (neighbours along the grid's 8-neighbourhood), each
// group in ascending order, the groups in the order of their first pin.
std::vector<std::vector<std::uint32_t>> pinGroups(const ClothDef& def, const ClothTopology& topology) {
  const int nu = def.resolutionU, nv = def.resolutionV;
  std::vector<std::uint8_t> pinned(static_cast<std::size_t>(nu) * nv, 0);
  for (const GridIndex& pin : def.pinned) pinned[topology.particleIndex(pin.i, pin.j)] = 1;
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<std::uint32_t> frontier;
  for (std::uint32_t start = 0; start < pinned.size(); ++start) {
    if (pinned[start] != 1) continue;
    std::vector<std::uint32_t>& group = groups.emplace_back();
    pinned[start] = 2;  // 2: already in a group
    frontier.assign(1, start);
    while (!frontier.empty()) {
      const std::uint32_t k = frontier.back();
      frontier.pop_back();
      group.push_back(k);
      const int i = static_cast<int>(k % static_cast<std::uint32_t>(nu)),
                j = static_cast<int>(k / static_cast<std::uint32_t>(nu));
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= nu || nj >= nv) continue;
          const std::uint32_t n = topology.particleIndex(ni, nj);
          if (pinned[n] != 1) continue;
          pinned[n] = 2;
          frontier.push_back(n);
        }
      }
    }
    std::sort(group.begin(), group.end());
  }
  return groups;
}

// For every particle, the pin of `sources` nearest to it along the cloth: a multi-source Dijkstra
// over the grid's 8-neighbourhood. Ties go to the smaller pin index.
std::vector<std::uint32_t> nearestPinsAlongGrid(const ClothDef& def, const ClothTopology& topology,
                                                const std::vector<std::uint32_t>& sources) {
  const int nu = def.resolutionU, nv = def.resolutionV;
  const std::size_t count = static_cast<std::size_t>(nu) * nv;
  std::vector<float> distance(count, std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> anchor(count, UINT32_MAX);
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  for (std::uint32_t k : sources) {
    distance[k] = 0.0f;
    anchor[k] = k;
    frontier.push({0.0f, k});
  }
  const double du = def.sizeU / static_cast<double>(nu - 1), dv = def.sizeV / static_cast<double>(nv - 1);
  while (!frontier.empty()) {
    const auto [d, k] = frontier.top();
    frontier.pop();
    if (d > distance[k]) continue;
    const int i = static_cast<int>(k % static_cast<std::uint32_t>(nu)),
              j = static_cast<int>(k / static_cast<std::uint32_t>(nu));
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nu || nj >= nv) continue;
        const std::uint32_t n = topology.particleIndex(ni, nj);
        const auto step = static_cast<float>(std::hypot(di * du, dj * dv));
        // Ties go to the smaller anchor index, so the result does not depend on the queue's order.
        if (d + step < distance[n] || (d + step == distance[n] && anchor[k] < anchor[n])) {
          distance[n] = d + step;
          anchor[n] = anchor[k];
          frontier.push({distance[n], n});
        }
      }
    }
  }
  return anchor;
}

// Most particle-pin distances a search of the pins measures.
constexpr std::size_t kExhaustiveBudget = std::size_t{1} << 26;

// For every particle, the pin of `group` nearest to it at rest. The cloth is flat at rest, so the
// straight distance is the distance along the cloth: a small group is searched exhaustively, a
// large one (a pinned row of a big cloth) by Dijkstra along the grid.
std::vector<std::uint32_t> nearestPinsOf(const ClothDef& def, const ClothTopology& topology,
                                         const std::vector<std::uint32_t>& group, const std::vector<Vec3>& rest) {
  if (group.size() * rest.size() > kExhaustiveBudget) return nearestPinsAlongGrid(def, topology, group);
  std::vector<std::uint32_t> anchor(rest.size());
  for (std::size_t k = 0; k < rest.size(); ++k) {
    float best = std::numeric_limits<float>::infinity();
    for (std::uint32_t pin : group) {
      const float d = lengthSquared(rest[k] - rest[pin]);
      if (d < best) {
        best = d;
        anchor[k] = pin;
      }
    }
  }
  return anchor;
}

// The pins of a group along the grid's lines, to find the first pin beyond a particle in each of the
// 8 directions of the grid: per row the pins' i, per column their j, per diagonal (i - j fixed) and
// anti-diagonal (i + j fixed) their i, each sorted.
struct PinLines {
  int nu = 0, nv = 0;
  std::vector<std::vector<int>> rows, columns, diagonals, antiDiagonals;

  PinLines(const std::vector<std::uint32_t>& group, int resolutionU, int resolutionV)
      : nu(resolutionU), nv(resolutionV), rows(nv), columns(nu), diagonals(nu + nv), antiDiagonals(nu + nv) {
    for (std::uint32_t pin : group) {
      const int i = static_cast<int>(pin) % nu, j = static_cast<int>(pin) / nu;
      rows[j].push_back(i);
      columns[i].push_back(j);
      diagonals[i - j + nv - 1].push_back(i);
      antiDiagonals[i + j].push_back(i);
    }
    for (auto* family : {&rows, &columns, &diagonals, &antiDiagonals})
      for (std::vector<int>& line : *family) std::sort(line.begin(), line.end());
  }

  // The first pin beyond (i, j) in each grid direction (up to 8), appended to out as indices.
  void beyond(int i, int j, std::vector<std::uint32_t>& out) const {
    const auto index = [&](int pi, int pj) { return static_cast<std::uint32_t>(pj * nu + pi); };
    const auto both = [&](const std::vector<int>& line, int at, auto&& pinAt) {
      const auto after = std::upper_bound(line.begin(), line.end(), at);
      if (after != line.end()) out.push_back(pinAt(*after));
      const auto before = std::lower_bound(line.begin(), line.end(), at);
      if (before != line.begin()) out.push_back(pinAt(*(before - 1)));
    };
    both(rows[j], i, [&](int pi) { return index(pi, j); });
    both(columns[i], j, [&](int pj) { return index(i, pj); });
    both(diagonals[i - j + nv - 1], i, [&](int pi) { return index(pi, pi - (i - j)); });
    both(antiDiagonals[i + j], i, [&](int pi) { return index(pi, (i + j) - pi); });
  }
};

// For every particle k, the pin of `group` on the far side of k from its nearest pin a = near[k]
// (dot(q - k, a - k) < 0 at rest) that makes the thinnest lens with a: the least
// |k - q| + |k - a| - |a - q|, which is 0 where k lies on the straight line between them. Where there
// is none (a curtain pinned along its top), and for the pins, the particle's nearest pin. A search
// over more than kExhaustiveBudget particle-pin pairs takes every s-th pin of the group only, s the
// least that keeps within it, and the first pin beyond the particle in each of the grid's 8
// directions: a particle on a line between two pins (a row of a net pinned round its border) still
// finds the one across, and its lens is still a point.
std::vector<std::uint32_t> pinsAcross(const std::vector<std::uint32_t>& group, const std::vector<std::uint32_t>& near,
                                      const std::vector<Vec3>& rest, int resolutionU, int resolutionV) {
  const std::size_t stride = (group.size() * rest.size() + kExhaustiveBudget - 1) / kExhaustiveBudget;
  const std::optional<PinLines> lines = stride > 1 && resolutionU > 0
                                            ? std::optional<PinLines>(std::in_place, group, resolutionU, resolutionV)
                                            : std::nullopt;
  std::vector<std::uint32_t> across(near), candidates;
  for (std::size_t k = 0; k < rest.size(); ++k) {
    if (near[k] == k) continue;
    const Vec3 toA = rest[near[k]] - rest[k];
    double thinnest = std::numeric_limits<double>::infinity();
    const auto consider = [&](std::uint32_t q) {
      const Vec3 toQ = rest[q] - rest[k];
      if (!(dot(toQ, toA) < 0.0f)) return;
      // Less |k - a|, the same for every q; in double, so that a pin on the line (slack 0) is not
      // beaten by rounding by one a hair off it.
      const double slack = distanceOf(rest[q], rest[k]) - distanceOf(rest[q], rest[near[k]]);
      if (slack < thinnest) {
        thinnest = slack;
        across[k] = q;
      }
    };
    if (lines) {
      candidates.clear();
      lines->beyond(static_cast<int>(k) % resolutionU, static_cast<int>(k) / resolutionU, candidates);
      for (std::uint32_t q : candidates) consider(q);
    }
    for (std::size_t g = 0; g < group.size(); g += stride) consider(group[g]);
  }
  return across;
}

}  // namespace

// Lays two tether layers where all pins are one group and some particle has a pin across (above):
// each particle tethered to its nearest pin and to its pin across. Each tether allows its straight
// rest distance, so a particle on the line between the two can be nowhere else, and one beside it
// only in a thin lens: a net pinned round its border is held flat, as an inextensible net pinned
// there is, in every sweep. With its nearest pin alone it sagged under a load by what the sweeps
// could not pull back within the step (a 1 kg ball on a 2 m, 32 x 32 net pinned round its border:
// 13 cm at 1 x 10, and it ploughed the dimple along, stopping 35 % short of where Coulomb friction
// says). Returns false, laying nothing, where no particle has a pin across.
bool layTethersAcross(ClothTopology& topology, const std::vector<std::uint32_t>& group,
                      const std::vector<std::uint32_t>& near, const std::vector<Vec3>& rest, int resolutionU,
                      int resolutionV) {
  const std::vector<std::uint32_t> across = pinsAcross(group, near, rest, resolutionU, resolutionV);
  if (across == near) return false;
  const auto anchorOf = [&](std::size_t layer, std::uint32_t k) { return layer == 0 ? near[k] : across[k]; };
  layTethers(
      topology, rest.size(), 2, anchorOf, [](std::size_t layer, std::uint32_t) { return layer; },
      [&](std::size_t layer, std::uint32_t k) {
        if (layer == 1 && across[k] == near[k]) return std::numeric_limits<float>::infinity();  // no pin across
        return length(rest[k] - rest[anchorOf(layer, k)]);
      });
  return true;
}

namespace {

// Tethers each free particle to the nearest pin of each of its kMaxTetherLayers nearest groups of
// pins, nearest group in layer 0 (Kim et al. 2012 attach a particle to every attachment; one per
// group keeps that for corners and rows at a bounded cost). A tether's length is the straight
// distance at rest (the cloth is flat at rest, so no path along it is shorter). With more than
// kMaxPinGroups groups (scattered pins) all pins count as one group: one tether, to the nearest.
void buildTethers(const ClothDef& def, ClothTopology& topology) {
  if (!def.tethers || def.pinned.empty()) return;  // no arrays: the solver skips the cloth
  std::vector<std::vector<std::uint32_t>> groups = pinGroups(def, topology);
  if (groups.size() > kMaxPinGroups) {
    std::vector<std::uint32_t> all;
    for (const auto& group : groups) all.insert(all.end(), group.begin(), group.end());
    std::sort(all.begin(), all.end());
    groups.assign(1, all);
  }
  const auto nu = static_cast<std::uint32_t>(def.resolutionU);
  const std::size_t count = static_cast<std::size_t>(def.resolutionU) * def.resolutionV;
  std::vector<Vec3> rest(count);
  for (std::uint32_t k = 0; k < count; ++k)
    rest[k] = gridPosition(def, static_cast<int>(k % nu), static_cast<int>(k / nu));
  std::vector<std::vector<std::uint32_t>> nearest;
  for (const auto& group : groups) nearest.push_back(nearestPinsOf(def, topology, group, rest));
  if (groups.size() != 1 ||
      !layTethersAcross(topology, groups[0], nearest[0], rest, def.resolutionU, def.resolutionV)) {
    layTethers(
        topology, count, groups.size(), [&](std::size_t g, std::uint32_t k) { return nearest[g][k]; },
        [&](std::size_t g, std::uint32_t k) { return lengthSquared(rest[k] - rest[nearest[g][k]]); },
        [&](std::size_t g, std::uint32_t k) { return length(rest[k] - rest[nearest[g][k]]); });
  }
  shortenTethersOnLines(topology, rest);
}

std::vector<ClothPatch> buildPatches(const ClothDef& def) {
  std::vector<ClothPatch> patches;
  const int cellsU = def.resolutionU - 1;
  const int cellsV = def.resolutionV - 1;
  for (int v = 0; v < cellsV; v += kPatchCells) {
    for (int u = 0; u < cellsU; u += kPatchCells) {
      patches.push_back({u, v, std::min(u + kPatchCells, cellsU), std::min(v + kPatchCells, cellsV)});
    }
  }
  return patches;
}

}  // namespace

// Strided runs shorter than this go to the gathering kernel instead (merged with their neighbours
// in the batch): a vector mostly empty costs more than gathering full ones. Since the skip-one
// links loaded both ends from the same memory (a stride-4 kernel, since replaced by paired skips),
// their runs of 7 on the 30 x 30 seed cloths are faster strided than gathered: with 4 instead of 8,
// the hanging scene went from 163 to 153 us per step and the 30 x 30 curtain with bending from 87
// to 79 us (drape_bench and drape_curtain_bench, best of 5, side by side).
constexpr std::uint32_t kShortestStridedRun = 4;

void appendRuns(const ClothTopology& topology, ConstraintRange batch, std::vector<ConstraintRun>& runs) {
  const std::uint32_t* first = topology.first.data();
  const std::uint32_t* second = topology.second.data();
  std::uint32_t c = batch.begin;
  while (c < batch.end) {
    ConstraintRun run{c, 1, first[c], second[c], 0};
    auto pairedSkip = [&](std::uint32_t k) {
      const std::uint32_t a = run.first + 4 * (k / 2) + k % 2;
      return first[c + k] == a && second[c + k] == a + 2;
    };
    if (c + 2 < batch.end && pairedSkip(1) && pairedSkip(2) && second[c] == first[c] + 2) {
      run.stride = kPairedSkips;
      while (c + run.count < batch.end && pairedSkip(run.count)) ++run.count;
    } else if (c + 1 < batch.end) {
      const std::uint32_t stride = first[c + 1] - first[c];
      const bool regular = (stride == 1 || stride == 2 || stride == 4) && second[c + 1] - second[c] == stride;
      if (regular) {
        run.stride = stride;
        while (c + run.count < batch.end && first[c + run.count] == run.first + stride * run.count &&
               second[c + run.count] == run.second + stride * run.count) {
          ++run.count;
        }
      }
    }
    if (run.count < kShortestStridedRun) run.stride = 0;
    // Consecutive irregular constraints share one run, for the gathering kernel.
    if (run.stride == 0 && c != batch.begin && !runs.empty() && runs.back().stride == 0 &&
        runs.back().begin + runs.back().count == c) {
      runs.back().count += run.count;
    } else {
      runs.push_back(run);
    }
    c += run.count;
  }
}

Vec3 gridPosition(const ClothDef& def, int i, int j) {
  // In double, so that rest lengths of large cloths are not rounded differently along the grid.
  const double u = def.sizeU * static_cast<double>(i) / (def.resolutionU - 1);
  const double v = def.sizeV * static_cast<double>(j) / (def.resolutionV - 1);
  const Vec3 au = normalize(def.axisU);
  const Vec3 av = normalize(def.axisV);
  return {static_cast<float>(def.origin.x + au.x * u + av.x * v),
          static_cast<float>(def.origin.y + au.y * u + av.y * v),
          static_cast<float>(def.origin.z + au.z * u + av.z * v)};
}

int defaultTileRows(int resolutionU, int resolutionV) {
  const int rows = (static_cast<int>(kTileParticles) + resolutionU - 1) / resolutionU;
  return std::clamp(rows, kMinTileRows, std::max(kMinTileRows, resolutionV));
}

namespace {

// The rest length shared by every constraint of a batch: each batch links particles one fixed grid
// offset apart (one family, one direction).
float batchRestLength(const ClothDef& def, const ConstraintList& list, ConstraintRange batch) {
  const auto nu = static_cast<std::uint32_t>(def.resolutionU);
  const std::uint32_t a = list.first[batch.begin], b = list.second[batch.begin];
  for (std::uint32_t c = batch.begin; c < batch.end; ++c) {
    DRAPE_ASSERT(list.second[c] - list.first[c] == b - a, "a batch links particles one grid offset apart");
  }
  const int di = static_cast<int>(b % nu) - static_cast<int>(a % nu);
  const int dj = static_cast<int>(b / nu) - static_cast<int>(a / nu);
  return restLength(def, di, dj);
}

}  // namespace

void buildTileRuns(ClothTopology& topology) {
  topology.runs.clear();
  topology.tileRuns.assign(1, 0);
  for (const ConstraintRange& batch : topology.batches) {
    std::uint32_t c = batch.begin;
    for (std::uint32_t tile = 0; tile < topology.tileCount; ++tile) {
      std::uint32_t end = c;
      while (end < batch.end && topology.first[end] < topology.tileStart[tile + 1]) ++end;
      appendRuns(topology, {c, end}, topology.runs);
      topology.tileRuns.push_back(static_cast<std::uint32_t>(topology.runs.size()));
      c = end;
    }
    DRAPE_ASSERT(c == batch.end, "a batch's constraints are in the order of their tiles");
  }
}

void shortenTethersOnLines(ClothTopology& topology, const std::vector<Vec3>& rest) {
  if (topology.tetherLayers != 2) return;
  constexpr float kShortening = 1.0f - 1.0f / 1048576.0f;
  const std::size_t count = rest.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t a = topology.tetherAnchor[k], b = topology.tetherAnchor[count + k];
    if (!std::isfinite(topology.tetherLength[k]) || !std::isfinite(topology.tetherLength[count + k])) continue;
    const double between = distanceOf(rest[a], rest[b]);
    if (distanceOf(rest[k], rest[a]) + distanceOf(rest[k], rest[b]) - between > 1e-9 * between)
      continue;  // off the line
    topology.tetherLength[k] *= kShortening;
    topology.tetherLength[count + k] *= kShortening;
  }
}

ClothTopology buildGridTopology(const ClothDef& def, int tileRows) {
  ConstraintList list;
  ClothTopology topology;
  topology.resolutionU = def.resolutionU;
  topology.resolutionV = def.resolutionV;
  topology.tileRows =
      tileRows > 0 ? std::max(tileRows, kMinTileRows) : defaultTileRows(def.resolutionU, def.resolutionV);
  topology.tileCount = static_cast<std::uint32_t>((def.resolutionV + topology.tileRows - 1) / topology.tileRows);
  const auto particles = static_cast<std::uint32_t>(def.resolutionU * def.resolutionV);
  for (std::uint32_t tile = 0; tile <= topology.tileCount; ++tile)
    topology.tileStart.push_back(
        std::min(particles, tile * static_cast<std::uint32_t>(topology.tileRows * def.resolutionU)));
  topology.vertexParticle.resize(particles);
  std::iota(topology.vertexParticle.begin(), topology.vertexParticle.end(), 0u);
  const ConstraintParams* params[kConstraintKindCount] = {&def.structural, &def.shear, &def.bend};
  void (*builders[kConstraintKindCount])(ConstraintList&, Batches&, const ClothDef&, int) = {addStructural, addShear,
                                                                                             addBend};
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    topology.ranges[kind].begin = list.size();
    if (params[kind]->enabled) builders[kind](list, topology.batches, def, topology.tileRows);
    topology.ranges[kind].end = list.size();
    while (topology.batchKinds.size() < topology.batches.size())
      topology.batchKinds.push_back(static_cast<std::uint8_t>(kind));
  }
  topology.first = AlignedArray<std::uint32_t>(list.first.size());
  topology.second = AlignedArray<std::uint32_t>(list.second.size());
  std::copy(list.first.begin(), list.first.end(), topology.first.data());
  std::copy(list.second.begin(), list.second.end(), topology.second.data());
  for (const ConstraintRange& batch : topology.batches) topology.batchRest.push_back(batchRestLength(def, list, batch));
  buildTileRuns(topology);
  topology.triangles = buildTriangles(def);
  topology.patches = buildPatches(def);
  buildTethers(def, topology);
  return topology;
}

}  // namespace drape
