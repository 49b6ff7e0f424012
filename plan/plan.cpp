#include "plan/plan.hpp"

namespace uavplan::plan {

const char* to_string(WaypointEvent e) {
  switch (e) {
    case WaypointEvent::none:
      return "";
    case WaypointEvent::takeoff:
      return "takeoff";
    case WaypointEvent::recharge:
      return "recharge";
    case WaypointEvent::land:
      return "land";
    case WaypointEvent::wait:
      return "wait";
  }
  return "";
}

std::optional<WaypointEvent> waypoint_event_from_string(const std::string& s) {
  if (s == "takeoff") return WaypointEvent::takeoff;
  if (s == "recharge") return WaypointEvent::recharge;
  if (s == "land") return WaypointEvent::land;
  if (s == "wait") return WaypointEvent::wait;
  return std::nullopt;
}

}  // namespace uavplan::plan
