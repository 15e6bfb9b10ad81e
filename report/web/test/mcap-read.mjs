// Reads an MCAP file with @mcap/core (the reader Foxglove's tools use), twice: front to back with
// the stream reader (CRCs validated), and by seeking with the indexed reader (which needs the
// summary, chunk indexes and message indexes). Prints what it holds as JSON: the header's library,
// schemas, channels, message counts and times per topic, the entity ids of the first and last
// message of every topic, the summary's statistics, what the indexed reader found (all messages,
// and those of the second half only), and whether the schema is @foxglove/schemas' SceneUpdate.
// Used by tau4d's export test.
import { openSync, readSync, fstatSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { decompress } from "fzstd";

const require = createRequire(import.meta.url);
const { SceneUpdate } = require("@foxglove/schemas/jsonschema");
const decompressHandlers = { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) };
const decoder = new TextDecoder();

function streamRead(bytes) {
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  reader.append(bytes);
  const out = { library: null, schemas: [], channels: {}, topics: {}, footer: false };
  const topicOf = new Map();
  const schemaIds = new Set();
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Header") out.library = record.library;
    if (record.type === "Schema" && !schemaIds.has(record.id)) {
      schemaIds.add(record.id);  // the summary repeats it
      out.schemas.push(record.name);
      out.schema_is_foxglove = decoder.decode(record.data) === JSON.stringify(SceneUpdate);
    }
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
  return out;
}

async function indexedRead(path) {
  const fd = openSync(path, "r");
  const readable = {
    size: async () => BigInt(fstatSync(fd).size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      readSync(fd, buffer, 0, buffer.length, Number(offset));
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const s = reader.statistics;
  const counts = {};
  for (const [id, n] of s.channelMessageCounts) counts[reader.channelsById.get(id).topic] = Number(n);
  const out = {
    statistics: {
      messages: Number(s.messageCount),
      schemas: s.schemaCount,
      channels: s.channelCount,
      chunks: s.chunkCount,
      start: Number(s.messageStartTime) / 1e9,
      end: Number(s.messageEndTime) / 1e9,
      per_topic: counts,
    },
    chunk_indexes: reader.chunkIndexes.length,
    compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
    read: 0,
    second_half: 0,
    second_half_first: null,
  };
  for await (const m of reader.readMessages()) out.read += 1;
  const middle = (s.messageStartTime + s.messageEndTime) / 2n;
  for await (const m of reader.readMessages({ startTime: middle })) {
    if (out.second_half === 0) out.second_half_first = Number(m.logTime) / 1e9;
    out.second_half += 1;
  }
  return out;
}

const path = process.argv[2];
const out = streamRead(readFileSync(path));
out.indexed = await indexedRead(path);
console.log(JSON.stringify(out));
