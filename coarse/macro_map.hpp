// coarse/macro_map — the coarse level's question: the 2D grid of macro cells (paper §III "Network
// model", Fig. 2) with cell kinds, the start and destination, and what every directed macro move
// costs in energy and time; plus the answer type every coarse method returns (Route) and the
// ASCII fixture format used by tests and docs.
//
// External documentation: paper §II–§IV, Algorithm 1; SPEC "Models the plan must honour"
// (battery as a fraction of a full battery in [0, 1]; --coarse-only accounting
// cell_m / (speed_mps · endurance_s) per macro move) and plan `coarse.route` / `coarse.policy`.
// Units: energy in full batteries, time in seconds. Leaf module: plain C++20, no other layer.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace uavplan::coarse {

/// Tolerance on battery comparisons (full batteries). Energies come from sums of floating point
/// values (0.1 is not exact in binary), so "battery ≥ min_battery" is tested as
/// battery ≥ min_battery − kBatteryTol. 1e-9 of a battery is ~0.6 µs of flight.
inline constexpr double kBatteryTol = 1e-9;

/// A macro cell: 0-based row and column (SPEC "Conventions"; the planner converts from
/// geometry::MacroCell, which coarse cannot include because it is a leaf).
struct Cell {
  int row{0};
  int col{0};
  friend bool operator==(const Cell&, const Cell&) = default;
  friend auto operator<=>(const Cell&, const Cell&) = default;
};

/// "[r, c]" — for messages that reproduce the case.
std::string to_string(Cell c);

/// A mid-flight state to plan from (re-planning, planner/replan.hpp) instead of the map's start
/// with a full battery (paper eq. 5): the cell the UAV is in and its battery on leaving it.
struct StartState {
  Cell cell;
  double battery{1.0};  ///< full batteries, in [0, 1]
};

/// The paper's four moves; the numeric values are the action indices of every coarse model and
/// match the order of geometry::Move (U = row−1, D = row+1, L = col−1, R = col+1).
enum class Move : std::uint8_t { U = 0, D = 1, L = 2, R = 3 };
inline constexpr int kNumMoves = 4;
inline constexpr std::array<Move, kNumMoves> kAllMoves{Move::U, Move::D, Move::L, Move::R};

/// 'U', 'D', 'L', 'R'.
char to_letter(Move m);
/// The cell one move away (may be outside the grid; check with MacroMap::contains).
Cell neighbour(Cell c, Move m);

/// What a macro cell is (paper Fig. 2 colours). The start is a power station.
enum class CellKind : std::uint8_t { regular, power_station, no_fly, destination };
/// "regular", "power_station", "no_fly", "destination".
const char* to_string(CellKind k);

/// Uniform per-move costs from the UAV's numbers (SPEC --coarse-only accounting):
/// energy = cell_m / (speed_mps · endurance_s), time = cell_m / speed_mps.
/// Paper §II: 800 m cells, 800 m/min, 10 min → 0.1 battery and 60 s per move.
struct UniformCosts {
  double cell_m{800.0};
  double speed_mps{800.0 / 60.0};
  double endurance_s{600.0};
  double energy() const { return cell_m / (speed_mps * endurance_s); }  ///< full batteries
  double time_s() const { return cell_m / speed_mps; }
};

/// The coarse map: rows × cols cells, kinds, start (a power station: the UAV leaves it full, paper
/// eq. 5), destination, and per directed move an "open" flag, an energy and a time.
///
/// Every move starts open with the uniform cost given at construction. The planner closes moves
/// the fine level cannot cross (set_open) and overwrites energies with refined values
/// (set_energy). Moves that leave the grid do not exist (open() is false for them).
/// No-fly cells are a kind, not a closed move: the paper learner may enter them with a penalty
/// (Algorithm 1), the energy learner and the exact solver never do (paper constraint).
class MacroMap {
 public:
  /// rows × cols regular cells, start (0, 0), destination (rows−1, cols−1), every in-grid move
  /// open with costs.energy() and costs.time_s(). Throws std::invalid_argument for rows or
  /// cols < 1, rows·cols < 2, or non-positive / non-finite costs.
  MacroMap(int rows, int cols, const UniformCosts& costs = {});

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int num_cells() const { return rows_ * cols_; }
  bool contains(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }
  /// Row-major index r·cols + c (no check).
  int index(Cell c) const { return c.row * cols_ + c.col; }
  /// Inverse of index (no check).
  Cell cell(int index) const { return {index / cols_, index % cols_}; }

  CellKind kind(Cell c) const;
  /// Sets a kind. Throws std::invalid_argument outside the grid, when turning the start into
  /// anything but a power station, or when setting `destination` (use set_destination).
  void set_kind(Cell c, CellKind k);
  bool is_power_station(Cell c) const { return kind(c) == CellKind::power_station; }
  bool is_no_fly(Cell c) const { return kind(c) == CellKind::no_fly; }

  Cell start() const { return start_; }
  /// Moves the start there and makes it a power station. Throws std::invalid_argument outside
  /// the grid or on the destination.
  void set_start(Cell c);
  Cell destination() const { return destination_; }
  /// Moves the destination there (the old destination becomes regular). Throws
  /// std::invalid_argument outside the grid or on the start.
  void set_destination(Cell c);
  /// Sets both at once (start becomes a power station, the old ones become regular). Throws
  /// std::invalid_argument outside the grid or when they are equal.
  void set_endpoints(Cell start, Cell destination);

  /// True when the move stays in the grid and has not been closed.
  bool open(Cell from, Move m) const;
  /// Throws std::invalid_argument when the move leaves the grid.
  void set_open(Cell from, Move m, bool open);
  /// Energy of the directed move in full batteries (meaningful for in-grid moves).
  double energy(Cell from, Move m) const { return energy_[slot(from, m)]; }
  /// Throws std::invalid_argument for a move leaving the grid or energy not in (0, ∞).
  void set_energy(Cell from, Move m, double energy);
  /// Time of the directed move in seconds.
  double time_s(Cell from, Move m) const { return time_s_[slot(from, m)]; }
  /// Throws std::invalid_argument for a move leaving the grid or time not in (0, ∞).
  void set_time_s(Cell from, Move m, double time_s);
  /// Sets every in-grid move's energy and time (does not reopen closed moves).
  void set_uniform_costs(const UniformCosts& costs);
  /// True when every open move has the same energy and the same time (within 1e-12 relative).
  bool uniform_costs() const;

  /// Time a recharge at a power station takes (SPEC uav.recharge_s; paper: 0). Setter throws
  /// std::invalid_argument for negative / non-finite.
  double recharge_s() const { return recharge_s_; }
  void set_recharge_s(double s);
  /// Battery that must remain everywhere (paper eq. 4, e ≥ e_min). Setter throws for values
  /// outside [0, 1).
  double min_battery() const { return min_battery_; }
  void set_min_battery(double b);

  /// Number of cells of a kind.
  int count(CellKind k) const;

 private:
  std::size_t slot(Cell c, Move m) const {
    return static_cast<std::size_t>(index(c)) * kNumMoves + static_cast<std::size_t>(m);
  }
  void check_move(Cell from, Move m, const char* what) const;

  int rows_{0}, cols_{0};
  std::vector<CellKind> kind_;
  std::vector<std::uint8_t> open_;
  std::vector<double> energy_, time_s_;
  Cell start_{0, 0}, destination_{0, 0};
  double recharge_s_{0.0};
  double min_battery_{0.0};
};

/// Reads an ASCII map, one line per row (row 0 first), one character per cell:
/// `S` start (a power station), `D` destination, `P` power station, `X` no-fly, `.` regular.
/// Blank lines and leading/trailing whitespace of lines are ignored; lines starting with '#' are
/// comments. Throws std::invalid_argument (message names line and column) for unequal row
/// lengths, unknown characters, or not exactly one S and one D.
MacroMap parse_ascii_map(std::string_view text, const UniformCosts& costs = {});
/// The map in the same format (one string per row).
std::vector<std::string> to_ascii(const MacroMap& map);

/// One macro cell of a route (SPEC plan `coarse.route`): battery on arrival, before any
/// recharge there; `recharge` where the UAV recharges (to 1, taking recharge_s).
struct RouteStep {
  Cell cell;
  double battery{1.0};
  bool recharge{false};
  friend bool operator==(const RouteStep&, const RouteStep&) = default;
};

/// What a coarse method answers. `steps` is in flying order, start first; for an infeasible
/// answer it holds what was flown/learned (possibly empty) and `reason` says what blocks.
///
/// Recharge convention: the start has recharge = false (the UAV leaves it full, eq. 5). With
/// recharge_s = 0 a recharge is free, so every power station on the route where the battery is
/// below 1 has recharge = true (the paper's accounting, "full at a PS"). With recharge_s > 0 the
/// method chooses (exact and energy) — the paper learner recharges at every PS it passes.
struct Route {
  bool feasible{false};          ///< reaches the destination, battery ≥ min everywhere, no no-fly
  std::string reason;            ///< empty when feasible; a sentence otherwise
  std::vector<RouteStep> steps;  ///< start … destination
  double time_s{0.0};            ///< flight + recharge time
  double min_battery{1.0};       ///< lowest battery on arrival anywhere on the route
  int recharges{0};              ///< steps with recharge = true
  int no_fly_crossed{0};         ///< steps on no-fly cells (paper learner only; else 0)
  bool reached_destination{false};  ///< last step is the destination
  bool loop{false};                 ///< greedy rollout revisited a state (learned routes only)
  bool battery_depleted{false};     ///< battery fell below min_battery somewhere

  int moves() const { return steps.empty() ? 0 : static_cast<int>(steps.size()) - 1; }
};

/// Re-simulates a cell sequence on the map with the real-valued energies: battery on arrival,
/// recharge at power stations per the convention above (`recharge_at` overrides it when non-empty:
/// one flag per cell), time, min battery, no-fly count, feasibility and reason. Consecutive cells
/// must be neighbours; a closed move or a move outside the grid makes the route infeasible
/// (reason says which). This is the single accounting used by every method.
Route simulate_route(const MacroMap& map, const std::vector<Cell>& cells,
                     const std::vector<bool>& recharge_at = {});

/// The same accounting from a mid-flight state (re-planning, planner/replan.hpp): the first cell
/// is left with `battery0` (recorded as its step's battery; at a power station a recharge per the
/// convention above refills it), and with from_map_start = false the route may begin anywhere.
/// simulate_route(map, cells, r) == simulate_route_from(map, cells, 1.0, r, true). Throws
/// std::invalid_argument for battery0 ∉ [0, 1] (and what simulate_route throws).
Route simulate_route_from(const MacroMap& map, const std::vector<Cell>& cells, double battery0,
                          const std::vector<bool>& recharge_at = {}, bool from_map_start = false);

}  // namespace uavplan::coarse
