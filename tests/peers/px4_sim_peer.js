// A test peer that behaves, on the wire, as PX4's MAVLink simulator interface does, and flies
// a hop with a multicopter control cascade of its own. Its codec is node-mavlink (not our
// code). What it does on the wire is read from PX4-Autopilot (citations: file @commit, lines;
// docs/px4.md lists them with what we do about each):
//   - PX4 is the TCP client and the simulator listens on 4560 (SimulatorMavlink.cpp @002cb24e,
//     run(): connect() retried until it succeeds); right after connecting, before any sensor
//     data, it sends one HEARTBEAT (type 0, autopilot 12 = MAV_AUTOPILOT_PX4, base_mode 0) and
//     COMMAND_LONG MAV_CMD_SET_MESSAGE_INTERVAL (511) asking for HIL_STATE_QUATERNION (115)
//     every 5000 us (request_hil_state_quaternion()); it sends no further heartbeat on this link.
//   - Its clock is the time_usec of each HIL_SENSOR with id 0 (handle_message_hil_sensor,
//     523-569: px4_clock_settime); while that clock is 0 no HIL_ACTUATOR_CONTROLS is ever sent
//     (send_controls, 179: only if the outputs' timestamp > 0).
//   - One HIL_ACTUATOR_CONTROLS per control cycle, i.e. per HIL_SENSOR in lockstep
//     (send(), 1264-1316), stamped with the lockstep clock: the time_usec of the HIL_SENSOR it
//     answers (actuator_controls_from_outputs, 121-142: time_usec = hrt_absolute_time()).
//   - controls[i] is output channel i (PWM_MAIN_FUNC(i+1)), normalised by pwm_out_sim
//     (PWMSim.cpp @171b2508, 66-103): motors 0..1, servos -1..1. Disarmed: all 16 zero and
//     mode = 1 (MAV_MODE_FLAG_CUSTOM_MODE_ENABLED); armed: mode = 129 (| SAFETY_ARMED);
//     flags = 1 (HIL_ACTUATOR_CONTROLS_FLAGS_LOCKSTEP) in every lockstep build, armed or not.
//   - HIL_SENSOR fields_updated: a group counts only with all its bits (SimulatorMavlink.hpp
//     95-101: accel 0-2, gyro 3-5, mag 6-8, baro 9+11+12, diff pressure 10); pressures in
//     hPa, mag in gauss (update_sensors, 194-348).
//   - HITL (--hitl): a board stamps HIL_ACTUATOR_CONTROLS with its own clock
//     (hrt_absolute_time() on the board, src/modules/mavlink/streams/HIL_ACTUATOR_CONTROLS.hpp)
//     and sets flags to the bitmask of motor channels (not the lockstep bit); mode has
//     custom | HIL_ENABLED (32) | armed. It does not ask for HIL_STATE_QUATERNION.
// The airframe is PX4's quad-X tilt-rotor VTOL (13030_generic_vtol_quad_tiltrotor, CA_AIRFRAME 3)
// with the outputs config/mavlink/quad_tiltrotor_px4_channels.yaml describes:
//   ch 0-3 Motor1..4 (CA_ROTOR0 front right, 1 rear left, 2 front left, 3 rear right);
//   ch 4-7 Servo5..8 = tilt TL0..TL3 (CA_SV_TLn_MINA -10, MAXA 90 deg; -1 -> -10 deg);
//   ch 8-10 Servo1..3 = CS0 left aileron, CS1 right aileron, CS2 elevator.
// Its control law (not PX4's, but a cascade of the same shape): an estimator from HIL_SENSOR
// and HIL_GPS only (gyro-integrated attitude with accelerometer and magnetometer correction,
// barometric height fused with the accelerometer, GNSS velocity), position -> velocity ->
// attitude -> rate loops, a quad-X mixer, yaw by differential tilt (CA_SV_TLn_CT = yaw) and
// rotor torque. The flight: disarmed for 2 s, armed, spool-up, climb at 2 m/s to 20 m, 3 s
// hover, descent, land detection, disarm; then disarmed zeros until it exits.
//
//   node px4_sim_peer.js PORT OUT.json [--hitl] [--height M] [--hold S] [--max-wall S]
// Writes what it saw and did to OUT.json one second after it disarms (or at --max-wall) and
// exits 0; exit 1 if it cannot connect.
'use strict';
const net = require('net');
const fs = require('fs');
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = require('node-mavlink');

const args = process.argv.slice(2);
const port = Number(args[0]);
const out = args[1];
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i >= 0 ? Number(args[i + 1]) : dflt;
};
const hitl = args.includes('--hitl');
const targetHeight = opt('--height', 20);
const holdS = opt('--hold', 3);
const maxWallS = opt('--max-wall', 300);

const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const protocol = new MavLinkProtocolV2(1, 1);  // PX4's system 1, autopilot component 1
let txSeq = 0;
const send = (socket, msg) => socket.write(protocol.serialize(msg, txSeq++ & 255));
const bootNs = process.hrtime.bigint();
// A HITL board's own clock: microseconds since it booted, which was 7 s before the sim.
const boardUsec = () => Number((process.hrtime.bigint() - bootNs) / 1000n) + 7000000;

const G = 9.80665;
const result = {
  profile: hitl ? 'hitl' : 'sitl', counts: {}, crc_errors: 0, seq_gaps: 0, acks: [], answers: 0,
  zero_stamps: 0, stamps_not_increasing: 0, first_sensor_usec: null, last_sensor_usec: null,
  imu_updates: 0, baro_updates: 0, mag_updates: 0, diff_updates: 0, gps_fixes: 0,
  gps_time_usec_first: null, state_quaternions: 0, armed_at_s: null, disarmed_at_s: null,
  max_height_m: 0, min_throttle_armed: 1, max_throttle: 0, phases: [], final_height_m: null,
};

// ---- estimator -------------------------------------------------------------------------
const est = {
  q: [1, 0, 0, 0], h: 0, vz: 0, vn: 0, ve: 0, pn: 0, pe: 0, h0: null, baroSum: 0, baroN: 0,
  gyroBias: [0, 0, 0], init: false, accSum: [0, 0, 0], accN: 0, magYaw: null,
};
const DECLINATION = Math.atan2(0.015, 0.213);  // PX4 takes it from the WMM at its position

function qmul(a, b) {
  return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
}
function qnorm(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return q.map((v) => v / n);
}
// Body to NED.
function rot(q, v) {
  const [w, x, y, z] = q;
  return [
    (1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2],
    2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2],
    2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2]];
}
function euler(q) {
  const [w, x, y, z] = q;
  return [Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
    Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x)))),
    Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))];
}
function fromEuler(r, p, y) {
  const cr = Math.cos(r / 2), sr = Math.sin(r / 2), cp = Math.cos(p / 2), sp = Math.sin(p / 2);
  const cy = Math.cos(y / 2), sy = Math.sin(y / 2);
  return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
    cr * cp * sy - sr * sp * cy];
}
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const clamp = (v, lo, hi) => Math.max(lo, Math.min(hi, v));
// Pressure altitude of the standard atmosphere (PX4's baro height is of the same form).
const baroHeight = (hpa) => 44330.8 * (1 - Math.pow(hpa / 1013.25, 0.190263));

function estimate(s, dt) {
  const f = [s.xacc, s.yacc, s.zacc];
  const w = [s.xgyro - est.gyroBias[0], s.ygyro - est.gyroBias[1], s.zgyro - est.gyroBias[2]];
  const upd = s.fieldsUpdated;
  const magYaw = () => {
    // Heading from the magnetometer, levelled with the current roll and pitch.
    const [r, p] = euler(est.q);
    const m = [s.xmag, s.ymag, s.zmag];
    const mx = m[0] * Math.cos(p) + (m[1] * Math.sin(r) + m[2] * Math.cos(r)) * Math.sin(p);
    const my = m[1] * Math.cos(r) - m[2] * Math.sin(r);
    return wrap(Math.atan2(-my, mx) + DECLINATION);
  };
  if (!est.init) {
    // Level and heading from the first half second at rest (PX4's EKF tilt alignment).
    for (let i = 0; i < 3; ++i) est.accSum[i] += f[i];
    est.accN++;
    if ((upd & 0b111000000) === 0b111000000) est.magYaw = magYaw();
    if (est.accN >= 125 && est.magYaw !== null) {
      const a = est.accSum.map((v) => v / est.accN);
      est.q = fromEuler(Math.atan2(-a[1], -a[2]), Math.atan2(a[0], Math.hypot(a[1], a[2])), est.magYaw);
      est.init = true;
    }
  } else {
    const dq = [1, 0.5 * w[0] * dt, 0.5 * w[1] * dt, 0.5 * w[2] * dt];
    est.q = qnorm(qmul(est.q, dq));
    // Tilt correction toward the measured gravity (complementary, 2 s), trusted only near 1 g.
    const fn = Math.hypot(f[0], f[1], f[2]);
    if (Math.abs(fn - G) < 1.5) {
      const [r, p, y] = euler(est.q);
      const rm = Math.atan2(-f[1], -f[2]), pm = Math.atan2(f[0], Math.hypot(f[1], f[2]));
      const k = dt / 2.0;
      est.q = fromEuler(r + k * wrap(rm - r), p + k * wrap(pm - p), y);
    }
    if ((upd & 0b111000000) === 0b111000000) {
      const [r, p, y] = euler(est.q);
      est.q = fromEuler(r, p, y + 0.02 * wrap(magYaw() - y));
    }
  }
  // Vertical channel: accelerometer in NED, corrected by the barometer.
  const a = rot(est.q, f);
  const az = a[2] + G;  // NED down acceleration
  est.vz += az * dt;
  est.h -= est.vz * dt;
  if ((upd & 6656) === 6656) {
    const hb = baroHeight(s.absPressure);
    if (est.h0 === null) {
      est.baroSum += hb;
      if (++est.baroN >= 25) {
        est.h0 = est.baroSum / est.baroN;
        est.h = 0;
        est.vz = 0;
      }
    } else {
      const e = (hb - est.h0) - est.h;
      // A second-order complementary filter at 1 rad/s, damping 0.7, per 50 Hz sample.
      est.h += 0.028 * e;
      est.vz -= 0.02 * e;
    }
  }
  est.pn += est.vn * dt;
  est.pe += est.ve * dt;
}

function onGps(g) {
  result.gps_fixes++;
  if (result.gps_time_usec_first === null) result.gps_time_usec_first = Number(g.timeUsec);
  if (g.fixType < 3) return;
  const k = 0.3;
  est.vn += k * (g.vn / 100 - est.vn);
  est.ve += k * (g.ve / 100 - est.ve);
}

// ---- control ---------------------------------------------------------------------------
const HOVER_THROTTLE = 0.68;            // MPC_THR_HOVER for this aircraft (docs/px4.md)
const TILT_MIN_DEG = -10, TILT_MAX_DEG = 90;  // CA_SV_TLn_MINA / MAXA
// PX4 quad X (CA_ROTORn_PX/PY as this aircraft's hubs, KM +-0.05: + is CCW).
const rotors = [
  { x: 2.4, y: 3.3, km: 0.05 }, { x: -2.4, y: -3.8, km: 0.05 },
  { x: 2.4, y: -3.3, km: -0.05 }, { x: -2.4, y: 3.8, km: -0.05 }];
const ctl = { armed: false, phase: 'disarmed', t0: null, tPhase: 0, hSp: 0, vzInt: 0, rateInt: [0, 0, 0],
  yawSp: null, landedFor: 0, thrust: 0 };

function setPhase(p, t) {
  ctl.phase = p;
  ctl.tPhase = t;
  result.phases.push({ phase: p, t_s: Math.round(t * 1000) / 1000, h_m: Math.round(est.h * 100) / 100 });
}

// Returns the 16 outputs (PX4's normalised channel values) for this cycle.
function control(t, dt) {
  const outputs = new Array(16).fill(0);
  if (!ctl.armed) {
    if (ctl.phase === 'disarmed' && est.init && est.h0 !== null && t - ctl.t0 > 2.0) {
      ctl.armed = true;
      result.armed_at_s = t;
      ctl.yawSp = euler(est.q)[2];
      setPhase('spoolup', t);
    } else {
      return outputs;
    }
  }
  const [roll, pitch, yaw] = euler(est.q);
  const since = t - ctl.tPhase;
  // Height set point by phase.
  if (ctl.phase === 'spoolup') {
    ctl.hSp = 0;
    if (since > 1.0) setPhase('climb', t);
  } else if (ctl.phase === 'climb') {
    ctl.hSp = Math.min(targetHeight, 2.0 * since);
    if (ctl.hSp >= targetHeight && Math.abs(est.h - targetHeight) < 0.5) setPhase('hold', t);
  } else if (ctl.phase === 'hold') {
    ctl.hSp = targetHeight;
    if (since > holdS) setPhase('land', t);
  } else if (ctl.phase === 'land') {
    const rate = est.h > 4 ? 1.5 : 0.5;
    ctl.hSp = Math.max(-1.0, ctl.hSp - rate * dt);
  }
  // Vertical: height -> climb rate -> acceleration -> collective thrust.
  const vzSp = clamp(1.0 * (ctl.hSp - est.h), -2.0, 2.5);  // up positive
  const climb = -est.vz;
  const accSp = 2.0 * (vzSp - climb) + ctl.vzInt;
  if (ctl.phase !== 'spoolup') ctl.vzInt = clamp(ctl.vzInt + 0.6 * (vzSp - climb) * dt, -3, 3);
  const tiltCos = Math.max(0.7, Math.cos(roll) * Math.cos(pitch));
  let thrust = (HOVER_THROTTLE * (1 + accSp / G)) / tiltCos;
  if (ctl.phase === 'spoolup') thrust = Math.min(thrust, HOVER_THROTTLE * (0.3 + 0.6 * since));
  thrust = clamp(thrust, 0.1, 0.95);
  // Horizontal: hold the take-off point (position -> velocity -> tilt).
  const an = clamp(0.3 * (0 - est.pn) * 0 + 0.8 * (0 - est.vn), -2, 2);
  const ae = clamp(0.8 * (0 - est.ve), -2, 2);
  const cy = Math.cos(yaw), sy = Math.sin(yaw);
  const ax = cy * an + sy * ae, ay = -sy * an + cy * ae;  // in the heading frame
  const pitchSp = clamp(-ax / G, -0.15, 0.15), rollSp = clamp(ay / G, -0.15, 0.15);
  // Attitude -> rates -> angular accelerations (rate PI).
  const rateSp = [3.0 * wrap(rollSp - roll), 3.0 * wrap(pitchSp - pitch), 1.5 * wrap(ctl.yawSp - yaw)];
  const rates = [lastSensor.xgyro, lastSensor.ygyro, lastSensor.zgyro];
  const alpha = [0, 0, 0];
  const kp = [5.0, 5.0, 3.0], ki = [1.0, 1.0, 0.5];
  for (let i = 0; i < 3; ++i) {
    const e = rateSp[i] - rates[i];
    if (ctl.phase !== 'spoolup') ctl.rateInt[i] = clamp(ctl.rateInt[i] + ki[i] * e * dt, -1, 1);
    alpha[i] = kp[i] * e + ctl.rateInt[i];
  }
  // Mixer: moment demands (angular accelerations through the aircraft's inertia) to
  // rotor thrusts, then throttles with the thrust's slope about hover (about 8500 N per
  // unit throttle a rotor). A rotor at (x, y) pushing T up gives roll -y T and pitch x T
  // (body FRD); a CCW rotor's drag torque (0.18 m of torque per newton of thrust at 12 deg)
  // yaws the body right. Yaw: a third from the rotors' torque, the rest from tilt.
  const inertia = [2600, 3600, 5800], slope = 8500, sumY2 = 50.66, sumX2 = 23.04, torquePerThrust = 0.18;
  const moment = alpha.map((a, i) => a * inertia[i]);
  const motors = rotors.map((r) => {
    const dT = -r.y * moment[0] / sumY2 + r.x * moment[1] / sumX2 +
               Math.sign(r.km) * (moment[2] / 3) / (4 * torquePerThrust);
    return clamp(thrust + dT / slope, 0, 1);
  });
  // Yaw by differential tilt (CA_SV_TLn_CT = yaw): a rotor at y tilted forward by delta
  // gives a yaw moment -y T sin(delta); within +-10 deg of upright.
  const tilts = rotors.map((r) => clamp(-r.y * (2 * moment[2] / 3) / (3430 * sumY2), -0.17, 0.17) * 180 / Math.PI);
  for (let i = 0; i < 4; ++i) {
    outputs[i] = motors[i];
    outputs[4 + i] = -1 + 2 * (tilts[i] - TILT_MIN_DEG) / (TILT_MAX_DEG - TILT_MIN_DEG);
  }
  ctl.thrust = thrust;
  result.max_throttle = Math.max(result.max_throttle, ...motors);
  // Land detector (PX4's shape: low thrust, no vertical motion, near the ground, 1 s).
  if (ctl.phase === 'land') {
    const still = Math.abs(climb) < 0.3 && est.h < 1.0 && ctl.hSp < 0.5;
    ctl.landedFor = still ? ctl.landedFor + dt : 0;
    if (ctl.landedFor > 1.0) {
      ctl.armed = false;
      result.disarmed_at_s = t;
      result.final_height_m = est.h;
      setPhase('landed', t);
      return new Array(16).fill(0);
    }
  }
  result.min_throttle_armed = Math.min(result.min_throttle_armed, ...motors);
  return outputs;
}

// ---- the link --------------------------------------------------------------------------
let lastSensor = null;
let lastUsec = null;
let lastSeq = null;
let finishing = false;

function answer(socket, s) {
  const t = Number(s.timeUsec);
  if (t === 0) {  // PX4's clock stays 0: nothing is sent (send_controls, 179)
    result.zero_stamps++;
    return;
  }
  if (lastUsec !== null && t <= lastUsec) result.stamps_not_increasing++;
  const dt = lastUsec === null ? 0.004 : clamp((t - lastUsec) * 1e-6, 0.0005, 0.05);
  lastUsec = t;
  lastSensor = s;
  if (ctl.t0 === null) ctl.t0 = t * 1e-6;
  estimate(s, dt);
  const outputs = control(t * 1e-6, dt);
  result.max_height_m = Math.max(result.max_height_m, est.h);
  const m = new common.HilActuatorControls();
  m.controls = outputs;
  if (hitl) {
    m.timeUsec = BigInt(boardUsec());
    m.mode = 1 | 32 | (ctl.armed ? 128 : 0);
    m.flags = BigInt(0b1111);  // the motor channels' bitmask, as a PX4 board sends it
  } else {
    m.timeUsec = BigInt(t);
    m.mode = ctl.armed ? 129 : 1;
    m.flags = BigInt(1);
  }
  if (!ctl.armed) m.controls = new Array(16).fill(0);
  send(socket, m);
  result.answers++;
  if (ctl.phase === 'landed' && !finishing && t * 1e-6 - result.disarmed_at_s > 1.0) finish(socket);
}

function finish(socket) {
  finishing = true;
  result.final_height_m = est.h;
  fs.writeFileSync(out, JSON.stringify(result, null, 1));
  setTimeout(() => {
    socket.destroy();
    process.exit(0);
  }, 200);
}

function connect() {
  const socket = net.connect({ host: '127.0.0.1', port }, () => {
    socket.setNoDelay(true);
    const hb = new minimal.Heartbeat();
    hb.type = 0;
    hb.autopilot = 12;  // MAV_AUTOPILOT_PX4
    hb.baseMode = 0;
    hb.customMode = 0;
    hb.systemStatus = 0;
    hb.mavlinkVersion = 3;
    send(socket, hb);
    if (!hitl) {
      const c = new common.CommandLong();
      c.targetSystem = 0;
      c.targetComponent = 0;
      c.command = 511;  // MAV_CMD_SET_MESSAGE_INTERVAL
      c._param1 = 115;  // HIL_STATE_QUATERNION
      c._param2 = 5000;  // us
      send(socket, c);
    }
    const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { result.crc_errors++; } });
    socket.pipe(splitter).pipe(new MavLinkPacketParser()).on('data', (packet) => {
      const h = packet.header;
      if (lastSeq !== null && h.seq !== ((lastSeq + 1) & 255)) result.seq_gaps++;
      lastSeq = h.seq;
      const clazz = registry[h.msgid];
      if (!clazz) return;
      const d = packet.protocol.data(packet.payload, clazz);
      const name = clazz.MSG_NAME;
      result.counts[name] = (result.counts[name] || 0) + 1;
      if (name === 'HIL_SENSOR') {
        if (d.id !== 0) return;
        const u = d.fieldsUpdated;
        if ((u & 0b111111) === 0b111111) result.imu_updates++;
        if ((u & 6656) === 6656) result.baro_updates++;
        if ((u & 0b111000000) === 0b111000000) result.mag_updates++;
        if ((u & 1024) === 1024) result.diff_updates++;
        if (result.first_sensor_usec === null) result.first_sensor_usec = Number(d.timeUsec);
        result.last_sensor_usec = Number(d.timeUsec);
        answer(socket, d);
      } else if (name === 'HIL_GPS') {
        onGps(d);
      } else if (name === 'HIL_STATE_QUATERNION') {
        result.state_quaternions++;
      } else if (name === 'COMMAND_ACK') {
        result.acks.push({ command: d.command, result: d.result });
      }
    });
  });
  socket.on('error', () => setTimeout(connect, 100));
}
connect();
setTimeout(() => {
  fs.writeFileSync(out, JSON.stringify({ ...result, timed_out: true }, null, 1));
  process.exit(0);
}, maxWallS * 1000);
