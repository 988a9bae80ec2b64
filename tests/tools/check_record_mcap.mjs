// Reads a `jointctl record` MCAP file with @mcap/core (Foxglove's reader, an independent
// implementation) both ways — indexed (summary, chunk and message indexes) and streamed (every
// record, in order) — and prints what the tests assert as one JSON object.
//   node check_record_mcap.mjs FILE   (NODE_PATH: where @mcap/core is installed)
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";

const require = createRequire(import.meta.url);
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");

const bytes = readFileSync(process.argv[2]);
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
};
const indexed = await McapIndexedReader.Initialize({ readable });
const cycles = [];
let first = null, firstLogTime = null;
for await (const m of indexed.readMessages()) {
  const v = JSON.parse(new TextDecoder().decode(m.data));
  if (first === null) {
    first = v;
    firstLogTime = Number(m.logTime) / 1e9;  // s since the epoch
  }
  cycles.push(v.cycle);
}
const channels = [...indexed.channelsById.values()];
const schemas = [...indexed.schemasById.values()];

const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
let streamed = 0, footer = false;
for (let r; (r = stream.nextRecord()); ) {
  if (r.type === "Message") ++streamed;
  if (r.type === "Footer") footer = true;
}
console.log(JSON.stringify({
  messages: cycles.length,
  streamed_messages: streamed,
  footer,
  done: stream.done(),
  statistics_messages: Number(indexed.statistics?.messageCount ?? -1),
  chunks: indexed.chunkIndexes.length,
  topics: channels.map((c) => c.topic),
  message_encodings: channels.map((c) => c.messageEncoding),
  schema_encodings: schemas.map((s) => s.encoding),
  first_cycle: cycles[0] ?? null,
  last_cycle: cycles[cycles.length - 1] ?? null,
  consecutive: cycles.every((c, i) => i === 0 || c === cycles[i - 1] + 1),
  first_message: first,
  first_log_time_s: firstLogTime,
}));
