// Two triangulations of one shape give corresponding GSMs (the paper's Figure 9): ../shared/meshes/kitten.off
// (67224 faces) and kitten-2500.off (5000, decimated), each through `gsm run MESH --auto` at the defaults, checked from
// the written files. --auto pins the two ends of a geodesic diameter; on these two meshes they are the same two points
// of the shape with f reversed (kitten-2500's f = 0 pin lies where kitten's f = 1 pin does), so only what does not
// depend on the direction of f is compared: both complete (nothing unresolved, no gap, chi 0 as the genus-1 solid),
// the slices' events the handle alone (one split, one merge, no hole event: kitten-2500's tail has a dent thinner
// than the slice spacing, which gsm slices no longer gives levels of its own), the handle as long in f, its thinner
// branch one curve element over most of it, the body (the longer stretch of f beyond the handle) swept by one sheet, the
// sheets' total area (relative to the diagonal) alike, and every sheet corresponding one to one in their order along
// the sweep with areas within a factor 2 (kitten-2500's tail was one edge for five slices after the handle's split,
// two small sheets more, before the near_circle_run rule).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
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
  int begin_above = 0, end_above = 0;        // the slices just above them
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
    (e["kind"] == "split" ? k.begin_above : k.end_above) = e["between"][1].get<int>();
  }
  INFO(file << " events: " << k.manifest["events"].dump());
  CHECK(events == std::map<std::string, int>{{"merge", 1}, {"split", 1}});
  if (k.handle_begin > k.handle_end) std::swap(k.handle_begin, k.handle_end), std::swap(k.begin_above, k.end_above);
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

// The sheets as (where the sweep enters them, area / diagonal^2), ordered along the sweep run from the body's end (f or
// 1 - f), ties by area.
std::vector<std::pair<double, double>> sheets_along_sweep(const KittenRun& k) {
  const auto& slices = k.manifest["slices"];
  const double lo = slices.front()["value"].get<double>(), hi = slices.back()["value"].get<double>();
  const bool body_below = k.handle_begin - lo > hi - k.handle_end;
  std::map<int, double> level;
  for (const auto& s : k.gsm["slices"]) level[s["index"].get<int>()] = s["value"].get<double>();
  const double diagonal2 = std::pow(k.gsm["diagonal"].get<double>(), 2);
  std::vector<std::pair<double, double>> out;
  for (const auto& sheet : k.gsm["sheets"]) {
    const double area = sheet["area"].get<double>();
    const double a = level.at(sheet["slices"][0].get<int>()), b = level.at(sheet["slices"][1].get<int>());
    const double enters = body_below ? std::min(a, b) : 1 - std::max(a, b);
    out.push_back({enters, area / diagonal2});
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
    // It runs from one event to the other, no one-edge stub at either end (kitten-2500's after the split, before
    // near_circle_run): from the slice above the handle's lower event to the one above its upper event.
    int tail_curves = 0;
    for (const auto& c : k->gsm["curves"])
      if (c["levels"][0].get<double>() < k->handle_end && c["levels"][1].get<double>() > k->handle_begin) {
        ++tail_curves;
        CHECK(c["slices"] == Json::array({k->begin_above, k->end_above}));
      }
    CHECK(tail_curves == 1);
    CHECK(body_is_one_sheet(*k));
  }
  // The handle spans as much of f on both (0.179 and 0.178: f is the same function up to the pins' regions).
  CHECK(std::abs((fine.handle_end - fine.handle_begin) - (coarse.handle_end - coarse.handle_begin)) < 0.03);
  const double fine_area = total_sheet_area(fine.gsm), coarse_area = total_sheet_area(coarse.gsm);
  INFO("total sheet area / diagonal^2: kitten " << fine_area << ", kitten-2500 " << coarse_area);
  CHECK(std::abs(fine_area - coarse_area) < 0.2 * std::max(fine_area, coarse_area));
  INFO("sheets: kitten " << fine.gsm["sheets"].dump() << "; kitten-2500 " << coarse.gsm["sheets"].dump());
  CHECK(fine.gsm["curves"].size() == coarse.gsm["curves"].size());
  const auto fine_sheets = sheets_along_sweep(fine), coarse_sheets = sheets_along_sweep(coarse);
  REQUIRE(fine_sheets.size() == coarse_sheets.size());
  for (std::size_t i = 0; i < fine_sheets.size(); ++i) {
    INFO("sheet " << i << " along the sweep: kitten " << fine_sheets[i].second << ", kitten-2500 " << coarse_sheets[i].second);
    CHECK(fine_sheets[i].second < 2 * coarse_sheets[i].second);
    CHECK(coarse_sheets[i].second < 2 * fine_sheets[i].second);
  }
}
