// gsm golden CURVE... -o DIR [--force]: per curve, the curve, its exact result and provenance metadata, for other
// projects to use as fixtures. This project's own fixtures come from this command (scripts/regenerate-golden).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "reference/input/curve_input.hpp"
#include "reference/input/region_input.hpp"
#include "reference/solvers/exact_medial.hpp"
#include "reference/core/input_error.hpp"
#include "reference/core/json_exact.hpp"
#include "reference/core/sha256.hpp"
#include "robust/cli/command.hpp"
#include "robust/cli/output_contract.hpp"
#include "robust/cli/medial_edges.hpp"

namespace {

struct GoldenArgs {
  std::vector<std::string> curves;
  std::string directory;
  bool force = false;
  int digits = 0;
};

// NAME of NAME.curve.json, NAME.region.json (or of NAME.json).
std::string stem(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (const std::string suffix : {".curve.json", ".region.json", ".json"})
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return name.substr(0, name.size() - suffix.size());
  return name;
}

gsm::cli::Action setup_golden(CLI::App& sub) {
  auto args = std::make_shared<GoldenArgs>();
  sub.add_option("curves", args->curves, "curves in gsm.curve/1 or regions with holes in gsm.region/1")->required();
  sub.add_option("-o,--output", args->directory,
                 "directory for NAME.curve.json (a region: NAME.region.json), NAME.expected.json, NAME.golden.json")
      ->required();
  sub.add_flag("--force", args->force, "replace golden files that already exist");
  sub.add_option("--digits", args->digits, "significant digits of the enclosures (default: width <= 1e-30 x diagonal)")
      ->check(CLI::Range(0, 1000));
  return [args]() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path dir(args->directory);
    // Every target is known from the names alone: two curves of one NAME (which would silently share one set of
    // files) or a target that is an input are refused before any solving.
    gsm::cli::FileRoles files;
    for (const auto& path : args->curves) files.input(path, "an input curve");
    // A region's copy is NAME.region.json, a curve's NAME.curve.json: the schema decides (inputs read once, here).
    std::vector<std::string> inputs;
    std::vector<gsm::JsonValue> documents;
    for (const auto& path : args->curves) {
      inputs.push_back(gsm::read_text_file(path));
      documents.push_back(gsm::parse_json_text(inputs.back(), path));
    }
    auto is_region = [&](std::size_t i) {
      const gsm::JsonValue* schema = documents[i].find("schema");
      return schema && schema->is_string() && schema->text == "gsm.region/1";
    };
    auto copy_name = [&](std::size_t i) {
      return stem(args->curves[i]) + (is_region(i) ? ".region.json" : ".curve.json");
    };
    auto copies_curve = [&](std::size_t i) {
      return !fs::equivalent(args->curves[i], dir / copy_name(i), ec);  // already its golden copy: not copied
    };
    for (std::size_t i = 0; i < args->curves.size(); ++i) {
      const std::string& path = args->curves[i];
      const std::string owner = "curve " + path;
      if (copies_curve(i)) files.output((dir / copy_name(i)).string(), owner);
      files.output((dir / (stem(path) + ".expected.json")).string(), owner);
      files.output((dir / (stem(path) + ".golden.json")).string(), owner);
    }
    fs::create_directories(args->directory, ec);
    if (!fs::is_directory(args->directory)) throw gsm::InputError(args->directory + ": cannot create output directory");
    // Everything is computed before anything is written, so a bad curve leaves the directory as it was.
    struct Output {
      std::string path, text;
    };
    std::vector<Output> outputs;
    for (std::size_t i = 0; i < args->curves.size(); ++i) {
      const std::string& path = args->curves[i];
      const std::string& input = inputs[i];
      const gsm::LoadedRegion region = gsm::load_region(documents[i], path);
      gsm::ExactOptions options;
      options.digits = args->digits;
      gsm::MedialResult result = gsm::solve_exact(region, options);
      // Edges: the boundary walk's exact topology, each confirmed by tracing; samples traced in double.
      for (const auto& note : gsm::add_medial_edges(region, result).notes) result.notes.push_back(note);
      const std::string name = stem(path);
      nlohmann::ordered_json meta;
      meta["schema"] = "gsm.golden/1";
      meta["tool"] = "gsm " GSM_VERSION;
      meta["schemas"] = {{"curve", is_region(i) ? "gsm.region/1" : "gsm.curve/1"}, {"result", "gsm.medial/1"}};
      meta["curve"] = copy_name(i);
      meta["result"] = name + ".expected.json";
      meta["curve_sha256"] = gsm::sha256_hex(input);
      meta["mode"] = "exact";
      meta["digits"] = args->digits;
      if (copies_curve(i)) outputs.push_back({(dir / copy_name(i)).string(), input});
      outputs.push_back({(dir / (name + ".expected.json")).string(), gsm::to_json_text(result)});
      outputs.push_back({(dir / (name + ".golden.json")).string(), meta.dump(1) + "\n"});
    }
    if (!args->force)
      for (const auto& o : outputs)
        if (fs::exists(o.path)) throw gsm::InputError(o.path + ": exists; pass --force to replace golden files");
    for (const auto& o : outputs) gsm::cli::write_output(o.path, o.text);
    return 0;
  };
}

}  // namespace

GSM_REGISTER_COMMAND(golden, "Golden data: curves with their exact results and provenance (SHA-256 of the input)",
                     setup_golden);
