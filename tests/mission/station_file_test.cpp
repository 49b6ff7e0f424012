// mission/station_file: the OpenCelliD reader on small hand-written files — layout, header
// detection, RFC 4180 quoting, CRLF, BOM, empty lines, the filters, duplicates, and the exact
// message of every kind of malformed row.
#include "mission/station_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "mission/mission_io.hpp"
#include "tests/mission/test_support.hpp"

namespace uavplan::mission {
namespace {

using ::testing::ElementsAre;

const std::string kHeader =
    "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,"
    "averageSignal\n";
// Origin of the tests' area; 0.01° of longitude ≈ 744 m, of latitude ≈ 1112 m there.
const GeoFrame kFrame(GeoOrigin{48.1, 11.45, 520.0});

/// A well-formed row at lon/lat with the given radio and cell id.
std::string row(const std::string& radio, long cell, double lon, double lat) {
  std::ostringstream s;
  s.precision(10);
  s << radio << ",262,1,4711," << cell << ",0," << lon << "," << lat
    << ",1000,12,1,1459692397,1459692398,0\n";
  return s.str();
}

StationFileResult read(const std::string& text, const StationFileFilter& filter = {}) {
  std::istringstream in(text, std::ios::binary);
  return read_opencellid(in, "towers.csv", kFrame, filter);
}

/// The message of the StationFileError that reading `text` throws ("" when none).
std::string error_of(const std::string& text, const StationFileFilter& filter = {}) {
  try {
    read(text, filter);
  } catch (const StationFileError& e) {
    return e.what();
  }
  return "";
}

TEST(StationFile, ReadsTheLayoutWithHeader) {
  const auto r = read(kHeader + row("LTE", 123456, 11.46, 48.11) + row("GSM", 7, 11.47, 48.12));
  EXPECT_TRUE(r.counts.header);
  EXPECT_EQ(r.counts, (StationFileCounts{2, 2, 0, 0, 0, true}));
  ASSERT_EQ(r.towers.size(), 2u);
  const CellTower& t = r.towers[0];
  EXPECT_EQ(t.id, "LTE-262-1-4711-123456");
  EXPECT_EQ(t.radio, "LTE");
  EXPECT_EQ(t.mcc, 262);
  EXPECT_EQ(t.net, 1);
  EXPECT_EQ(t.area, 4711);
  EXPECT_EQ(t.cell, 123456);
  EXPECT_DOUBLE_EQ(t.lon_deg, 11.46);
  EXPECT_DOUBLE_EQ(t.lat_deg, 48.11);
  EXPECT_EQ(t.range_m, 1000);
  EXPECT_EQ(t.samples, 12);
  EXPECT_EQ(t.line, 2u);
  EXPECT_EQ(r.towers[1].line, 3u);
  // Position: the frame's own conversion (0.01° east ≈ 744 m, 0.01° north ≈ 1112 m).
  EXPECT_TRUE(t.position_m.isApprox(kFrame.horizontal_m(48.11, 11.46)));
  EXPECT_NEAR(t.position_m.x(), 744.0, 2.0);
  EXPECT_NEAR(t.position_m.y(), 1112.0, 2.0);
}

TEST(StationFile, HeaderIsOptional) {
  const auto r = read(row("LTE", 1, 11.46, 48.11) + row("NR", 2, 11.46, 48.11));
  EXPECT_FALSE(r.counts.header);
  EXPECT_EQ(r.counts.rows, 2u);
  EXPECT_EQ(r.towers[0].line, 1u);
  EXPECT_EQ(r.towers[1].id, "NR-262-1-4711-2");
}

TEST(StationFile, EmptyFileAndHeaderOnly) {
  EXPECT_EQ(read("").counts, (StationFileCounts{}));
  EXPECT_EQ(read(kHeader).counts, (StationFileCounts{0, 0, 0, 0, 0, true}));
}

TEST(StationFile, AWrongHeaderIsAnError) {
  std::string bad = kHeader;
  bad.replace(bad.find("lat,"), 4, "lati,");
  EXPECT_THAT(error_of(bad + row("LTE", 1, 11.46, 48.11)),
              ::testing::StartsWith("towers.csv:1: expected the header radio,mcc,net,area,cell,"
                                    "unit,lon,lat,range,samples,changeable,created,updated,"
                                    "averageSignal, got \"radio,mcc,net,area,cell,unit,lon,lati,"));
}

TEST(StationFile, QuotedFieldsDoubledQuotesAndNewlinesInsideQuotes) {
  // Every field may be quoted; a quoted field may hold commas, doubled quotes and line feeds.
  const std::string quoted_row =
      "\"LTE\",\"262\",\"1\",\"4711\",\"99\",\"\",\"11.46\",\"48.11\",\"1000\",\"12\",\"1\","
      "\"1459692397\",\"1459692398\",\"\"\n";
  const auto r = read(kHeader + quoted_row + row("GSM", 5, 11.46, 48.11));
  ASSERT_EQ(r.towers.size(), 2u);
  EXPECT_EQ(r.towers[0].id, "LTE-262-1-4711-99");
  // A quoted line feed belongs to its field: the next rows' line numbers still count it.
  const std::string multiline =
      kHeader + "LTE,262,1,4711,5,0,11.46,48.11,1000,12,1,1459692397,1459692398,\"-7\n0\"\n" +
      "LTE,262,1,4711,6,0,11.46,north,1000,12,1,1459692397,1459692398,0\n";
  EXPECT_EQ(error_of(multiline),
            "towers.csv:2: averageSignal: expected empty or an integer in "
            "[-200, 200] (dBm), got \"-7\\x0a0\"");
  EXPECT_EQ(error_of(kHeader + "\"LT\nE\",262,1,4711,5,0,11.46,48.11,1,1,1,1,1,0\n"),
            "towers.csv:2: radio: expected one of GSM, UMTS, CDMA, LTE, NR, got \"LT\\x0aE\"");
  EXPECT_EQ(error_of(kHeader + "\"LT\nE\",262,1,4711,5,0,11.46,48.11,1,1,1,1,1\n"),
            "towers.csv:2: expected 14 columns (radio,mcc,net,area,cell,unit,lon,lat,range,"
            "samples,changeable,created,updated,averageSignal), got 13");
  const std::string comma_in_quotes = kHeader + "LTE,262,1,4711,5,0,\"11,46\",48.11,1,1,1,1,1,0\n";
  EXPECT_EQ(error_of(comma_in_quotes),
            "towers.csv:2: lon: expected a number in [-180, 180], got \"11,46\"");
}

TEST(StationFile, MalformedQuotingNamesLineAndColumn) {
  EXPECT_EQ(error_of(kHeader + row("LTE", 1, 11.46, 48.11) +
                     "LTE,262,\"1\"x,4711,5,0,11.46,48.11,1,1,1,1,1,0\n"),
            "towers.csv:3: net: expected a well-formed CSV field (a quote may only open a field, "
            "be doubled inside it and close it before a comma or the line end)");
  EXPECT_EQ(error_of(kHeader + "LTE,26\"2,1,4711,5,0,11.46,48.11,1,1,1,1,1,0\n"),
            "towers.csv:2: mcc: expected a well-formed CSV field (a quote may only open a field, "
            "be doubled inside it and close it before a comma or the line end)");
  EXPECT_EQ(error_of(kHeader + row("LTE", 1, 11.46, 48.11) + "LTE,262,1,4711,5,0,\"11.46\n"),
            "towers.csv:3: lon: a quoted field is not closed before the end of the file");
}

TEST(StationFile, CrlfLineEndsReadLikeLf) {
  std::string lf = kHeader + row("LTE", 1, 11.46, 48.11) + row("GSM", 2, 11.47, 48.12);
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto a = read(lf), b = read(crlf);
  EXPECT_EQ(a.counts, b.counts);
  ASSERT_EQ(b.towers.size(), 2u);
  EXPECT_EQ(b.towers[1].id, "GSM-262-1-4711-2");
  EXPECT_EQ(b.towers[1].line, 3u);
  // Errors keep their line numbers with CRLF, and a last row without a line end is read.
  EXPECT_EQ(error_of(crlf + "\r\nLTE,262,1,4711,5,0,11.46,x,1,1,1,1,1,0"),
            "towers.csv:5: lat: expected a number in [-90, 90], got \"x\"");
}

TEST(StationFile, Utf8BomIsSkipped) {
  const auto with_header = read("\xEF\xBB\xBF" + kHeader + row("LTE", 1, 11.46, 48.11));
  EXPECT_TRUE(with_header.counts.header);
  EXPECT_EQ(with_header.counts.kept, 1u);
  const auto without_header = read("\xEF\xBB\xBF" + row("LTE", 1, 11.46, 48.11));
  EXPECT_FALSE(without_header.counts.header);
  EXPECT_EQ(without_header.towers.at(0).radio, "LTE");
}

TEST(StationFile, EmptyLinesAreIgnoredButCounted) {
  const std::string text = "\n" + kHeader + "\n\n" + row("LTE", 1, 11.46, 48.11) + "   \n" +
                           row("LTE", 2, 11.46, 48.11) + "\n" +
                           "LTE,262,1,4711,5,0,11.46,forty-eight,1,1,1,1,1,0\n\n";
  EXPECT_EQ(error_of(text),
            "towers.csv:9: lat: expected a number in [-90, 90], got "
            "\"forty-eight\"");
  const auto r = read("\n" + kHeader + "\n\n" + row("LTE", 1, 11.46, 48.11) + "\n\n");
  EXPECT_TRUE(r.counts.header);
  EXPECT_EQ(r.counts.rows, 1u);
  EXPECT_EQ(r.towers.at(0).line, 5u);
}

TEST(StationFile, SpecMessageForAMalformedLatitude) {
  EXPECT_EQ(error_of(kHeader + row("LTE", 1, 11.46, 48.11) +
                     "LTE,262,1,4711,5,0,11.46,forty-eight,1,1,1,1,1,0\n"),
            "towers.csv:3: lat: expected a number in [-90, 90], got \"forty-eight\"");
}

TEST(StationFile, WrongColumnCounts) {
  const std::string expect =
      "expected 14 columns (radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,"
      "updated,averageSignal), got ";
  EXPECT_EQ(error_of(kHeader + "LTE,262,1,4711,5,0,11.46,48.11,1,1,1,1,1\n"),
            "towers.csv:2: " + expect + "13");
  EXPECT_EQ(error_of(kHeader + "LTE,262,1,4711,5,0,11.46,48.11,1,1,1,1,1,0,9\n"),
            "towers.csv:2: " + expect + "15");
  EXPECT_EQ(error_of(row("LTE", 1, 11.46, 48.11) + "just some text\n"),
            "towers.csv:2: " + expect + "1");
  // A short header row is a wrong header, not data.
  EXPECT_THAT(error_of("radio,mcc,net\n"),
              ::testing::StartsWith("towers.csv:1: expected the header radio,mcc,"));
}

/// One row with column `col` (0-based) replaced by `value`.
std::string row_with(std::size_t col, const std::string& value) {
  std::vector<std::string> f = {"LTE",   "262", "1", "4711", "5",          "0",          "11.46",
                                "48.11", "1",   "1", "1",    "1459692397", "1459692398", "0"};
  f[col] = value;
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s + "\n";
}

TEST(StationFile, EveryColumnsRangeIsChecked) {
  struct Case {
    std::size_t col;
    std::string value;
    std::string message;
  };
  const std::vector<Case> cases = {
      {0, "5G", "radio: expected one of GSM, UMTS, CDMA, LTE, NR, got \"5G\""},
      {0, "lte", "radio: expected one of GSM, UMTS, CDMA, LTE, NR, got \"lte\""},
      {1, "1000", "mcc: expected an integer in [0, 999], got \"1000\""},
      {1, "-1", "mcc: expected an integer in [0, 999], got \"-1\""},
      {1, "262.5", "mcc: expected an integer in [0, 999], got \"262.5\""},
      {1, "", "mcc: expected an integer in [0, 999], got \"\""},
      {2, "32768", "net: expected an integer in [0, 32767], got \"32768\""},
      {3, "16777216", "area: expected an integer in [0, 16777215], got \"16777216\""},
      {4, "68719476736", "cell: expected an integer in [0, 68719476735], got \"68719476736\""},
      {4, "99999999999999999999",
       "cell: expected an integer in [0, 68719476735], got "
       "\"99999999999999999999\""},
      {5, "-2", "unit: expected empty or an integer in [-1, 65535], got \"-2\""},
      {5, "65536", "unit: expected empty or an integer in [-1, 65535], got \"65536\""},
      {6, "180.5", "lon: expected a number in [-180, 180], got \"180.5\""},
      {6, "-181", "lon: expected a number in [-180, 180], got \"-181\""},
      {6, "nan", "lon: expected a number in [-180, 180], got \"nan\""},
      {6, "inf", "lon: expected a number in [-180, 180], got \"inf\""},
      {7, "90.0001", "lat: expected a number in [-90, 90], got \"90.0001\""},
      {7, "", "lat: expected a number in [-90, 90], got \"\""},
      {7, "48.1x", "lat: expected a number in [-90, 90], got \"48.1x\""},
      {8, "-5", "range: expected an integer in [0, 2147483647] (metres), got \"-5\""},
      {9, "2147483648", "samples: expected an integer in [0, 2147483647], got \"2147483648\""},
      {10, "2", "changeable: expected 0 or 1, got \"2\""},
      {11, "-1", "created: expected a non-negative integer (Unix time), got \"-1\""},
      {12, "soon", "updated: expected a non-negative integer (Unix time), got \"soon\""},
      {13, "-201",
       "averageSignal: expected empty or an integer in [-200, 200] (dBm), got "
       "\"-201\""},
  };
  for (const Case& c : cases)
    EXPECT_EQ(error_of(kHeader + row_with(0, "GSM") + row_with(c.col, c.value)),
              "towers.csv:3: " + c.message)
        << "column " << c.col << " value " << c.value;
  // The bounds themselves are accepted, and so are empty optional columns.
  for (const auto& [col, value] :
       std::vector<std::pair<std::size_t, std::string>>{{1, "0"},
                                                        {1, "999"},
                                                        {4, "68719476735"},
                                                        {5, ""},
                                                        {5, "-1"},
                                                        {6, "-180"},
                                                        {6, "180"},
                                                        {7, "-90"},
                                                        {7, "90"},
                                                        {10, "0"},
                                                        {13, ""},
                                                        {13, "-200"}})
    EXPECT_EQ(error_of(row_with(col, value)), "") << "column " << col << " value " << value;
  // A malformed row is an error even when the filters would skip it.
  StationFileFilter only_nr;
  only_nr.radios = {"NR"};
  EXPECT_EQ(error_of(row_with(7, "x"), only_nr),
            "towers.csv:1: lat: expected a number in [-90, 90], got \"x\"");
}

TEST(StationFile, LongAndControlCharacterValuesAreQuotedSafely) {
  EXPECT_EQ(
      error_of(row_with(7, "\"" + std::string(50, '9') + "\t\"\"\"")),
      "towers.csv:1: lat: expected a number in [-90, 90], got \"" + std::string(40, '9') + "...\"");
  EXPECT_EQ(error_of(row_with(7, "\"4\"\"8\"")),
            "towers.csv:1: lat: expected a number in [-90, 90], got \"4\\\"8\"");
}

TEST(StationFile, RadioAreaAndDuplicateFilters) {
  StationFileFilter f;
  f.radios = {"LTE", "NR"};
  // The area: 2 km × 2 km from the origin.
  f.inside = [](const Eigen::Vector2d& p) {
    return p.x() >= 0 && p.x() < 2000 && p.y() >= 0 && p.y() < 2000;
  };
  const auto r = read(kHeader +                            // line 1
                          row("LTE", 1, 11.46, 48.11) +    // 2: kept
                          row("GSM", 2, 11.46, 48.11) +    // 3: other radio
                          row("UMTS", 3, 11.46, 48.11) +   // 4: other radio
                          row("NR", 4, 11.60, 48.11) +     // 5: outside (11 km east)
                          row("LTE", 5, 11.44, 48.11) +    // 6: outside (west of the corner)
                          row("LTE", 1, 11.461, 48.111) +  // 7: duplicate of line 2
                          row("NR", 4, 11.46, 48.11) +     // 8: kept (its twin was outside)
                          row("NR", 4, 11.47, 48.11),      // 9: duplicate of line 8
                      f);
  EXPECT_EQ(r.counts, (StationFileCounts{8, 2, 2, 2, 2, true}));
  ASSERT_EQ(r.towers.size(), 2u);
  EXPECT_EQ(r.towers[0].id, "LTE-262-1-4711-1");
  EXPECT_EQ(r.towers[0].line, 2u);
  EXPECT_DOUBLE_EQ(r.towers[0].lon_deg, 11.46);  // the first row is the one kept
  EXPECT_EQ(r.towers[1].id, "NR-262-1-4711-4");
  EXPECT_EQ(r.towers[1].line, 8u);
  EXPECT_EQ(summary_line(r.counts),
            "8 rows: 2 kept inside the area, 6 skipped: other radio 2, outside 2, duplicate 2");
  EXPECT_EQ(summary_line(read(row("LTE", 1, 11.46, 48.11)).counts),
            "1 rows: 1 kept inside the area, 0 skipped");
}

TEST(StationFile, UnknownRadioInTheFilterIsMisuse) {
  StationFileFilter f;
  f.radios = {"LTE", "5G"};
  EXPECT_THROW(read(row("LTE", 1, 11.46, 48.11), f), std::invalid_argument);
}

TEST(StationFile, ReadsFromAFileAndNamesAMissingOne) {
  const testing::TempDir dir;
  const auto p = dir.write("towers.csv", kHeader + row("LTE", 1, 11.46, 48.11));
  const auto r = read_opencellid(p, kFrame, {});
  EXPECT_EQ(r.counts.kept, 1u);
  try {
    read_opencellid(dir.path() / "missing.csv", kFrame, {}, "missing.csv");
    FAIL() << "no error";
  } catch (const StationFileError& e) {
    EXPECT_STREQ(e.what(), "missing.csv: cannot open the file");
    EXPECT_EQ(e.line(), 0u);
  }
  // The error is an InputError (the CLI's exit 2) with file() = file:line.
  try {
    read(row_with(7, "x"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "towers.csv:1");
    EXPECT_EQ(e.pointer(), "");  // no JSON pointer in a CSV
    EXPECT_EQ(e.message(), "lat: expected a number in [-90, 90], got \"x\"");
    const auto& s = dynamic_cast<const StationFileError&>(e);
    EXPECT_EQ(s.path(), "towers.csv");
    EXPECT_EQ(s.line(), 1u);
    EXPECT_EQ(s.column(), "lat");
  }
}

TEST(StationFile, ManyRowsAcrossBlockBoundaries) {
  // 5000 rows (~400 KB, several 64 KiB blocks, so fields and CRLFs straddle block ends); every
  // 7th a duplicate, the error on the last line still has its exact line number.
  std::string text = kHeader;
  for (int i = 0; i < 5000; ++i) {
    const int cell = i % 7 == 6 ? i - 1 : i;
    text += row(cell % 2 ? "LTE" : "GSM", cell, 11.46, 48.11);
  }
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto r = read(crlf);
  EXPECT_EQ(r.counts.rows, 5000u);
  EXPECT_EQ(r.counts.duplicate + r.counts.kept, 5000u);
  EXPECT_EQ(r.counts.duplicate, 5000u / 7);
  EXPECT_EQ(error_of(crlf + row_with(4, "-3")),
            "towers.csv:5002: cell: expected an integer in [0, 68719476735], got \"-3\"");
}

TEST(StationFile, ExampleTowerFileGivesTheDefaultMissionsGroundStations) {
  // data/towers-example.csv (tests/mission/make_example_towers.cpp) over the default mission's
  // area at SPEC's example origin: only the 10 ground stations survive the filters.
  const Mission m = read_mission(UAVPLAN_SOURCE_DIR "/data/default.json");
  StationFileFilter f;
  f.radios = {"LTE", "NR"};
  f.inside = [&](const Eigen::Vector2d& p) {
    return geometry::macro_cell_of_checked(m.grid, p).has_value();
  };
  const auto r = read_opencellid(UAVPLAN_SOURCE_DIR "/data/towers-example.csv", kFrame, f,
                                 "towers-example.csv");
  EXPECT_EQ(r.counts, (StationFileCounts{300, 10, 120, 150, 20, true}));
  EXPECT_EQ(summary_line(r.counts),
            "300 rows: 10 kept inside the area, 290 skipped: other radio 120, outside 150, "
            "duplicate 20");
  std::vector<Eigen::Vector2d> ground;
  for (const auto& b : m.base_stations)
    if (b.type == channel::StationType::ground) ground.push_back(b.position_m.head<2>());
  ASSERT_EQ(r.towers.size(), ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i)
    EXPECT_LT((r.towers[i].position_m - ground[i]).norm(), 0.1) << r.towers[i].id;
}

}  // namespace
}  // namespace uavplan::mission
