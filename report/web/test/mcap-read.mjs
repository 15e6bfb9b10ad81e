// Reads an MCAP file with @mcap/core (the reader Foxglove's tools use) and prints what it holds as
// JSON: the header's library, schemas, channels, message counts and times per topic, and the
// entity ids of the first and last message of every topic. Used by tau4d's export test.
import { readFileSync } from "node:fs";
import { McapStreamReader } from "@mcap/core";

const reader = new McapStreamReader({ validateCrcs: true });
reader.append(readFileSync(process.argv[2]));
const out = { library: null, schemas: [], channels: {}, topics: {}, footer: false };
const topicOf = new Map();
const decoder = new TextDecoder();
for (let record; (record = reader.nextRecord()); ) {
  if (record.type === "Header") out.library = record.library;
  if (record.type === "Schema") out.schemas.push(record.name);
  if (record.type === "Channel") {
    topicOf.set(record.id, record.topic);
    out.channels[record.topic] = record.messageEncoding;
  }
  if (record.type === "Message") {
    const topic = topicOf.get(record.channelId);
    const scene = JSON.parse(decoder.decode(record.data));
    const t = Number(record.logTime) / 1e9;
    const entry = (out.topics[topic] ??= { messages: 0, first: t, last: t, ids: [] });
    entry.messages += 1;
    entry.first = Math.min(entry.first, t);
    entry.last = Math.max(entry.last, t);
    entry.ids = scene.entities.map((e) => e.id);
    if (entry.messages === 1) entry.first_ids = entry.ids;
  }
  if (record.type === "Footer") out.footer = true;
}
if (!reader.done()) throw new Error("the reader did not reach the end of the file");
console.log(JSON.stringify(out));
