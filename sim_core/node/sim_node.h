#pragma once
// evtol_sim: the physics (sim/simulation.h) as a DDS participant (DESIGN.md, "Time").
//
// Per frame k the node publishes SensorSample k and VehicleState k, then
//   lockstep: waits for the ActuatorCommand answering k, applies it, runs the frame's
//             RK4 steps. While it waits it republishes SensorSample k every frame
//             period (the sensor topic is best effort). No command within the
//             scenario's timeout: the timeout policy (hold last, hold trim, stop).
//             The controller vanishing (liveliness lost) sends the sim back to
//             holding frame k until a controller is there again.
//   realtime: frames on absolute CLOCK_MONOTONIC deadlines; each step waits for its
//             own deadline (frame start + i * step), and the newest command received
//             by then is applied at that step boundary. Overruns, late and missed
//             commands are counted.
// A controller is a live ActuatorCommand writer that has sent a command for this vehicle
// (command_inbox.h). Until one first appears the sim holds its initial condition (or free
// runs on the initial controls, per scenario). SimControl requests act between frames.
// What each frame is, is decided by the frame policy (frame_policy.h, no DDS); every sample
// read is refused unless it is the contract's (idl/sample_guard.h), and peers whose writers
// cannot match are named (peer_list.h, idl/qos_contract.h).

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "sim_core/sim/scenario.h"

namespace evtol {

struct SimNodeOptions {
  std::string scenario_file;
  std::optional<SimModeKind> mode;  // overrides the scenario's
  int domain_id = 0;
  std::string dds_profiles;         // empty: dds::default_profiles_file()
  std::string participant_name = "evtol_sim";
  std::string state_log;            // CSV per frame, empty: none
  std::uint64_t max_frames = 0;     // stop after this many frames (0: run until stopped)
  double max_wall_s = 0.0;          // stop after this much wall time (0: no limit)
  bool interference_off = false;    // every interference class off (Scenario::interference_off)
  std::string turbulence;           // light | moderate | severe: set_turbulence(); empty: the scenario's
  std::uint64_t turbulence_seed = 1;
  int wait_state_readers = 0;       // hold until the state topic has this many readers (a recorder from frame 0)
};

// Exit codes of run().
inline constexpr int kSimExitOk = 0;
inline constexpr int kSimExitError = 1;          // bad configuration or a DDS failure
inline constexpr int kSimExitTimeoutStop = 3;    // lockstep timeout with policy "stop"
inline constexpr int kSimExitDiverged = 4;       // the physics diverged (sim_core/sim/divergence_guard.h)

// Runs until `stop` becomes true (signals), a SimControl STOP, max_frames, the timeout
// policy "stop" or a divergence of the physics (logged with the state and value that
// diverged; the state log ends with the last full frame, the final status says why).
// Never throws: errors are logged and give kSimExitError.
int run_sim_node(const SimNodeOptions& options, const std::atomic<bool>& stop);

}  // namespace evtol
