// A patient file: the patient's keys kept apart from a configuration, merged under it when it is read (the
// configuration's own keys win), written out in a result's config.toml, and every mistake said of the file
// that holds it.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "crutchgait/run/config_file.hpp"
#include "crutchgait/run/config_overrides.hpp"
#include "crutchgait/testing/scratch_path.hpp"
#include "crutchgait/user_error.hpp"

using namespace crutchgait;
namespace fs = std::filesystem;

namespace {

/// A fresh folder with the given files.
fs::path folderWith(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path dir = crutchgait::testing::scratchPath("crutchgait_test_patient_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  return dir;
}

const std::string kPatient =
    "[model]\nsubject = \"custom\"\nheight = 1.75\nmass = 72.0\nsex = \"male\"\n"
    "[gait]\ninjured_side = \"left\"\n"
    "[actuation.weakness]\nknee_extension_l = 0.6\n"
    "[weight_bearing]\nmode = \"free\"\ntolerated_load = 0.2\n";

std::string errorOf(const fs::path& config) {
  try {
    run::readConfigFile(config.string());
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a patient file's keys are read under the configuration, whose own keys win") {
  const fs::path dir = folderWith(
      "merge", {{"patient.toml", kPatient},
                {"run.toml",
                 "[patient]\nfile = \"patient.toml\"\n[actuation]\ntype = \"mtg\"\n"
                 "[actuation.weakness]\nhip_extension_l = 0.8\n[weight_bearing]\ntolerated_load = 0.3\n"}});
  const gait::GaitConfig c = run::readConfigFile((dir / "run.toml").string());
  CHECK(c.patient.file == fs::absolute(dir / "patient.toml").lexically_normal().string());
  CHECK(c.model.subject == "custom");
  CHECK(c.model.height == 1.75);
  CHECK(c.model.mass == 72.0);
  CHECK(c.gait.injured_side == gait::Side::Left);
  CHECK(c.weight_bearing.mode == gait::WeightBearingMode::Free);
  CHECK(c.weight_bearing.tolerated_load == 0.3);              // the configuration's own value
  CHECK(c.actuation.weakness.at("knee_extension_l") == 0.6);  // tables merge key by key
  CHECK(c.actuation.weakness.at("hip_extension_l") == 0.8);

  // A result's config.toml stands alone: the patient's values written out, the file only as a comment.
  const std::string written = run::configToToml(c);
  CHECK(written.find("# file = ") != std::string::npos);
  const gait::GaitConfig again = run::parseConfigToml(written, "config.toml");
  CHECK(again.patient.file.empty());
  gait::GaitConfig without_record = c;
  without_record.patient.file.clear();
  CHECK(run::configToToml(again) == run::configToToml(without_record));
}

TEST_CASE("a patient file's mistakes name the file and the key") {
  const fs::path dir =
      folderWith("errors", {{"solver.toml", "[solver]\ntolerance = 1e-3\n"},
                            {"negative.toml", "[actuation.weakness]\nknee_extension_r = -0.5\n"},
                            {"broken.toml", "[model\n"},
                            {"a.toml", "[patient]\nfile = \"solver.toml\"\n"},
                            {"b.toml", "[patient]\nfile = \"negative.toml\"\n"},
                            {"c.toml", "[patient]\nfile = \"missing.toml\"\n"},
                            {"d.toml", "[patient]\nfile = \"broken.toml\"\n"}});
  const std::string at = fs::absolute(dir).lexically_normal().string() + "/";
  CHECK(errorOf(dir / "a.toml").rfind(at + "solver.toml: solver.tolerance: is no patient key", 0) == 0);
  CHECK(errorOf(dir / "b.toml") ==
        at + "negative.toml: actuation.weakness.knee_extension_r: value -0.5: expected a number > 0");
  const std::string missing = errorOf(dir / "c.toml");
  CHECK(missing.rfind((dir / "c.toml").string() + ": patient.file: ", 0) == 0);
  CHECK(missing.find("missing.toml") != std::string::npos);
  CHECK(errorOf(dir / "d.toml").rfind(at + "broken.toml: TOML syntax error", 0) == 0);
}

TEST_CASE("--set cannot name a patient file: it is read with the configuration file") {
  CHECK_THROWS_WITH_AS(
      run::withOverrides(run::configToToml(gait::GaitConfig()), {"patient.file=\"p.toml\""}, "run.toml"),
      doctest::Contains("--set: patient.file"), UserError);
}
