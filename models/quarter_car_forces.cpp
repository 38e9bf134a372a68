// Force elements of the quarter car: a preloaded suspension strut between the sprung mass's
// spring seat and the wheel, and a point-contact tyre on a flat road.
#include "elements/axial_element.h"
#include "elements/point_contact_tyre.h"
#include "quarter_car_model.h"
#include "vehicle_model.h"

namespace bumpwave {

namespace vehicles {
VehicleDescription quarter_car() {
  namespace model = generated::quarter_car;
  return {model::definition(), [](const ModelDefinition& def, const VehicleSetup& setup) {
            const Eigen::VectorXd& p = setup.parameters;
            namespace P = model::parameter_index;
            ForceElements elements;
            // Preloaded so that the nominal suspension length carries the sprung weight.
            const double preload = p[P::m_s] * p[P::g];
            elements.push_back(AxialElement::along_axis(
                "suspension", FrameRef::of_point(def, model::point_index::spring_seat),
                FrameRef::of_body(model::body_index::wheel), Eigen::Vector3d(0, 0, -1), 0.0,
                std::make_unique<LinearSpringDamper>(p[P::k_s], p[P::c_s], preload)));
            elements.push_back(std::make_unique<PointContactTyre>(
                "tyre", FrameRef::of_body(model::body_index::wheel),
                PointContactTyreData{p[P::r0], p[P::k_t], p[P::c_t]}, setup.left_track));
            return elements;
          }};
}

}  // namespace vehicles

}  // namespace bumpwave
