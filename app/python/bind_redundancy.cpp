// swivel.arcs, arcs_all, arcs_batch, free_arcs and sweep: the library calls
// of `swivel arcs` and `swivel sweep` (app/cli/cmd_arcs.cpp, cmd_sweep.cpp),
// with a collision environment as their --environment / --urdf (issue 15).
#include <pybind11/stl.h>

#include <optional>

#include "analysis/core/input_error.hpp"
#include "analysis/metrics/sweep_figures.hpp"
#include "analysis/redundancy/arcs.hpp"
#include "app/python/bindings.hpp"
#include "app/python/convert.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/free_arcs.hpp"

namespace swivel::py {

namespace {

const char* const kJointGroups = "all, arm (1-4), wrist (5-7) or one joint '1'..'7'";

void check_joints(const std::string& joints) {
  static const char* names[] = {"all", "arm", "wrist", "1", "2", "3", "4", "5", "6", "7"};
  for (const char* n : names)
    if (joints == n) return;
  throw InputError("joints: unknown joint group '" + joints + "' (allowed: " + kJointGroups + ")");
}

// The arcs of one pose, every configuration: empty sets when out of reach
// (no ψ is feasible there).
std::array<IntervalSet, 8> pose_arcs(const Robot& robot, const Pose& pose, PsiReference ref, const std::string& joints) {
  std::array<IntervalSet, 8> out;
  const SwivelForms forms = swivel_forms(robot, pose, ref);
  if (forms.reach != Reach::Ok) return out;
  const FeasibleArcs arcs = feasible_arcs(robot, forms);
  for (int gc = 0; gc < 8; ++gc) out[gc] = select(arcs.gc[gc], joints);
  return out;
}

// The collision scene of an environment file and the arm's collision model
// (the URDF's <collision> geometry, else the built-in link shapes), as the
// CLI's --environment / --urdf; none without an environment.
std::optional<CollisionScene> cell_of(const Robot& robot, const pyb::object& environment, const std::string& urdf) {
  if (environment.is_none()) {
    if (!urdf.empty()) throw InputError("urdf: only with environment (allowed: environment=FILE, urdf=FILE)");
    return std::nullopt;
  }
  return make_scene(robot, collision_model_for(robot, urdf), read_environment(pyb::str(environment)));
}

pyb::array_t<double> rows_array(const std::vector<double>& v, int gcs, size_t n) {
  auto a = new_array({gcs, static_cast<pyb::ssize_t>(n)});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

void bind_redundancy(pyb::module_& m) {
  m.def(
      "arcs",
      [](const Robot& r, const pyb::object& pose, const pyb::object& gc_obj, const std::string& joints,
         const std::string& ref) {
        const Pose p = as_pose(pose);
        const int gc = as_gc(gc_obj);
        check_joints(joints);
        return to_array(pose_arcs(r, p, as_reference(ref), joints)[gc]);
      },
      pyb::arg("robot"), pyb::arg("pose"), pyb::arg("gc"), pyb::arg("joints") = "all", pyb::arg("psi_ref") = "shimizu",
      "arcs(robot, pose, gc, joints='all', psi_ref='shimizu') -> (n, 2)\n\n"
      "The exact feasible psi intervals [lo, hi] (rad, sorted, disjoint, inside [-pi, pi]; an arc across\n"
      "+-pi is split in two) of configuration gc under the joint limits, from the closed-form limit\n"
      "crossings of every joint's a sin psi + b cos psi + c form (Shimizu et al. 2008 §IV; seed 000 eqs.\n"
      "(53)-(74); seed 001 §3.1). joints: 'all', 'arm' (1-4), 'wrist' (5-7) or one joint '1'..'7'.\n"
      "Empty (0, 2) when the pose is out of reach. The same numbers as `swivel arcs --json`.");
  m.def(
      "arcs_all",
      [](const Robot& r, const pyb::object& pose, const std::string& joints, const std::string& ref) {
        const Pose p = as_pose(pose);
        check_joints(joints);
        const auto a = pose_arcs(r, p, as_reference(ref), joints);
        pyb::list out;
        for (const auto& s : a) out.append(to_array(s));
        return out;
      },
      pyb::arg("robot"), pyb::arg("pose"), pyb::arg("joints") = "all", pyb::arg("psi_ref") = "shimizu",
      "arcs_all(robot, pose, joints='all', psi_ref='shimizu') -> list of 8 (n, 2) arrays, index gc\n\n"
      "arcs of every configuration: feasible psi intervals in rad (seed 001 figs. 3.6-3.9).");
  m.def(
      "arcs_batch",
      [](const Robot& r, const pyb::object& poses_obj, const pyb::object& gc_obj, const std::string& joints,
         const std::string& ref_name) {
        const Array P = as_float_array(poses_obj, "poses");
        check_shape(P, {-1, 4, 4}, "poses", "(N, 4, 4) flange poses");
        const int gc = as_gc(gc_obj);
        check_joints(joints);
        const PsiReference ref = as_reference(ref_name);
        const pyb::ssize_t n = P.shape(0);
        std::vector<IntervalSet> sets(static_cast<size_t>(n));
        {
          pyb::gil_scoped_release release;
          for (pyb::ssize_t k = 0; k < n; ++k) {
            const Pose pose = pose_from_rows(P.data() + 16 * k, "poses", long(k));
            const SwivelForms forms = swivel_forms(r, pose, ref);
            if (forms.reach == Reach::Ok) sets[k] = select(configuration_arcs(r, forms, gc), joints);
          }
        }
        pyb::list out;
        for (const auto& s : sets) out.append(to_array(s));
        return out;
      },
      pyb::arg("robot"), pyb::arg("poses"), pyb::arg("gc"), pyb::arg("joints") = "all", pyb::arg("psi_ref") = "shimizu",
      "arcs_batch(robot, poses, gc, joints='all', psi_ref='shimizu') -> list of N (n_k, 2) arrays\n\n"
      "arcs of every pose of poses (N, 4, 4) in configuration gc: feasible psi intervals in rad (seed 000\n"
      "eqs. (53)-(74)), empty where out of reach; releases the GIL while computing.");

  m.def(
      "free_arcs",
      [](const Robot& r, const pyb::object& pose, const pyb::object& environment, const std::string& urdf, const std::string& joints,
         const std::string& ref) {
        const Pose p = as_pose(pose);
        check_joints(joints);
        const std::optional<CollisionScene> scene = cell_of(r, environment, urdf);
        if (!scene) throw InputError("environment: missing (allowed: the path of an environment file)");
        FreeArcs fa;
        {
          pyb::gil_scoped_release release;
          const SwivelForms forms = swivel_forms(r, p, as_reference(ref));
          FreeArcOptions fo;
          fo.joints = joints;
          if (forms.reach == Reach::Ok) fa = free_arcs(*scene, forms, feasible_arcs(r, forms), fo);
        }
        pyb::list out;
        for (const CollisionArcs& a : fa.gc) {
          pyb::list blocked;
          for (const BlockedArc& b : a.collisions) {
            pyb::dict d;
            d["from"] = b.psi.lo;
            d["to"] = b.psi.hi;
            d["pair"] = pyb::make_tuple(b.a, b.b);
            pyb::list pairs;
            for (const auto& pr : b.pairs) pairs.append(pyb::make_tuple(pr.first, pr.second));
            d["pairs"] = pairs;
            d["grazing"] = b.grazing;
            blocked.append(d);
          }
          pyb::dict g;
          g["limits"] = to_array(a.limits);
          g["free"] = to_array(a.free);
          g["collisions"] = blocked;
          out.append(g);
        }
        return out;
      },
      pyb::arg("robot"), pyb::arg("pose"), pyb::arg("environment"), pyb::arg("urdf") = "", pyb::arg("joints") = "all",
      pyb::arg("psi_ref") = "shimizu",
      "free_arcs(robot, pose, environment, urdf='', joints='all', psi_ref='shimizu') -> list of 8 dicts, index gc\n\n"
      "The certified collision-free psi arcs (rad) of every configuration in the environment file's cell\n"
      "(docs/collision.md): limits (n, 2), the joint-limit arcs (seed 000 eqs. (53)-(74)); free (m, 2), the\n"
      "part of them where no checked pair comes within padding_m, every boundary to 1e-4 rad and no free\n"
      "psi in collision; collisions, the rest, as dicts {from, to, pair: (a, b), pairs, grazing}. urdf:\n"
      "collide with that URDF's <collision> geometry (default: the built-in link shapes). The same numbers\n"
      "as `swivel arcs --environment FILE [--urdf FILE] --json`; empty where the pose is out of reach.");

  m.def(
      "sweep",
      [](const Robot& r, const pyb::object& pose_obj, int samples, const pyb::object& direction_obj,
         const pyb::object& toward_obj, double priority, const std::string& ref, const pyb::object& environment,
         const std::string& urdf) {
        const Pose pose = as_pose(pose_obj);
        if (samples < 2 || samples > 1000000)
          throw InputError("samples: " + std::to_string(samples) + " is out of range (allowed: 2..1000000)");
        if (!(priority >= 0 && priority <= 1)) throw InputError("priority: must lie in [0, 1]");
        SweepFigureOptions opt;
        const Array d = as_float_array(direction_obj, "direction");
        check_shape(d, {3}, "direction", "(3,) a non-zero vector");
        check_finite(d.data(), 3, "direction", -1, "(3,) a non-zero vector");
        opt.direction = Vec3(d.data()[0], d.data()[1], d.data()[2]);
        if (!(opt.direction.norm() > 1e-12)) throw InputError("direction: zero vector (allowed: a non-zero (3,) vector)");
        opt.priority = priority;
        const SwivelForms forms = swivel_forms(r, pose, as_reference(ref));
        if (forms.reach != Reach::Ok) throw InputError(reach_message(r, forms));
        if (toward_obj.is_none()) {
          opt.toward = forms.wrist + 0.1 * pose.R.col(2);  // the CLI's default
        } else {
          const Array t = as_float_array(toward_obj, "toward");
          check_shape(t, {3}, "toward", "(3,) a point in m");
          check_finite(t.data(), 3, "toward", -1, "(3,) a point in m");
          opt.toward = Vec3(t.data()[0], t.data()[1], t.data()[2]);
          if ((opt.toward - forms.wrist).norm() < 1e-12)
            throw InputError("toward: the point is the wrist centre (allowed: any other point)");
        }
        const std::optional<CollisionScene> scene = cell_of(r, environment, urdf);
        PsiSweep sw;
        std::array<ConfigurationFigures, 8> fig;
        std::vector<double> clear;  // (8, S) with an environment
        {
          pyb::gil_scoped_release release;
          sw = psi_sweep(r, forms, samples);
          fig = sweep_figures(r, forms, sw, opt);
          if (scene)
            for (int gc = 0; gc < 8; ++gc)
              for (const Joints& q : sw.gc[gc].q) {
                const double d = clearance(*scene, q).distance_m;
                clear.push_back(std::isfinite(d) ? d : 1e9);  // nothing checked: "far", as the CLI
              }
        }
        const size_t n = sw.psi.size();
        auto psi = new_array({static_cast<pyb::ssize_t>(n)});
        std::copy(sw.psi.begin(), sw.psi.end(), psi.mutable_data());
        auto q = new_array({8, static_cast<pyb::ssize_t>(n), 7});
        pyb::array_t<bool> within({8, static_cast<int>(n)}), brk({8, static_cast<int>(n)}),
            ksing({8, static_cast<int>(n)});
        std::vector<double> cols[6];
        for (int gc = 0; gc < 8; ++gc) {
          for (size_t k = 0; k < n; ++k) {
            Eigen::Map<Joints>(q.mutable_data() + (gc * n + k) * 7) = sw.gc[gc].q[k];
            within.mutable_data()[gc * n + k] = sw.gc[gc].within_limits[k];
            brk.mutable_data()[gc * n + k] = sw.gc[gc].branch_break[k];
            ksing.mutable_data()[gc * n + k] = fig[gc].stiffness_singular[k];
          }
          const std::vector<double>* src[6] = {&fig[gc].k_xx, &fig[gc].k_u, &fig[gc].yoshikawa,
                                               &fig[gc].c_g,  &fig[gc].c_m, &fig[gc].c_tot};
          for (int c = 0; c < 6; ++c) cols[c].insert(cols[c].end(), src[c]->begin(), src[c]->end());
        }
        pyb::dict out;
        out["psi"] = psi;
        out["q"] = q;
        out["within_limits"] = within;
        out["branch_break"] = brk;
        const char* names[6] = {"k_xx", "k_u", "yoshikawa", "c_G", "c_M", "c_TOT"};
        for (int c = 0; c < 6; ++c) out[names[c]] = rows_array(cols[c], 8, n);
        out["stiffness_singular"] = ksing;
        auto smax = new_array({8});
        for (int gc = 0; gc < 8; ++gc) smax.mutable_data()[gc] = fig[gc].sigma_max;
        out["sigma_max"] = smax;
        out["toward"] = to_array(opt.toward);
        if (scene) {
          pyb::array_t<bool> col({8, static_cast<int>(n)});
          for (size_t k = 0; k < clear.size(); ++k) col.mutable_data()[k] = clear[k] <= scene->env.padding_m;
          out["collides"] = col;
          out["clearance_m"] = rows_array(clear, 8, n);
        }
        return out;
      },
      pyb::arg("robot"), pyb::arg("pose"), pyb::arg("samples") = 360,
      pyb::arg("direction") = std::vector<double>{1, 0, 0}, pyb::arg("toward") = pyb::none(),
      pyb::arg("priority") = 0.5, pyb::arg("psi_ref") = "shimizu", pyb::arg("environment") = pyb::none(),
      pyb::arg("urdf") = "",
      "sweep(robot, pose, samples=360, direction=(1, 0, 0), toward=None, priority=0.5, psi_ref='shimizu',\n"
      "      environment=None, urdf='') -> dict\n\n"
      "A psi-sweep of the pose, psi_k = -pi + k 2 pi / samples (the CLI's `swivel sweep`):\n"
      "  psi (S,) rad; q (8, S, 7) rad; within_limits, branch_break, stiffness_singular (8, S) bool;\n"
      "  k_xx = K[0, 0] (seed 000 eq. (91)) and k_u = 1 / (u^T C_tt u) along `direction`, N/m (8, S);\n"
      "  yoshikawa sqrt(det J J^T); c_G (seed 001 eq. (4.4)), c_M (eq. (4.7)) toward P_M = `toward`\n"
      "  (default 0.1 m ahead of the wrist along the flange z axis), c_TOT (eq. (4.10)) with priority p;\n"
      "  sigma_max (8,) (eq. (4.7)); toward (3,) m. Rows are gc 0..7; figures are 0 outside the limits.\n"
      "With environment (an environment file; urdf: its <collision> geometry, as free_arcs): also\n"
      "  clearance_m (8, S), the smallest distance over the checked pairs in m (0 in contact, 1e9 when no\n"
      "  pair is checked), and collides (8, S) bool, clearance within padding_m.\n"
      "ValueError with the CLI's reach message when the pose is out of reach.");
}

}  // namespace swivel::py
