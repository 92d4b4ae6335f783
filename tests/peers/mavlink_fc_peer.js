// An independent MAVLink v2 peer in the flight controller's seat: node-mavlink (the
// ArduPilot project's JavaScript implementation, not our code) decodes every frame the
// adapter sends and answers each HIL_SENSOR with a HIL_ACTUATOR_CONTROLS of its own
// serialisation, carrying the sample's time_usec (PX4's lockstep convention).
//
//   node mavlink_fc_peer.js PORT SAMPLES OUT.json
// Connects to 127.0.0.1:PORT (the adapter's tcp-listen), answers SAMPLES samples, then
// writes what it decoded to OUT.json and exits. Commands: rotor i collective 2 + i deg,
// tilt 2 i deg, surface k (k + 1) deg, armed; the channel map is
// config/mavlink/paper_evtol_channels.yaml (collective -5..45, tilt -10..95, surfaces +-15).
'use strict';
const net = require('net');
const fs = require('fs');
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = require('node-mavlink');

const [port, samples, out] = [Number(process.argv[2]), Number(process.argv[3]), process.argv[4]];
const registry = { ...minimal.REGISTRY, ...common.REGISTRY };
const protocol = new MavLinkProtocolV2(1, 1);
const result = { counts: {}, crc_errors: 0, unknown: [], seq_gaps: 0, sensor_times_usec: [], first: {}, last: {},
                 answered: 0 };
let lastSeq = null;
let txSeq = 0;

function plain(data) {
  const o = {};
  for (const [k, v] of Object.entries(data)) o[k] = typeof v === 'bigint' ? Number(v) : v;
  return o;
}

function command(timeUsec) {
  const m = new common.HilActuatorControls();
  m.timeUsec = BigInt(timeUsec);
  const controls = new Array(16).fill(0);
  for (let i = 0; i < 6; ++i) {
    controls[i] = (2 + i - 20) / 25;        // collective deg -> -1..1
    controls[6 + i] = (2 * i - 42.5) / 52.5; // tilt deg -> -1..1
  }
  for (let k = 0; k < 4; ++k) controls[12 + k] = (k + 1) / 15;
  m.controls = controls;
  m.mode = 129;  // MAV_MODE_FLAG_SAFETY_ARMED | CUSTOM_MODE_ENABLED
  m.flags = BigInt(1);
  return protocol.serialize(m, txSeq++ & 255);
}

function finish(socket) {
  fs.writeFileSync(out, JSON.stringify(result, null, 1));
  socket.destroy();
  process.exit(0);
}

function connect(tries) {
  const socket = net.connect({ host: '127.0.0.1', port }, () => {
    socket.setNoDelay(true);
    const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { result.crc_errors++; } });
    socket.pipe(splitter).pipe(new MavLinkPacketParser()).on('data', (packet) => {
      const h = packet.header;
      if (lastSeq !== null && h.seq !== ((lastSeq + 1) & 255)) result.seq_gaps++;
      lastSeq = h.seq;
      const clazz = registry[h.msgid];
      if (!clazz) {
        result.unknown.push(h.msgid);
        return;
      }
      const data = plain(packet.protocol.data(packet.payload, clazz));
      const name = clazz.MSG_NAME;
      result.counts[name] = (result.counts[name] || 0) + 1;
      if (!(name in result.first)) result.first[name] = data;
      result.last[name] = data;
      if (name === 'HIL_SENSOR') {
        result.sensor_times_usec.push(data.timeUsec);
        socket.write(command(data.timeUsec));
        if (++result.answered >= samples) setTimeout(() => finish(socket), 300);
      }
    });
  });
  socket.on('error', (e) => {
    if (tries > 0) setTimeout(() => connect(tries - 1), 100);
    else { console.error('mavlink_fc_peer: ' + e.message); process.exit(1); }
  });
}
connect(100);
