#include "protocol/controller_port.hpp"

namespace jointd::protocol {

std::optional<CommandAck> ControllerPort::set_parameter(std::uint64_t id, std::string_view,
                                                        std::string_view, std::string& why) {
  why = "this controller has no live parameters";
  CommandAck a;
  a.id = id;
  a.code = AckCode::kInvalidParameter;
  return a;
}

double coupled_value(const CoupledLimitInfo& c, const JointArray& q) {
  double v = 0;
  for (std::size_t j = 0; j < c.coefficients.size() && j < q.size(); ++j)
    v += c.coefficients[j] * q[j];
  return v;
}

}  // namespace jointd::protocol
