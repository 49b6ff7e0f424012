#include "mission/station_file.hpp"

#include <csv.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

namespace uavplan::mission {

namespace {

constexpr std::size_t kColumnCount = 14;
constexpr std::size_t kBlockBytes = 64 * 1024;
// A field longer than this is not an OpenCelliD value; stop before libcsv's buffer grows
// without bound on a file that is not a tower list (one unterminated quote swallows the rest).
constexpr std::size_t kMaxFieldBytes = 64 * 1024;
constexpr const char* kHeaderText =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal";

enum Col : std::size_t {
  kRadio,
  kMcc,
  kNet,
  kArea,
  kCell,
  kUnit,
  kLon,
  kLat,
  kRange,
  kSamples,
  kChangeable,
  kCreated,
  kUpdated,
  kAverageSignal
};

enum class Kind { radio, integer, optional_integer, number };

/// What each column accepts. Integer ranges follow the identifiers' widths in 3GPP (MCC 3
/// digits; MNC 3 digits, CDMA SID 15 bits; TAC up to 24 bits in NR; cell identity up to 36 bits
/// in NR); the columns the planner does not use (unit, range, samples, changeable, created,
/// updated, averageSignal) are only checked for being numbers of a plausible sign and size.
struct Column {
  const char* name;
  Kind kind;
  std::int64_t lo, hi;  ///< integer kinds
  double lo_d, hi_d;    ///< number kind
  const char* expect;
};

constexpr std::int64_t kI64Max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kI32Max = std::numeric_limits<std::int32_t>::max();

constexpr std::array<Column, kColumnCount> kColumns{{
    {"radio", Kind::radio, 0, 0, 0, 0, "one of GSM, UMTS, CDMA, LTE, NR"},
    {"mcc", Kind::integer, 0, 999, 0, 0, "an integer in [0, 999]"},
    {"net", Kind::integer, 0, 32767, 0, 0, "an integer in [0, 32767]"},
    {"area", Kind::integer, 0, 16777215, 0, 0, "an integer in [0, 16777215]"},
    {"cell", Kind::integer, 0, 68719476735, 0, 0, "an integer in [0, 68719476735]"},
    {"unit", Kind::optional_integer, -1, 65535, 0, 0, "empty or an integer in [-1, 65535]"},
    {"lon", Kind::number, 0, 0, -180.0, 180.0, "a number in [-180, 180]"},
    {"lat", Kind::number, 0, 0, -90.0, 90.0, "a number in [-90, 90]"},
    {"range", Kind::integer, 0, kI32Max, 0, 0, "an integer in [0, 2147483647] (metres)"},
    {"samples", Kind::integer, 0, kI32Max, 0, 0, "an integer in [0, 2147483647]"},
    {"changeable", Kind::integer, 0, 1, 0, 0, "0 or 1"},
    {"created", Kind::integer, 0, kI64Max, 0, 0, "a non-negative integer (Unix time)"},
    {"updated", Kind::integer, 0, kI64Max, 0, 0, "a non-negative integer (Unix time)"},
    {"averageSignal", Kind::optional_integer, -200, 200, 0, 0,
     "empty or an integer in [-200, 200] (dBm)"},
}};

bool known_radio(std::string_view r) {
  return std::any_of(std::begin(kOpenCellIdRadios), std::end(kOpenCellIdRadios),
                     [&](const char* k) { return r == k; });
}

/// The field as the message quotes it: at most 40 bytes, quotes and control bytes escaped.
std::string quote_field(std::string_view s) {
  std::string out = "\"";
  const std::size_t n = std::min<std::size_t>(s.size(), 40);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (s.size() > n) out += "...";
  return out + "\"";
}

std::size_t count_lf(std::string_view s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

/// The streaming state that libcsv's callbacks fill. Callbacks are called from C code, so they
/// never throw: the first error is stored and every later callback returns at once.
class Reader {
 public:
  Reader(std::string name, const GeoFrame& frame, const StationFileFilter& filter)
      : name_(std::move(name)), frame_(frame), filter_(filter) {
    for (const std::string& r : filter_.radios)
      if (!known_radio(r))
        throw std::invalid_argument("station file radio filter: \"" + r +
                                    "\" is not one of GSM, UMTS, CDMA, LTE, NR");
  }

  StationFileResult run(std::istream& in) {
    csv_parser parser;
    if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_REPALL_NL) != 0)
      throw std::bad_alloc();
    struct Free {
      csv_parser* p;
      ~Free() { csv_free(p); }
    } free_parser{&parser};

    std::string block(kBlockBytes, '\0');
    bool first = true;
    std::size_t lf_before_block = 0;
    while (in) {
      in.read(block.data(), static_cast<std::streamsize>(block.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      if (got == 0) break;
      std::string_view data(block.data(), got);
      if (first && data.substr(0, 3) == "\xEF\xBB\xBF") data.remove_prefix(3);  // UTF-8 BOM
      first = false;
      const std::size_t used =
          csv_parse(&parser, data.data(), data.size(), &Reader::on_field, &Reader::on_record, this);
      rethrow_if_failed();
      if (used < data.size()) {
        // libcsv stops at the offending byte: its line is 1 + the line feeds before it.
        const std::size_t line = 1 + lf_before_block + count_lf(data.substr(0, used));
        if (csv_error(&parser) == CSV_EPARSE)
          fail(line, column_name(fields_),
               "expected a well-formed CSV field (a quote may only open a field, be doubled "
               "inside it and close it before a comma or the line end)");
        throw std::bad_alloc();
      }
      if (csv_get_buffer_size(&parser) > kMaxFieldBytes)
        fail(line_, column_name(fields_),
             "expected a field shorter than 64 KiB (is a quote left open?)");
      lf_before_block += count_lf(data);
    }
    if (in.bad()) throw StationFileError(name_, 0, "", "cannot read the file");
    if (csv_fini(&parser, &Reader::on_field, &Reader::on_record, this) != 0)
      fail(line_, column_name(fields_), "a quoted field is not closed before the end of the file");
    rethrow_if_failed();
    return std::move(result_);
  }

 private:
  static const char* column_name(std::size_t index) {
    return index < kColumnCount ? kColumns[index].name : "";
  }

  [[noreturn]] void fail(std::size_t line, std::string column, std::string message) const {
    throw StationFileError(name_, line, std::move(column), std::move(message));
  }

  void rethrow_if_failed() {
    if (error_) std::rethrow_exception(error_);
  }

  static void on_field(void* data, std::size_t len, void* self) {
    auto* r = static_cast<Reader*>(self);
    if (r->error_) return;
    try {
      r->field({static_cast<const char*>(data), len});
    } catch (...) {
      r->error_ = std::current_exception();
    }
  }

  static void on_record(int terminator, void* self) {
    auto* r = static_cast<Reader*>(self);
    if (r->error_) return;
    try {
      r->record(terminator);
    } catch (...) {
      r->error_ = std::current_exception();
    }
  }

  void field(std::string_view text) {
    if (fields_ == 0) record_line_ = line_;
    if (fields_ < kColumnCount) row_[fields_].assign(text);
    ++fields_;
    line_ += count_lf(text);  // line feeds inside a quoted field
  }

  void record(int terminator) {
    // CSV_REPALL_NL reports every line end outside a field, also the LF of a CRLF and empty
    // lines (zero fields): lines are counted by their LFs.
    if (fields_ > 0 && !(fields_ == 1 && row_[0].empty())) row();
    fields_ = 0;
    if (terminator == '\n') ++line_;
  }

  void row() {
    if (!seen_first_record_) {
      seen_first_record_ = true;
      if (row_[0] == "radio") {  // the header row
        std::string got;
        for (std::size_t i = 0; i < std::min(fields_, kColumnCount); ++i)
          got += (i ? "," : "") + row_[i];
        if (fields_ != kColumnCount || got != kHeaderText)
          fail(record_line_, "",
               std::string("expected the header ") + kHeaderText + ", got " + quote_field(got));
        result_.counts.header = true;
        return;
      }
    }
    if (fields_ != kColumnCount)
      fail(
          record_line_, "",
          "expected 14 columns (" + std::string(kHeaderText) + "), got " + std::to_string(fields_));
    ++result_.counts.rows;

    const std::string& radio = row_[kRadio];
    if (!known_radio(radio)) bad(kRadio);
    std::array<std::int64_t, kColumnCount> ints{};
    double lon = 0.0, lat = 0.0;
    for (std::size_t c = 1; c < kColumnCount; ++c) {
      const Column& col = kColumns[c];
      const std::string& s = row_[c];
      if (col.kind == Kind::number) {
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v) ||
            v < col.lo_d || v > col.hi_d)
          bad(c);
        (c == kLon ? lon : lat) = v;
      } else {
        if (col.kind == Kind::optional_integer && s.empty()) continue;
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < col.lo ||
            v > col.hi)
          bad(c);
        ints[c] = v;
      }
    }

    if (!filter_.radios.empty() &&
        std::find(filter_.radios.begin(), filter_.radios.end(), radio) == filter_.radios.end()) {
      ++result_.counts.other_radio;
      return;
    }
    const Eigen::Vector2d p = frame_.horizontal_m(lat, lon);
    if (filter_.inside && !filter_.inside(p)) {
      ++result_.counts.outside;
      return;
    }
    std::string id = radio + "-" + std::to_string(ints[kMcc]) + "-" + std::to_string(ints[kNet]) +
                     "-" + std::to_string(ints[kArea]) + "-" + std::to_string(ints[kCell]);
    if (!ids_.insert(id).second) {
      ++result_.counts.duplicate;
      return;
    }
    CellTower t;
    t.id = std::move(id);
    t.radio = radio;
    t.mcc = static_cast<int>(ints[kMcc]);
    t.net = static_cast<int>(ints[kNet]);
    t.area = ints[kArea];
    t.cell = ints[kCell];
    t.lon_deg = lon;
    t.lat_deg = lat;
    t.position_m = p;
    t.range_m = ints[kRange];
    t.samples = ints[kSamples];
    t.line = record_line_;
    result_.towers.push_back(std::move(t));
    ++result_.counts.kept;
  }

  [[noreturn]] void bad(std::size_t c) const {
    fail(record_line_, kColumns[c].name,
         std::string("expected ") + kColumns[c].expect + ", got " + quote_field(row_[c]));
  }

  std::string name_;
  const GeoFrame& frame_;
  const StationFileFilter& filter_;
  std::array<std::string, kColumnCount> row_;
  std::size_t fields_{0};
  std::size_t line_{1};         ///< 1 + line feeds consumed by completed fields and records
  std::size_t record_line_{1};  ///< line on which the current record began
  bool seen_first_record_{false};
  std::unordered_set<std::string> ids_;  ///< ids of kept towers only: memory ∝ towers kept
  StationFileResult result_;
  std::exception_ptr error_;
};

std::string join_file_line(const std::string& file, std::size_t line) {
  return line == 0 ? file : file + ":" + std::to_string(line);
}

}  // namespace

StationFileError::StationFileError(const std::string& file, std::size_t line, std::string column,
                                   const std::string& message)
    : InputError(join_file_line(file, line), "",
                 column.empty() ? message : column + ": " + message),
      path_(file),
      line_(line),
      column_(std::move(column)) {}

StationFileResult read_opencellid(std::istream& in, const std::string& display_name,
                                  const GeoFrame& frame, const StationFileFilter& filter) {
  return Reader(display_name, frame, filter).run(in);
}

StationFileResult read_opencellid(const std::filesystem::path& file, const GeoFrame& frame,
                                  const StationFileFilter& filter, std::string display_name) {
  if (display_name.empty()) display_name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StationFileError(display_name, 0, "", "cannot open the file");
  return read_opencellid(in, display_name, frame, filter);
}

std::string summary_line(const StationFileCounts& c) {
  const std::size_t skipped = c.other_radio + c.outside + c.duplicate;
  std::string s = std::to_string(c.rows) + " rows: " + std::to_string(c.kept) +
                  " kept inside the area, " + std::to_string(skipped) + " skipped";
  if (skipped > 0)
    s += ": other radio " + std::to_string(c.other_radio) + ", outside " +
         std::to_string(c.outside) + ", duplicate " + std::to_string(c.duplicate);
  return s;
}

}  // namespace uavplan::mission
