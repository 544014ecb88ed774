#include "handy/io/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

#include "handy/io/archive.h"

#include "batch_common.h"
#include "yaml_file_cache.h"

namespace handy::io {
namespace {

namespace fs = std::filesystem;

using detail::WhyNotAFile;  // a path from the file may be anything: never throws

/// True when `key` is under `prefix` ("vehicle" or "plant.vehicle": `vehicle.mass`,
/// `vehicle[...]`).
bool IsOverrideUnder(const std::string& key, const std::string& prefix) {
  return key.rfind(prefix + ".", 0) == 0 || key.rfind(prefix + "[", 0) == 0;
}

std::string RelativeTo(const std::string& scenario_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::shared_ptr<YamlSource> VehicleSource(const YamlSource& scenario, const std::string& file) {
  auto v = std::make_shared<YamlSource>();
  v->override_prefix = "vehicle.";
  v->overrides = scenario.overrides;
  if (file.empty()) {  // inline map: keys are vehicle.* of the scenario file
    v->file = scenario.file;
    v->key_prefix = "vehicle.";
  } else {
    v->file = file;
    v->note = " (the vehicle of " + scenario.file + ")";
  }
  return v;
}

/// The vehicle file `file` parsed (ParseVehicle, `role`), errors named by `source`. While a
/// YamlFileCache lives (a sweep, whose every run reads the same vehicle file) the file's tree
/// is the cache's, so its VehicleSpec is too: parsed once in the cache's period and copied.
VehicleSpec ParseVehicleFile(const std::string& file, std::shared_ptr<const YamlSource> source,
                             VehicleRole role) {
  struct Parsed {
    std::mutex mutex;
    uint64_t epoch = 0;
    std::map<std::pair<std::string, VehicleRole>, VehicleSpec> specs;
  };
  static Parsed parsed;
  const uint64_t epoch = detail::YamlFileCacheEpoch();
  if (epoch != 0) {
    std::lock_guard<std::mutex> lock(parsed.mutex);
    const auto it = parsed.epoch == epoch ? parsed.specs.find({file, role}) : parsed.specs.end();
    if (it != parsed.specs.end()) return it->second;
  }
  YamlReader vr(LoadYamlFile(file), std::move(source));
  VehicleSpec spec = ParseVehicle(vr, role);
  spec.file = file;
  if (epoch != 0) {
    std::lock_guard<std::mutex> lock(parsed.mutex);
    if (parsed.epoch != epoch) {  // a new period: what the last one parsed may be stale
      parsed.specs.clear();
      parsed.epoch = epoch;
    }
    parsed.specs.emplace(std::make_pair(file, role), spec);
  }
  return spec;
}

/// UnsharedTree(LoadYamlFile(path), path): the scenario file's tree with its aliases expanded,
/// which the overrides then change. While a YamlFileCache lives (a sweep, whose every run loads
/// the same base with its own overrides) it is made once in the cache's period and each load
/// gets a clone of it (a tree without aliases clones to one without: YAML::Clone keeps the
/// sharing there is, and there is none), instead of a clone of the file's tree expanded anew.
/// Cloned under the lock: yaml-cpp's const traversal of a tree is not safe from two threads.
YAML::Node UnsharedScenarioTree(const std::string& path) {
  struct Trees {
    std::mutex mutex;
    uint64_t epoch = 0;
    std::map<std::string, YAML::Node> trees;
  };
  static Trees cached;
  const uint64_t epoch = detail::YamlFileCacheEpoch();
  if (epoch == 0) return UnsharedTree(LoadYamlFile(path), path);
  {
    std::lock_guard<std::mutex> lock(cached.mutex);
    const auto it = cached.epoch == epoch ? cached.trees.find(path) : cached.trees.end();
    if (it != cached.trees.end()) return YAML::Clone(it->second);
  }
  YAML::Node tree = UnsharedTree(LoadYamlFile(path), path);  // throws before anything is kept
  std::lock_guard<std::mutex> lock(cached.mutex);
  if (cached.epoch != epoch) {  // a new period: what the last one kept may be stale
    cached.trees.clear();
    cached.epoch = epoch;
  }
  if (cached.trees.count(path) == 0) cached.trees.emplace(path, YAML::Clone(tree));
  return tree;
}

Scenario Parse(const YAML::Node& root, std::shared_ptr<const YamlSource> source) {
  Scenario s;
  s.source = source;
  YamlReader r(root, source);
  ReadFields(r, &s);  // Scenario::Serialize
  r.Done();
  return s;
}

}  // namespace

void ReadField(YamlReader& r, const std::string& key, VehicleSpec* vehicle,
               const VehicleFileOrMap&) {
  const YamlSource& source = r.source();
  if (!r.Has(key)) throw r.Error(key, "missing required key (a vehicle file or map)");
  const YAML::Node vn = r.Get(key);
  if (vn.IsScalar()) {
    const std::string file = RelativeTo(source.file, vn.Scalar());
    if (const auto why = WhyNotAFile(file)) {
      throw r.Error(key, fmt::format("expected a vehicle file (path relative to the scenario), "
                                     "got {}: {} {}",
                                     QuotedText(vn.Scalar()), file, *why));
    }
    *vehicle = ParseVehicleFile(file, VehicleSource(source, file), VehicleRole::kController);
  } else if (vn.IsMap()) {
    YamlReader vr(vn, VehicleSource(source, source.inlined_vehicle_file), "");
    *vehicle = ParseVehicle(vr);
    vehicle->file = source.inlined_vehicle_file;
  } else {
    throw r.Expected(key, "a vehicle file path or a vehicle map", vn);
  }
}

void WriteField(YAML::Node* map, const std::string& key, const VehicleSpec& vehicle,
                const VehicleFileOrMap&) {
  (*map)[key] = VehicleToYaml(vehicle);
}

void ReadField(YamlReader& r, const std::string& key, std::optional<VehicleSpec>* vehicle,
               const VehicleFileOrMap&) {
  if (!r.Has(key)) return;  // the plant is the scenario's vehicle
  const YamlSource& scenario = r.source();
  const YAML::Node vn = r.Get(key);
  auto source = std::make_shared<YamlSource>();
  source->override_prefix = "plant.vehicle.";
  source->overrides = scenario.overrides;
  if (vn.IsScalar()) {
    const std::string file = RelativeTo(scenario.file, vn.Scalar());
    if (const auto why = WhyNotAFile(file)) {
      throw r.Error(key, fmt::format("expected a vehicle file (path relative to the scenario), "
                                     "got {}: {} {}",
                                     QuotedText(vn.Scalar()), file, *why));
    }
    source->file = file;
    source->note = " (the plant's vehicle of " + scenario.file + ")";
    *vehicle = ParseVehicleFile(file, source, VehicleRole::kPlant);
  } else if (vn.IsMap() && !scenario.inlined_plant_vehicle_file.empty()) {
    // A vehicle file inlined for an override under plant.vehicle.: errors name that file.
    source->file = scenario.inlined_plant_vehicle_file;
    source->note = " (the plant's vehicle of " + scenario.file + ")";
    YamlReader vr(vn, source, "");
    *vehicle = ParseVehicle(vr, VehicleRole::kPlant);
    (*vehicle)->file = source->file;
  } else if (vn.IsMap()) {
    source->file = scenario.file;
    source->key_prefix = scenario.key_prefix + "plant.vehicle.";
    YamlReader vr(vn, source, "");
    *vehicle = ParseVehicle(vr, VehicleRole::kPlant);
  } else {
    throw r.Expected(key, "a vehicle file path or a vehicle map", vn);
  }
}

void WriteField(YAML::Node* map, const std::string& key, const std::optional<VehicleSpec>& vehicle,
                const VehicleFileOrMap&) {
  if (vehicle) (*map)[key] = VehicleToYaml(*vehicle);
}

Scenario ParseScenario(const YAML::Node& root, std::shared_ptr<const YamlSource> source) {
  return Parse(root, std::move(source));
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& override_texts) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  std::vector<Override> overrides;
  for (const std::string& text : override_texts) {
    overrides.push_back(ParseOverride(text));
    source->overrides.push_back(overrides.back().key);
    source->override_texts.push_back(text);
  }
  // Overrides of the scenario's keys only (a sweep's runs, most often): the expanded tree,
  // kept while a YamlFileCache lives.
  const bool in_a_vehicle = std::any_of(overrides.begin(), overrides.end(), [](const Override& o) {
    return IsOverrideUnder(o.key, "vehicle") || IsOverrideUnder(o.key, "plant.vehicle");
  });
  if (!overrides.empty() && !in_a_vehicle) {
    YAML::Node root = UnsharedScenarioTree(path);
    for (const Override& o : overrides) ApplyOverride(root, o);
    return Parse(root, source);
  }
  YAML::Node root = LoadYamlFile(path);
  // An override inside a vehicle given by path (the scenario's or the plant's): inline the
  // file's map first, so the override has a map to land in (errors on the other keys still
  // name the vehicle file).
  // (Reads go through const nodes, which add no key; an absent key is a node that is not
  // IsDefined(), and asking its type would throw.)
  const auto inline_vehicle = [&](YAML::Node parent, const std::string& prefix,
                                  std::string* inlined) {
    const YAML::Node& cparent = parent;
    const YAML::Node vehicle = cparent["vehicle"];
    if (!vehicle.IsDefined() || !vehicle.IsScalar()) return;
    for (const Override& o : overrides) {
      if (!IsOverrideUnder(o.key, prefix)) continue;
      *inlined = RelativeTo(path, vehicle.Scalar());
      if (const auto why = WhyNotAFile(*inlined)) {
        throw InputError(path, prefix,
                         fmt::format("expected a vehicle file, got {}: {} {}",
                                     QuotedText(vehicle.Scalar()), *inlined, *why));
      }
      parent["vehicle"] = LoadYamlFile(*inlined);
      return;
    }
  };
  inline_vehicle(root, "vehicle", &source->inlined_vehicle_file);
  const YAML::Node& croot = root;
  if (const YAML::Node plant = croot["plant"]; plant.IsDefined() && plant.IsMap()) {
    inline_vehicle(root["plant"], "plant.vehicle", &source->inlined_plant_vehicle_file);
  }
  // Aliases expanded first, so that an override changes the path it names and no other.
  if (!overrides.empty()) root = UnsharedTree(root, path);
  for (const Override& o : overrides) ApplyOverride(root, o);
  return Parse(root, source);
}

}  // namespace handy::io
