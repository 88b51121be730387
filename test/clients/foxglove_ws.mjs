// A Foxglove WebSocket client written by others (@foxglove/ws-protocol, over the ws package)
// against swarm-monitor foxglove: it must see every channel, subscribe to each, and decode what
// comes, the cdr channels with Foxglove's IDL decoder against the schema the server advertised.
// Prints one JSON object: the channels, and per channel the messages decoded and the first one.
//   node foxglove_ws.mjs URL SECONDS
import wsProtocol from "@foxglove/ws-protocol"; // CommonJS: no named exports
const { FoxgloveClient } = wsProtocol;
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";

const [url, seconds] = [process.argv[2], Number(process.argv[3])];
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = new Map(); // subscription id -> { channel, decode }
const counts = {};
const first = {};
let serverInfo = null;
const errors = [];
client.on("serverInfo", (info) => (serverInfo = info));
client.on("status", (s) => errors.push(s.message));
client.on("error", (e) => errors.push(String(e)));
client.on("advertise", (advertised) => {
  for (const channel of advertised) {
    let decode;
    if (channel.encoding === "cdr") {
      const reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
      decode = (data) => reader.readMessage(data);
    } else {
      decode = (data) => JSON.parse(new TextDecoder().decode(data));
    }
    channels.set(client.subscribe(channel.id), { channel, decode });
    counts[channel.topic] = 0;
  }
});
client.on("message", ({ subscriptionId, data }) => {
  const { channel, decode } = channels.get(subscriptionId);
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  const decoded = decode(bytes);
  counts[channel.topic] += 1;
  first[channel.topic] ??= decoded;
  if (Object.values(counts).length > 0 && Object.values(counts).every((n) => n > 0)) finish();
});
const finish = () => {
  const advertised = [...channels.values()].map(({ channel }) => ({
    topic: channel.topic, encoding: channel.encoding, schemaName: channel.schemaName, schemaEncoding: channel.schemaEncoding,
  }));
  const replacer = (_, v) => (typeof v === "bigint" ? Number(v) : v);
  console.log(JSON.stringify({ serverInfo, advertised, counts, first, errors }, replacer));
  client.close();
  process.exit(0);
};
setTimeout(finish, seconds * 1000);
