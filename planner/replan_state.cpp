#include "planner/replan_state.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <ios>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "plan/plan_io.hpp"
#include "planner/macro_costs.hpp"

namespace uavplan::planner {
namespace {

constexpr char kMagic[16] = {'U', 'A', 'V', 'P', 'L', 'A',  'N',  '-',
                             'S', 'T', 'A', 'T', 'E', '\n', '\0', '\0'};
constexpr std::uint32_t kByteOrder = 0x01020304U;
constexpr std::uint32_t kEnd = 0x454E4421U;

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// --- writing -------------------------------------------------------------------------------------

class Writer {
 public:
  template <typename T>
  void pod(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void string(std::string_view s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_.append(s);
  }
  void voxels(const std::vector<geometry::Voxel>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const geometry::Voxel& x : v) {
      pod(static_cast<std::int32_t>(x.row));
      pod(static_cast<std::int32_t>(x.col));
      pod(static_cast<std::int32_t>(x.level));
    }
  }
  void face_field(const FaceField& f) {
    for (std::size_t k = 0; k < 4; ++k) {
      pod(static_cast<std::uint64_t>(f.energy[k].size()));
      for (double e : f.energy[k]) pod(e);
      for (double t : f.time_s[k]) pod(t);
    }
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// --- reading -------------------------------------------------------------------------------------

class Reader {
 public:
  Reader(std::string_view bytes, const std::filesystem::path& source)
      : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw mission::InputError(source_.string(), "",
                              "expected a uavplan re-plan state file (version " +
                                  std::to_string(kReplanStateVersion) +
                                  ", written by `uavplan "
                                  "plan --save-state`): " +
                                  what);
  }
  template <typename T>
  T pod(const char* what) {
    if (bytes_.size() - at_ < sizeof(T)) fail(std::string("truncated at ") + what);
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  // A length, at most `max` items of `item_bytes` bytes each and no more than the bytes left.
  std::size_t length(std::size_t max, std::size_t item_bytes, const char* what) {
    const auto n = pod<std::uint64_t>(what);
    if (n > max) fail(std::string("bad length of ") + what);
    if (n * item_bytes > bytes_.size() - at_) fail(std::string("truncated at ") + what);
    return static_cast<std::size_t>(n);
  }
  template <typename T>
  std::vector<T> array(std::size_t max, const char* what) {
    const std::size_t n = length(max, sizeof(T), what);
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }
  std::string string(std::size_t max, const char* what) {
    const std::size_t n = length(max, 1, what);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::vector<geometry::Voxel> voxels(const geometry::GridSpec& g, const char* what) {
    const std::size_t n = length(g.voxels_per_macro(), 12, what);
    std::vector<geometry::Voxel> out(n);
    for (geometry::Voxel& v : out) {
      v.row = pod<std::int32_t>(what);
      v.col = pod<std::int32_t>(what);
      v.level = pod<std::int32_t>(what);
      if (!geometry::contains(g, v)) fail(std::string("a voxel outside the grid in ") + what);
    }
    return out;
  }
  FaceField face_field(const geometry::GridSpec& g) {
    FaceField f;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t along =
          k < 2 ? static_cast<std::size_t>(g.fine_cols) : static_cast<std::size_t>(g.fine_rows);
      const std::size_t n = length(along * g.altitudes_m.size(), 16, "a face field");
      if (n != 0 && n != along * g.altitudes_m.size()) fail("a face field of the wrong size");
      f.energy[k].resize(n);
      f.time_s[k].resize(n);
      for (double& e : f.energy[k]) e = pod<double>("a face field");
      for (double& t : f.time_s[k]) t = pod<double>("a face field");
    }
    const bool empty = f.energy[0].empty();
    for (std::size_t k = 1; k < 4; ++k) {
      if (f.energy[k].empty() != empty) fail("a face field with some faces missing");
    }
    return f;
  }
  bool done() const { return at_ == bytes_.size(); }
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  std::string_view bytes_;
  std::filesystem::path source_;
  std::size_t at_{0};
};

std::string octomap_line(const std::optional<std::filesystem::path>& path) {
  if (!path) return "octomap none";
  std::ifstream f(*path, std::ios::binary);
  std::ostringstream bytes;
  bytes << f.rdbuf();
  const std::string b = bytes.str();
  std::ostringstream os;
  os << "octomap " << path->string() << " bytes " << b.size() << " fnv1a " << std::hex << fnv1a(b);
  return os.str();
}

// The first line where two fingerprints differ (1-based), for the error message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(ia, la));
    const bool gb = static_cast<bool>(std::getline(ib, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb) {
      return "the state has \"" + (ga ? la : std::string("(end)")) + "\", the mission \"" +
             (gb ? lb : std::string("(end)")) + "\"";
    }
  }
}

}  // namespace

std::string mission_fingerprint(const mission::Mission& m) {
  std::ostringstream os;
  os << std::hexfloat;
  const geometry::GridSpec& g = m.grid;
  os << "name " << m.name << "\nseed " << m.seed << "\ngrid " << g.rows << ' ' << g.cols << ' '
     << g.cell_m << ' ' << g.fine_rows << ' ' << g.fine_cols;
  for (double a : g.altitudes_m) os << ' ' << a;
  const mission::UavParams& u = m.uav;
  const mission::RotaryWingParams& w = u.rotary_wing;
  os << "\nuav " << u.speed_mps << ' ' << u.endurance_s << ' ' << u.min_battery << ' '
     << u.climb_s_per_m << ' ' << u.safety_radius_m << ' ' << u.recharge_s << ' '
     << static_cast<int>(u.energy_model) << ' ' << u.land_to_recharge << "\nrotary_wing "
     << w.blade_profile_power_w << ' ' << w.induced_power_w << ' ' << w.tip_speed_mps << ' '
     << w.mean_induced_velocity_mps << ' ' << w.fuselage_drag_ratio << ' ' << w.air_density_kg_m3
     << ' ' << w.rotor_solidity << ' ' << w.rotor_disc_area_m2 << ' ' << w.mass_kg << ' '
     << w.battery_wh;
  os << "\nstart " << geometry::to_string(m.start) << "\ndestination "
     << geometry::to_string(m.destination);
  for (const auto& c : m.power_stations) os << "\npower_station " << geometry::to_string(c);
  for (const auto& c : m.no_fly_cells) os << "\nno_fly_cell " << geometry::to_string(c);
  for (const auto& z : m.no_fly_zones) {
    os << "\nno_fly_zone " << z.center_m.x() << ' ' << z.center_m.y() << ' ' << z.radius_m << ' '
       << z.top_m;
  }
  for (const auto& b : m.obstacles) {
    os << "\nobstacle " << b.min_m.x() << ' ' << b.min_m.y() << ' ' << b.min_m.z() << ' '
       << b.max_m.x() << ' ' << b.max_m.y() << ' ' << b.max_m.z();
  }
  os << '\n' << octomap_line(m.octomap_path);
  const channel::RadioParams& r = m.radio;
  os << "\nradio " << r.carrier_hz << ' ' << r.bandwidth_hz << ' ' << r.noise_dbm << ' '
     << r.min_snr_db << ' ';
  if (r.min_sinr_db) {
    os << *r.min_sinr_db;
  } else {
    os << "none";
  }
  os << ' ' << static_cast<int>(r.model) << ' ' << r.min_coverage_probability;
  for (const auto& s : m.base_stations) {
    os << "\nbase_station " << s.id << ' ' << channel::to_string(s.type) << ' ' << s.position_m.x()
       << ' ' << s.position_m.y() << ' ' << s.position_m.z() << ' ' << s.tx_power_dbm;
    if (s.antenna) {
      os << " antenna " << s.antenna->azimuth_deg << ' ' << s.antenna->downtilt_deg << ' '
         << s.antenna->elements;
    }
  }
  const mission::CoarseConfig& c = m.coarse;
  os << "\ncoarse " << mission::to_string(c.method) << ' ' << c.episodes << ' ' << c.gamma << ' '
     << c.alpha << ' ' << c.rewards.power_station << ' ' << c.rewards.regular << ' '
     << c.rewards.destination << ' ' << c.rewards.no_fly << "\nfine "
     << mission::to_string(m.fine.method) << '\n';
  return os.str();
}

std::uint64_t plan_digest(const plan::Plan& p) { return fnv1a(plan::plan_to_json(p)); }

std::string state_to_bytes(const mission::Mission& m, const PlannerResult& r) {
  if (!r.plan.feasible || r.plan.coarse_only || !r.world) {
    throw std::invalid_argument(
        "state_to_bytes: needs a feasible full plan made with PlannerOptions::keep_world");
  }
  const FineWorld& fw = *r.world;
  const geometry::GridSpec& g = fw.grid;
  if (fw.maps.size() != g.macro_count() || fw.fields.size() != g.macro_count() || fw.air) {
    throw std::invalid_argument("state_to_bytes: the fine world is not a whole plan's");
  }
  Writer w;
  for (char c : kMagic) w.pod(c);
  w.pod(kReplanStateVersion);
  w.pod(kByteOrder);
  w.string(mission_fingerprint(m));
  w.pod(plan_digest(r.plan));
  w.pod(r.coarse.energy_quantum);
  w.array(r.coarse.q);
  for (int v : {g.rows, g.cols, g.fine_rows, g.fine_cols, g.levels()}) {
    w.pod(static_cast<std::uint32_t>(v));
  }
  w.pod(g.cell_m);
  for (double a : g.altitudes_m) w.pod(a);
  for (const fine::FineVoxelMap& map : fw.maps) {
    for (const auto* v : {&map.reasons, &map.moves, &map.ground}) w.array(*v);
  }
  for (const CellFields& f : fw.fields) {
    w.voxels(f.hub);
    w.voxels(f.pad_free);
    w.face_field(f.from_hub);
    w.face_field(f.to_hub);
    w.pod(static_cast<std::uint8_t>(f.takeoff_ok));
    w.pod(static_cast<std::uint8_t>(f.landing_ok));
  }
  w.pod(kEnd);
  return w.take();
}

ReplanState parse_state(std::string_view bytes, const std::filesystem::path& source) {
  Reader in(bytes, source);
  for (char c : kMagic) {
    if (in.pod<char>("the header") != c) in.fail("the file does not start with UAVPLAN-STATE");
  }
  const auto version = in.pod<std::uint32_t>("the version");
  if (in.pod<std::uint32_t>("the byte order") != kByteOrder) {
    in.fail("written on a machine of another byte order");
  }
  if (version != kReplanStateVersion) in.fail("got version " + std::to_string(version));
  ReplanState st;
  st.mission_fingerprint = in.string(std::numeric_limits<std::uint32_t>::max(), "the mission");
  st.plan_digest = in.pod<std::uint64_t>("the plan digest");
  st.warm.energy_quantum = in.pod<double>("the quantum");
  st.warm.q = in.array<double>(std::numeric_limits<std::uint32_t>::max(), "the Q table");
  geometry::GridSpec g;
  g.rows = static_cast<int>(in.pod<std::uint32_t>("the grid"));
  g.cols = static_cast<int>(in.pod<std::uint32_t>("the grid"));
  g.fine_rows = static_cast<int>(in.pod<std::uint32_t>("the grid"));
  g.fine_cols = static_cast<int>(in.pod<std::uint32_t>("the grid"));
  const auto levels = in.pod<std::uint32_t>("the grid");
  g.cell_m = in.pod<double>("the grid");
  constexpr std::uint32_t kMaxSide = 1U << 16;
  if (g.rows <= 0 || g.cols <= 0 || g.fine_rows <= 0 || g.fine_cols <= 0 || levels == 0 ||
      static_cast<std::uint32_t>(g.rows) > kMaxSide ||
      static_cast<std::uint32_t>(g.cols) > kMaxSide ||
      static_cast<std::uint32_t>(g.fine_rows) > 1024 ||
      static_cast<std::uint32_t>(g.fine_cols) > 1024 || levels > 1024) {
    in.fail("a grid out of range");
  }
  g.altitudes_m.resize(levels);
  for (double& a : g.altitudes_m) a = in.pod<double>("the altitudes");
  auto world = std::make_shared<FineWorld>();
  world->grid = g;
  const std::size_t v = g.voxels_per_macro();
  const std::size_t ground = static_cast<std::size_t>(g.fine_rows) * g.fine_cols;
  // Every cell's map takes its three lengths and arrays: a grid the file cannot hold is refused
  // before anything is allocated for it.
  if (g.macro_count() > in.left() / (3 * sizeof(std::uint64_t) + 2 * v + ground)) {
    in.fail("truncated: the grid it declares does not fit in the file");
  }
  world->maps.resize(g.macro_count());
  for (std::size_t i = 0; i < g.macro_count(); ++i) {
    fine::FineVoxelMap& map = world->maps[i];
    map.grid = g;
    map.cell = geometry::macro_from_index(g, i);
    for (auto [dst, n] :
         {std::pair{&map.reasons, v}, std::pair{&map.moves, v}, std::pair{&map.ground, ground}}) {
      *dst = in.array<std::uint8_t>(n, "a voxel map");
      if (dst->size() != n) in.fail("a voxel map of the wrong size");
    }
  }
  world->fields.resize(g.macro_count());
  for (CellFields& f : world->fields) {
    f.hub = in.voxels(g, "a hub");
    f.pad_free = in.voxels(g, "a pad column");
    f.from_hub = in.face_field(g);
    f.to_hub = in.face_field(g);
    f.takeoff_ok = in.pod<std::uint8_t>("the fields") != 0;
    f.landing_ok = in.pod<std::uint8_t>("the fields") != 0;
  }
  if (in.pod<std::uint32_t>("the end mark") != kEnd || !in.done()) in.fail("a bad end mark");
  st.warm.world = std::move(world);
  return st;
}

ReplanState read_state(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw mission::InputError(file.string(), "",
                              "expected a re-plan state file, but it does not exist or is not a "
                              "file");
  }
  std::ifstream f(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << f.rdbuf();
  if (!f && !f.eof()) throw mission::InputError(file.string(), "", "cannot read the file");
  return parse_state(bytes.str(), file);
}

WarmStart checked_warm_start(ReplanState state, const mission::Mission& m, const plan::Plan& p,
                             const std::filesystem::path& source) {
  const std::string fp = mission_fingerprint(m);
  if (state.mission_fingerprint != fp) {
    throw mission::InputError(source.string(), "",
                              "expected the state of a plan of this mission (saved by `uavplan "
                              "plan --save-state` with the same mission), but the mission "
                              "differs: " +
                                  first_difference(state.mission_fingerprint, fp));
  }
  if (state.plan_digest != plan_digest(p)) {
    throw mission::InputError(source.string(), "",
                              "expected the state saved with this plan, but it was saved with "
                              "another plan of the mission (another seed, method or run)");
  }
  // The fingerprint names the grid too, but the voxel maps carry their own copy: a file edited
  // (or damaged) past its fingerprint must not hand the re-plan maps of another shape, nor a
  // warm start without a usable battery quantum.
  const geometry::GridSpec& g = state.warm.world ? state.warm.world->grid : m.grid;
  if (g.rows != m.grid.rows || g.cols != m.grid.cols || g.fine_rows != m.grid.fine_rows ||
      g.fine_cols != m.grid.fine_cols || g.altitudes_m != m.grid.altitudes_m ||
      g.cell_m != m.grid.cell_m) {
    throw mission::InputError(source.string(), "",
                              "expected the state of a plan of this mission, but its voxel maps "
                              "are on another grid than the mission's");
  }
  if (!state.warm.q.empty() &&
      !(std::isfinite(state.warm.energy_quantum) && state.warm.energy_quantum > 0.0)) {
    throw mission::InputError(source.string(), "",
                              "expected a uavplan re-plan state file: a Q table with a battery "
                              "quantum that is not a positive number");
  }
  return std::move(state.warm);
}

}  // namespace uavplan::planner
