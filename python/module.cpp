// python/module — the `uavplan` Python module's C++ part (uavplan._core, pybind11): thin
// bindings over the public API, no second implementation of anything (issue #15, DESIGN.md
// "python/"). The package's __init__.py adds the Gymnasium-style spaces and re-exports these.
//
// Errors, as app/errors.hpp maps them to exit codes: util::InputError (and an unreadable OctoMap,
// geometry::OctomapFileError) becomes uavplan.InputError (a ValueError) whose str() is the one
// line the CLI prints and whose .file, .pointer (RFC 6901) and .message are its parts; an output
// that cannot be written (std::system_error) OSError; std::invalid_argument ValueError, other
// std::exceptions RuntimeError (pybind11's own translations).
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "coarse/macro_map.hpp"
#include "geometry/world.hpp"
#include "python/coarse_env.hpp"
#include "uavplan/uavplan.hpp"

namespace py = pybind11;

namespace uavplan::python {
namespace {

// The InputError type, alive as long as the interpreter (a leaked reference, never destroyed
// at exit after the interpreter is gone).
py::handle input_error_type;

py::tuple cell_tuple(const geometry::MacroCell& c) { return py::make_tuple(c.row, c.col); }

py::list cells(const std::vector<geometry::MacroCell>& v) {
  py::list out;
  for (const auto& c : v) out.append(cell_tuple(c));
  return out;
}

py::tuple vec3(const Eigen::Vector3d& p) { return py::make_tuple(p.x(), p.y(), p.z()); }

// The trajectory as an (N, 5) float64 array t_s, x_m, y_m, z_m, battery when NumPy can be
// imported, else as a list of such 5-tuples.
py::object trajectory(const plan::Plan& p) {
  const std::size_t n = p.trajectory.size();
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    py::list out;
    for (const auto& w : p.trajectory) {
      out.append(
          py::make_tuple(w.t_s, w.position_m.x(), w.position_m.y(), w.position_m.z(), w.battery));
    }
    return out;
  }
  py::array_t<double> a({static_cast<py::ssize_t>(n), py::ssize_t{5}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const plan::Waypoint& w = p.trajectory[i];
    const auto row = static_cast<py::ssize_t>(i);
    r(row, 0) = w.t_s;
    r(row, 1) = w.position_m.x();
    r(row, 2) = w.position_m.y();
    r(row, 3) = w.position_m.z();
    r(row, 4) = w.battery;
  }
  return a;
}

py::object simple_namespace(py::kwargs kw) {
  return py::module_::import("types").attr("SimpleNamespace")(**kw);
}

EnvObservation observation_of(py::handle h) {
  const auto s = py::reinterpret_borrow<py::sequence>(h);
  if (py::len(s) != 3) throw py::value_error("CoarseEnv: an observation is (row, col, battery)");
  return {s[0].cast<int>(), s[1].cast<int>(), s[2].cast<int>()};
}

py::tuple obs_tuple(const EnvObservation& o) { return py::make_tuple(o.row, o.col, o.battery); }

py::dict env_info(const CoarseEnv& env, const EnvStep* s) {
  py::dict info;
  const EnvObservation o = env.observation();
  info["reached_destination"] = s ? s->reached_destination : false;
  info["crashed"] = s ? s->crashed : false;
  info["invalid_action"] = s ? s->invalid_action : false;
  info["battery_depleted"] = s ? s->battery_depleted : false;
  info["battery"] = env.battery_fraction(o);
  info["steps"] = env.steps();
  return info;
}

plan::Plan plan_mission(const mission::Mission& m, std::optional<std::uint64_t> seed,
                        std::optional<std::string> coarse, std::optional<std::string> fine,
                        bool coarse_only, unsigned threads) {
  // The same option handling as `uavplan plan` (app/cmd_plan.cpp), so the plans are equal.
  planner::PlannerOptions po = planner::options_from_mission(m);
  if (seed) po.seed = *seed;
  if (coarse) {
    const auto c = mission::coarse_method_from_string(*coarse);
    if (!c) {
      throw mission::InputError("coarse", "",
                                "expected paper, energy or exact, got \"" + *coarse + "\"");
    }
    po.coarse_method = *c;
  }
  if (fine) {
    const auto f = mission::fine_method_from_string(*fine);
    if (!f) throw mission::InputError("fine", "", "expected q or exact, got \"" + *fine + "\"");
    po.fine_method = *f;
  }
  po.coarse_only = coarse_only;
  po.threads = threads;
  py::gil_scoped_release unlocked;  // minutes of C++ that touch no Python object
  return planner::plan_mission(m, po).plan;
}

}  // namespace
}  // namespace uavplan::python

PYBIND11_MODULE(_core, m) {
  using namespace uavplan;
  using python::CoarseEnv;
  m.doc() = "uavplan: the hierarchical planner for cellular-connected UAVs (C++ core)";
  m.attr("__version__") = UAVPLAN_VERSION;

  // 1. Errors.
  python::input_error_type =
      py::exception<mission::InputError>(m, "InputError", PyExc_ValueError).inc_ref();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mission::InputError& e) {
      py::object err = python::input_error_type(e.what());
      err.attr("file") = e.file();
      err.attr("pointer") = e.pointer();
      err.attr("message") = e.message();
      PyErr_SetObject(python::input_error_type.ptr(), err.ptr());
    } catch (const geometry::OctomapFileError& e) {
      // An OctoMap replaced since the mission was read: bad input too (exit 2 in the CLI).
      const std::string what = e.what();
      py::object err = python::input_error_type(what);
      err.attr("file") = what.substr(0, what.size() - std::min(what.size(), e.reason().size() + 2));
      err.attr("pointer") = "";
      err.attr("message") = e.reason();
      PyErr_SetObject(python::input_error_type.ptr(), err.ptr());
    } catch (const std::system_error& e) {
      // An output that cannot be written (write_plan, render): OSError with the errno.
      py::object err = py::handle(PyExc_OSError)(e.code().value(), e.what());
      PyErr_SetObject(PyExc_OSError, err.ptr());
    }
  });

  // 2. Missions.
  py::class_<mission::Mission>(m, "Mission", "A validated mission (SPEC \"Mission file\").")
      .def_readonly("name", &mission::Mission::name)
      .def_readonly("seed", &mission::Mission::seed)
      .def_property_readonly("rows", [](const mission::Mission& x) { return x.grid.rows; })
      .def_property_readonly("cols", [](const mission::Mission& x) { return x.grid.cols; })
      .def_property_readonly("cell_m", [](const mission::Mission& x) { return x.grid.cell_m; })
      .def_property_readonly("altitudes_m",
                             [](const mission::Mission& x) { return x.grid.altitudes_m; })
      .def_property_readonly("start",
                             [](const mission::Mission& x) { return python::cell_tuple(x.start); })
      .def_property_readonly(
          "destination",
          [](const mission::Mission& x) { return python::cell_tuple(x.destination); })
      .def_property_readonly(
          "power_stations",
          [](const mission::Mission& x) { return python::cells(x.power_stations); })
      .def_property_readonly(
          "no_fly_cells", [](const mission::Mission& x) { return python::cells(x.no_fly_cells); })
      .def_property_readonly(
          "base_stations",
          [](const mission::Mission& x) {
            std::vector<std::string> ids;
            for (const auto& b : x.base_stations) ids.push_back(b.id);
            return ids;
          },
          "The base stations' ids.")
      .def_property_readonly("speed_mps", [](const mission::Mission& x) { return x.uav.speed_mps; })
      .def_property_readonly("endurance_s",
                             [](const mission::Mission& x) { return x.uav.endurance_s; })
      .def_property_readonly("min_battery",
                             [](const mission::Mission& x) { return x.uav.min_battery; })
      .def_property_readonly("recharge_s",
                             [](const mission::Mission& x) { return x.uav.recharge_s; })
      .def_property_readonly("coarse_method",
                             [](const mission::Mission& x) { return to_string(x.coarse.method); })
      .def_property_readonly("fine_method",
                             [](const mission::Mission& x) { return to_string(x.fine.method); })
      .def_readonly("source", &mission::Mission::source)
      .def("__repr__", [](const mission::Mission& x) {
        return "<uavplan.Mission '" + x.name + "' " + std::to_string(x.grid.rows) + "x" +
               std::to_string(x.grid.cols) + ">";
      });
  m.def("read_mission", &mission::read_mission, py::arg("path"),
        "Reads and validates a mission file; raises InputError (file, JSON pointer, what was "
        "expected) like `uavplan validate`.");
  m.def("parse_mission", &mission::parse_mission, py::arg("text"), py::arg("source_name"),
        "Parses mission JSON text; source_name names it in errors and is the base of relative "
        "paths.");

  // 3. Plans.
  py::class_<plan::RouteStep>(m, "RouteStep", "One macro cell of coarse.route.")
      .def_property_readonly("cell",
                             [](const plan::RouteStep& s) { return python::cell_tuple(s.cell); })
      .def_readonly("battery", &plan::RouteStep::battery)
      .def_readonly("recharge", &plan::RouteStep::recharge)
      .def("__repr__", [](const plan::RouteStep& s) {
        return "RouteStep(cell=" + geometry::to_string(s.cell) +
               ", battery=" + std::to_string(s.battery) +
               ", recharge=" + (s.recharge ? "True" : "False") + ")";
      });
  py::class_<plan::Waypoint>(m, "Waypoint", "One trajectory waypoint (on arrival).")
      .def_readonly("t_s", &plan::Waypoint::t_s)
      .def_property_readonly("position_m",
                             [](const plan::Waypoint& w) { return python::vec3(w.position_m); })
      .def_readonly("battery", &plan::Waypoint::battery)
      .def_property_readonly("event", [](const plan::Waypoint& w) { return to_string(w.event); });
  py::class_<plan::PlanSummary>(m, "PlanSummary", "The plan file's summary.")
      .def_readonly("time_s", &plan::PlanSummary::time_s)
      .def_readonly("distance_m", &plan::PlanSummary::distance_m)
      .def_readonly("energy", &plan::PlanSummary::energy)
      .def_readonly("min_battery", &plan::PlanSummary::min_battery)
      .def_readonly("recharges", &plan::PlanSummary::recharges)
      .def_readonly("coarse_steps", &plan::PlanSummary::coarse_steps)
      .def("__repr__", [](const plan::PlanSummary& s) {
        return "PlanSummary(time_s=" + std::to_string(s.time_s) +
               ", coarse_steps=" + std::to_string(s.coarse_steps) +
               ", recharges=" + std::to_string(s.recharges) + ")";
      });
  py::class_<plan::Plan>(m, "Plan", "A plan; its fields mirror the plan file (SPEC).")
      .def_readonly("mission", &plan::Plan::mission)
      .def_readonly("feasible", &plan::Plan::feasible)
      .def_property_readonly("reason",
                             [](const plan::Plan& p) -> std::optional<std::string> {
                               if (p.feasible) return std::nullopt;
                               return p.reason;
                             })
      .def_property_readonly("coarse",
                             [](const plan::Plan& p) {
                               py::kwargs kw;
                               kw["method"] = to_string(p.coarse_method);
                               kw["route"] = p.route;
                               kw["policy"] = p.policy;
                               return python::simple_namespace(kw);
                             })
      .def_property_readonly("fine",
                             [](const plan::Plan& p) {
                               py::kwargs kw;
                               kw["method"] = to_string(p.fine_method);
                               return python::simple_namespace(kw);
                             })
      .def_property_readonly("trajectory", &python::trajectory,
                             "(N, 5) array of t_s, x_m, y_m, z_m, battery (a list of tuples "
                             "without NumPy); empty for coarse-only plans.")
      .def_property_readonly("events",
                             [](const plan::Plan& p) {
                               std::vector<std::string> e;
                               for (const auto& w : p.trajectory) e.push_back(to_string(w.event));
                               return e;
                             })
      .def_readonly("waypoints", &plan::Plan::trajectory)
      .def_readonly("summary", &plan::Plan::summary)
      .def_readonly("seed", &plan::Plan::seed)
      .def_readonly("coarse_only", &plan::Plan::coarse_only)
      .def(py::self == py::self)
      .def("__repr__", [](const plan::Plan& p) {
        return "<uavplan.Plan of '" + p.mission + "' " + (p.feasible ? "feasible" : "infeasible") +
               ", " + std::to_string(p.summary.coarse_steps) + " macro moves>";
      });
  m.def("plan", &python::plan_mission, py::arg("mission"), py::arg("seed") = py::none(),
        py::arg("coarse") = py::none(), py::arg("fine") = py::none(),
        py::arg("coarse_only") = false, py::arg("threads") = 0u,
        "Plans the mission like `uavplan plan` (seed, coarse, fine default to the mission's; "
        "threads 0 = all cores, results do not depend on it). Infeasible missions return a plan "
        "with feasible False and a reason.");
  m.def("plan_to_json", &plan::plan_to_json, py::arg("plan"),
        "The plan file's text, the same bytes `uavplan plan -o` writes.");
  m.def(
      "plan_from_json",
      [](const std::string& text, const std::string& source_name) {
        return plan::parse_plan(text, source_name);
      },
      py::arg("text"), py::arg("source_name") = "<plan>");
  m.def("read_plan", &plan::read_plan, py::arg("path"));
  m.def("write_plan", &plan::write_plan_atomic, py::arg("plan"), py::arg("path"),
        "Writes the plan file atomically (temp file, fsync, rename).");

  // 4. Verify and render.
  py::class_<plan::Violation>(m, "Violation", "One violation found by verify.")
      .def_property_readonly("kind", [](const plan::Violation& v) { return to_string(v.kind); })
      .def_readonly("message", &plan::Violation::message)
      .def_readonly("route_index", &plan::Violation::route_index)
      .def_readonly("waypoint_index", &plan::Violation::waypoint_index)
      .def_readonly("segment_index", &plan::Violation::segment_index)
      .def_property_readonly("position_m",
                             [](const plan::Violation& v) -> py::object {
                               if (!v.position_m) return py::none();
                               return python::vec3(*v.position_m);
                             })
      .def_property_readonly("cell",
                             [](const plan::Violation& v) -> py::object {
                               if (!v.cell) return py::none();
                               return python::cell_tuple(*v.cell);
                             })
      .def_readonly("t_s", &plan::Violation::t_s)
      .def_readonly("samples", &plan::Violation::samples)
      .def_readonly("uav", &plan::Violation::uav)
      .def("__repr__", [](const plan::Violation& v) {
        return std::string("Violation(") + to_string(v.kind) + ": " + v.message + ")";
      });
  py::class_<plan::VerifyReport>(m, "VerifyReport", "The verdict of verify.")
      .def_property_readonly("ok", &plan::VerifyReport::ok)
      .def_readonly("violations", &plan::VerifyReport::violations)
      .def_readonly("coarse_only", &plan::VerifyReport::coarse_only)
      .def_readonly("uavs", &plan::VerifyReport::uavs)
      .def_readonly("waypoints", &plan::VerifyReport::waypoints)
      .def_readonly("segments", &plan::VerifyReport::segments)
      .def_readonly("samples", &plan::VerifyReport::samples)
      .def("__bool__", &plan::VerifyReport::ok)
      .def("__str__", &plan::format_report);
  m.def(
      "verify",
      [](const mission::Mission& mi, const plan::Plan& p) {
        py::gil_scoped_release unlocked;
        return plan::verify_plan(mi, p);
      },
      py::arg("mission"), py::arg("plan"),
      "The independent check of `uavplan verify`; str(report) is its output.");
  m.def(
      "render",
      [](const mission::Mission& mi, const plan::Plan& p, const std::filesystem::path& dir,
         int width_px, int height_px) {
        py::gil_scoped_release unlocked;
        std::filesystem::create_directories(dir);
        render::RenderAllOptions ro;
        ro.view3d.width_px = width_px;
        ro.view3d.height_px = height_px;
        return render::render_all(mi, p, dir, ro);
      },
      py::arg("mission"), py::arg("plan"), py::arg("dir"), py::arg("width_px") = 1280,
      py::arg("height_px") = 960,
      "The images of `uavplan render` into dir (created); returns the files written.");

  // 5. The coarse environment (the package's CoarseEnv adds the spaces and reset()).
  py::class_<CoarseEnv>(m, "_CoarseEnv", py::dynamic_attr())
      .def(py::init([](const mission::Mission& mi, const std::string& mode,
                       std::int64_t max_episode_steps) {
             if (mode != "energy" && mode != "paper") {
               throw py::value_error("CoarseEnv: mode must be \"energy\" or \"paper\", got \"" +
                                     mode + "\"");
             }
             return std::make_unique<CoarseEnv>(
                 mi, mode == "energy" ? python::EnvMode::energy : python::EnvMode::paper,
                 max_episode_steps);
           }),
           py::arg("mission"), py::arg("mode") = "energy", py::arg("max_episode_steps") = 0)
      .def_property_readonly("mode",
                             [](const CoarseEnv& e) {
                               return e.mode() == python::EnvMode::energy ? "energy" : "paper";
                             })
      .def_property_readonly("num_actions", &CoarseEnv::num_actions)
      .def_property_readonly("rows", &CoarseEnv::rows)
      .def_property_readonly("cols", &CoarseEnv::cols)
      .def_property_readonly("battery_levels", &CoarseEnv::battery_levels)
      .def_property_readonly("quantum", &CoarseEnv::quantum)
      .def_property_readonly("empty_penalty_s", &CoarseEnv::empty_penalty_s)
      .def_property_readonly("max_episode_steps", &CoarseEnv::max_episode_steps)
      .def_property_readonly("start",
                             [](const CoarseEnv& e) {
                               return py::make_tuple(e.map().start().row, e.map().start().col);
                             })
      .def_property_readonly("destination",
                             [](const CoarseEnv& e) {
                               return py::make_tuple(e.map().destination().row,
                                                     e.map().destination().col);
                             })
      .def(
          "ascii_map", [](const CoarseEnv& e) { return coarse::to_ascii(e.map()); },
          "The environment's map, one string per row: S start, D destination, P power "
          "station, X no-fly (the mission's and the uncovered cells), . regular.")
      .def("_reset", [](CoarseEnv& e) { return python::obs_tuple(e.reset()); })
      .def("_info", [](const CoarseEnv& e) { return python::env_info(e, nullptr); })
      .def(
          "step",
          [](CoarseEnv& e, int action) {
            const python::EnvStep s = e.step(action);
            return py::make_tuple(python::obs_tuple(s.obs), s.reward, s.terminated, s.truncated,
                                  python::env_info(e, &s));
          },
          py::arg("action"),
          "Takes an action: (obs, reward, terminated, truncated, info), as Gymnasium's step.")
      .def(
          "optimal_action",
          [](const CoarseEnv& e, py::handle obs) {
            return e.optimal_action(python::observation_of(obs));
          },
          py::arg("obs"), "The exact solver's action from obs; None where there is none.")
      .def(
          "allowed",
          [](const CoarseEnv& e, py::handle obs, int a) {
            return e.allowed(python::observation_of(obs), a);
          },
          py::arg("obs"), py::arg("action"))
      .def(
          "action_mask",
          [](const CoarseEnv& e, py::handle obs) {
            const python::EnvObservation o = python::observation_of(obs);
            std::vector<bool> mask;
            for (int a = 0; a < e.num_actions(); ++a) mask.push_back(e.allowed(o, a));
            return mask;
          },
          py::arg("obs"), "One flag per action: True where the model allows it.")
      .def(
          "battery_fraction",
          [](const CoarseEnv& e, py::handle obs) {
            return e.battery_fraction(python::observation_of(obs));
          },
          py::arg("obs"));
}
