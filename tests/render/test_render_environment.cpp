// The collision environment in pictures (issue 15): the obstacles and the
// table drawn by both backends, the elbow circle's ψ within the limits but
// in collision drawn magenta, and those ψ from the certified free arcs
// (render/scene/environment_overlay.hpp), checked against FCL's collision
// test at the arcs' midpoints.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/io/robot_file.hpp"
#include "meshes/builtin_iiwa.hpp"
#include "meshes/primitives.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/collision_model.hpp"
#include "render/embree/embree_renderer.hpp"
#include "render/gl/osmesa_renderer.hpp"
#include "render/scene/environment_overlay.hpp"
#include "render/scene/renderer.hpp"
#include "render/scene/scene_builder.hpp"

using namespace swivel;

namespace {

const Joints kPaperQ = (Joints() << 0, 0.5, 0, -1.2, 0, 0.8, 0).finished();

const Robot& robot() {
  static const Robot r = load_robot("iiwa7");
  return r;
}
const RobotVisual& visual() {
  static const RobotVisual v = builtin_iiwa_visual(robot(), {0.008});
  return v;
}

Obstacle make_obstacle(const std::string& name, Obstacle::Shape shape, const Vec3& at) {
  Obstacle o;
  o.name = name;
  o.shape = shape;
  o.pose.p = at;
  o.size_m = Vec3(0.08, 0.3, 0.5);
  o.radius_m = shape == Obstacle::Shape::Sphere ? 0.07 : 0.04;
  o.length_m = 0.5;
  return o;
}

// A box, a cylinder and a sphere beside the arm at kPaperQ, and the table.
Environment beside_the_arm() {
  const Vec3 f = fk(robot(), kPaperQ).flange().p;
  Environment env;
  env.floor_z_m = 0.0;
  env.obstacles.push_back(make_obstacle("block", Obstacle::Shape::Box, f + Vec3(0.2, -0.3, -0.1)));
  env.obstacles.push_back(make_obstacle("post", Obstacle::Shape::Cylinder, f + Vec3(-0.1, 0.35, 0)));
  env.obstacles.push_back(make_obstacle("ball", Obstacle::Shape::Sphere, f + Vec3(0.05, 0.0, 0.35)));
  return env;
}

std::unique_ptr<Renderer> backend(const std::string& name) {
  if (name == "embree") return make_embree_renderer();
  try {
    return make_osmesa_renderer();
  } catch (const std::exception&) {
    return nullptr;
  }
}

Image draw(Renderer& r, const OverlayData& o, const std::string& overlays) {
  SceneOptions opt;
  opt.overlays = parse_overlays(overlays);
  opt.aspect = 320.0 / 240.0;
  opt.camera.distance_m = 2.6;  // one view for every variant (the obstacles do not move it)
  RenderSettings rs;
  rs.width = 320;
  rs.height = 240;
  rs.samples_per_pixel = 2;
  return r.render(build_scene(visual(), robot(), kPaperQ, o, opt), rs);
}

// The collision colour, shaded: red and blue high, green well below both
// (palette::infeasible's red and the orange arm have little blue, the blue
// circle little red).
bool magenta(const uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 120 && b > 90 && g * 10 < 6 * std::min(r, b) && std::abs(r - b) < 110;
}
int count(const Image& im, bool (*pred)(const uint8_t*)) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += pred(im.at(x, y));
  return n;
}

// Pixels that differ by more than 40 in some channel between a and b, and
// of those the ones that are grey in `a` (channels within 40 of each other).
std::pair<int, int> changed_and_grey(const Image& a, const Image& b) {
  int changed = 0, grey = 0;
  for (size_t i = 0; i + 2 < a.rgb.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
    if (d <= 40) continue;
    ++changed;
    const int hi = std::max({a.rgb[i], a.rgb[i + 1], a.rgb[i + 2]}), lo = std::min({a.rgb[i], a.rgb[i + 1], a.rgb[i + 2]});
    grey += hi - lo <= 40;
  }
  return {changed, grey};
}

class EnvironmentRender : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(EnvironmentOverlay, MeshesEveryObstacleInItsFrameAndTheTable) {
  const Environment env = beside_the_arm();
  const EnvironmentOverlay e = environment_overlay(env);
  ASSERT_EQ(e.obstacles.size(), 3u);
  ASSERT_TRUE(e.floor_z_m.has_value());
  // The box's mesh spans its size about the obstacle frame's origin, the
  // cylinder its length along local z and the sphere its radius.
  const Bounds box = e.obstacles[0].mesh->bounds();
  EXPECT_NEAR(box.hi.x() - box.lo.x(), 0.08, 1e-5);
  EXPECT_NEAR(box.hi.z() - box.lo.z(), 0.5, 1e-5);
  EXPECT_NEAR(box.centre().norm(), 0.0, 1e-5);
  const Bounds cyl = e.obstacles[1].mesh->bounds();
  EXPECT_NEAR(cyl.hi.z() - cyl.lo.z(), 0.5, 1e-5);
  EXPECT_NEAR(cyl.hi.x(), 0.04, 1e-4);
  EXPECT_NEAR(e.obstacles[2].mesh->bounds().hi.z(), 0.07, 1e-4);
  EXPECT_EQ((e.obstacles[1].pose.p - env.obstacles[1].pose.p).norm(), 0.0);
  // A mesh obstacle is drawn as read (shared, not copied), at its pose.
  Environment with_mesh = env;
  Obstacle fixture = make_obstacle("fixture", Obstacle::Shape::Mesh, Vec3(0.4, 0.2, 0.1));
  fixture.pose.R = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  fixture.mesh = std::make_shared<const TriangleMesh>(sphere(Vec3(0, 0, 0.05), 0.05, 16, 8));
  with_mesh.obstacles.push_back(fixture);
  const EnvironmentOverlay em = environment_overlay(with_mesh);
  ASSERT_EQ(em.obstacles.size(), 4u);
  EXPECT_EQ(em.obstacles[3].mesh, fixture.mesh);
  EXPECT_EQ(em.obstacles[3].name, "fixture");
  EXPECT_TRUE(em.obstacles[3].pose.R.isApprox(fixture.pose.R));

  OverlayData o = overlay_from_kinematics(robot(), kPaperQ);
  SceneOptions opt;
  opt.overlays = parse_overlays("none");
  const size_t plain = build_scene(visual(), robot(), kPaperQ, o, opt).instances.size();
  o.environment = e;
  EXPECT_EQ(build_scene(visual(), robot(), kPaperQ, o, opt).instances.size(), plain);  // not asked for
  opt.overlays = parse_overlays("environment");
  EXPECT_EQ(build_scene(visual(), robot(), kPaperQ, o, opt).instances.size(), plain + 4);  // 3 obstacles + table
  o.environment = em;
  const Scene sm = build_scene(visual(), robot(), kPaperQ, o, opt);
  ASSERT_EQ(sm.instances.size(), plain + 5);
  // The mesh's instance carries the obstacle's pose (mesh frame → base).
  const Instance& in = sm.instances[plain + 3];
  EXPECT_EQ(in.mesh, fixture.mesh);
  EXPECT_TRUE(in.transform.translation().isApprox(Vec3f(0.4f, 0.2f, 0.1f)));
  EXPECT_LT(in.material.opacity, 1.0f);  // translucent
  // No floor in the environment: no table.
  o.environment->floor_z_m.reset();
  EXPECT_EQ(build_scene(visual(), robot(), kPaperQ, o, opt).instances.size(), plain + 4);
}

TEST_P(EnvironmentRender, ObstaclesShowGreyAndNothingChangesWithoutTheOverlay) {
  auto r = backend(GetParam());
  if (!r) GTEST_SKIP() << "OpenGL through OSMesa unavailable";
  OverlayData o = overlay_from_kinematics(robot(), kPaperQ);
  const Image base = draw(*r, o, "elbow");
  o.environment = environment_overlay(beside_the_arm());
  const Image off = draw(*r, o, "elbow");
  const ImageDiff same = compare_images(base, off, 0);
  EXPECT_EQ(same.fraction_over, 0.0) << "the environment's data alone must not change a picture";
  const Image on = draw(*r, o, "elbow,environment");
  const auto [changed, grey] = changed_and_grey(on, base);
  const int pixels = on.width * on.height;
  EXPECT_GT(changed, pixels / 20) << "the table and three obstacles cover well over 5 % of the view";
  EXPECT_GT(grey, changed / 2) << "they are neutral grey";
  const int stray = count(on, magenta);  // a few mixed edge pixels at most
  EXPECT_LT(stray, 30) << "nothing collides: no magenta";
  // The ball touching the arm: drawn magenta.
  o.environment->colliding = {"ball"};
  EXPECT_GT(count(draw(*r, o, "elbow,environment"), magenta), 100 + stray);
}

TEST_P(EnvironmentRender, CollidedPsiOnTheElbowCircleIsMagenta) {
  auto r = backend(GetParam());
  if (!r) GTEST_SKIP() << "OpenGL through OSMesa unavailable";
  OverlayData o = overlay_from_kinematics(robot(), kPaperQ);
  const SwivelForms forms = swivel_forms(robot(), o.flange);
  o.arcs = feasible_arc_bands(robot(), forms, swivel_state(robot(), kPaperQ).gc);
  ASSERT_EQ(o.arcs.size(), 1u);
  const Image limits_only = draw(*r, o, "elbow,arcs");
  EXPECT_LT(count(limits_only, magenta), 5);
  // Half of the widest feasible arc collided.
  const IntervalSet feasible = normalized(o.arcs[0].feasible);
  Interval widest{0, 0};
  for (const Interval& i : feasible)
    if (i.width() > widest.width()) widest = i;
  ASSERT_GT(widest.width(), 0.5);
  o.arcs[0].collided = IntervalSet{{widest.lo, widest.lo + 0.5 * widest.width()}};
  const Image with = draw(*r, o, "elbow,arcs");
  EXPECT_GT(count(with, magenta), 40) << "the collided half of the arc shows in the collision colour";
}

INSTANTIATE_TEST_SUITE_P(Backends, EnvironmentRender, ::testing::Values("embree", "gl"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// A ball on the elbow circle at ψc: mark_arc_collisions blocks ψ around ψc
// (within the limits only), FCL's collision test agrees at the midpoint of
// every collided and every free arc, and colliding_obstacles names the ball
// for the arm at ψc and nothing in a free arc.
TEST(EnvironmentOverlay, CollidedArcsComeFromTheCertifiedFreeArcs) {
  const Robot& rb = robot();
  const Pose flange = fk(rb, kPaperQ).flange();
  const SwivelForms forms = swivel_forms(rb, flange);
  const int gc = swivel_state(rb, kPaperQ).gc;
  const double psi_c = swivel_state(rb, kPaperQ).psi;
  const std::optional<ElbowCircle> circle = elbow_circle(rb, forms, gc, psi_c);
  ASSERT_TRUE(circle.has_value());
  Environment env;
  env.self_collision = false;
  Obstacle ball = make_obstacle("ball", Obstacle::Shape::Sphere, circle->point(psi_c) + 0.05 * circle->normal);
  ball.radius_m = 0.1;  // crosses the elbow's surface (a ball wholly inside a link mesh touches no triangle)
  env.obstacles.push_back(ball);
  const CollisionScene scene = make_scene(rb, builtin_collision_model(rb), env);

  std::vector<ArcBand> bands = feasible_arc_bands(rb, forms, gc);
  ASSERT_EQ(bands.size(), 1u);
  ASSERT_TRUE(contains(bands[0].feasible, psi_c));
  const auto blocked = mark_arc_collisions(bands, scene, forms);
  const IntervalSet& collided = bands[0].collided;
  ASSERT_FALSE(collided.empty());
  EXPECT_TRUE(contains(collided, psi_c));
  EXPECT_NEAR(measure(intersect(collided, complement(normalized(bands[0].feasible)))), 0.0, 1e-9);
  EXPECT_LT(measure(collided), measure(bands[0].feasible));
  ASSERT_EQ(blocked.size(), 1u);
  ASSERT_FALSE(blocked[0].empty());
  EXPECT_EQ(blocked[0][0].b, "ball");
  for (const Interval& i : collided)
    EXPECT_TRUE(in_collision(scene, joints_at(rb, forms, 0.5 * (i.lo + i.hi), gc).q)) << i.lo << " " << i.hi;
  const IntervalSet free = normalized(intersect(normalized(bands[0].feasible), complement(collided)));
  for (const Interval& i : free) {
    if (i.width() <= 1e-3) continue;
    EXPECT_FALSE(in_collision(scene, joints_at(rb, forms, 0.5 * (i.lo + i.hi), gc).q)) << i.lo << " " << i.hi;
  }
  EXPECT_EQ(colliding_obstacles(scene, kPaperQ), std::vector<std::string>{"ball"});
  for (const Interval& i : free)
    if (i.width() > 1e-3) {
      EXPECT_TRUE(colliding_obstacles(scene, joints_at(rb, forms, 0.5 * (i.lo + i.hi), gc).q).empty());
      break;
    }
}
