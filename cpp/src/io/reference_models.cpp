#include "crutchgait/io/reference_models.hpp"

#include "crutchgait/biomech/human_model.hpp"
#include "crutchgait/io/model_file.hpp"

namespace crutchgait::io {

std::vector<ReferenceModel> referenceModels() {
  using namespace biomech;
  std::vector<ReferenceModel> models;
  for (const std::string& name : referenceSubjectNames())
    for (const Dimension d : {Dimension::D2, Dimension::D2_5, Dimension::D3}) {
      multibody::ModelSpec spec = buildHumanModelSpec(referenceSubject(name), d);
      models.push_back(ReferenceModel{spec.name + ".toml", std::move(spec)});
    }
  return models;
}

void writeReferenceModels(const std::string& directory) {
  for (const ReferenceModel& m : referenceModels()) writeModelFile(m.spec, directory + "/" + m.file_name);
}

}  // namespace crutchgait::io
