// coarse/macro_map — cell kinds, per-move costs, ASCII fixtures and the one route accounting.
#include "coarse/macro_map.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace uavplan::coarse {

std::string to_string(Cell c) {
  std::string s("[");
  s.append(std::to_string(c.row));
  s.append(", ");
  s.append(std::to_string(c.col));
  s.push_back(']');
  return s;
}

char to_letter(Move m) {
  switch (m) {
    case Move::U:
      return 'U';
    case Move::D:
      return 'D';
    case Move::L:
      return 'L';
    case Move::R:
      return 'R';
  }
  return '?';
}

Cell neighbour(Cell c, Move m) {
  switch (m) {
    case Move::U:
      return {c.row - 1, c.col};
    case Move::D:
      return {c.row + 1, c.col};
    case Move::L:
      return {c.row, c.col - 1};
    case Move::R:
      return {c.row, c.col + 1};
  }
  return c;
}

const char* to_string(CellKind k) {
  switch (k) {
    case CellKind::regular:
      return "regular";
    case CellKind::power_station:
      return "power_station";
    case CellKind::no_fly:
      return "no_fly";
    case CellKind::destination:
      return "destination";
  }
  return "?";
}

namespace {
void check_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("coarse::MacroMap: ") + what +
                                " must be finite and > 0, got " + std::to_string(v));
  }
}
}  // namespace

MacroMap::MacroMap(int rows, int cols, const UniformCosts& costs) : rows_(rows), cols_(cols) {
  if (rows < 1 || cols < 1 || static_cast<long long>(rows) * cols < 2 ||
      static_cast<long long>(rows) * cols > (1LL << 28)) {
    throw std::invalid_argument(
        "coarse::MacroMap: need rows, cols ≥ 1, 2 ≤ rows·cols ≤ 2^28, got " + std::to_string(rows) +
        " × " + std::to_string(cols));
  }
  const auto n = static_cast<std::size_t>(num_cells());
  kind_.assign(n, CellKind::regular);
  open_.assign(n * kNumMoves, 0);
  energy_.assign(n * kNumMoves, 0.0);
  time_s_.assign(n * kNumMoves, 0.0);
  for (int i = 0; i < num_cells(); ++i) {
    for (Move m : kAllMoves) {
      open_[slot(cell(i), m)] = contains(neighbour(cell(i), m)) ? 1 : 0;
    }
  }
  set_uniform_costs(costs);
  start_ = {0, 0};
  destination_ = {rows - 1, cols - 1};
  kind_[static_cast<std::size_t>(index(start_))] = CellKind::power_station;
  kind_[static_cast<std::size_t>(index(destination_))] = CellKind::destination;
}

CellKind MacroMap::kind(Cell c) const { return kind_[static_cast<std::size_t>(index(c))]; }

void MacroMap::set_kind(Cell c, CellKind k) {
  if (!contains(c))
    throw std::invalid_argument("coarse::MacroMap::set_kind: cell " + to_string(c) +
                                " outside the grid");
  if (k == CellKind::destination)
    throw std::invalid_argument("coarse::MacroMap::set_kind: use set_destination");
  if (c == start_ && k != CellKind::power_station) {
    throw std::invalid_argument("coarse::MacroMap::set_kind: the start " + to_string(c) +
                                " must stay a power station");
  }
  if (c == destination_) {
    throw std::invalid_argument("coarse::MacroMap::set_kind: " + to_string(c) +
                                " is the destination; move it first");
  }
  kind_[static_cast<std::size_t>(index(c))] = k;
}

void MacroMap::set_start(Cell c) {
  if (!contains(c))
    throw std::invalid_argument("coarse::MacroMap::set_start: cell " + to_string(c) +
                                " outside the grid");
  if (c == destination_)
    throw std::invalid_argument("coarse::MacroMap::set_start: start " + to_string(c) +
                                " equals the destination");
  start_ = c;
  kind_[static_cast<std::size_t>(index(c))] = CellKind::power_station;
}

void MacroMap::set_destination(Cell c) {
  if (!contains(c))
    throw std::invalid_argument("coarse::MacroMap::set_destination: cell " + to_string(c) +
                                " outside the grid");
  if (c == start_)
    throw std::invalid_argument("coarse::MacroMap::set_destination: destination " + to_string(c) +
                                " equals the start");
  kind_[static_cast<std::size_t>(index(destination_))] = CellKind::regular;
  destination_ = c;
  kind_[static_cast<std::size_t>(index(c))] = CellKind::destination;
}

void MacroMap::set_endpoints(Cell start, Cell destination) {
  if (!contains(start) || !contains(destination)) {
    throw std::invalid_argument("coarse::MacroMap::set_endpoints: " + to_string(start) + " or " +
                                to_string(destination) + " outside the grid");
  }
  if (start == destination) {
    throw std::invalid_argument("coarse::MacroMap::set_endpoints: start equals destination " +
                                to_string(start));
  }
  kind_[static_cast<std::size_t>(index(start_))] = CellKind::regular;
  kind_[static_cast<std::size_t>(index(destination_))] = CellKind::regular;
  start_ = start;
  destination_ = destination;
  kind_[static_cast<std::size_t>(index(start_))] = CellKind::power_station;
  kind_[static_cast<std::size_t>(index(destination_))] = CellKind::destination;
}

void MacroMap::check_move(Cell from, Move m, const char* what) const {
  if (!contains(from) || !contains(neighbour(from, m))) {
    throw std::invalid_argument(std::string("coarse::MacroMap::") + what + ": move " +
                                to_letter(m) + " from " + to_string(from) + " leaves the grid");
  }
}

bool MacroMap::open(Cell from, Move m) const { return contains(from) && open_[slot(from, m)] != 0; }

void MacroMap::set_open(Cell from, Move m, bool is_open) {
  check_move(from, m, "set_open");
  open_[slot(from, m)] = is_open ? 1 : 0;
}

void MacroMap::set_energy(Cell from, Move m, double energy) {
  check_move(from, m, "set_energy");
  check_positive(energy, "energy");
  energy_[slot(from, m)] = energy;
}

void MacroMap::set_time_s(Cell from, Move m, double time_s) {
  check_move(from, m, "set_time_s");
  check_positive(time_s, "time_s");
  time_s_[slot(from, m)] = time_s;
}

void MacroMap::set_uniform_costs(const UniformCosts& costs) {
  check_positive(costs.cell_m, "cell_m");
  check_positive(costs.speed_mps, "speed_mps");
  check_positive(costs.endurance_s, "endurance_s");
  const double e = costs.energy();
  const double t = costs.time_s();
  check_positive(e, "energy per move");
  check_positive(t, "time per move");
  std::fill(energy_.begin(), energy_.end(), e);
  std::fill(time_s_.begin(), time_s_.end(), t);
}

bool MacroMap::uniform_costs() const {
  double e0 = -1.0, t0 = -1.0;
  for (std::size_t i = 0; i < open_.size(); ++i) {
    if (open_[i] == 0) continue;
    if (e0 < 0.0) {
      e0 = energy_[i];
      t0 = time_s_[i];
      continue;
    }
    if (std::abs(energy_[i] - e0) > 1e-12 * e0 || std::abs(time_s_[i] - t0) > 1e-12 * t0)
      return false;
  }
  return true;
}

void MacroMap::set_recharge_s(double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) {
    throw std::invalid_argument("coarse::MacroMap: recharge_s must be finite and ≥ 0, got " +
                                std::to_string(s));
  }
  recharge_s_ = s;
}

void MacroMap::set_min_battery(double b) {
  if (!(b >= 0.0 && b < 1.0)) {
    throw std::invalid_argument("coarse::MacroMap: min_battery must be in [0, 1), got " +
                                std::to_string(b));
  }
  min_battery_ = b;
}

int MacroMap::count(CellKind k) const {
  return static_cast<int>(std::count(kind_.begin(), kind_.end(), k));
}

MacroMap parse_ascii_map(std::string_view text, const UniformCosts& costs) {
  std::vector<std::string> rows;
  std::vector<int> line_no;
  int line = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line;
    std::string_view l = text.substr(pos, end - pos);
    while (!l.empty() && (l.front() == ' ' || l.front() == '\t' || l.front() == '\r'))
      l.remove_prefix(1);
    while (!l.empty() && (l.back() == ' ' || l.back() == '\t' || l.back() == '\r'))
      l.remove_suffix(1);
    if (!l.empty() && l.front() != '#') {
      rows.emplace_back(l);
      line_no.push_back(line);
    }
    pos = end + 1;
  }
  if (rows.empty()) throw std::invalid_argument("coarse::parse_ascii_map: empty map");
  const auto cols = rows.front().size();
  int starts = 0, dests = 0;
  Cell s{}, d{};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != cols) {
      throw std::invalid_argument("coarse::parse_ascii_map: line " + std::to_string(line_no[r]) +
                                  " has " + std::to_string(rows[r].size()) + " cells, expected " +
                                  std::to_string(cols));
    }
    for (std::size_t c = 0; c < cols; ++c) {
      const char ch = rows[r][c];
      if (ch == 'S') {
        ++starts;
        s = {static_cast<int>(r), static_cast<int>(c)};
      } else if (ch == 'D') {
        ++dests;
        d = {static_cast<int>(r), static_cast<int>(c)};
      } else if (ch != 'P' && ch != 'X' && ch != '.') {
        throw std::invalid_argument("coarse::parse_ascii_map: line " + std::to_string(line_no[r]) +
                                    " column " + std::to_string(c + 1) + ": unknown cell '" +
                                    std::string(1, ch) + "' (expected S D P X .)");
      }
    }
  }
  if (starts != 1 || dests != 1) {
    throw std::invalid_argument("coarse::parse_ascii_map: need exactly one S and one D, got " +
                                std::to_string(starts) + " S and " + std::to_string(dests) + " D");
  }
  MacroMap map(static_cast<int>(rows.size()), static_cast<int>(cols), costs);
  map.set_endpoints(s, d);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Cell cell{static_cast<int>(r), static_cast<int>(c)};
      const char ch = rows[r][c];
      if (ch == 'P')
        map.set_kind(cell, CellKind::power_station);
      else if (ch == 'X')
        map.set_kind(cell, CellKind::no_fly);
    }
  }
  return map;
}

std::vector<std::string> to_ascii(const MacroMap& map) {
  std::vector<std::string> out(static_cast<std::size_t>(map.rows()),
                               std::string(static_cast<std::size_t>(map.cols()), '.'));
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const Cell cell{r, c};
      char ch = '.';
      switch (map.kind(cell)) {
        case CellKind::regular:
          ch = '.';
          break;
        case CellKind::power_station:
          ch = 'P';
          break;
        case CellKind::no_fly:
          ch = 'X';
          break;
        case CellKind::destination:
          ch = 'D';
          break;
      }
      if (cell == map.start()) ch = 'S';
      out[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = ch;
    }
  }
  return out;
}

namespace {
std::optional<Move> move_between(Cell a, Cell b) {
  for (Move m : kAllMoves) {
    if (neighbour(a, m) == b) return m;
  }
  return std::nullopt;
}
}  // namespace

Route simulate_route(const MacroMap& map, const std::vector<Cell>& cells,
                     const std::vector<bool>& recharge_at) {
  return simulate_route_from(map, cells, 1.0, recharge_at, /*from_map_start=*/true);
}

Route simulate_route_from(const MacroMap& map, const std::vector<Cell>& cells, double battery0,
                          const std::vector<bool>& recharge_at, bool from_map_start) {
  if (!(battery0 >= 0.0 && battery0 <= 1.0)) {
    throw std::invalid_argument("coarse::simulate_route_from: battery must be in [0, 1]");
  }
  Route route;
  if (!recharge_at.empty() && recharge_at.size() != cells.size()) {
    throw std::invalid_argument(
        "coarse::simulate_route: recharge_at must be empty or one flag per cell");
  }
  if (cells.empty()) {
    route.reason = "empty route";
    route.min_battery = 1.0;
    return route;
  }
  const double floor_b = map.min_battery() - kBatteryTol;
  std::string reason;
  double battery = battery0;  // eq. 5: e(S) = E_max from the map's start
  route.steps.push_back({cells.front(), battery0, false});
  route.min_battery = std::min(route.min_battery, battery0);
  const bool front_ps = map.is_power_station(cells.front());
  // A re-planned start at a power station below full: recharge there when asked to, or for free
  // when recharge_s = 0 (the convention above).
  const bool front_recharge =
      front_ps && (recharge_at.empty() ? (battery0 < 1.0 - kBatteryTol && map.recharge_s() == 0.0 &&
                                          cells.size() > 1)
                                       : static_cast<bool>(recharge_at.front()));
  if (front_recharge) {
    route.steps.front().recharge = true;
    route.time_s += map.recharge_s();
    ++route.recharges;
    battery = 1.0;
  }
  if (from_map_start && !(cells.front() == map.start()) && reason.empty()) {
    reason = "route does not begin at the start " + to_string(map.start());
  }
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const Cell a = cells[i - 1], b = cells[i];
    const auto m = move_between(a, b);
    if (!m || !map.contains(b) || !map.contains(a)) {
      if (reason.empty())
        reason =
            "cells " + to_string(a) + " and " + to_string(b) + " are not neighbours in the grid";
      route.steps.push_back({b, battery, false});
      continue;
    }
    if (!map.open(a, *m) && reason.empty()) {
      reason = std::string("move ") + to_letter(*m) + " from " + to_string(a) + " is closed";
    }
    battery -= map.energy(a, *m);
    route.time_s += map.time_s(a, *m);
    RouteStep step{b, battery, false};
    if (map.is_no_fly(b)) {
      ++route.no_fly_crossed;
      if (reason.empty()) reason = "the route crosses the no-fly cell " + to_string(b);
    }
    if (battery < floor_b) {
      if (!route.battery_depleted && reason.empty()) {
        reason = "battery runs below the minimum (" + std::to_string(battery) + ") on arrival at " +
                 to_string(b);
      }
      route.battery_depleted = true;
    }
    route.min_battery = std::min(route.min_battery, battery);
    const bool at_ps = map.is_power_station(b);
    bool recharge = false;
    if (!recharge_at.empty()) {
      recharge = recharge_at[i] && at_ps;
    } else {
      recharge = at_ps && battery < 1.0 - kBatteryTol && i + 1 < cells.size();
    }
    if (recharge) {
      step.recharge = true;
      ++route.recharges;
      route.time_s += map.recharge_s();
      battery = 1.0;
    }
    route.steps.push_back(step);
  }
  route.reached_destination = cells.back() == map.destination();
  if (!route.reached_destination && reason.empty())
    reason = "the route does not reach the destination";
  route.reason = reason;
  route.feasible = reason.empty();
  return route;
}

}  // namespace uavplan::coarse
