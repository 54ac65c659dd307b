// The skin mesh at rest: pieces of smoothly united link shapes, polygonised by surface nets, with
// bone weights from the distance to each link's shapes (see skin.hpp).
//
// Signed distances in a shape's frame (h the half size, r the radius):
//   box       |max(|p| - h, 0)| + min(max_i(|p_i| - h_i), 0)   (edges rounded, see below)
//   sphere    |p| - r
//   ellipsoid k0 (k0 - 1) / k1, k0 = |p / r|, k1 = |p / r^2|   (a first-order approximation)
//   cylinder  the 2D box distance of (|p_xy| - r, |p_z| - h)
//   capsule   |p - (0, 0, clamp(p_z, -h, h))| - r
// Boxes and cylinders get their edges rounded by kEdgeRounding x their thickness (the distance to
// the shape shrunk by rho, minus rho): a sharp edge would come out of the grid as a saw tooth.
// Smooth union: smin(a, b, k) = min(a, b) - s^2 k / 4, s = max(k - |a - b|, 0) / k.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "marionette/motion/skin.hpp"
#include "marionette/numerics/aabb.hpp"

namespace marionette {
namespace {

constexpr double kFar = 1e30;  // the field's value where no shape is near
constexpr int kProjectionSteps = 4;
constexpr double kGradientStep = 0.02;  // x cell: central differences of the field
constexpr double kMaxProjection = 1.5;  // x cell: how far a vertex may move onto the surface
constexpr double kCellPadding = 2.0;    // cells around a piece's shapes in its grid
constexpr double kCullPadding = 3.0;    // cells beyond a shape's blend reach where it is sampled
constexpr double kEdgeRounding = 0.4;   // x thickness: the radius boxes' and cylinders' edges get
// Colours change over this fraction of a shape's blend radius (at least half a cell) from where it
// stops being the nearest: about the width of the fillet, so the eyes stay eyes.
constexpr double kColorBlend = 0.3;
constexpr double kMinColorBlend = 0.5;  // x cell: narrower would show the grid as a stair
// A cover (hair over a head, a belt round a waist): a shape of another colour lying mostly inside
// its link's first shape (the link's body: the models list it first). In the field it would only
// tint the skin around it and swell the body (burying what sits on it, as the ears on the head),
// so it stays rigid.
constexpr double kCoverInside = 0.6;          // of its volume inside the body, at least
constexpr double kCoverColorDistance = 0.25;  // RGB distance from the body's colour, at least
constexpr int kCoverSamples = 10;             // grid points per axis of its box, when measuring

std::atomic<std::uint64_t> g_next_serial{1};

// A link shape placed at rest, with what the field and the weights need.
struct Prim {
  ShapeType type = ShapeType::kSphere;
  Rigid shape_from_world;
  Vec3 half{0.0};
  Vec3 color{0.0};
  int link = -1;
  double thickness = 0.0;  // the smallest half extent that matters for its shape
  double blend = 0.0;      // smooth-union radius k
  double rounding = 0.0;   // edge radius rho (boxes, cylinders)
  Aabb bounds;             // world
};

double box_distance(const Vec3& p, const Vec3& h) {
  const Vec3 q = glm::abs(p) - h;
  const Vec3 outside = glm::max(q, Vec3(0.0));
  return norm(outside) + std::min(std::max({q.x, q.y, q.z}), 0.0);
}

double prim_distance(const Prim& s, const Vec3& p_world) {
  const Vec3 p = s.shape_from_world.apply(p_world);
  const Vec3& h = s.half;
  switch (s.type) {
    case ShapeType::kBox:
      return box_distance(p, h - Vec3(s.rounding)) - s.rounding;
    case ShapeType::kSphere:
      return norm(p) - h.x;
    case ShapeType::kEllipsoid: {
      const double k0 = norm(p / h);
      const double k1 = norm(p / (h * h));
      if (k1 < 1e-300) return -std::min({h.x, h.y, h.z});  // the centre
      return k0 * (k0 - 1.0) / k1;
    }
    case ShapeType::kCylinder: {
      const double dx = std::sqrt(p.x * p.x + p.y * p.y) - (h.x - s.rounding);
      const double dz = std::abs(p.z) - (h.z - s.rounding);
      const double ox = std::max(dx, 0.0), oz = std::max(dz, 0.0);
      return std::sqrt(ox * ox + oz * oz) + std::min(std::max(dx, dz), 0.0) - s.rounding;
    }
    case ShapeType::kCapsule:
      return norm(p - Vec3(0.0, 0.0, std::clamp(p.z, -h.z, h.z))) - h.x;
  }
  return kFar;
}

double smooth_min(double a, double b, double k) {
  const double s = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - s * s * k * 0.25;
}

double smoothstep01(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Prim make_prim(const Skeleton& skeleton, int link, const Shape& shape, double blend) {
  Prim s;
  s.type = shape.type;
  s.link = link;
  s.color = shape.color;
  const Rigid world_from_shape = Rigid{Mat3(1.0), skeleton.center(link)} * shape.body_from_shape;
  s.shape_from_world = world_from_shape.inverse();
  s.half = shape.half_size;
  Vec3 extent = s.half;
  switch (shape.type) {
    case ShapeType::kBox:
    case ShapeType::kEllipsoid:
      s.thickness = std::min({s.half.x, s.half.y, s.half.z});
      break;
    case ShapeType::kSphere:
      s.thickness = s.half.x;
      extent = Vec3(s.half.x);
      break;
    case ShapeType::kCylinder:
      s.thickness = std::min(s.half.x, s.half.z);
      extent = {s.half.x, s.half.x, s.half.z};
      break;
    case ShapeType::kCapsule:
      s.thickness = s.half.x;
      extent = {s.half.x, s.half.x, s.half.z + s.half.x};
      break;
  }
  s.blend = blend * s.thickness;
  if (shape.type == ShapeType::kBox || shape.type == ShapeType::kCylinder)
    s.rounding = kEdgeRounding * s.thickness;
  for (int k = 0; k < 8; ++k)
    s.bounds.add(
        world_from_shape.apply({(k & 1) ? extent.x : -extent.x, (k & 2) ? extent.y : -extent.y,
                                (k & 4) ? extent.z : -extent.z}));
  return s;
}

// The share of `a`'s volume inside `b`, measured on a grid over a's box.
double inside_fraction(const Prim& a, const Prim& b) {
  int in_a = 0, in_both = 0;
  const Vec3 size = a.bounds.hi - a.bounds.lo;
  for (int i = 0; i < kCoverSamples; ++i)
    for (int j = 0; j < kCoverSamples; ++j)
      for (int k = 0; k < kCoverSamples; ++k) {
        const Vec3 f((i + 0.5) / kCoverSamples, (j + 0.5) / kCoverSamples,
                     (k + 0.5) / kCoverSamples);
        const Vec3 p = a.bounds.lo + f * size;
        if (prim_distance(a, p) > 0.0) continue;
        ++in_a;
        if (prim_distance(b, p) <= 0.0) ++in_both;
      }
  return in_a > 0 ? static_cast<double>(in_both) / in_a : 0.0;
}

// Whether shape k of `shapes` (one link's, with their prims) is a cover: another colour than the
// link's first shape (its body, by the models' convention), lying mostly inside it.
bool is_cover(std::span<const Shape> shapes, std::span<const Prim* const> prims, std::size_t k) {
  if (k == 0 || norm(shapes[0].color - shapes[k].color) < kCoverColorDistance) return false;
  return inside_fraction(*prims[k], *prims[0]) >= kCoverInside;
}

// The smooth union of a piece's shapes (sorted thickest first) at a point.
double field(std::span<const Prim* const> prims, const Vec3& p) {
  double d = kFar;
  for (const Prim* s : prims) d = smooth_min(d, prim_distance(*s, p), s->blend);
  return d;
}

Vec3 field_gradient(std::span<const Prim* const> prims, const Vec3& p, double step) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 e(0.0);
    e[a] = step;
    g[a] = (field(prims, p + e) - field(prims, p - e)) / (2.0 * step);
  }
  return g;
}

// A piece's grid: the field sampled at lo + cell * (i, j, k).
struct Grid {
  Vec3 lo{0.0};
  double cell = 0.0;
  int n[3] = {0, 0, 0};  // points per axis
  std::vector<double> value;

  std::int64_t index(int i, int j, int k) const {
    return (static_cast<std::int64_t>(k) * n[1] + j) * n[0] + i;
  }
  Vec3 point(int i, int j, int k) const { return lo + cell * Vec3(i, j, k); }
};

// Samples the smooth union on the grid; each shape only where it can change the field near the
// zero set (its bounds plus its blend reach), which keeps the cost near the surface's.
void sample_field(std::span<const Prim* const> prims, Grid& g) {
  g.value.assign(static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2], kFar);
  for (const Prim* s : prims) {
    const double pad = 1.5 * s->blend + kCullPadding * g.cell;
    int from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      from[a] =
          std::max(0, static_cast<int>(std::floor((s->bounds.lo[a] - pad - g.lo[a]) / g.cell)));
      to[a] = std::min(g.n[a] - 1,
                       static_cast<int>(std::ceil((s->bounds.hi[a] + pad - g.lo[a]) / g.cell)));
    }
    for (int k = from[2]; k <= to[2]; ++k)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int i = from[0]; i <= to[0]; ++i) {
          double& v = g.value[static_cast<std::size_t>(g.index(i, j, k))];
          v = smooth_min(v, prim_distance(*s, g.point(i, j, k)), s->blend);
        }
  }
}

struct Builder {
  const Skeleton& skeleton;
  const SkinOptions& options;
  std::vector<Prim> prims;
  std::vector<std::vector<int>> prims_of_link;
  std::vector<double> link_thickness;
  SkinMesh& mesh;

  // Appends the vertices (with colours and weights) and the triangles of one piece.
  void polygonise(std::span<const Prim* const> piece, const std::vector<int>& candidates,
                  double cell) {
    // the grid around the piece's shapes
    Aabb box;
    double reach = 0.0;
    for (const Prim* s : piece) {
      box.add(s->bounds);
      reach = std::max(reach, 0.25 * s->blend);
    }
    Grid g;
    for (;;) {
      const double pad = reach + kCellPadding * cell;
      g.lo = box.lo - Vec3(pad);
      g.cell = cell;
      std::int64_t total = 1;
      for (int a = 0; a < 3; ++a) {
        g.n[a] = static_cast<int>(std::ceil((box.hi[a] - box.lo[a] + 2.0 * pad) / cell)) + 1;
        total *= g.n[a];
      }
      if (total <= SkinOptions::kMaxGridPoints) break;
      cell *= std::cbrt(static_cast<double>(total) / SkinOptions::kMaxGridPoints) * 1.01;
    }
    mesh.cell = mesh.cell == 0.0 ? cell : std::min(mesh.cell, cell);
    sample_field(piece, g);
    auto inside = [&](int i, int j, int k) {
      return g.value[static_cast<std::size_t>(g.index(i, j, k))] < 0.0;
    };

    // one vertex per cell the surface crosses: the mean of its edge crossings, projected
    const int cx = g.n[0] - 1, cy = g.n[1] - 1, cz = g.n[2] - 1;
    std::vector<int> cell_vertex(static_cast<std::size_t>(cx) * cy * cz, -1);
    auto cell_index = [&](int i, int j, int k) {
      return (static_cast<std::size_t>(k) * cy + j) * cx + i;
    };
    static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    static constexpr int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                         {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    const double grad_step = kGradientStep * cell;
    for (int k = 0; k < cz; ++k)
      for (int j = 0; j < cy; ++j)
        for (int i = 0; i < cx; ++i) {
          double v[8];
          int in = 0;
          for (int c = 0; c < 8; ++c) {
            v[c] = g.value[static_cast<std::size_t>(
                g.index(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2]))];
            in += v[c] < 0.0 ? 1 : 0;
          }
          if (in == 0 || in == 8) continue;
          Vec3 sum(0.0);
          int crossings = 0;
          for (const auto& e : kEdge) {
            const double a = v[e[0]], b = v[e[1]];
            if ((a < 0.0) == (b < 0.0)) continue;
            const double t = a / (a - b);
            const Vec3 pa(kCorner[e[0]][0], kCorner[e[0]][1], kCorner[e[0]][2]);
            const Vec3 pb(kCorner[e[1]][0], kCorner[e[1]][1], kCorner[e[1]][2]);
            sum += pa + t * (pb - pa);
            ++crossings;
          }
          const Vec3 start = g.point(i, j, k) + cell * (sum / double(crossings));
          // Newton steps onto the zero set, never far from the cell
          Vec3 p = start;
          Vec3 grad = field_gradient(piece, p, grad_step);
          for (int step = 0; step < kProjectionSteps; ++step) {
            const double f = field(piece, p);
            const double g2 = dot(grad, grad);
            if (!(g2 > 1e-24)) break;
            Vec3 move = (f / g2) * grad;
            const double m = norm(move);
            if (m > cell) move *= cell / m;
            p -= move;
            const Vec3 off = p - start;
            const double o = norm(off);
            if (o > kMaxProjection * cell) p = start + off * (kMaxProjection * cell / o);
            grad = field_gradient(piece, p, grad_step);
          }
          const double gl = norm(grad);
          cell_vertex[cell_index(i, j, k)] = static_cast<int>(mesh.positions.size());
          mesh.positions.push_back(p);
          mesh.normals.push_back(gl > 1e-12 ? grad / gl : Vec3(0, 0, 1));
          add_color_and_weights(piece, candidates, p, cell);
        }

    // a quad around every grid edge the surface crosses, facing out (toward growing field)
    for (int axis = 0; axis < 3; ++axis) {
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      int idx[3];
      for (idx[2] = 0; idx[2] < g.n[2]; ++idx[2])
        for (idx[1] = 0; idx[1] < g.n[1]; ++idx[1])
          for (idx[0] = 0; idx[0] < g.n[0]; ++idx[0]) {
            if (idx[axis] >= g.n[axis] - 1 || idx[b] < 1 || idx[c] < 1 || idx[b] >= g.n[b] - 1 ||
                idx[c] >= g.n[c] - 1)
              continue;
            int next[3] = {idx[0], idx[1], idx[2]};
            ++next[axis];
            const bool in0 = inside(idx[0], idx[1], idx[2]);
            if (in0 == inside(next[0], next[1], next[2])) continue;
            // the four cells around the edge, in a ring
            int ring[4];
            const int db[4] = {-1, 0, 0, -1}, dc[4] = {-1, -1, 0, 0};
            bool ok = true;
            for (int r = 0; r < 4; ++r) {
              int m[3] = {idx[0], idx[1], idx[2]};
              m[b] += db[r];
              m[c] += dc[r];
              ring[r] = cell_vertex[cell_index(m[0], m[1], m[2])];
              ok = ok && ring[r] >= 0;
            }
            if (!ok) continue;
            Vec3 outward(0.0);
            outward[axis] = in0 ? 1.0 : -1.0;
            const Vec3* q[4];
            for (int r = 0; r < 4; ++r) q[r] = &mesh.positions[static_cast<std::size_t>(ring[r])];
            if (dot(cross(*q[2] - *q[0], *q[3] - *q[1]), outward) < 0.0) {
              std::swap(ring[1], ring[3]);
              std::swap(q[1], q[3]);
            }
            // split along the shorter diagonal
            const bool d02 = glm::length(*q[2] - *q[0]) <= glm::length(*q[3] - *q[1]);
            const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
            const int alt[2][3] = {{1, 2, 3}, {1, 3, 0}};
            for (const auto& t : d02 ? tri : alt)
              for (int corner : t) mesh.indices.push_back(static_cast<std::uint32_t>(ring[corner]));
          }
    }
  }

  void add_color_and_weights(std::span<const Prim* const> piece, const std::vector<int>& candidates,
                             const Vec3& p, double cell) {
    // colour: the shapes within their blend reach of the nearest, weighted by closeness
    double nearest = kFar;
    std::vector<double> d(piece.size());
    for (std::size_t s = 0; s < piece.size(); ++s) {
      d[s] = prim_distance(*piece[s], p);
      nearest = std::min(nearest, d[s]);
    }
    Vec3 color(0.0);
    double total = 0.0;
    for (std::size_t s = 0; s < piece.size(); ++s) {
      const double width = std::max(kColorBlend * piece[s]->blend, kMinColorBlend * cell);
      const double u = std::max(0.0, 1.0 - (d[s] - nearest) / width);
      color += u * u * piece[s]->color;
      total += u * u;
    }
    mesh.colors.push_back(total > 0.0 ? color / total : piece[0]->color);

    // weights: falloff with the distance outside each candidate link's shapes
    std::array<double, kSkinInfluences> w{};
    std::array<int, kSkinInfluences> b{};
    int closest = candidates.front();
    double closest_d = kFar;
    for (int link : candidates) {
      double dl = kFar;
      for (int s : prims_of_link[static_cast<std::size_t>(link)])
        dl = std::min(dl, std::max(prim_distance(prims[static_cast<std::size_t>(s)], p), 0.0));
      if (dl < closest_d) closest_d = dl, closest = link;
      const double radius = options.falloff * link_thickness[static_cast<std::size_t>(link)];
      const double f = 1.0 - smoothstep01(dl / radius);
      const double weight = f * f;
      if (!(weight > 0.0)) continue;
      // insert into the largest kSkinInfluences, kept in descending order
      for (int slot = 0; slot < kSkinInfluences; ++slot) {
        if (weight > w[static_cast<std::size_t>(slot)]) {
          for (int m = kSkinInfluences - 1; m > slot; --m) {
            w[static_cast<std::size_t>(m)] = w[static_cast<std::size_t>(m - 1)];
            b[static_cast<std::size_t>(m)] = b[static_cast<std::size_t>(m - 1)];
          }
          w[static_cast<std::size_t>(slot)] = weight;
          b[static_cast<std::size_t>(slot)] = link;
          break;
        }
      }
    }
    double sum = 0.0;
    for (double x : w) sum += x;
    if (!(sum > 0.0)) {
      w = {1.0, 0.0, 0.0, 0.0};
      b = {closest, 0, 0, 0};
      sum = 1.0;
    }
    for (double& x : w) x /= sum;
    mesh.weights.push_back(w);
    mesh.bones.push_back(b);
  }
};

}  // namespace

Result<SkinMesh> make_skin(const Skeleton& skeleton, const SkinOptions& options) {
  const int n = skeleton.link_count();
  if (n > kMaxSkinBones)
    return make_error("skin: '" + skeleton.name() + "' has " + std::to_string(n) +
                      " links, more than the " + std::to_string(kMaxSkinBones) +
                      " a skin can have");
  if (!(options.cell_fraction > 0.0) || !(options.blend > 0.0) || !(options.falloff > 0.0))
    return make_error("skin: cell_fraction, blend and falloff must be > 0");
  SkinMesh mesh;
  Builder builder{skeleton, options, {}, {}, {}, mesh};
  builder.prims_of_link.resize(static_cast<std::size_t>(n));
  builder.link_thickness.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<double> subtree_volume(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    for (const Shape& shape : skeleton.link(i).shapes) {
      builder.prims_of_link[static_cast<std::size_t>(i)].push_back(
          static_cast<int>(builder.prims.size()));
      builder.prims.push_back(make_prim(skeleton, i, shape, options.blend));
      builder.link_thickness[static_cast<std::size_t>(i)] = std::max(
          builder.link_thickness[static_cast<std::size_t>(i)], builder.prims.back().thickness);
      subtree_volume[static_cast<std::size_t>(i)] += shape.volume();
    }
  }
  if (builder.prims.empty()) return make_error("skin: '" + skeleton.name() + "' has no shapes");
  // shapes the grid cannot resolve, and covers, stay rigid, unless that would leave the skin empty
  const double cell = options.cell_fraction * skeleton.characteristic_length();
  {
    std::vector<Prim> kept;
    std::vector<std::vector<int>> kept_of_link(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto& shapes = skeleton.link(i).shapes;
      std::vector<const Prim*> link_prims;
      for (int index : builder.prims_of_link[static_cast<std::size_t>(i)])
        link_prims.push_back(&builder.prims[static_cast<std::size_t>(index)]);
      for (int k = 0; k < static_cast<int>(shapes.size()); ++k) {
        const Prim& s = *link_prims[static_cast<std::size_t>(k)];
        if (s.thickness < SkinOptions::kMinResolvedCells * cell ||
            is_cover(shapes, link_prims, static_cast<std::size_t>(k))) {
          mesh.rigid_shapes.push_back({i, k});
          continue;
        }
        kept_of_link[static_cast<std::size_t>(i)].push_back(static_cast<int>(kept.size()));
        kept.push_back(s);
      }
    }
    if (!kept.empty()) {
      builder.prims = std::move(kept);
      builder.prims_of_link = std::move(kept_of_link);
    } else {
      mesh.rigid_shapes.clear();
    }
  }
  for (int i = n - 1; i > 0; --i)
    subtree_volume[static_cast<std::size_t>(skeleton.parent(i))] +=
        subtree_volume[static_cast<std::size_t>(i)];

  // pieces: a link continues its parent's piece if it is the child with the most volume below it
  std::vector<int> heavy_child(static_cast<std::size_t>(n), -1);
  for (int i = 1; i < n; ++i) {
    int& h = heavy_child[static_cast<std::size_t>(skeleton.parent(i))];
    if (h < 0 ||
        subtree_volume[static_cast<std::size_t>(i)] > subtree_volume[static_cast<std::size_t>(h)])
      h = i;
  }
  mesh.piece_of_link.assign(static_cast<std::size_t>(n), 0);
  std::vector<int> piece_root;
  for (int i = 0; i < n; ++i) {
    const int p = skeleton.parent(i);
    if (p >= 0 && heavy_child[static_cast<std::size_t>(p)] == i) {
      mesh.piece_of_link[static_cast<std::size_t>(i)] =
          mesh.piece_of_link[static_cast<std::size_t>(p)];
    } else {
      mesh.piece_of_link[static_cast<std::size_t>(i)] = static_cast<int>(piece_root.size());
      piece_root.push_back(i);
    }
  }
  mesh.piece_count = static_cast<int>(piece_root.size());
  mesh.link_count = n;

  // every piece polygonised into a builder's mesh on a grid of cell `c`
  auto polygonise_pieces = [&](Builder& b, double c) {
    auto has_prims = [&](int link) {
      return !b.prims_of_link[static_cast<std::size_t>(link)].empty();
    };
    for (int piece = 0; piece < mesh.piece_count; ++piece) {
      std::vector<const Prim*> shapes;
      std::vector<int> candidates;
      for (int i = 0; i < n; ++i) {
        if (mesh.piece_of_link[static_cast<std::size_t>(i)] != piece) continue;
        for (int s : b.prims_of_link[static_cast<std::size_t>(i)])
          shapes.push_back(&b.prims[static_cast<std::size_t>(s)]);
        if (has_prims(i)) candidates.push_back(i);
        // the first links of the pieces that hang from this one
        for (int ch : skeleton.children(i))
          if (mesh.piece_of_link[static_cast<std::size_t>(ch)] != piece && has_prims(ch))
            candidates.push_back(ch);
      }
      if (shapes.empty()) continue;
      // the nearest ancestor with shapes that the piece hangs from
      for (int a = skeleton.parent(piece_root[static_cast<std::size_t>(piece)]); a >= 0;
           a = skeleton.parent(a)) {
        if (has_prims(a)) {
          candidates.push_back(a);
          break;
        }
      }
      std::stable_sort(shapes.begin(), shapes.end(),
                       [](const Prim* x, const Prim* y) { return x->thickness > y->thickness; });
      b.polygonise(shapes, candidates, c);
    }
  };
  polygonise_pieces(builder, cell);
  if (mesh.indices.empty()) return make_error("skin: '" + skeleton.name() + "' gave no surface");
  mesh.serial = g_next_serial.fetch_add(1);
  // the coarse level: the same shapes, pieces, weights' rule and rigid shapes on a coarser grid
  if (options.coarse_factor > 1.0) {
    auto coarse = std::make_shared<SkinMesh>();
    coarse->piece_of_link = mesh.piece_of_link;
    coarse->rigid_shapes = mesh.rigid_shapes;
    coarse->piece_count = mesh.piece_count;
    coarse->link_count = mesh.link_count;
    Builder b{skeleton, options, builder.prims, builder.prims_of_link, builder.link_thickness,
              *coarse};
    polygonise_pieces(b, cell * options.coarse_factor);
    if (!coarse->indices.empty()) {
      coarse->serial = g_next_serial.fetch_add(1);
      mesh.coarse = std::move(coarse);
    }
  }
  return mesh;
}

std::uint64_t new_skin_serial() {
  return g_next_serial.fetch_add(1);
}

void set_link_bounds(SkinMesh& skin) {
  skin.link_bounds.assign(static_cast<std::size_t>(skin.link_count), Aabb{});
  for (std::size_t v = 0; v < skin.positions.size(); ++v)
    for (int k = 0; k < kSkinInfluences; ++k)
      if (skin.weights[v][static_cast<std::size_t>(k)] > 0.0)
        skin.link_bounds[static_cast<std::size_t>(skin.bones[v][static_cast<std::size_t>(k)])].add(
            skin.positions[v]);
}

Aabb posed_skin_bounds(const SkinMesh& skin, std::span<const Rigid> bones) {
  Aabb box;
  for (std::size_t b = 0; b < skin.link_bounds.size() && b < bones.size(); ++b) {
    const Aabb& rest = skin.link_bounds[b];
    if (rest.empty()) continue;
    // the box's eight corners, moved
    for (int c = 0; c < 8; ++c)
      box.add(bones[b].apply(Vec3((c & 1) ? rest.hi.x : rest.lo.x, (c & 2) ? rest.hi.y : rest.lo.y,
                                  (c & 4) ? rest.hi.z : rest.lo.z)));
  }
  return box;
}

}  // namespace marionette
