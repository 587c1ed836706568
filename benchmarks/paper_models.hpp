// The paper's view-planning models of the public meshes, for the benchmarks that solve them
// (exact versus CBC, local search): one definition, so both benchmark the same models.
#pragma once

#include <string>

#include "analysis/plan/planner.hpp"
#include "formulations/formulation.hpp"
#include "instances/visibility/instance_builder.hpp"

namespace osvp::bench {

// The raw visibility instance of a mesh file on a view set (`osvp instance` defaults otherwise).
inline Instance paper_visibility_instance(const std::string& mesh_file, const std::string& views) {
  InstanceBuildOptions build;
  build.mesh = mesh_file;
  build.views = views;
  return build_visibility_instance(build).instance;
}

// The paper's formulation at alpha: rows seen by more than 20 views, the start view nearest the
// default initial camera position.
inline FormulationOptions paper_formulation(int alpha) {
  FormulationOptions f;
  f.alpha = alpha;
  f.row_filter = RowFilter::kPaperCompatible;
  f.initial_position = kDefaultInitialView;
  return f;
}

}  // namespace osvp::bench
