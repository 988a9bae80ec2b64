// The rig's stand-in for an arm whose file has no `drives: plants:`: a coupled arm plant (the
// file's own chain dynamics under gravity, through its transmission) with one electric drive per
// joint sized from what the file does say — motors that deliver the joint effort limits and
// speeds through the transmission, rotors matched to the load they see, stiff well-damped
// elastic elements, ideal current amplifiers — so that the drives' loops are stable and the arm
// moves the way the file says on it. Links the file leaves without mass get a small one (the
// chain's mass matrix must be invertible); every such choice is said in the notes.
#pragma once

#include <string>
#include <vector>

#include "rig/plants/plant_loader.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"

namespace jointd::rig {

// `model` may be padded (massless links); `t`: the file's transmission, null for none.
// Throws std::invalid_argument when the joint ranges leave the transmission's valid range.
PlantConfig derive_plant_config(kin::Model& model, const transmission::Transmission* t,
                                        std::vector<std::string>& notes);

}  // namespace jointd::rig
