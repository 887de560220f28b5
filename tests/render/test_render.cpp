// render/: PNG files, the overlay data from fk/ik, the scene builder and
// camera, Embree's determinism across thread counts, GL against Embree.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "analysis/core/input_error.hpp"
#include "render/embree/embree_renderer.hpp"
#include "render/gl/osmesa_renderer.hpp"
#include "analysis/io/robot_file.hpp"
#include "meshes/builtin_iiwa.hpp"
#include "meshes/primitives.hpp"
#include "render/scene/overlay_assembly.hpp"
#include "render/scene/renderer.hpp"
#include "render/scene/scene_builder.hpp"
#include "render/scene/screen_rect.hpp"
#include "render/scene/shading.hpp"
#include "tests/support/test_support.hpp"

using namespace swivel;
namespace fs = std::filesystem;

namespace {

const Joints kPaperQ = (Joints() << 0, 0.5, 0, -1.2, 0, 0.8, 0).finished();

// A small test scene: a sphere on a floor, lit with shadows, seen at an angle.
Scene sphere_scene() {
  Scene s;
  Material m;
  m.color = palette::kuka_orange;
  s.instances.push_back({std::make_shared<const TriangleMesh>(sphere(Vec3(0, 0, 0.3), 0.25, 48, 24)),
                         Eigen::Affine3f::Identity(), m});
  Material glass;
  glass.color = palette::manipulability;
  glass.opacity = 0.35f;
  glass.casts_shadow = false;
  s.instances.push_back({std::make_shared<const TriangleMesh>(sphere(Vec3(0.3, -0.3, 0.35), 0.15, 32, 16)),
                         Eigen::Affine3f::Identity(), glass});
  Material floor;
  floor.color = Vec3f(0.82f, 0.83f, 0.84f);
  floor.grid_spacing_m = 0.1f;
  floor.grid_line_m = 0.004f;
  floor.casts_shadow = false;
  floor.fade_start_m = 0.8f;
  floor.fade_end_m = 1.6f;
  s.instances.push_back({std::make_shared<const TriangleMesh>(floor_quad(2.0)), Eigen::Affine3f::Identity(), floor});
  CameraSpec spec;
  spec.distance_m = 2.2;
  s.camera = orbit_camera(s.instances[0].mesh->bounds(), spec, 4.0 / 3.0);
  s.lights = studio_lights(spec);
  return s;
}

std::unique_ptr<Renderer> gl_or_null(std::string& why) {
  try {
    return make_osmesa_renderer();
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

}  // namespace

TEST(Png, RoundTripsAndNeverLeavesAPartialFile) {
  Image img(7, 5);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 37);
  const fs::path dir = test::temp_path("png_test");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "a.png").string();
  write_png(path, img);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_TRUE(std::isinf(compare_images(img, back, 0).psnr_db));
  // Overwriting goes through a temporary file: nothing else is left behind.
  write_png(path, img);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
  EXPECT_THROW(write_png((dir / "no" / "such" / "b.png").string(), img), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "no"));
  EXPECT_THROW(read_png((dir / "missing.png").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Png, CompareImagesCountsPixelsOverTheThreshold) {
  Image a(10, 10), b(10, 10);
  b.at(3, 4)[1] = 50;
  const ImageDiff d = compare_images(a, b, 24);
  EXPECT_DOUBLE_EQ(d.fraction_over, 0.01);
  EXPECT_EQ(d.max_abs, 50);
  EXPECT_GT(d.psnr_db, 30);
  EXPECT_EQ(d.diff.at(3, 4)[1], 200);
  EXPECT_EQ(compare_images(a, Image(10, 11), 24).fraction_over, 1.0);
}

TEST(OverlayData, ElbowCircleCarriesTheElbowForEveryPsi) {
  for (const char* name : {"iiwa7", "iiwa14"}) {
    const Robot robot = load_robot(name);
    std::mt19937_64 rng(11);
    for (int k = 0; k < 200; ++k) {
      const Joints q = test::random_q_within(robot, rng, 0.1);
      if (std::abs(std::sin(q[3])) < 0.05) continue;
      const OverlayData o = overlay_from_kinematics(robot, q);
      ASSERT_TRUE(o.elbow_circle);
      const ElbowCircle& c = *o.elbow_circle;
      // The drawn elbow is the circle's point at the arm's ψ …
      EXPECT_LT((c.point(c.psi) - o.elbow).norm(), 1e-9);
      EXPECT_NEAR(c.normal.dot(o.wrist - o.shoulder), (o.wrist - o.shoulder).norm(), 1e-12);
      // … and every ψ's elbow of the same configuration lies where the circle says.
      const SwivelForms forms = swivel_forms(robot, o.flange);
      const int gc = swivel_state(robot, q).gc;
      for (double psi : {-3.0, -1.0, 0.0, 0.7, 2.5}) {
        const Joints qp = joints_at(robot, forms, psi, gc).q;
        EXPECT_LT((fk(robot, qp).elbow - c.point(psi)).norm(), 1e-9) << name << " psi " << psi;
      }
    }
  }
}

TEST(OverlayData, StretchedArmHasNoCircleAndArcsComeFromTheAnalysis) {
  const Robot robot = load_robot("iiwa7");
  Joints q = Joints::Zero();
  q[1] = 0.3;
  EXPECT_FALSE(overlay_from_kinematics(robot, q).elbow_circle);
  const OverlayData o = overlay_from_kinematics(robot, kPaperQ);
  const auto bands = feasible_arc_bands(robot, swivel_forms(robot, o.flange), swivel_state(robot, kPaperQ).gc);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_TRUE(contains(bands[0].feasible, o.elbow_circle->psi));  // the arm at q is within its limits
  EXPECT_LT((bands[0].zero_dir - o.elbow_circle->zero_dir).norm(), 1e-12);
}

TEST(OverlayAssembly, AssemblesWhatTheSetAsksForFromTheHooks) {
  const Robot robot = load_robot("iiwa7");
  const OverlayData base = overlay_from_kinematics(robot, kPaperQ);
  const OverlayData none = assemble_overlays(robot, kPaperQ, PsiReference::Shimizu, OverlaySet{});
  EXPECT_TRUE(none.arcs.empty());
  EXPECT_FALSE(none.manipulability);
  EXPECT_FALSE(none.compliance);
  ASSERT_TRUE(none.elbow_circle && base.elbow_circle);
  EXPECT_EQ(none.elbow, base.elbow);
  EXPECT_EQ(none.elbow_circle->centre, base.elbow_circle->centre);

  const OverlayData all = assemble_overlays(robot, kPaperQ, PsiReference::Shimizu, parse_overlays("all"));
  const auto bands = feasible_arc_bands(robot, swivel_forms(robot, flange_pose(robot, kPaperQ)),
                                        swivel_state(robot, kPaperQ).gc);
  ASSERT_EQ(all.arcs.size(), bands.size());
  ASSERT_EQ(all.arcs[0].feasible.size(), bands[0].feasible.size());
  for (size_t i = 0; i < bands[0].feasible.size(); ++i) {
    EXPECT_EQ(all.arcs[0].feasible[i].lo, bands[0].feasible[i].lo);
    EXPECT_EQ(all.arcs[0].feasible[i].hi, bands[0].feasible[i].hi);
  }
  EXPECT_EQ(all.arcs[0].gc, swivel_state(robot, kPaperQ).gc);
  ASSERT_TRUE(all.manipulability && all.compliance);
  EXPECT_TRUE(all.manipulability->axes == velocity_manipulability_ellipsoid(robot, kPaperQ)->axes);
  EXPECT_TRUE(all.compliance->axes == compliance_ellipsoid(robot, kPaperQ)->axes);
  EXPECT_EQ(all.compliance->centre, base.flange.p);  // at the flange

  // Another configuration's forms and gc: that configuration's arcs.
  const SwivelForms forms = swivel_forms(robot, base.flange);
  const OverlayData other = assemble_overlays(robot, kPaperQ, PsiReference::Shimizu, parse_overlays("arcs"), forms, 5);
  ASSERT_EQ(other.arcs.size(), 1u);
  EXPECT_EQ(other.arcs[0].gc, 5);
  EXPECT_EQ(other.arcs[0].feasible.size(), feasible_arc_bands(robot, forms, 5)[0].feasible.size());
}

TEST(OverlayAssembly, PathTargetsSpreadOrAtTheEnds) {
  std::vector<Pose> poses(14);
  for (size_t k = 0; k < poses.size(); ++k) poses[k].p = Vec3(0.01 * double(k), 0, 0.5);
  const PathOverlay ends = path_overlay(poses, PathTargets::Ends);
  EXPECT_EQ(ends.points.size(), 14u);
  ASSERT_EQ(ends.targets.size(), 2u);
  EXPECT_EQ(ends.targets[1].p, poses.back().p);
  const PathOverlay spread = path_overlay(poses, PathTargets::Spread);
  ASSERT_EQ(spread.targets.size(), 8u);  // stride 14 / 6 = 2: points 0, 2, …, 12, and the last
  EXPECT_EQ(spread.targets[1].p, poses[2].p);
  EXPECT_EQ(spread.targets.back().p, poses.back().p);
  poses.pop_back();  // 13 points: the last (12) is on the stride, not repeated
  EXPECT_EQ(path_overlay(poses, PathTargets::Spread).targets.size(), 7u);
  EXPECT_TRUE(path_overlay({}, PathTargets::Spread).targets.empty());
}

TEST(SceneBuilder, OverlaysParseAndBadWordsAreInputErrors) {
  const OverlaySet all = parse_overlays("all");
  EXPECT_TRUE(all.elbow && all.arcs && all.ellipsoid && all.stiffness && all.path && all.axes && all.floor &&
              all.environment);
  EXPECT_TRUE(parse_overlays("environment").environment && !parse_overlays("environment").floor);
  EXPECT_FALSE(all.plate);
  EXPECT_FALSE(all.path_arcs || all.plan || all.plan_optimum || all.plan_constant || all.arc_groups);
  const OverlaySet study = parse_overlays("path-arcs,plan,plan-optimum,plan-constant");
  EXPECT_TRUE(study.path_arcs && study.plan && study.plan_optimum && study.plan_constant && !study.arc_groups);
  EXPECT_TRUE(parse_overlays("arc-groups").path_arcs);  // groups imply the circles
  const OverlaySet two = parse_overlays("floor,plate");
  EXPECT_TRUE(two.floor && two.plate && !two.elbow);
  EXPECT_FALSE(parse_overlays("none").floor);
  try {
    parse_overlays("elbow,clouds");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--overlays: unknown overlay 'clouds' (allowed: elbow, arcs, ellipsoid, stiffness, path, axes, floor, "
              "environment, plate, path-arcs, arc-groups, plan, plan-optimum, plan-constant, all, none)");
  }
}

TEST(SceneBuilder, RobotInstancesFollowFkAndTheCameraSeesEverything) {
  const Robot robot = load_robot("iiwa7");
  const RobotVisual v = builtin_iiwa_visual(robot, {0.008});
  SceneOptions opt;
  opt.overlays = parse_overlays("all,plate");
  OverlayData o = overlay_from_kinematics(robot, kPaperQ);
  o.manipulability = EllipsoidOverlay{o.wrist, Mat3::Identity() * 0.5};
  o.path = PathOverlay{{Vec3(0.5, -0.2, 0.3), Vec3(0.5, 0.2, 0.3)}, {Pose{}}};
  const Scene s = build_scene(v, robot, kPaperQ, o, opt);
  ASSERT_GT(s.instances.size(), v.parts.size());
  const ArmFrames a = fk(robot, kPaperQ);
  for (size_t i = 0; i < v.parts.size(); ++i) {
    EXPECT_EQ(s.instances[i].mesh, v.parts[i].mesh);  // shared, not copied
    const Pose T = v.part_pose(i, a);
    EXPECT_LT((s.instances[i].transform.translation().cast<double>() - T.p).norm(), 1e-6);
  }
  // Every vertex but the floor's projects into the image.
  const CameraBasis cb = camera_basis(s.camera, 160, 90);
  for (const auto& in : s.instances) {
    if (in.material.fade_end_m > 0) continue;
    for (const auto& p : in.mesh->positions) {
      const Eigen::Vector3f d = in.transform * p - cb.eye;
      const float z = d.dot(cb.forward);
      ASSERT_GT(z, 0);
      EXPECT_LE(std::abs(d.dot(cb.right) / z), cb.tan_half_fov * cb.aspect * 1.0001f);
      EXPECT_LE(std::abs(d.dot(cb.up) / z), cb.tan_half_fov * 1.0001f);
    }
  }
}

TEST(Embree, SameImageWhateverTheThreadCount) {
  auto r = make_embree_renderer();
  const Scene s = sphere_scene();
  RenderSettings rs;
  rs.width = 96;
  rs.height = 72;
  rs.threads = 1;
  const Image one = r->render(s, rs);
  for (int t : {2, 3, 8}) {
    rs.threads = t;
    EXPECT_EQ(r->render(s, rs).rgb, one.rgb) << t << " threads";
  }
  // A fresh renderer (new device and BVHs) draws the same image too.
  EXPECT_EQ(make_embree_renderer()->render(s, rs).rgb, one.rgb);
}

TEST(Embree, ShadowsAndTransparencyShowWhereTheyShould) {
  auto r = make_embree_renderer();
  Scene s = sphere_scene();
  RenderSettings rs;
  rs.width = 120;
  rs.height = 90;
  const Image lit = r->render(s, rs);
  rs.shadows = false;
  rs.ambient_occlusion = false;
  const Image flat = r->render(s, rs);
  // The shadow darkens some floor pixels by a lot; nothing gets brighter by much.
  size_t darker = 0;
  for (size_t i = 0; i < lit.rgb.size(); ++i) darker += lit.rgb[i] + 40 < flat.rgb[i];
  EXPECT_GT(darker, 60u);
  // The translucent sphere lets the floor through: its centre pixel is not its own colour.
  s.instances[1].material.opacity = 1.0f;
  rs.shadows = true;
  const Image opaque = r->render(s, rs);
  EXPECT_GT(compare_images(lit, opaque, 24).fraction_over, 0.005);
}

// screen_rect (where the GL renderer's FXAA runs) against an independent
// route: points spread over the boxes' faces, projected one by one, all
// fall inside the rectangle, and the rectangle is no wider than the
// projected corners need (within the pad and a pixel).
TEST(ScreenRect, CoversEveryProjectedPointOfTheBoxes) {
  const int w = 320, h = 200;
  // A perspective camera at (2, −1.5, 1) looking at the origin, 45° vertical field.
  const Eigen::Vector3f eye(2.0f, -1.5f, 1.0f), f = -eye.normalized();
  const Eigen::Vector3f r = f.cross(Eigen::Vector3f::UnitZ()).normalized(), u = r.cross(f);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = r.transpose(), view.block<1, 3>(1, 0) = u.transpose(), view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -r.dot(eye), view(1, 3) = -u.dot(eye), view(2, 3) = f.dot(eye);
  const float t = std::tan(22.5f * float(kPi) / 180), n = 0.1f, fa = 20.0f;
  Eigen::Matrix4f proj = Eigen::Matrix4f::Zero();
  proj(0, 0) = 1 / (t * w / h), proj(1, 1) = 1 / t, proj(2, 2) = -(fa + n) / (fa - n), proj(2, 3) = -2 * fa * n / (fa - n);
  proj(3, 2) = -1;
  const Eigen::Matrix4f vp = proj * view;
  std::vector<Bounds> boxes(2);
  boxes[0].add(Vec3f(-0.2f, -0.1f, 0.0f)), boxes[0].add(Vec3f(0.1f, 0.3f, 0.5f));
  boxes[1].add(Vec3f(0.3f, 0.2f, 0.1f)), boxes[1].add(Vec3f(0.35f, 0.4f, 0.2f));
  const int pad = 3;
  const auto [x0, y0, x1, y1] = screen_rect(boxes, vp, w, h, pad);
  ASSERT_LT(x0, x1);
  ASSERT_LT(y0, y1);
  EXPECT_LT(double(x1 - x0) * (y1 - y0), 0.5 * w * h);  // a small part of the image
  float px0 = 1e9f, py0 = 1e9f, px1 = -1e9f, py1 = -1e9f;
  for (const Bounds& b : boxes)
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 20; ++j)
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            Vec3f p;
            p[axis] = side ? b.hi[axis] : b.lo[axis];
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            p[a1] = b.lo[a1] + (b.hi[a1] - b.lo[a1]) * i / 20.0f;
            p[a2] = b.lo[a2] + (b.hi[a2] - b.lo[a2]) * j / 20.0f;
            const Eigen::Vector4f c = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
            const float x = (0.5f + 0.5f * c.x() / c.w()) * w, y = (0.5f + 0.5f * c.y() / c.w()) * h;
            EXPECT_GE(x, x0 + pad - 1e-3f);
            EXPECT_LT(x, x1 - pad);
            EXPECT_GE(y, y0 + pad - 1e-3f);
            EXPECT_LT(y, y1 - pad);
            px0 = std::min(px0, x), px1 = std::max(px1, x), py0 = std::min(py0, y), py1 = std::max(py1, y);
          }
  EXPECT_LE(px0 - x0, pad + 1.0f);  // the corners are on the faces: the rectangle is tight
  EXPECT_LE(x1 - px1, pad + 2.0f);
  EXPECT_LE(py0 - y0, pad + 1.0f);
  EXPECT_LE(y1 - py1, pad + 2.0f);
  // A box around the eye reaches behind it: the whole image. No box: nothing.
  std::vector<Bounds> around(1);
  around[0].add(eye - Vec3f::Constant(0.5f)), around[0].add(eye + Vec3f::Constant(0.5f));
  EXPECT_EQ(screen_rect(around, vp, w, h, pad), (std::array<int, 4>{0, 0, w, h}));
  EXPECT_EQ(screen_rect({Bounds{}}, vp, w, h, pad), (std::array<int, 4>{0, 0, 0, 0}));
  // Off to the side: clamped to the image.
  std::vector<Bounds> wide(1);
  wide[0].add(Vec3f(-3, -3, 0)), wide[0].add(Vec3f(3, 3, 0.1f));
  const auto c = screen_rect(wide, vp, w, h, pad);
  EXPECT_GE(c[0], 0);
  EXPECT_GE(c[1], 0);
  EXPECT_LE(c[2], w);
  EXPECT_LE(c[3], h);
}

TEST(Gl, DrawsTheSameSceneAsEmbree) {
  std::string why;
  auto gl = gl_or_null(why);
  if (!gl) GTEST_SKIP() << "OpenGL through OSMesa unavailable: " << why;
  const Scene s = sphere_scene();
  RenderSettings rs;
  rs.width = 128;
  rs.height = 96;
  rs.ambient_occlusion = false;
  const Image a = gl->render(s, rs);
  const Image b = make_embree_renderer()->render(s, rs);
  const ImageDiff d = compare_images(a, b, 40);
  // Same camera, lights and shading: only edges, shadow filtering and the
  // translucent sphere's blending differ.
  EXPECT_GT(d.psnr_db, 26.0);
  EXPECT_LT(d.fraction_over, 0.02);
  if (HasFailure()) {
    write_png("gl_vs_embree.gl.png", a);
    write_png("gl_vs_embree.embree.png", b);
    write_png("gl_vs_embree.diff.png", d.diff);
  }
  // Size changes and repeated frames work on one context.
  rs.width = 64;
  rs.height = 40;
  EXPECT_EQ(gl->render(s, rs).width, 64);
  EXPECT_EQ(gl->render(s, rs).rgb, gl->render(s, rs).rgb);
}
