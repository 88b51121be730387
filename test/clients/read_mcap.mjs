// Reads an MCAP recording as Foxglove does, with the MCAP project's own TypeScript reader
// (@mcap/core, through its chunk indexes) and Foxglove's OMG IDL decoder
// (@foxglove/omgidl-parser, @foxglove/omgidl-serialization), against the schema stored in the file.
// Prints one JSON object: messages per channel, the schema of each, the swarm_run metadata, the
// first message of each channel decoded, and with --cdr every message's bytes ([topic, hex], in
// log-time order). Fails on a message that does not decode.
//   node read_mcap.mjs FILE.mcap [--cdr]
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const file = await open(process.argv[2], "r");
const readable = {
  size: async () => BigInt((await file.stat()).size),
  read: async (offset, length) => {
    const buffer = new Uint8Array(Number(length));
    await file.read(buffer, 0, buffer.length, Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({ readable });
if (reader.chunkIndexes.length === 0) throw new Error("no chunk index");
const decoders = new Map();
for (const [id, schema] of reader.schemasById) {
  if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
  decoders.set(id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
}
const counts = {};
const types = {};
const first = {};
const cdr = [];
for await (const message of reader.readMessages()) {
  const channel = reader.channelsById.get(message.channelId);
  const decoded = decoders.get(channel.schemaId).readMessage(message.data);
  counts[channel.topic] = (counts[channel.topic] ?? 0) + 1;
  types[channel.topic] = reader.schemasById.get(channel.schemaId).name;
  first[channel.topic] ??= decoded;
  if (process.argv[3] === "--cdr") cdr.push([channel.topic, Buffer.from(message.data).toString("hex")]);
}
let run = null;
for await (const metadata of reader.readMetadata({ name: "swarm_run" })) run = Object.fromEntries(metadata.metadata);
const replacer = (_, v) => (typeof v === "bigint" ? Number(v) : v);
console.log(JSON.stringify({ counts, types, run, first, cdr }, replacer));
await file.close();
