// `uavplan export`: the export layer (export/export.hpp) on a mission and its plan, after the
// independent check of `verify`, so that no file reaches an autopilot from a plan that breaks
// the mission's models.
#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/export_command.hpp"
#include "export/export.hpp"
#include "mission/mission_io.hpp"
#include "plan/plan_io.hpp"
#include "plan/verify.hpp"

namespace uavplan::app {

int cmd_export(const ExportCliOptions& o, std::ostream& /*out*/, std::ostream& err) {
  if (o.format != "qgc" && o.format != "geojson" && o.format != "octomap") {
    throw mission::InputError("--format", "",
                              "expected qgc, geojson or octomap, got \"" + o.format + "\"");
  }
  const mission::Mission m = mission::read_mission(o.mission);
  const plan::Plan p = plan::read_plan(o.plan);
  if (p.mission != m.name) {
    throw mission::InputError(
        o.plan.string(), "/mission",
        "expected a plan of mission \"" + m.name + "\", got \"" + p.mission + "\"");
  }
  exporter::ExportOptions eo;
  eo.origin = m.origin;
  // QGroundControl legs take off and land (PX4 disarms on landing): the export layer refuses a
  // mission that does not recharge on the ground, naming /uav/land_to_recharge.
  eo.land_to_recharge = m.uav.land_to_recharge;
  eo.plan_file = o.plan;

  // Build everything in memory first: a refusal leaves DIR untouched.
  exporter::QgcExport legs;
  std::string geojson;
  exporter::OctomapExport octomap;
  if (o.format == "qgc") {
    legs = exporter::export_qgc(m, p, eo);
  } else if (o.format == "geojson") {
    geojson = exporter::export_geojson(m, p, eo);
  } else {
    octomap = exporter::export_octomap(m, p, eo);
  }
  const plan::VerifyReport rep = plan::verify_plan(m, p, {});
  if (!rep.ok()) {
    err << plan::format_report(rep);
    err << "uavplan: export refused: " << o.plan.string()
        << " fails verify against its mission; nothing written\n";
    return kExitInfeasible;
  }

  std::filesystem::create_directories(o.output_dir);
  if (o.format == "qgc") {
    exporter::write_qgc(legs, o.output_dir);
    for (const auto& n : legs.notes) err << "uavplan: note: " << n << '\n';
    for (const auto& leg : legs.legs)
      err << "uavplan: wrote " << (o.output_dir / leg.file_name).string() << '\n';
  } else if (o.format == "geojson") {
    exporter::write_geojson(geojson, o.output_dir);
    err << "uavplan: wrote " << (o.output_dir / "plan.geojson").string() << '\n';
  } else {
    exporter::write_octomap(octomap, o.output_dir);
    char res[64];
    std::snprintf(res, sizeof res, "%g m", octomap.resolution_m);
    char moved[64];
    std::snprintf(moved, sizeof moved, "%g m", octomap.max_boundary_error_m);
    err << "uavplan: wrote " << (o.output_dir / "route.bt").string() << ": " << octomap.cells.size()
        << " route cells, " << octomap.occupied_voxels << " no-fly voxels occupied, "
        << octomap.free_voxels << " free voxels free, " << octomap.leaves
        << " leaves after pruning; resolution " << res
        << (octomap.exact ? " (every voxel box exact)"
                          : std::string(" (approximate: boundaries moved by up to ") + moved + ")")
        << '\n';
  }
  return kExitOk;
}

}  // namespace uavplan::app
