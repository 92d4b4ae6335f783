// A Foxglove WebSocket client made of @foxglove/ws-protocol (Foxglove's own implementation of
// the protocol) over the `ws` package: connects to ws://127.0.0.1:PORT, subscribes to every
// advertised channel, collects for SECONDS and writes what it got to OUT.json.
//   node foxglove_ws_check.js PORT SECONDS OUT.json
'use strict';
const fs = require('fs');
const WebSocket = require('ws');
const { FoxgloveClient } = require('@foxglove/ws-protocol');

const [port, seconds, out] = [Number(process.argv[2]), Number(process.argv[3]), process.argv[4]];
const result = { server: null, channels: [], counts: {}, first: {}, last: {}, statuses: [], timestamps_monotonic: true,
                 schemas_parse: true, errors: [] };
const byId = new Map();
const lastTs = new Map();

const ws = new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
client.on('error', (e) => result.errors.push(String(e && e.message ? e.message : e)));
client.on('serverInfo', (info) => { result.server = info; });
client.on('status', (s) => result.statuses.push(s));
client.on('advertise', (channels) => {
  for (const ch of channels) {
    result.channels.push({ id: ch.id, topic: ch.topic, encoding: ch.encoding, schemaName: ch.schemaName,
                           schemaEncoding: ch.schemaEncoding });
    try { JSON.parse(ch.schema); } catch (e) { result.schemas_parse = false; }
    const sub = client.subscribe(ch.id);
    byId.set(sub, ch.topic);
  }
});
client.on('message', ({ subscriptionId, timestamp, data }) => {
  const topic = byId.get(subscriptionId);
  const m = JSON.parse(new TextDecoder().decode(data));
  result.counts[topic] = (result.counts[topic] || 0) + 1;
  if (!(topic in result.first)) result.first[topic] = m;
  result.last[topic] = m;
  if (lastTs.has(topic) && timestamp < lastTs.get(topic)) result.timestamps_monotonic = false;
  lastTs.set(topic, timestamp);
});
setTimeout(() => {
  fs.writeFileSync(out, JSON.stringify(result, null, 1));
  client.close();
  process.exit(0);
}, seconds * 1000);
