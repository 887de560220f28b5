// Triangle meshes and surface appearance: what every 3D thing in swivel is
// made of before a renderer sees it (robot links, overlays, the floor).
// Single precision: these are pixels' inputs, not analysis results.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace swivel {

using Vec3f = Eigen::Vector3f;

// Colours are sRGB in [0, 1] (what a user writes, what a PNG holds);
// renderers convert to linear light before shading.
struct Material {
  Vec3f color{0.7f, 0.7f, 0.7f};
  float opacity = 1.0f;          // < 1: translucent, drawn over what it hides
  float specular = 0.25f;        // Blinn–Phong weight of the key light
  float shininess = 48.0f;       // Blinn–Phong exponent
  bool casts_shadow = true;      // overlays that must not darken the robot say no
  bool unlit = false;            // flat colour (markers, labels)
  // Procedural floor: lines every grid_spacing_m (0: none) of grid_color,
  // fading to the background between fade_start_m and fade_end_m from the
  // origin (0: no fade).
  float grid_spacing_m = 0.0f;
  float grid_line_m = 0.0f;
  Vec3f grid_color{0.5f, 0.5f, 0.5f};
  float fade_start_m = 0.0f, fade_end_m = 0.0f;
};

struct Bounds {
  Vec3f lo{1e30f, 1e30f, 1e30f};
  Vec3f hi{-1e30f, -1e30f, -1e30f};
  bool empty() const { return lo.x() > hi.x(); }
  void add(const Vec3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Bounds& b) {
    if (!b.empty()) add(b.lo), add(b.hi);
  }
  Vec3f centre() const { return 0.5f * (lo + hi); }
};

// Indexed triangles, counter-clockwise seen from outside, one unit normal per
// vertex; `colors` is empty or one sRGB colour per vertex that replaces the
// material's colour (arcs, axes).
struct TriangleMesh {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;
  std::vector<Vec3f> colors;
  std::vector<std::array<uint32_t, 3>> triangles;
  // Known to be closed, counter-clockwise outside (every edge in two
  // triangles, once each way; or closed pieces put together by append):
  // rasterizers may cull its back faces. False means "draw both sides".
  bool closed = false;
  // Wound counter-clockwise outside wherever two triangles meet (no edge run
  // twice the same way) and enclosing a positive volume, but perhaps with
  // holes (edges of one triangle only), as CAD exports like the iiwa's
  // links have (84–514 such edges per link, at seams). Culling its back
  // faces loses only what shows through the holes. closed implies outward.
  // Both are set by mark_closed(), by the primitives that are so
  // (meshes/primitives.hpp) and kept by append() where every piece is.
  bool outward = false;

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
  Bounds bounds() const;
  Bounds bounds(const Eigen::Affine3f& T) const;
  // Appends `m` moved by T (normals by T's inverse transpose, renormalized).
  // Both meshes must agree on having per-vertex colours; the second form
  // paints m's vertices `color` first.
  void append(const TriangleMesh& m, const Eigen::Affine3f& T = Eigen::Affine3f::Identity());
  void append(const TriangleMesh& m, const Eigen::Affine3f& T, const Vec3f& color);
  // Gives every vertex one colour (allocates `colors`).
  void paint(const Vec3f& color);
  // Throws std::logic_error when sizes disagree or an index is out of range.
  void check() const;
};

using MeshPtr = std::shared_ptr<const TriangleMesh>;

// Sets m.closed: true when, with equal positions welded, every edge belongs
// to exactly two triangles that run it in opposite directions, and the
// enclosed volume is positive (outward winding). Sets m.outward: no edge
// run twice the same way, no degenerate triangle, positive volume.
void mark_closed(TriangleMesh& m);

// Rebuilds normals from the faces: positions are welded, each corner gets
// the area-weighted mean of the face normals around it that lie within
// crease_deg of its own face (hard edges stay hard), and equal
// (position, normal) corners are shared. Drops degenerate triangles.
TriangleMesh smooth_normals(const TriangleMesh& m, double crease_deg);

// sRGB → linear light and back (IEC 61966-2-1).
float srgb_to_linear(float c);
float linear_to_srgb(float c);
inline Vec3f srgb_to_linear(const Vec3f& c) {
  return {srgb_to_linear(c.x()), srgb_to_linear(c.y()), srgb_to_linear(c.z())};
}

// Colours used across swivel's figures (sRGB).
namespace palette {
inline const Vec3f kuka_orange{1.0f, 0.4235f, 0.0392f};  // the iiwa URDF's "Orange"
inline const Vec3f kuka_grey{0.62f, 0.63f, 0.64f};
inline const Vec3f dark_grey{0.22f, 0.23f, 0.25f};
inline const Vec3f feasible{0.13f, 0.62f, 0.30f};
inline const Vec3f infeasible{0.84f, 0.15f, 0.16f};
inline const Vec3f elbow_circle{0.20f, 0.35f, 0.85f};
inline const Vec3f axis_x{0.86f, 0.16f, 0.14f};
inline const Vec3f axis_y{0.16f, 0.66f, 0.20f};
inline const Vec3f axis_z{0.14f, 0.32f, 0.86f};
inline const Vec3f manipulability{0.25f, 0.55f, 0.95f};
inline const Vec3f compliance{0.62f, 0.30f, 0.80f};
inline const Vec3f path{0.10f, 0.60f, 0.65f};
}  // namespace palette

}  // namespace swivel
