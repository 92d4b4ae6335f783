#pragma once
// The aircraft's sensor set, sampled once per frame at the frame start. Each sensor
// has a rate that divides the frame rate (checked); a sensor whose period has not
// come keeps its last value and its bit stays clear in new_mask. Every sensor has its
// own random stream derived from one seed, so adding or retuning one sensor does not
// change the noise of the others. Faults (sensor_faults.h: SimControl INJECT_FAULT and a
// scenario's scripted faults) act on each sample after the models.

#include <cstdint>

#include "idl/contract/sensor_frame.h"
#include "sim_core/sensors/air_data.h"
#include "sim_core/sensors/barometer.h"
#include "sim_core/sensors/gnss.h"
#include "sim_core/sensors/imu.h"
#include "sim_core/sensors/magnetometer.h"
#include "sim_core/sensors/sensor_faults.h"

namespace evtol {

struct SensorSuiteParams {
  ImuParams imu;  // every frame
  MagnetometerParams magnetometer;
  double magnetometer_rate_hz = 0.0;
  BarometerParams barometer;
  double barometer_rate_hz = 0.0;
  AirDataParams air_data;
  double air_data_rate_hz = 0.0;
  GnssParams gnss;
};

class SensorSuite {
 public:
  SensorSuite(const SensorSuiteParams& p, const GeodeticOrigin& origin, double frame_s, std::uint64_t seed);

  // The sample opening `frame`; call once per frame, in frame order.
  const SensorFrame& sample(std::uint64_t frame, const SensorTruth& truth);

  const SensorFrame& last() const { return out_; }
  // The calendar every sample carries (SensorFrame::utc_start_usec; the scenario's start_utc).
  void set_utc_start_usec(std::int64_t utc_start_usec) { out_.utc_start_usec = utc_start_usec; }
  SensorFaultStage& faults() { return faults_; }
  const SensorFaultStage& faults() const { return faults_; }
  const SensorSuiteParams& params() const { return p_; }

 private:
  SensorSuiteParams p_;
  double frame_s_;
  int mag_period_, baro_period_, air_period_, gnss_period_;
  Imu imu_;
  Magnetometer mag_;
  Barometer baro_;
  AirData air_;
  Gnss gnss_;
  SensorFaultStage faults_;
  SensorFrame out_, previous_;  // previous_: the last sample, kept while a fault is set
  bool first_ = true;
};

}  // namespace evtol
