// Two triangulations of one shape give corresponding GSMs (the paper's Figure 9): ../shared/meshes/kitten.off
// (67224 faces) and kitten-2500.off (5000, decimated), each through `gsm run MESH --auto` at the defaults, checked from
// the written files. --auto pins the two ends of a geodesic diameter; on these two meshes they are the same two points
// of the shape with f reversed (kitten-2500's f = 0 pin lies where kitten's f = 1 pin does), so only what does not
// depend on the direction of f is compared: both complete (nothing unresolved, no gap, chi 0 as the genus-1 solid),
// the slices' events the handle alone (one split, one merge, no hole event: kitten-2500's tail has a dent thinner
// than the slice spacing, which gsm slices no longer gives levels of its own), the handle as long in f, its thinner
// branch one curve element over most of it, the body (the longer stretch of f beyond the handle) swept by one sheet, the
// sheets' total area (relative to the diagonal) alike, and the sheets of 2 % of that area or more corresponding one
// to one in their order along the sweep with areas within a factor 2 (the smaller ones are listed).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "oracle_tests/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using gsm::testing::fresh_scratch;
using gsm::testing::run_cli;
using Json = nlohmann::json;

const fs::path shared = fs::path(GSM_SHARED) / "meshes";

Json read_json(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE_MESSAGE(in, "cannot read " << p.string());
  return Json::parse(in);
}

struct KittenRun {
  Json gsm, manifest;
  double handle_begin = 0, handle_end = 0;  // levels of the handle's split and merge
};

KittenRun run_kitten(const std::string& file) {
  const fs::path out = fresh_scratch("sweep-kitten", file);
  const std::string cmd = "run " + (shared / file).string() + " --auto -o " + (out / "run").string();
  const auto run = run_cli(cmd);
  REQUIRE_MESSAGE(run.exit_code == 0, "gsm " << cmd << " failed: " << run.err);
  KittenRun k;
  k.gsm = read_json(out / "run" / "gsm.json");
  k.manifest = read_json(out / "run" / "slices" / "manifest.json");
  std::map<std::string, int> events;
  for (const auto& e : k.manifest["events"]) {
    ++events[e["kind"].get<std::string>()];
    const double level = k.manifest["slices"][e["between"][0].get<int>()]["value"].get<double>();
    (e["kind"] == "split" ? k.handle_begin : k.handle_end) = level;
  }
  INFO(file << " events: " << k.manifest["events"].dump());
  CHECK(events == std::map<std::string, int>{{"merge", 1}, {"split", 1}});
  if (k.handle_begin > k.handle_end) std::swap(k.handle_begin, k.handle_end);
  return k;
}

double total_sheet_area(const Json& gsm) {
  double area = 0;
  for (const auto& s : gsm["sheets"]) area += s["area"].get<double>();
  return area / std::pow(gsm["diagonal"].get<double>(), 2);
}

// The f range covered by curve elements inside [lo, hi], over hi - lo.
double curve_cover(const Json& gsm, double lo, double hi) {
  double covered = 0;
  for (const auto& c : gsm["curves"]) {
    const double a = std::max(lo, c["levels"][0].get<double>()), b = std::min(hi, c["levels"][1].get<double>());
    covered += std::max(0.0, b - a);
  }
  return covered / (hi - lo);
}

// The body: the slices beyond the handle on the side where f runs longer (on both meshes the body is longer than the
// head along the diameter), those with edges. Whether one sheet spans all of them (kitten's slice 7, a near-circle
// between one-edge slices, cut it into three: sheet, curve element, sheet).
bool body_is_one_sheet(const KittenRun& k) {
  const auto& slices = k.manifest["slices"];
  const double lo = slices.front()["value"].get<double>(), hi = slices.back()["value"].get<double>();
  const bool body_below = k.handle_begin - lo > hi - k.handle_end;
  int first = -1, last = -1;
  for (const auto& s : k.gsm["slices"]) {
    const double v = s["value"].get<double>();
    if (body_below ? v > k.handle_begin : v <= k.handle_end) continue;
    bool edges = false;
    for (const auto& c : s["components"]) edges = edges || c["edges"].get<int>() > 0;
    if (!edges) continue;
    const int index = s["index"].get<int>();
    if (first < 0) first = index;
    last = index;
  }
  INFO("body slices with edges " << first << " to " << last);
  REQUIRE(first >= 0);
  for (const auto& sheet : k.gsm["sheets"])
    if (sheet["slices"][0].get<int>() <= first && sheet["slices"][1].get<int>() >= last) return true;
  return false;
}

// The sheets of at least 2 % of the total sheet area, as (where the sweep enters them, area / diagonal^2), ordered
// along the sweep run from the body's end (f or 1 - f), ties by area; the smaller ones are listed in `small`.
std::vector<std::pair<double, double>> large_sheets(const KittenRun& k, std::ostringstream& small) {
  const auto& slices = k.manifest["slices"];
  const double lo = slices.front()["value"].get<double>(), hi = slices.back()["value"].get<double>();
  const bool body_below = k.handle_begin - lo > hi - k.handle_end;
  std::map<int, double> level;
  for (const auto& s : k.gsm["slices"]) level[s["index"].get<int>()] = s["value"].get<double>();
  const double diagonal2 = std::pow(k.gsm["diagonal"].get<double>(), 2), total = total_sheet_area(k.gsm) * diagonal2;
  std::vector<std::pair<double, double>> out;
  for (const auto& sheet : k.gsm["sheets"]) {
    const double area = sheet["area"].get<double>();
    const double a = level.at(sheet["slices"][0].get<int>()), b = level.at(sheet["slices"][1].get<int>());
    const double enters = body_below ? std::min(a, b) : 1 - std::max(a, b);
    if (area >= 0.02 * total) out.push_back({enters, area / diagonal2});
    else small << " " << area / diagonal2 << " (slices " << sheet["slices"].dump() << ")";
  }
  // Sheets entered within f 0.01 of each other (the branches of one junction) are ordered by area.
  std::sort(out.begin(), out.end());
  for (std::size_t i = 0; i < out.size();) {
    std::size_t j = i + 1;
    while (j < out.size() && out[j].first - out[i].first < 0.01) ++j;
    std::sort(out.begin() + i, out.begin() + j, [](const auto& x, const auto& y) { return x.second > y.second; });
    i = j;
  }
  return out;
}

}  // namespace

TEST_CASE("kitten and kitten-2500 give corresponding GSMs") {
  if (!fs::exists(shared / "kitten.off") || !fs::exists(shared / "kitten-2500.off")) {
    MESSAGE("../shared/meshes/kitten.off or kitten-2500.off NOT found (" << shared.string() << "): nothing compared");
    return;
  }
  const KittenRun fine = run_kitten("kitten.off"), coarse = run_kitten("kitten-2500.off");
  for (const KittenRun* k : {&fine, &coarse}) {
    INFO(k->gsm["input"].get<std::string>() << " counts " << k->gsm["counts"].dump());
    CHECK(k->gsm["unresolved"].empty());
    CHECK(k->gsm["gaps"].empty());
    CHECK(k->gsm["counts"]["euler_characteristic"].get<int>() == 0);
    CHECK(k->gsm["counts"]["sheets"].get<int>() <= 10);  // kitten-2500 gave 15, 5 of them each within f 0.00003
    // The handle's thinner branch (the tail) is a curve element over most of the handle.
    CHECK(curve_cover(k->gsm, k->handle_begin, k->handle_end) > 0.75);
    // One curve element, not cut by a one-slice sheet (kitten's slice 39 before near_circle_point).
    int tail_curves = 0;
    for (const auto& c : k->gsm["curves"])
      tail_curves += c["levels"][0].get<double>() < k->handle_end && c["levels"][1].get<double>() > k->handle_begin;
    CHECK(tail_curves == 1);
    CHECK(body_is_one_sheet(*k));
  }
  // The handle spans as much of f on both (0.179 and 0.178: f is the same function up to the pins' regions).
  CHECK(std::abs((fine.handle_end - fine.handle_begin) - (coarse.handle_end - coarse.handle_begin)) < 0.03);
  const double fine_area = total_sheet_area(fine.gsm), coarse_area = total_sheet_area(coarse.gsm);
  INFO("total sheet area / diagonal^2: kitten " << fine_area << ", kitten-2500 " << coarse_area);
  CHECK(std::abs(fine_area - coarse_area) < 0.2 * std::max(fine_area, coarse_area));
  std::ostringstream fine_small, coarse_small;
  const auto fine_large = large_sheets(fine, fine_small), coarse_large = large_sheets(coarse, coarse_small);
  MESSAGE("sheets under 2 % of the sheet area (area / diagonal^2): kitten" << fine_small.str() << "; kitten-2500" << coarse_small.str());
  REQUIRE(fine_large.size() == coarse_large.size());
  for (std::size_t i = 0; i < fine_large.size(); ++i) {
    INFO("large sheet " << i << " along the sweep: kitten " << fine_large[i].second << ", kitten-2500 " << coarse_large[i].second);
    CHECK(fine_large[i].second < 2 * coarse_large[i].second);
    CHECK(coarse_large[i].second < 2 * fine_large[i].second);
  }
}
