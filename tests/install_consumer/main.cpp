// Uses each imported target of an installed evtol: one hover evaluation of the paper's
// rotor from the installed config (evtol::sim_core), a SensorSample through its CDR
// serialisation (evtol::msgs), the stub's controller config (evtol::fcs). Prints one line
// per part; exits 1 if any result is not what it must be.
#include <cmath>
#include <cstdio>
#include <string>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "evtol_msgs/sensor_sample.h"
#include "evtol_msgs/sensor_samplePubSubTypes.h"
#include "flight_control_stub/controller_config.h"
#include "sim_core/components/rotor_steady.h"
#include "sim_core/config/rotor_config.h"

int main() {
  const std::string data = EVTOL_DATA;
  const evtol::Rotor rotor(evtol::load_rotor_file(data + "/config/rotors/paper_rotor.yaml"));
  evtol::SteadyCondition c;
  c.omega_radps = 100.0;
  c.collective_rad = 10.0 * M_PI / 180.0;
  c.density_kgpm3 = 1.225;
  c.speed_of_sound_mps = 340.3;
  const evtol::SteadyResult hover = evtol::solve_steady(rotor, c);
  std::printf("rotor: converged %d, thrust %.1f N, power %.1f W\n", hover.converged, hover.mean.thrust_n,
              hover.mean.power_w);
  if (!hover.converged || !(hover.mean.thrust_n > 0.0) || !(hover.mean.power_w > 0.0)) return 1;

  evtol_msgs::msg::SensorSample sample;
  sample.vehicle_id(7);
  sample.frame(42);
  evtol_msgs::msg::SensorSamplePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  evtol_msgs::msg::SensorSample back;
  if (!type.serialize(&sample, &payload) || !type.deserialize(&payload, &back)) return 1;
  std::printf("msgs: %s, %u bytes, frame %lu\n", type.getName(), payload.length,
              static_cast<unsigned long>(back.frame()));
  if (back.frame() != 42 || back.vehicle_id() != 7) return 1;

  const evtol::fcs::ControllerConfig config =
      evtol::fcs::load_controller_config(data + "/config/controllers/paper_evtol_stub.yaml");
  std::printf("fcs: controller config loaded\n");
  (void)config;
  return 0;
}
