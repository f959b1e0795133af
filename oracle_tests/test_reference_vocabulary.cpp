// Shared vocabulary: exact JSON numbers, outward decimal rounding, the result schema round trip, SHA-256,
// the boundary-walk topology and the optimal assignment.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>

#include "reference/checker/checker.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/topology/medial_topology.hpp"
#include "reference/numbers/rational.hpp"
#include "reference/core/sha256.hpp"

using namespace gsm;

TEST_CASE("JSON numbers are the exact decimals they spell") {
  const JsonValue v = parse_json_text(R"({"a": [0.1, 1e-3, -2.5E2, 12345678901234567890123, "7/3"]})", "test");
  const auto& a = v.find("a")->items;
  Rational q;
  REQUIRE(parse_rational(a[0].text, false, q));
  CHECK(q == Rational(1, 10));
  REQUIRE(parse_rational(a[1].text, false, q));
  CHECK(q == Rational(1, 1000));
  REQUIRE(parse_rational(a[2].text, false, q));
  CHECK(q == Rational(-250));
  REQUIRE(parse_rational(a[3].text, false, q));
  CHECK(q == Rational(mpz_class("12345678901234567890123")));
  REQUIRE(parse_rational(a[4].text, true, q));
  CHECK(q == Rational(7, 3));
  CHECK_FALSE(parse_rational("1e999", false, q));
  CHECK_FALSE(parse_rational("1/0", true, q));
  CHECK_FALSE(parse_rational("nan", true, q));
  CHECK_THROWS_AS(parse_json_text("{\"a\": [1, 2", "broken"), InputError);
}

TEST_CASE("decimal bounds are rounded outward") {
  const Rational third(1, 3);
  CHECK(to_decimal_down(third, 5) == "3.3333e-1");
  CHECK(to_decimal_up(third, 5) == "3.3334e-1");
  CHECK(to_decimal_down(-third, 5) == "-3.3334e-1");
  Rational lo, hi;
  REQUIRE(parse_rational(to_decimal_down(third, 40), false, lo));
  REQUIRE(parse_rational(to_decimal_up(third, 40), false, hi));
  CHECK(lo < third);
  CHECK(third < hi);
  CHECK(to_decimal_down(Rational(5, 2), 10) == "2.5");
  CHECK(to_double_down(Rational(1, 10)) < to_double_up(Rational(1, 10)));
}

TEST_CASE("gsm.medial/1 survives a round trip and names a malformed field") {
  MedialResult r;
  r.mode = "exact";
  r.diagonal = 2;
  TransitionPoint p;
  p.type = PointType::distance_critical;
  p.role = Role::sink;
  p.center = {0.5, -0.25};
  p.radius = 1;
  p.feet = {{0, {0, 1}}, {2, {0, -1}}};
  p.enclosure = Enclosure{{DecimalInterval{"0.4", "0.6"}, DecimalInterval{"-0.3", "-0.2"}}, {"0.9", "1.1"}, {}};
  r.points.push_back(p);
  canonicalize(r);
  r.edges.push_back({"D0", "D0", {{0, 0, 1, 0, 2}}});
  const MedialResult back = medial_result_from_json_text(to_json_text(r), "t");
  REQUIRE(back.points.size() == 1);
  CHECK(back.points[0].id == "D0");
  CHECK(back.points[0].role == Role::sink);
  CHECK(back.points[0].enclosure->radius.hi == "1.1");
  CHECK(back.edges.at(0).samples.at(0)[4] == 2);
  CHECK_THROWS_WITH_AS(medial_result_from_json_text(R"({"schema":"gsm.medial/1","points":[{"type":"end"}]})", "cand.json"),
                       "cand.json: points[0].center: missing", InputError);
  CHECK_THROWS_WITH_AS(medial_result_from_json_text(R"({"schema":"gsm.medial/1","points":[{"type":"corner","center":[0,0],"radius":1}]})", "c"),
                       "c: points[0].type: unknown type \"corner\"", InputError);
}

TEST_CASE("SHA-256 matches the FIPS 180-4 examples") {
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Digests written by coreutils' sha256sum, an implementation independent of OpenSSL: lengths around the 55/56-byte
// padding boundary and the 64-byte block, and bytes that are not text (NUL, 0x80, 0xff).
TEST_CASE("SHA-256 agrees with coreutils sha256sum at the padding boundaries and on binary bytes") {
  CHECK(sha256_hex(std::string(55, 'x')) == "d5e285683cd4efc02d021a5c62014694958901005d6f71e89e0989fac77e4072");
  CHECK(sha256_hex(std::string(56, 'x')) == "04c26261370ee7541549d16dee320c723e3fd14671e66a099afe0a377c16888e");
  CHECK(sha256_hex(std::string(63, 'x')) == "75220b47218278e656f2013bb8f0c455a25eaf01e86c64924e9d48d89776d6f2");
  CHECK(sha256_hex(std::string(64, 'x')) == "7ce100971f64e7001e8fe5a51973ecdfe1ced42befe7ee8d5fd6219506b5393c");
  CHECK(sha256_hex(std::string(65, 'x')) == "9537c5fdf120482f7d58d25e9ed583f52c02b4e304ea814db1633ad565aed7e9");
  std::string all_bytes;
  for (int repeat = 0; repeat < 3; ++repeat)
    for (int b = 0; b < 256; ++b) all_bytes += static_cast<char>(b);
  CHECK(sha256_hex(all_bytes) == "f3a25aa93aa2fbba28d79260535bbd6a5eb0fc1c24a8b0f04e12b484c1dfe363");
}

// The golden files were written with the former hand-written SHA-256: the library must reproduce every digest.
TEST_CASE("SHA-256 reproduces the digest every golden file records for its curve") {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(GSM_FIXTURES) + "/curves")) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".golden.json")) continue;
    const JsonValue golden = parse_json_text(read_text_file(entry.path().string()), name);
    const std::string curve = entry.path().parent_path().string() + "/" + golden.find("curve")->text;
    CAPTURE(name);
    CHECK(sha256_hex(read_text_file(curve)) == golden.find("curve_sha256")->text);
    ++checked;
  }
  CHECK(checked >= 20);
}

namespace {
TransitionPoint point(PointType type, std::vector<double> us) {
  TransitionPoint p;
  p.type = type;
  Enclosure e;
  for (double u : us) {
    p.feet.push_back({u, {0, 0}});
    const std::string s = std::to_string(u);
    e.feet.push_back({{s, s}, {}});
  }
  p.enclosure = e;
  return p;
}
}  // namespace

TEST_CASE("the boundary walk of an ellipse gives the path E0 - D0 - E1") {
  MedialResult r;
  r.points = {point(PointType::end, {2}), point(PointType::end, {6}), point(PointType::distance_critical, {0, 4})};
  canonicalize(r);
  const TourTopology t = tour_topology(r, Rational(8));
  REQUIRE_MESSAGE(t.valid, t.reason);
  CHECK(t.edges.size() == 2);
  for (const auto& e : t.edges) CHECK((r.points[e.from].type == PointType::distance_critical) != (r.points[e.to].type == PointType::distance_critical));
}

TEST_CASE("the boundary walk of the dumbbell is a tree with the right degrees") {
  // Feet from ../shared/oracle-examples/dumbbell.expected.json.
  MedialResult r;
  r.points = {point(PointType::end, {3}), point(PointType::end, {7}), point(PointType::end, {9}), point(PointType::end, {1}),
              point(PointType::junction, {2, 4.244333102160286, 11.755666897839715}),
              point(PointType::junction, {5.755666897839714, 8, 10.244333102160287}),
              point(PointType::distance_critical, {5, 11})};
  canonicalize(r);
  const TourTopology t = tour_topology(r, Rational(12));
  REQUIRE_MESSAGE(t.valid, t.reason);
  CHECK(t.edges.size() == 6);
  std::map<std::string, int> degree;
  for (const auto& e : t.edges) {
    ++degree[r.points[e.from].id];
    ++degree[r.points[e.to].id];
  }
  CHECK(degree["J0"] == 3);
  CHECK(degree["J1"] == 3);
  CHECK(degree["D0"] == 2);
  CHECK(degree["E0"] == 1);
}

TEST_CASE("a boundary walk that is no tree is refused with the reason") {
  MedialResult r;
  r.points = {point(PointType::end, {1}), point(PointType::end, {2}), point(PointType::end, {3})};
  canonicalize(r);
  const TourTopology t = tour_topology(r, Rational(4));
  CHECK_FALSE(t.valid);
  CHECK(t.reason.find("tree") != std::string::npos);
  MedialResult same;
  same.points = {point(PointType::end, {1}), point(PointType::distance_critical, {1, 3})};
  canonicalize(same);
  CHECK(tour_topology(same, Rational(4)).reason.find("cannot be separated") != std::string::npos);
}

TEST_CASE("optimal assignment finds the minimum-cost matching, rectangular too") {
  const std::vector<std::vector<double>> cost = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  const auto a = optimal_assignment(cost);
  CHECK(cost[0][a[0]] + cost[1][a[1]] + cost[2][a[2]] == 5);
  const auto wide = optimal_assignment({{9, 1, 9, 9}, {1, 9, 9, 9}});
  CHECK(wide[0] == 1);
  CHECK(wide[1] == 0);
  const auto tall = optimal_assignment({{5}, {1}, {7}});
  CHECK(tall[1] == 0);
  CHECK(tall[0] == -1);
  CHECK(tall[2] == -1);
}
