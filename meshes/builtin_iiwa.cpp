// The built-in LBR iiwa. Each body is a signed distance function in the
// zero-pose world frame (arm straight up along z, pitch axes J2, J4, J6
// along y), meshed by surface nets; the part offset maps it onto DH frame
// k. Dimensions are the iiwa 7 R800's (measured off iiwa_stack's meshes:
// link radius 0.068 m, pitch housings 0.1146 m either side of the split
// plane, upper links 0.184 m from pitch axis to roll interface, wrist link
// to the J7 interface 0.081 m, flange ∅ 0.104 m); the lengths between
// joints follow the robot file, so an iiwa 14 is drawn to its own scale.
//
// The iiwa's look comes from its pitch joints: the lower link rises from
// its roll interface and leans into one half of a round housing about the
// pitch axis, the upper link holds the other half and leans back to the
// axis of the next roll joint.
#include "meshes/builtin_iiwa.hpp"
#include "meshes/tool_visual.hpp"

#include <algorithm>
#include <cmath>

#include "meshes/primitives.hpp"
#include "meshes/sdf_mesher.hpp"

namespace swivel {
namespace {

using V = Vec3f;

constexpr float kR = 0.068f;      // link radius
constexpr float kH = 0.1146f;     // pitch housing: split plane → outer face
constexpr float kUpper = 0.184f;  // pitch axis → roll interface of the upper links

float smin(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}
float smax(float a, float b, float k) { return -smin(-a, -b, k); }

// Cylinder about the unit `axis` through c: radius r, half length hl, edges
// rounded with radius e.
float cylinder_sdf(const V& p, const V& c, const V& axis, float r, float hl, float e) {
  const V d = p - c;
  const float t = d.dot(axis);
  const float radial = (d - t * axis).norm();
  const float qx = radial - (r - e), qy = std::abs(t) - (hl - e);
  return std::min(std::max(qx, qy), 0.0f) + std::hypot(std::max(qx, 0.0f), std::max(qy, 0.0f)) - e;
}

// A cone with spherical ends: radius r1 at a, r2 at b (Quilez, "distance
// functions", sdRoundCone).
float round_cone_sdf(const V& p, const V& a, const V& b, float r1, float r2) {
  const V ba = b - a;
  const float l2 = ba.dot(ba), rr = r1 - r2, a2 = l2 - rr * rr, il2 = 1.0f / l2;
  const V pa = p - a;
  const float y = pa.dot(ba), z = y - l2;
  const V xv = pa * l2 - ba * y;
  const float x2 = xv.dot(xv), y2 = y * y * l2, z2 = z * z * l2;
  const float k = (rr > 0 ? 1.0f : (rr < 0 ? -1.0f : 0.0f)) * rr * rr * x2;
  if ((z > 0 ? 1.0f : -1.0f) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
  if ((y > 0 ? 1.0f : -1.0f) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
  return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

float box_sdf(const V& p, const V& c, const V& half, float e) {
  const V q = (p - c).cwiseAbs() - half + V::Constant(e);
  return q.cwiseMax(0.0f).norm() + std::min(q.maxCoeff(), 0.0f) - e;
}

const V kY = V::UnitY(), kZ = V::UnitZ();

// Distance from p to the pitch axis (along y) at height zp.
float to_pitch_axis(const V& p, float zp) { return std::hypot(p.x(), p.z() - zp); }

// The half of the pitch housing at zp that lies on side −s: the space the
// neighbouring link owns, which a link's own body must leave free.
float other_half(const V& p, float zp, float s) { return std::max(s * p.y(), to_pitch_axis(p, zp) - (kR + 0.0015f)); }

// Lower link of a pitch joint: from its roll interface at z0 (full disc) it
// leans into the half housing on side s (±1 along y) about the axis at zp.
float lower_link(const V& p, float z0, float zp, float s) {
  const float L = zp - z0;
  const float housing = cylinder_sdf(p, V(0, s * 0.5f * kH, zp), kY, kR, 0.5f * kH, 0.04f);
  const V mid(0, s * 0.048f, z0 + 0.55f * L);
  float body = round_cone_sdf(p, V(0, 0, z0), mid, kR, 0.056f);
  body = smin(body, round_cone_sdf(p, mid, V(0, s * 0.057f, zp), 0.056f, 0.060f), 0.02f);
  float d = smin(housing, body, 0.03f);
  d = smax(d, -other_half(p, zp, s), 0.003f);
  return smax(d, z0 - p.z(), 0.003f);
}

// Upper link: the other half housing (side s) about the axis at zp, leaning
// back to the full disc of the roll interface at z1.
float upper_link(const V& p, float zp, float z1, float s) {
  const float L = z1 - zp;
  const float housing = cylinder_sdf(p, V(0, s * 0.5f * kH, zp), kY, kR, 0.5f * kH, 0.04f);
  const V mid(0, s * 0.046f, zp + 0.45f * L);
  float body = round_cone_sdf(p, V(0, s * 0.057f, zp), mid, 0.060f, 0.056f);
  body = smin(body, round_cone_sdf(p, mid, V(0, 0, z1), 0.056f, kR), 0.02f);
  float d = smin(housing, body, 0.03f);
  d = smax(d, -other_half(p, zp, s), 0.003f);
  return smax(d, p.z() - z1, 0.003f);
}

// Link 6's J6 housing about the wrist centre W = (0, 0, zw), beside link 5's ear.
float wrist_housing(const V& p, float zw) {
  const float housing = cylinder_sdf(p, V(0, 0.004f, zw), kY, 0.066f, 0.062f, 0.034f);
  const float chin = round_cone_sdf(p, V(0, 0.004f, zw), V(0, 0.004f, zw - 0.030f), 0.058f, 0.056f);
  return std::max(smin(housing, chin, 0.02f), -0.058f - p.y());
}

struct Dims {
  float z1, zs, z3, ze, z5, zw, z7, zf;  // roll interfaces and joint centres
};

// A thin dark band around a joint: the split line of the housings.
TriangleMesh band(const V& centre, const V& axis, float radius, float width) {
  const Vec3 c = centre.cast<double>(), a = axis.cast<double>();
  return cylinder(c - 0.5 * width * a, c + 0.5 * width * a, radius, 64, false);
}

}  // namespace

RobotVisual builtin_iiwa_visual(const Robot& robot, const BuiltinModelOptions& options) {
  RobotVisual v;
  v.source = "built-in " + robot.name + " model";
  const ArmFrames a0 = fk(robot, Joints::Zero());
  Dims d;
  d.zs = static_cast<float>(robot.d_bs_m);
  d.ze = d.zs + static_cast<float>(robot.d_se_m);
  d.zw = d.ze + static_cast<float>(robot.d_ew_m);
  d.zf = d.zw + static_cast<float>(robot.d_wf_m);
  d.z1 = d.zs - 0.1825f;  // base height: 0.1575 m on the iiwa 7
  d.z3 = d.zs + kUpper;
  d.z5 = d.ze + kUpper;
  d.z7 = d.zf - 0.045f;  // the flange is 45 mm tall
  const float h = static_cast<float>(options.resolution_m);

  for (int k = 0; k < 8; ++k) {
    VisualLink l;
    l.name = "link_" + std::to_string(k);
    l.body = k;
    l.offset = inverse(a0.frames[k]);
    v.links.push_back(l);
  }
  const Vec3f orange = palette::kuka_orange, grey(0.50f, 0.51f, 0.53f), flange_grey(0.42f, 0.43f, 0.45f),
              band_grey(0.16f, 0.16f, 0.17f);
  auto part = [&](int body, TriangleMesh m, const Vec3f& color, float specular, const std::string& name) {
    VisualPart p;
    p.body = body;
    p.offset = inverse(a0.frames[body]);  // meshes are in zero-pose world coordinates
    p.bounds = m.bounds();
    mark_closed(m);
    p.mesh = std::make_shared<const TriangleMesh>(std::move(m));
    p.material.color = color;
    p.material.specular = specular;
    p.material.shininess = 50.0f;
    p.name = name;
    v.parts.push_back(std::move(p));
  };
  auto sdf_part = [&](int body, const Sdf& f, const V& lo, const V& hi, const Vec3f& color, const std::string& name) {
    Bounds b;
    b.add(lo);
    b.add(hi);
    part(body, mesh_sdf(f, b, h), color, 0.30f, name);
  };

  // Base: a cone from the ∅ 0.208 m foot to the link radius, the connector
  // housing at −x.
  sdf_part(0, [&](const V& p) {
    float col = round_cone_sdf(p, V(0, 0, 0.0f), V(0, 0, 0.075f), 0.104f, kR + 0.002f);
    col = smin(col, cylinder_sdf(p, V(0, 0, 0.5f * (0.06f + d.z1)), kZ, kR + 0.002f, 0.5f * (d.z1 - 0.06f), 0.003f), 0.03f);
    const float connector = box_sdf(p, V(-0.088f, 0, 0.074f), V(0.026f, 0.040f, 0.066f), 0.010f);
    float s = smin(col, connector, 0.012f);
    s = smax(s, -p.z(), 0.002f);
    return smax(s, p.z() - d.z1, 0.003f);
  }, V(-0.14f, -0.14f, -0.01f), V(0.14f, 0.14f, d.z1 + 0.01f), grey, "base");

  sdf_part(1, [&](const V& p) { return lower_link(p, d.z1, d.zs, -1.0f); }, V(-0.08f, -0.13f, d.z1 - 0.01f),
           V(0.08f, 0.08f, d.zs + 0.08f), orange, "link_1");
  sdf_part(2, [&](const V& p) { return upper_link(p, d.zs, d.z3, +1.0f); }, V(-0.08f, -0.08f, d.zs - 0.08f),
           V(0.08f, 0.13f, d.z3 + 0.01f), orange, "link_2");
  sdf_part(3, [&](const V& p) { return lower_link(p, d.z3, d.ze, +1.0f); }, V(-0.08f, -0.08f, d.z3 - 0.01f),
           V(0.08f, 0.13f, d.ze + 0.08f), orange, "link_3");
  sdf_part(4, [&](const V& p) { return upper_link(p, d.ze, d.z5, -1.0f); }, V(-0.08f, -0.13f, d.ze - 0.08f),
           V(0.08f, 0.08f, d.z5 + 0.01f), orange, "link_4");

  // Link 5: from the J5 interface, flattening, into a narrow ear at −y
  // that holds J6 beside link 6's housing.
  sdf_part(5, [&](const V& p) {
    const float L = d.zw - d.z5;
    const float ear = cylinder_sdf(p, V(0, -0.080f, d.zw), kY, 0.051f, 0.019f, 0.009f);
    const V mid(0, -0.050f, d.z5 + 0.55f * L);
    float body = round_cone_sdf(p, V(0, 0, d.z5), V(0, -0.020f, d.z5 + 0.25f * L), kR, 0.062f);
    // Flattened along y towards the ear: distances along y count double.
    const V q(p.x(), -0.050f + 1.6f * (p.y() + 0.050f), p.z());
    body = smin(body, 0.8f * round_cone_sdf(q, V(0, -0.030f, d.z5 + 0.25f * L), mid, 0.062f, 0.045f), 0.03f);
    body = smin(body, 0.8f * round_cone_sdf(q, mid, V(0, -0.080f, d.zw), 0.045f, 0.040f), 0.02f);
    float s = smin(ear, body, 0.02f);
    s = smax(s, -(wrist_housing(p, d.zw) - 0.0015f), 0.003f);
    return smax(s, d.z5 - p.z(), 0.003f);
  }, V(-0.08f, -0.11f, d.z5 - 0.01f), V(0.08f, 0.08f, d.zw + 0.06f), orange, "link_5");

  // Link 6: the J6 housing, up to the J7 interface.
  sdf_part(6, [&](const V& p) {
    const float neck = cylinder_sdf(p, V(0, 0, 0.5f * (d.zw + d.z7)), kZ, 0.0545f, 0.5f * (d.z7 - d.zw), 0.002f);
    const float s = smin(wrist_housing(p, d.zw), neck, 0.03f);
    return smax(s, p.z() - d.z7, 0.003f);
  }, V(-0.08f, -0.07f, d.zw - 0.1f), V(0.08f, 0.08f, d.z7 + 0.01f), orange, "link_6");

  // Link 7: the media flange, turned.
  {
    const double b = d.z7;
    std::vector<std::pair<double, double>> prof = {
        {0.0, b},           {0.0515, b},        {0.0515, b},        {0.0515, b + 0.010}, {0.0480, b + 0.014},
        {0.0470, b + 0.030}, {0.0400, b + 0.036}, {0.0315, b + 0.039}, {0.0315, b + 0.039}, {0.0315, d.zf},
        {0.0315, d.zf},     {0.0, d.zf}};
    part(7, lathe(prof, 72), flange_grey, 0.45f, "flange");
    // A mark on the rim at the flange's +x axis, so that q7 shows.
    Pose mark;
    mark.p = Vec3(0.0505, 0, b + 0.020);
    TriangleMesh m = box(mark, Vec3(0.003, 0.007, 0.007));
    mark_closed(m);
    part(7, std::move(m), band_grey, 0.2f, "flange_mark");
  }

  // Dark split lines: roll interfaces J1, J3, J5, J7 and pitch joints J2, J4, J6.
  {
    TriangleMesh bands;
    bands.append(band(V(0, 0, d.z1 + 0.0015f), kZ, kR + 0.0012f, 0.004f));
    part(0, std::move(bands), band_grey, 0.2f, "band_j1");
  }
  part(2, band(V(0, 0, d.z3 - 0.0015f), kZ, kR + 0.0012f, 0.004f), band_grey, 0.2f, "band_j3");
  part(4, band(V(0, 0, d.z5 - 0.0015f), kZ, kR + 0.0012f, 0.004f), band_grey, 0.2f, "band_j5");
  part(6, band(V(0, 0, d.z7 - 0.0015f), kZ, 0.0555f, 0.004f), band_grey, 0.2f, "band_j7");
  part(1, band(V(0, -0.0015f, d.zs), kY, kR + 0.0010f, 0.004f), band_grey, 0.2f, "band_j2");
  part(3, band(V(0, 0.0015f, d.ze), kY, kR + 0.0010f, 0.004f), band_grey, 0.2f, "band_j4");
  add_tool_visual(v, robot);  // the robot file's tool shapes, if any (meshes/tool_visual.hpp)
  return v;
}

}  // namespace swivel
