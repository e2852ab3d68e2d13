#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/error.h"
#include "sim/world/builtin_tracks.h"
#include "sim/world/track.h"
#include "sim/world/track_spec.h"

namespace {

using namespace lmsim::world;

std::string message_of(const std::string& text, const std::string& source = "tracks/x.json") {
  try {
    Track::from_json_text(text, source);
  } catch (const lmsim::SimError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kOne = R"({"type": "straight", "length_cm": 100})";

std::string with_segments(const std::string& segments, const std::string& extra = "") {
  return "{" + extra + "\"segments\": [" + segments + "]}";
}

TEST(WorldTrackJson, DefaultsAndComments) {
  const Track t = Track::from_json_text(
      with_segments(R"({"type": "straight", "length_cm": 100, "note": "comments go anywhere"})",
                    R"("description": "the shortest track", )"),
      "mem");
  EXPECT_EQ(t.name(), "track");
  EXPECT_EQ(t.line_width_cm(), 2.0);
  EXPECT_EQ(t.start().x_cm, 0);
  EXPECT_EQ(t.start().y_cm, 0);
  EXPECT_EQ(t.start().heading_rad, 0);
  EXPECT_TRUE(t.obstacles().empty());
  EXPECT_DOUBLE_EQ(t.length_cm(), 100);
}

TEST(WorldTrackJson, ReadsEveryKey) {
  const Track t = Track::from_json_text(R"({
    "name": "demo", "line_width_cm": 2.5,
    "start": {"x_cm": 10, "y_cm": -20, "heading_deg": 90},
    "segments": [{"type": "straight", "length_cm": 100}, {"type": "arc", "radius_cm": 20, "angle_deg": -45}],
    "obstacles": [{"at_cm": 50, "offset_cm": 3, "width_cm": 12, "depth_cm": 8}]})",
                                        "mem");
  EXPECT_EQ(t.name(), "demo");
  EXPECT_EQ(t.line_width_cm(), 2.5);
  EXPECT_NEAR(t.start().heading_rad, kPi / 2, 1e-12);
  ASSERT_EQ(t.segments().size(), 2u);
  EXPECT_NEAR(t.segments()[1].spec.angle_rad, -kPi / 4, 1e-12);
  ASSERT_EQ(t.obstacles().size(), 1u);
  EXPECT_EQ(t.obstacles()[0].offset_cm, 3);
  EXPECT_EQ(t.obstacles()[0].width_cm, 12);
  EXPECT_EQ(t.obstacles()[0].depth_cm, 8);
}

TEST(WorldTrackJson, FileNameIsTheDefaultName) {
  const std::string path = testing::TempDir() + "/world_json_my_loop.json";
  std::ofstream(path) << with_segments(kOne);
  EXPECT_EQ(Track::from_file(path).name(), "world_json_my_loop");
  EXPECT_EQ(Track::load(path).name(), "world_json_my_loop");
}

// Every kind of bad input: the message starts with the source and names the key
// path, what was expected and what was found.
TEST(WorldTrackJson, ErrorMessageTable) {
  struct Case { std::string text; std::vector<std::string> parts; };
  const std::string two = std::string(kOne) + ", ";
  const Case cases[] = {
      {"[1, 2]", {"expected a JSON object at the top level, got [1,2]"}},
      {"{}", {"segments: missing, expected a non-empty array"}},
      {R"({"segments": []})", {"segments: expected a non-empty array of segments, got []"}},
      {R"({"segments": {"type": "straight"}})", {"segments: expected a non-empty array"}},
      {with_segments("5"), {"segments[0]: expected an object, got 5"}},
      {with_segments(R"({"length_cm": 10})"), {"segments[0].type: missing, expected \"straight\" or \"arc\""}},
      {with_segments(two + R"({"type": "spiral"})"), {"segments[1].type: expected \"straight\" or \"arc\", got \"spiral\""}},
      {with_segments(R"({"type": "straight"})"), {"segments[0].length_cm: missing, expected a number > 0"}},
      {with_segments(R"({"type": "straight", "length_cm": "long"})"),
       {"segments[0].length_cm: expected a number > 0, got \"long\""}},
      {with_segments(R"({"type": "straight", "length_cm": 0})"), {"segments[0].length_cm: expected a number > 0, got 0"}},
      {with_segments(two + two + R"({"type": "arc", "radius_cm": -5, "angle_deg": 90})"),
       {"segments[2].radius_cm: expected a number > 0, got -5"}},
      {with_segments(R"({"type": "arc", "radius_cm": 0.5, "angle_deg": 90})"),
       {"segments[0].radius_cm: expected a number >= 1 (half of line_width_cm), got 0.5"}},
      {with_segments(R"({"type": "arc", "radius_cm": 20})"), {"segments[0].angle_deg: missing, expected a non-zero number"}},
      {with_segments(R"({"type": "arc", "radius_cm": 20, "angle_deg": 0})"),
       {"segments[0].angle_deg: expected a non-zero number in [-360, 360], got 0"}},
      {with_segments(R"({"type": "arc", "radius_cm": 20, "angle_deg": 400})"), {"segments[0].angle_deg:", "got 400"}},
      {with_segments(R"({"type": "arc", "radius_cm": true, "angle_deg": 90})"),
       {"segments[0].radius_cm: expected a number > 0, got true"}},
      {with_segments(kOne, R"("line_width_cm": 12, )"), {"line_width_cm: expected a number in (0, 10], got 12"}},
      {with_segments(kOne, R"("line_width_cm": 0, )"), {"line_width_cm: expected a number in (0, 10], got 0"}},
      {with_segments(kOne, R"("line_width_cm": null, )"), {"line_width_cm: expected a number in (0, 10], got null"}},
      {with_segments(kOne, R"("name": 5, )"), {"name: expected a string, got 5"}},
      {with_segments(kOne, R"("start": [0, 0], )"), {"start: expected an object with x_cm, y_cm and heading_deg"}},
      {with_segments(kOne, R"("start": {"x_cm": 0, "y_cm": 0}, )"), {"start.heading_deg: missing, expected a number"}},
      {with_segments(kOne, R"("start": {"x_cm": "a", "y_cm": 0, "heading_deg": 0}, )"),
       {"start.x_cm: expected a number, got \"a\""}},
      {with_segments(kOne, R"("obstacles": {}, )"), {"obstacles: expected an array, got {}"}},
      {with_segments(kOne, R"("obstacles": [3], )"), {"obstacles[0]: expected an object, got 3"}},
      {with_segments(kOne, R"("obstacles": [{"width_cm": 5}], )"), {"obstacles[0].at_cm: missing, expected a number >= 0"}},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50}, {"at_cm": 900}], )"),
       {"obstacles[1].at_cm: 900 is beyond the end of the track (100.0 cm)"}},
      {with_segments(kOne, R"("obstacles": [{"at_cm": -3}], )"), {"obstacles[0].at_cm: expected a number >= 0, got -3"}},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "width_cm": 0}], )"),
       {"obstacles[0].width_cm: expected a number > 0, got 0"}},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "depth_cm": -1}], )"),
       {"obstacles[0].depth_cm: expected a number > 0, got -1"}},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "offset_cm": "left"}], )"),
       {"obstacles[0].offset_cm: expected a number, got \"left\""}},
      {"{\n  \"segments\": [\n    {\"type\" \"arc\"}\n  ]\n}", {"not valid JSON at line 3, column ", "syntax error"}},
      {"", {"not valid JSON at line 1, column 1: "}},
      {with_segments(R"({"type": "straight", "length_cm": 1e999})"), {"not valid JSON: ", "overflow"}},
  };
  for (const Case& c : cases) {
    const std::string m = message_of(c.text);
    EXPECT_EQ(m.rfind("tracks/x.json: ", 0), 0u) << m;
    for (const std::string& part : c.parts) EXPECT_NE(m.find(part), std::string::npos) << "want: " << part << "\ngot:  " << m;
  }
}

// issue 15: unknown keys ran silently on the defaults (`line_widht_cm`,
// `offset`, `width`); each is refused with its path and the likely key.
TEST(WorldTrackJson, UnknownKeysAreRefusedWithTheLikelyOne) {
  struct Case { std::string text, message; };
  const Case cases[] = {
      {with_segments(kOne, R"("line_widht_cm": 3, )"),
       "tracks/x.json: line_widht_cm: unknown key (did you mean line_width_cm?); expected name, line_width_cm, start, "
       "segments, obstacles (or description, note)"},
      {with_segments(kOne, R"("width": 3, )"), "tracks/x.json: width: unknown key (did you mean line_width_cm?);"},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "offset": 3}], )"),
       "tracks/x.json: obstacles[0].offset: unknown key (did you mean offset_cm?); expected at_cm, offset_cm, width_cm, "
       "depth_cm (or description, note)"},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "width": 3}], )"),
       "tracks/x.json: obstacles[0].width: unknown key (did you mean width_cm?)"},
      {with_segments(R"({"type": "straight", "length_cm": 100, "radius_cm": 5})"),
       "tracks/x.json: segments[0].radius_cm: unknown key; expected type, length_cm (or description, note)"},
      {with_segments(R"({"type": "arc", "radius_cm": 20, "angle": 90})"),
       "tracks/x.json: segments[0].angle: unknown key (did you mean angle_deg?)"},
      {with_segments(kOne, R"("start": {"x_cm": 0, "y_cm": 0, "heading_deg": 0, "z_cm": 1}, )"),
       "tracks/x.json: start.z_cm: unknown key (did you mean x_cm?)"},
      {R"({"segmens": []})", "tracks/x.json: segmens: unknown key (did you mean segments?)"},
  };
  for (const Case& c : cases) EXPECT_EQ(message_of(c.text).rfind(c.message, 0), 0u) << message_of(c.text);
}

// issue 14: 80 000 nested '[' crashed (SIGSEGV) while the error was printed.
TEST(WorldTrackJson, DeepNestingIsRefusedQuickly) {
  EXPECT_EQ(message_of(std::string(80000, '[')),
            "tracks/x.json: not valid JSON at line 1, column 33: nested more than 32 levels deep");
  EXPECT_EQ(message_of(R"({"name": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[", )" + with_segments(kOne).substr(1)),
            "(no error)");  // brackets inside a string do not count
  EXPECT_EQ(message_of(R"({"note": )" + std::string(20, '[') + std::string(20, ']') + ", " + with_segments(kOne).substr(1)),
            "(no error)");
}

// issue 14: `length_cm` 1e308 never ended; a radius or start of 1e300 was accepted.
TEST(WorldTrackJson, SizesStopAtAKilometre) {
  struct Case { std::string text, message; };
  const Case cases[] = {
      {with_segments(R"({"type": "straight", "length_cm": 1e308})"),
       "tracks/x.json: segments[0].length_cm: expected a number <= 100000 (1 km), got 1e+308"},
      {with_segments(R"({"type": "arc", "radius_cm": 1e300, "angle_deg": 90})"),
       "tracks/x.json: segments[0].radius_cm: expected a number <= 100000 (1 km), got 1e+300"},
      {with_segments(kOne, R"("start": {"x_cm": 1e300, "y_cm": 0, "heading_deg": 0}, )"),
       "tracks/x.json: start.x_cm: expected a number in [-100000, 100000], got 1e+300"},
      {with_segments(kOne, R"("start": {"x_cm": 0, "y_cm": -1e300, "heading_deg": 0}, )"),
       "tracks/x.json: start.y_cm: expected a number in [-100000, 100000], got -1e+300"},
      {with_segments(kOne, R"("start": {"x_cm": 0, "y_cm": 0, "heading_deg": 1e300}, )"),
       "tracks/x.json: start.heading_deg: expected a number in [-360, 360], got 1e+300"},
      {with_segments(R"({"type": "straight", "length_cm": 60000}, {"type": "straight", "length_cm": 60000})"),
       "tracks/x.json: segments: 120000 cm of track, at most 100000 (1 km)"},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "width_cm": 1e300}], )"),
       "tracks/x.json: obstacles[0].width_cm: expected a number in [0, 1000], got 1e+300"},
      {with_segments(kOne, R"("obstacles": [{"at_cm": 50, "offset_cm": -2000}], )"),
       "tracks/x.json: obstacles[0].offset_cm: expected a number in [-1000, 1000], got -2000"},
  };
  for (const Case& c : cases) EXPECT_EQ(message_of(c.text), c.message);
  EXPECT_EQ(message_of(with_segments(R"({"type": "straight", "length_cm": 100000})")), "(no error)");
}

// issue 15: `--track oval` with a folder named oval said "not valid JSON at line 1".
TEST(WorldTrackJson, AFolderIsNotATrackFile) {
  const std::string dir = testing::TempDir() + "/world_json_oval";
  std::filesystem::create_directories(dir);
  for (const std::string& name : {dir, dir + "/"}) {
    try {
      Track::load(name);
      ADD_FAILURE() << "no error";
    } catch (const lmsim::SimError& e) {
      EXPECT_EQ(std::string(e.what()), name + ": a folder, not a track file (built-in tracks: paper, curves15, straight, obstacle, oval)");
    }
  }
}

TEST(WorldTrackJson, LongTrackLengthInMessage) {
  // The brief's example: 612.4 cm of track, obstacle at 900.
  const std::string text = with_segments(R"({"type": "straight", "length_cm": 612.4})", R"("obstacles": [{"at_cm": 900}], )");
  EXPECT_NE(message_of(text).find("obstacles[0].at_cm: 900 is beyond the end of the track (612.4 cm)"), std::string::npos);
}

TEST(WorldTrackJson, UnknownNamesListTheBuiltIns) {
  for (const auto& call : {+[] { Track::builtin("nope"); }, +[] { Track::load("nope"); }}) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const lmsim::SimError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("\"nope\""), std::string::npos) << m;
      EXPECT_NE(m.find("paper, curves15, straight, obstacle, oval"), std::string::npos) << m;
    }
  }
  EXPECT_THROW(Track::load("/no/such/dir/track.json"), lmsim::SimError);
  try {
    Track::from_file("/no/such/track.json");
  } catch (const lmsim::SimError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/no/such/track.json: ", 0), 0u) << e.what();
  }
}

TEST(WorldTrackJson, FromSpecValidatesToo) {
  TrackSpec spec;
  spec.segments = {SegmentSpec::straight(100), SegmentSpec::arc(-5, 90)};
  try {
    Track::from_spec(spec, "code");
    ADD_FAILURE() << "no error";
  } catch (const lmsim::SimError& e) {
    EXPECT_STREQ(e.what(), "code: segments[1].radius_cm: expected a number > 0, got -5");
  }
}

}  // namespace
