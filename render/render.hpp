// render — pictures of a mission and its plan, written as PNG files without a display:
// an offscreen 3D image of the mission (OSMesa, legacy GL behind a small scene API so that the GL
// code can move to EGL surfaceless when Mesa drops OSMesa) and the paper's 2D figures (cairo):
// the policy map (paper Fig. 2), convergence of Q-learning (Fig. 3), success probability against
// the number of extra power stations (Fig. 4), the battery along the trajectory and a coverage
// heat map (best SNR of paper eq. 2 at one altitude, eq. 1 discs).
//
// External documentation: docs/render.md (what each image shows, options, how to regenerate).
// Units: metres in the world frame (x east, y north, z up), seconds, dB; pixels with the origin
// at the top-left corner of the image, x to the right, y down. Battery as a fraction in [0, 1].
//
// Every function writes its PNG atomically (temporary file + rename) and throws
// std::invalid_argument for bad options or inputs, std::runtime_error when OSMesa or cairo fail.
// The same inputs give the same bytes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mission/mission.hpp"
#include "plan/plan.hpp"

namespace uavplan::render {

/// An 8-bit sRGB colour.
struct Rgb8 {
  std::uint8_t r{0}, g{0}, b{0};
  friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

/// A colour with alpha, components in [0, 1] (cairo's: the 2D figures and the overlay).
struct Color {
  double r{0}, g{0}, b{0}, a{1};
  static Color of(Rgb8 c, double alpha = 1.0) {
    return {c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha};
  }
  Color with_alpha(double alpha) const { return {r, g, b, alpha}; }
};

/// Colours of the 3D image and of the 2D figures (which use the first block where the same thing
/// appears, and the second for what only they draw; their data series take matplotlib's tab10).
struct Palette {
  Rgb8 background{246, 247, 249};
  Rgb8 regular{226, 222, 208};      ///< ordinary macro cell (ground tint)
  Rgb8 power_station{76, 175, 80};  ///< paper Fig. 2: green
  Rgb8 no_fly{217, 72, 65};         ///< paper Fig. 2: red
  Rgb8 start{66, 135, 245};         ///< the start is a power station too; shown apart
  Rgb8 destination{255, 179, 0};
  Rgb8 grid_line{150, 146, 134};
  Rgb8 obstacle{96, 112, 128};
  Rgb8 mast{70, 70, 78};
  Rgb8 aerial{156, 39, 176};
  Rgb8 coverage{30, 136, 229};  ///< translucent coverage discs

  // 2D figures.
  Color paper{1, 1, 1, 1};                  ///< background, cell borders, light letters and fills
  Color text{0.1, 0.1, 0.1, 1};             ///< labels, dark letters, dark outlines
  Color ink{0.05, 0.05, 0.05, 1};           ///< the start's frame, outlines of markers and glyphs
  Color legend_edge{0.3, 0.3, 0.3, 1};      ///< outline of legend patches
  Rgb8 policy_cell{52, 101, 164};           ///< policy map: a regular cell (paper Fig. 2: blue)
  Rgb8 impassable{150, 120, 120};           ///< policy map: 'X' that is not a mission no-fly cell
  Color route{1.0, 0.93, 0.25, 1};          ///< policy map: outline of the route's cells
  Color route_line{0.1, 0.1, 0.1, 0.55};    ///< policy map: the route through the cell centres
  Color recharge_edge{0.05, 0.35, 0.1, 1};  ///< policy map: rim of a recharge stop's dot
  Color recharge{0.18, 0.65, 0.25, 1};      ///< battery figure: a recharge stop
  Color reachable{0.35, 0.35, 0.35, 1};     ///< sweep: fraction of free cells that reach D
  Color all_reachable{0.6, 0.6, 0.6, 1};    ///< sweep: trials where every free cell reaches D
  Color contour{1, 1, 1, 0.95};             ///< coverage map: the min_snr_db contour
  Color contour_key{0.6, 0.6, 0.6, 1};      ///< its legend line (white would not show there)
  Rgb8 uncovered{200, 200, 200};            ///< coverage map: uncovered ground is dimmed toward it
  Color uncovered_key{0.8, 0.8, 0.8, 1};    ///< its legend patch
  Color uncovered_key_edge{0.4, 0.4, 0.4, 1};
  Color macro_grid{1, 1, 1, 0.18};    ///< coverage map: macro-cell lines over the heat map
  Color threshold{0.8, 0.1, 0.1, 1};  ///< coverage map: min_snr_db on the colour bar
};

/// Which camera the 3D image uses.
enum class View {
  overview,  ///< perspective from the south-west, above the area
  top,       ///< orthographic, straight down, north up
};

/// Options of the 3D mission image.
struct RenderOptions {
  int width_px{1280};
  int height_px{960};
  View view{View::overview};
  /// Heights are multiplied by this in the picture (and in Camera::project): the area is
  /// kilometres wide, flight altitudes are ~100 m.
  double vertical_exaggeration{15.0};
  /// Altitude of the coverage discs (eq. 1); default: the middle of grid.altitudes_m.
  std::optional<double> coverage_altitude_m;
  bool show_coverage{true};
  /// Each pixel averages supersample² GL samples (anti-aliasing; OSMesa has no MSAA). 1..4.
  int supersample{2};
  double trajectory_width_px{5.0};
  std::string title;   ///< default: "<mission name> — overview" / "— top view"
  bool overlay{true};  ///< title, legend and colour bar (cairo, on top of the GL frame)
  /// Draw the occupied voxels of mission.octomap_path (if any). At most max_octomap_voxels leaves
  /// are drawn (the first ones in OctoMap's deterministic leaf order).
  bool show_octomap{true};
  std::size_t max_octomap_voxels{200000};
  Palette palette;
};

/// The camera of a 3D image: heights scaled by the vertical exaggeration, then the view and
/// projection matrices (OpenGL conventions, column vectors), then the viewport.
struct Camera {
  Eigen::Matrix4d view{Eigen::Matrix4d::Identity()};
  Eigen::Matrix4d projection{Eigen::Matrix4d::Identity()};
  int width_px{0};
  int height_px{0};
  double vertical_exaggeration{1.0};
  /// The scaling diag(1, 1, exaggeration, 1) that maps the world into the drawn model space.
  Eigen::Matrix4d model() const;
  /// projection · view · model.
  Eigen::Matrix4d world_to_clip() const;
  /// Where a world point lands in the image: pixel coordinates (x right, y down; pixel (i, j)
  /// covers [i, i+1) × [j, j+1)), and the depth in [-1, 1]; std::nullopt behind the camera.
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& p_W) const;
};

/// The camera render_mission_3d uses for these options (for tests and overlays).
Camera mission_camera(const mission::Mission& mission, const RenderOptions& options);

/// The trajectory colour map: battery 0 → dark purple, 1 → yellow (matplotlib "plasma").
Rgb8 battery_color(double battery);
/// The heat-map colour map (matplotlib "viridis"), t in [0, 1] (clamped).
Rgb8 viridis(double t);

/// 3D image of the mission: ground with macro-grid lines, cells tinted by kind, obstacles,
/// no-fly zones (translucent cylinders), base stations (masts / markers) with their eq. 1
/// coverage discs at one altitude, and — when plan has a trajectory — the trajectory coloured by
/// battery with recharge stops, take-off and landing marked. plan may be null.
void render_mission_3d(const mission::Mission& mission, const plan::Plan* plan,
                       const RenderOptions& options, const std::filesystem::path& png);

/// Options of the 2D figures.
struct FigureOptions {
  int width_px{1000};
  int height_px{750};
  std::string title;  ///< empty: each figure's default title
  Palette palette;
};

/// The policy map of paper Fig. 2: one square per macro cell (power stations green, no-fly red,
/// regular blue, destination gold, the start outlined), the policy letter (SPEC coarse.policy:
/// U D L R, X no-fly, * destination) in every cell, the route cells outlined and joined, recharge
/// stops marked. Row 0 is at the top as in the paper (so that U points up). policy may be empty
/// (cells without letters); when not, it must have grid.rows strings of grid.cols letters.
void render_policy_map(const mission::Mission& mission, std::span<const std::string> policy,
                       std::span<const plan::RouteStep> route, const FigureOptions& options,
                       const std::filesystem::path& png);

/// A pixel rectangle (x, y of the top-left corner; width, height).
struct PixelBox {
  double x{0}, y{0}, w{0}, h{0};
};

/// Where render_policy_map draws a macro cell with these options (for tests and annotations).
PixelBox policy_map_cell_px(const mission::Mission& mission, const FigureOptions& options,
                            const geometry::MacroCell& cell);

/// Paper Fig. 3: the largest |ΔQ| of each episode (deltas[i] for episode i+1), log-scale y.
/// More episodes than pixels are drawn as a per-column min–max band with the column median.
/// Non-positive deltas are drawn at the bottom of the axis. convergence_episode (1-based) is
/// marked with a vertical line when given.
void render_convergence(std::span<const double> deltas,
                        std::optional<std::int64_t> convergence_episode,
                        const FigureOptions& options, const std::filesystem::path& png);

/// One point of the paper's Fig. 4 sweep: success probabilities (fractions of trials) with their
/// confidence intervals. NaN in a field leaves that point out of its series.
struct SweepPoint {
  int extra_ps{0};  ///< extra random power stations
  double exact{0}, exact_lo{0}, exact_hi{0};
  double energy{0}, energy_lo{0}, energy_hi{0};
  double paper{0}, paper_lo{0}, paper_hi{0};
  double reachable_fraction{0};  ///< trials whose destination is reachable at all
  double all_reachable{0};       ///< trials in which every non-no-fly cell is reachable
};

/// Paper Fig. 4: success probability against the number of extra power stations for the exact,
/// energy and paper methods (lines with CI bands and bars), plus the reachable fractions.
void render_sweep(std::span<const SweepPoint> points, const FigureOptions& options,
                  const std::filesystem::path& png);

/// Battery along the trajectory against time, recharges as vertical jumps (after recharge_s),
/// the min_battery line, take-off and landing marked. With an empty trajectory the coarse route
/// is drawn instead, against the macro step.
void render_battery(const mission::Mission& mission, const plan::Plan& plan,
                    const FigureOptions& options, const std::filesystem::path& png);

/// Coverage heat map: best SNR (dB) over all base stations at altitude_m on a raster of the area,
/// a colour bar in dB, the min_snr_db contour, uncovered ground dimmed, no-fly cells and zones,
/// power stations and base stations marked. Throws std::invalid_argument without base stations.
void render_coverage_map(const mission::Mission& mission, double altitude_m,
                         const FigureOptions& options, const std::filesystem::path& png);

/// Where render_coverage_map draws the world point (x, y) with these options.
Eigen::Vector2d coverage_map_px(const mission::Mission& mission, const FigureOptions& options,
                                const Eigen::Vector2d& p_W);

/// The leg map: the plan's battery legs (split at its recharge waypoints, as `export --format qgc`
/// splits them) drawn over the area north up, one colour per leg with its number halfway along,
/// the recharge pads, the take-off and the destination, no-fly cells and zones, and per leg its
/// horizontal length, duration and battery at its end. Throws std::invalid_argument for a plan
/// without trajectory.
void render_leg_map(const mission::Mission& mission, const plan::Plan& plan,
                    const FigureOptions& options, const std::filesystem::path& png);

/// Where render_leg_map draws the world point (x, y) with these options.
Eigen::Vector2d leg_map_px(const mission::Mission& mission, const FigureOptions& options,
                           const Eigen::Vector2d& p_W);

/// The colour of leg `leg_index` (0-based) in the leg map: matplotlib's tab10 cycle.
Color leg_color(int leg_index);

/// One bar of the pad timeline: a UAV holding a pad over [from_s, to_s] (to_s = +inf: it landed
/// there for good; drawn to the right edge, ending in an arrow), with the parts spent waiting
/// hatched.
struct PadBar {
  int row{0};  ///< index into PadTimeline::rows (row 0 is drawn on top)
  int uav{0};  ///< index into PadTimeline::uavs: its colour (tab10 cycle) and label
  double from_s{0.0};
  double to_s{0.0};
  std::vector<std::pair<double, double>> waits;  ///< hatched sub-intervals (s)
};

/// The input of render_pad_timeline: one row per pad (e.g. "[2, 2] pad 1"), or any other lane
/// the caller wants to show (UAVs hovering while they wait), and the bars.
struct PadTimeline {
  std::vector<std::string> rows;
  std::vector<std::string> uavs;
  std::vector<PadBar> bars;
};

/// The pad timeline of a fleet plan: a Gantt chart of pads × time (min), one bar per hold in
/// its UAV's colour, waits hatched, a legend of the UAVs. Throws std::invalid_argument without
/// rows, for a bar outside the rows or UAVs, or for times that are not finite (to_s may be
/// +inf) or that end before they start.
void render_pad_timeline(const PadTimeline& timeline, const FigureOptions& options,
                         const std::filesystem::path& png);

/// One UAV's battery against time: the polyline (t_s, battery) through arrivals and departures
/// (a recharge is a vertical jump, a hover wait a slope, a wait on the ground a flat line), and
/// the recharge stops (t_s, arrival battery).
struct BatterySeries {
  std::string label;
  std::vector<std::pair<double, double>> points;
  std::vector<std::pair<double, double>> recharges;
};

/// The battery of every UAV of a fleet in one figure: one line each (tab10 cycle, in order),
/// recharge stops marked, the min_battery line. Throws std::invalid_argument without series or
/// with times that are not finite.
void render_fleet_battery(std::span<const BatterySeries> series, double min_battery,
                          const FigureOptions& options, const std::filesystem::path& png);

/// One UAV of a fleet for the 3D image: its id, start and destination cells (drawn like the
/// single plan's start and destination) and its trajectory.
struct FleetTrack {
  std::string id;
  geometry::MacroCell start;
  geometry::MacroCell destination;
  std::vector<plan::Waypoint> trajectory;
};

/// The 3D image of a fleet: the mission as render_mission_3d draws it, with every UAV's
/// trajectory in its own colour (tab10 cycle, in order), events marked and a legend of the UAVs.
void render_fleet_3d(const mission::Mission& mission, std::span<const FleetTrack> tracks,
                     const RenderOptions& options, const std::filesystem::path& png);

/// What render_all writes.
struct RenderAllOptions {
  RenderOptions view3d;  ///< view is overridden for the two 3D images
  FigureOptions figures;
  std::optional<double> coverage_altitude_m;  ///< default: middle of grid.altitudes_m
  std::span<const double> deltas;             ///< convergence.png only when not empty
  std::optional<std::int64_t> convergence_episode;
};

/// The standard set for a plan into dir (created if needed): 3d_overview.png, 3d_top.png,
/// policy.png, battery.png, coverage.png (only with base stations), convergence.png (only with
/// deltas), legs.png (only with a trajectory). Returns the files written, in that order. A fleet
/// plan gets render_fleet_all's set.
std::vector<std::filesystem::path> render_all(const mission::Mission& mission,
                                              const plan::Plan& plan,
                                              const std::filesystem::path& dir,
                                              const RenderAllOptions& options = {});

/// The pad timeline of a fleet plan: a row per pad in its `pads` (by cell, pad; labelled with
/// the plan's 0-based pad number), a bar per hold with the waits on the pad hatched (wait_s of
/// the take-off or recharge that starts the hold), then a row per UAV that hovers at `wait`
/// waypoints. Throws std::invalid_argument for a hold of a UAV that is not in the fleet.
PadTimeline pad_timeline_of(const mission::Mission& mission, const plan::Plan& plan);

/// The battery of every UAV of a fleet plan against time: arrivals, departures after recharges
/// (full) and waits (a hover's energy, mission::hover_energy; free on a pad).
std::vector<BatterySeries> battery_series_of(const mission::Mission& mission,
                                             const plan::Plan& plan);

/// The UAVs of a fleet plan for render_fleet_3d (a coarse-only plan's routes centre to centre at
/// the middle altitude, as for one UAV).
std::vector<FleetTrack> fleet_tracks_of(const mission::Mission& mission, const plan::Plan& plan);

/// The standard set for a fleet plan into dir: 3d_overview.png, 3d_top.png (every UAV in its
/// colour), pads.png (the pad timeline) and battery.png (every UAV) when the plan has
/// trajectories, coverage.png with base stations. Returns the files written, in that order.
std::vector<std::filesystem::path> render_fleet_all(const mission::Mission& mission,
                                                    const plan::Plan& plan,
                                                    const std::filesystem::path& dir,
                                                    const RenderAllOptions& options = {});

}  // namespace uavplan::render
