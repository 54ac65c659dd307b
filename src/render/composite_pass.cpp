// The composite pass: the character's multisampled image resolved (shaders/composite.frag reads
// and averages its samples) and blended over the target framebuffer, in the tiles of its
// rectangle that something covers.
#include <algorithm>
#include <cmath>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// The composite reads the character's samples only in the tiles of its rectangle that something
// covers (a leg across the rectangle leaves most of it empty): tiles of this many pixels, a
// shape's bounds taken in up to kMaxShapePieces pieces along its longest axis, and this many
// pixels of margin around them for the anti-aliased edges.
constexpr int kCompositeTile = 16;
constexpr int kMaxShapePieces = 8;
constexpr double kCompositeMargin = 3.0;

}  // namespace

void Renderer::Impl::create_composite_buffers() {
  GL_CHECK(glGenVertexArrays(1, &composite_vao));
  GL_CHECK(glGenBuffers(1, &composite_vbo));
  GL_CHECK(glBindVertexArray(composite_vao));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, composite_vbo));
  GL_CHECK(glEnableVertexAttribArray(0));
  GL_CHECK(glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr));
  GL_CHECK(glBindVertexArray(0));
}

// The tiles of the rectangle (GL's bottom-up pixels) that the character's shapes and markers may
// cover, less those wholly within scene.covered, as quads in composite_quads.
void Renderer::Impl::build_composite_quads(const Frame& frame, const ScreenRect& rect) {
  const Scene& scene = frame.scene;
  const glm::dmat4& view_projection = frame.view_projection;
  const int x0 = rect.x0, y0 = rect.y0, x1 = rect.x1, y1 = rect.y1;
  const int w = frame.width, h = frame.height;
  const int nx = (x1 - x0 + kCompositeTile - 1) / kCompositeTile;
  const int ny = (y1 - y0 + kCompositeTile - 1) / kCompositeTile;
  tiles.assign(static_cast<std::size_t>(nx) * ny, 0);
  // marks the tiles a pixel box overlaps (with the margin)
  auto mark = [&](double lo_x, double lo_y, double hi_x, double hi_y) {
    const int tx0 = std::max(int(std::floor((lo_x - kCompositeMargin - x0) / kCompositeTile)), 0);
    const int ty0 = std::max(int(std::floor((lo_y - kCompositeMargin - y0) / kCompositeTile)), 0);
    const int tx1 =
        std::min(int(std::floor((hi_x + kCompositeMargin - x0) / kCompositeTile)), nx - 1);
    const int ty1 =
        std::min(int(std::floor((hi_y + kCompositeMargin - y0) / kCompositeTile)), ny - 1);
    for (int ty = ty0; ty <= ty1; ++ty)
      std::fill_n(tiles.begin() + ty * nx + tx0, std::max(tx1 - tx0 + 1, 0), 1);
  };
  bool everywhere = scene.skin != nullptr;  // the skin reaches beyond the shapes
  const Skeleton& s = *scene.skeleton;
  for (int i = 0; i < s.link_count() && !everywhere; ++i) {
    for (const Shape& shape : s.link(i).shapes) {
      const Rigid world_from_shape = scene.pose->world_from_body[i] * shape.body_from_shape;
      // the shape's box in its frame, cut into pieces along its longest axis
      const Vec3& hs = shape.half_size;
      Vec3 e = hs;
      if (shape.type == ShapeType::kSphere) e = Vec3(hs.x);
      if (shape.type == ShapeType::kCylinder) e = Vec3(hs.x, hs.x, hs.z);
      if (shape.type == ShapeType::kCapsule) e = Vec3(hs.x, hs.x, hs.z + hs.x);
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (e[k] > e[axis]) axis = k;
      const double thickest = std::max({e[(axis + 1) % 3], e[(axis + 2) % 3], 1e-9});
      const int pieces = std::clamp(int(std::ceil(e[axis] / thickest)), 1, kMaxShapePieces);
      Vec3 piece = e;
      piece[axis] = e[axis] / pieces;
      for (int p = 0; p < pieces && !everywhere; ++p) {
        Vec3 center(0.0);
        center[axis] = -e[axis] + (2 * p + 1) * piece[axis];
        double lo_x = w, lo_y = h, hi_x = 0, hi_y = 0;
        for (int k = 0; k < 8; ++k) {
          const Vec3 corner =
              center + Vec3((k & 1) ? piece.x : -piece.x, (k & 2) ? piece.y : -piece.y,
                            (k & 4) ? piece.z : -piece.z);
          const glm::dvec4 clip = view_projection * glm::dvec4(world_from_shape.apply(corner), 1.0);
          if (!(clip.w > 1e-9)) {
            everywhere = true;  // behind the eye: its image is unbounded
            break;
          }
          const double px = (0.5 * clip.x / clip.w + 0.5) * w,
                       py = (0.5 * clip.y / clip.w + 0.5) * h;
          lo_x = std::min(lo_x, px);
          hi_x = std::max(hi_x, px);
          lo_y = std::min(lo_y, py);
          hi_y = std::max(hi_y, py);
        }
        mark(lo_x, lo_y, hi_x, hi_y);
      }
    }
  }
  if (everywhere) std::fill(tiles.begin(), tiles.end(), 1);
  // the markers' triangles (top-down pixels)
  for (const auto* list : {&tested, &on_top})
    for (std::size_t v = 0; v + 3 <= list->size(); v += 3) {
      const OverlayVertex* t = list->data() + v;
      const double lo_x = std::min({t[0].pixel[0], t[1].pixel[0], t[2].pixel[0]});
      const double hi_x = std::max({t[0].pixel[0], t[1].pixel[0], t[2].pixel[0]});
      const double lo_y = h - std::max({t[0].pixel[1], t[1].pixel[1], t[2].pixel[1]});
      const double hi_y = h - std::min({t[0].pixel[1], t[1].pixel[1], t[2].pixel[1]});
      mark(lo_x, lo_y, hi_x, hi_y);
    }
  // what is painted over afterwards needs no composite
  const ScreenRect& c = scene.covered;
  if (!c.empty())
    for (int ty = 0; ty < ny; ++ty)
      for (int tx = 0; tx < nx; ++tx)
        if (x0 + tx * kCompositeTile >= c.x0 && x0 + (tx + 1) * kCompositeTile <= c.x1 &&
            y0 + ty * kCompositeTile >= c.y0 && y0 + (ty + 1) * kCompositeTile <= c.y1)
          tiles[ty * nx + tx] = 0;
  // each row's runs of marked tiles, one quad each
  composite_quads.clear();
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx;) {
      if (!tiles[ty * nx + tx]) {
        ++tx;
        continue;
      }
      const int run = tx;
      while (tx < nx && tiles[ty * nx + tx]) ++tx;
      const float qx0 = float(x0 + run * kCompositeTile), qy0 = float(y0 + ty * kCompositeTile);
      const float qx1 = float(std::min(x0 + tx * kCompositeTile, x1));
      const float qy1 = float(std::min(y0 + (ty + 1) * kCompositeTile, y1));
      composite_quads.insert(composite_quads.end(),
                             {qx0, qy0, qx1, qy0, qx1, qy1, qx0, qy0, qx1, qy1, qx0, qy1});
    }
}

void Renderer::Impl::draw_composite(const Frame& frame, const ScreenRect& rect) const {
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, frame.target_framebuffer));
  GL_CHECK(glViewport(0, 0, frame.width, frame.height));
  GL_CHECK(glEnable(GL_BLEND));
  if (!rect.empty() && !composite_quads.empty()) {
    GL_CHECK(glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    const int samples = targets.samples;
    const Program& co = samples > 0 ? composite : composite_single;
    GL_CHECK(glUseProgram(co.id()));
    GL_CHECK(glUniform2f(co.uniform("u_viewport"), float(frame.width), float(frame.height)));
    GL_CHECK(glUniform1i(co.uniform("u_character"), 0));
    GL_CHECK(glUniform2i(co.uniform("u_origin"), rect.x0, rect.y0));
    const GLenum kind = samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    GL_CHECK(glActiveTexture(GL_TEXTURE0));
    GL_CHECK(glBindTexture(kind, targets.scene_color));
    GL_CHECK(glBindVertexArray(composite_vao));
    GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, composite_vbo));
    GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                          static_cast<GLsizeiptr>(composite_quads.size() * sizeof(float)),
                          composite_quads.data(), GL_STREAM_DRAW));
    GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(composite_quads.size() / 2)));
    GL_CHECK(glBindTexture(kind, 0));
  }
  GL_CHECK(glDisable(GL_BLEND));
}

}  // namespace marionette::render
