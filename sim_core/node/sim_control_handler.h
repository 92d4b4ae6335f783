#pragma once
// One SimControl request (idl/sim_control.idl) applied to the simulation and the frame
// policy, between frames. No DDS entities and no clocks: what the request asks of the
// node's own bookkeeping (forget earlier answers, restart the frame clock) comes back as
// a ControlEffect for the node to carry out. Unit-tested without DDS
// (tests/unit/sim_control_handler_test.cpp).

#include <stdexcept>
#include <string>

#include "evtol_msgs/sim_control.h"
#include "sim_core/node/frame_policy.h"
#include "sim_core/sim/simulation.h"

namespace evtol {

struct ControlEffect {
  bool reset = false;          // the sim is back at frame 0: answers from before are not for it
  bool clear_pacing = false;   // forget the last frame start and the last command time
  bool restart_clock = false;  // the next frame starts now
  std::string message;         // for SimStatus.message and the log; empty: the state change says it
};

// Throws (std::invalid_argument, or std::out_of_range for a rotor index the aircraft does
// not have), naming the field, for a request it refuses; the simulation is then unchanged.
// FAULT_SENSOR_SPIKES over SimControl (which carries one value, the amplitude): the share of
// a channel's samples that get a spike. A scenario's scripted fault states its own.
inline constexpr double kSimControlSpikeProbability = 0.05;

ControlEffect apply_sim_control(const evtol_msgs::msg::SimControl& c, Simulation& sim, FramePolicy& policy);

}  // namespace evtol
