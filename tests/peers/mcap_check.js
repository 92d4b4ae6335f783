// Reads an MCAP file with @mcap/core (an independent reader: both its indexed reader,
// which uses the summary, chunk indexes and message indexes, and its stream reader, which
// reads every record in order; both check the CRCs) and decodes each message with
// @foxglove/omgidl-parser + @foxglove/omgidl-serialization from the schema the file
// carries. Writes what it found to OUT.json:
//   node mcap_check.js FILE.mcap OUT.json STATES.csv
// STATES.csv: each decoded VehicleState as frame,sim_time_ns,n_m,e_m,d_m,qw,rotors.
// Exit 0 when the file reads; 1 with the reader's error otherwise.
'use strict';
const fs = require('fs');
const { McapIndexedReader, McapStreamReader } = require('@mcap/core');
const { parseIDL } = require('@foxglove/omgidl-parser');
const { MessageReader } = require('@foxglove/omgidl-serialization');

const [file, out, statesCsv] = process.argv.slice(2);

async function main() {
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable });
  const result = {
    profile: indexed.header.profile,
    library: indexed.header.library,
    statistics_message_count: Number(indexed.statistics ? indexed.statistics.messageCount : -1),
    chunk_count: indexed.chunkIndexes.length,
    schemas: {},
    channels: {},
    topics: {},
    commands: 0,
    log_time_monotonic: true,
  };
  const readers = new Map();
  for (const [id, s] of indexed.schemasById) {
    result.schemas[s.name] = { encoding: s.encoding };
  }
  for (const [id, ch] of indexed.channelsById) {
    const schema = indexed.schemasById.get(ch.schemaId);
    result.channels[ch.topic] = { message_encoding: ch.messageEncoding, schema: schema.name, metadata: Object.fromEntries(ch.metadata) };
    const defs = parseIDL(new TextDecoder().decode(schema.data));
    readers.set(id, new MessageReader(schema.name, defs));
  }
  const states = ['frame,sim_time_ns,n_m,e_m,d_m,qw,rotors'];
  const lastLog = new Map();
  for await (const m of indexed.readMessages()) {
    const ch = indexed.channelsById.get(m.channelId);
    const t = result.topics[ch.topic] || (result.topics[ch.topic] = { count: 0, first_log_time_ns: m.logTime.toString() });
    t.count++;
    t.last_log_time_ns = m.logTime.toString();
    if (lastLog.has(m.channelId) && m.logTime < lastLog.get(m.channelId)) result.log_time_monotonic = false;
    lastLog.set(m.channelId, m.logTime);
    const msg = readers.get(m.channelId).readMessage(m.data);
    if (ch.topic === 'rt/evtol/state') {
      states.push([msg.frame, msg.sim_time_ns, msg.position_ned_m.x, msg.position_ned_m.y, msg.position_ned_m.z,
                   msg.q_ned_body.w, msg.rotor_speed_radps.length].map((v) => v.toString()).join(','));
    } else if (ch.topic === 'rt/evtol/actuators') {
      result.commands++;
      if (!result.first_command) result.first_command = { answers_frame: Number(msg.answers_frame), armed: msg.armed,
                                                          controller: msg.controller, rotors: msg.rotor_speed_radps.length };
    }
  }
  // The same file once more, record by record.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  let records = 0, messages = 0, footer = false;
  for (let r; (r = stream.nextRecord()); ) {
    records++;
    if (r.type === 'Message') messages++;
    if (r.type === 'Footer') footer = true;
  }
  result.topic_counts = Object.fromEntries(Object.entries(result.topics).map(([k, v]) => [k, v.count]));
  result.stream = { records, messages, footer, done: stream.done() };
  fs.writeFileSync(out, JSON.stringify(result, null, 1));
  fs.writeFileSync(statesCsv, states.join('\n') + '\n');
}

main().catch((e) => {
  console.error('mcap_check: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
