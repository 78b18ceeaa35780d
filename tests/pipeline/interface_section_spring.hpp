// Test helper: the interface-section axial springs (default CNS model) the pipeline tests share.
#pragma once

#include <memory>

#include "interface/cns_interface_model.hpp"
#include "pipeline/pipeline_setup.hpp"
#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline::testing {

/// Pipe sections of the default CNS model at 30 kPa on the default pipe, with stiff bearing
/// (500 kN/m over 30 mm) and uplift (50 kN/m over 20 mm) springs.
struct InterfaceSections {
  std::shared_ptr<const interface::CnsInterfaceModel> model =
      std::make_shared<interface::CnsInterfaceModel>(interface::CnsInterfaceParameters{});
  interface::PipeSectionSetup section = [] {
    interface::PipeSectionSetup s;
    s.D = PipeProperties{}.D;
    s.sigma_c = 30e3;
    s.vertical = {500e3, 0.03, 50e3, 0.02};
    return s;
  }();
  /// One spring per node, all alike.
  SpringFactory springs() const {
    return [model = model, section = section](double) {
      return std::make_unique<PipeSectionSpring>(model, section);
    };
  }
};

}  // namespace aspi::pipeline::testing
