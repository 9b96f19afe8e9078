// MCAP conformance against @mcap/core (the MCAP project's TypeScript implementation).
//   node mcap_conformance.mjs write DATA_DIR OUT_DIR
//     @mcap/core writes every conformance record list with the features its file name states
//     (McapWriter; McapRecordBuilder with padRecords for "pad" variants, which McapWriter lacks).
//   node mcap_conformance.mjs read IN_DIR
//     @mcap/core reads every IN_DIR/*.mcap: streaming (X.stream.json, the conformance record
//     list) and, for the variants its indexed reader supports, indexed (X.indexed.json).
import { McapWriter, McapRecordBuilder, McapChunkBuilder, McapStreamReader, McapIndexedReader, Opcode } from "@mcap/core";
import { crc32, crc32Init, crc32Update, crc32Final } from "@foxglove/crc";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import fs from "node:fs";
import path from "node:path";

const FEATURES = { ch: "UseChunks", mx: "UseMessageIndex", st: "UseStatistics", rsh: "UseRepeatedSchemas",
  rch: "UseRepeatedChannelInfos", ax: "UseAttachmentIndex", mdx: "UseMetadataIndex", chx: "UseChunkIndex",
  sum: "UseSummaryOffset", pad: "AddExtraDataToRecords" };

const decompressHandlers = {
  zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))),
  lz4: (data, size) => Uint8Array.from(lz4.decompress(data, Number(size))),
};

function featuresOf(file) {
  const parts = path.basename(file, ".json").split("-").slice(1);
  for (const p of parts) if (!(p in FEATURES)) throw new Error(`${file}: unknown feature '${p}'`);
  return new Set(parts);
}

const camel = (s) => s.replace(/_([a-z])/g, (_, c) => c.toUpperCase());
const snake = (s) => s.replace(/[A-Z]/g, (c) => "_" + c.toLowerCase());

// Conformance JSON record -> @mcap/core typed record.
function parseRecord(rec) {
  const f = Object.fromEntries(rec.fields.map(([k, v]) => [camel(k), v]));
  const bytes = (a) => Uint8Array.from(a.map(Number));
  switch (rec.type) {
    case "Header": return { type: rec.type, profile: f.profile, library: f.library };
    case "Schema": return { type: rec.type, id: Number(f.id), name: f.name, encoding: f.encoding, data: bytes(f.data) };
    case "Channel": return { type: rec.type, id: Number(f.id), schemaId: Number(f.schemaId), topic: f.topic,
      messageEncoding: f.messageEncoding, metadata: new Map(Object.entries(f.metadata)) };
    case "Message": return { type: rec.type, channelId: Number(f.channelId), sequence: Number(f.sequence),
      logTime: BigInt(f.logTime), publishTime: BigInt(f.publishTime), data: bytes(f.data) };
    case "Attachment": return { type: rec.type, name: f.name, logTime: BigInt(f.logTime), createTime: BigInt(f.createTime),
      mediaType: f.mediaType, data: bytes(f.data) };
    case "Metadata": return { type: rec.type, name: f.name, metadata: new Map(Object.entries(f.metadata)) };
    default: return undefined;  // written by the writer itself
  }
}

// @mcap/core typed record -> conformance JSON record (fields sorted by name, values as strings).
const FIELDS = {
  Header: ["library", "profile"],
  Footer: ["summaryCrc", "summaryOffsetStart", "summaryStart"],
  Schema: ["data", "encoding", "id", "name"],
  Channel: ["id", "messageEncoding", "metadata", "schemaId", "topic"],
  Message: ["channelId", "data", "logTime", "publishTime", "sequence"],
  ChunkIndex: ["chunkLength", "chunkStartOffset", "compressedSize", "compression", "messageEndTime",
    "messageIndexLength", "messageIndexOffsets", "messageStartTime", "uncompressedSize"],
  Attachment: ["createTime", "data", "logTime", "mediaType", "name"],
  AttachmentIndex: ["createTime", "dataSize", "length", "logTime", "mediaType", "name", "offset"],
  Statistics: ["attachmentCount", "channelCount", "channelMessageCounts", "chunkCount", "messageCount",
    "messageEndTime", "messageStartTime", "metadataCount", "schemaCount"],
  Metadata: ["metadata", "name"],
  MetadataIndex: ["length", "name", "offset"],
  SummaryOffset: ["groupLength", "groupOpcode", "groupStart"],
  DataEnd: ["dataSectionCrc"],
};
function jsonValue(v) {
  if (v instanceof Uint8Array) return Array.from(v, String);
  if (v instanceof Map) return Object.fromEntries([...v].map(([k, x]) => [String(k), String(x)]));
  return String(v);
}
function toJson(type, rec) {
  if (!FIELDS[type]) throw new Error(`no conformance fields for ${type}`);
  return { type, fields: FIELDS[type].map((k) => [snake(k), jsonValue(rec[k])]) };
}

async function writeWithMcapWriter(records, features) {
  const chunks = [];
  let size = 0n;
  const writable = { position: () => size, write: async (b) => { chunks.push(b.slice()); size += BigInt(b.byteLength); } };
  const writer = new McapWriter({
    writable, startChannelId: 1,
    useStatistics: features.has("st"), useSummaryOffsets: features.has("sum"), useChunks: features.has("ch"),
    repeatSchemas: features.has("rsh"), repeatChannels: features.has("rch"), useAttachmentIndex: features.has("ax"),
    useMetadataIndex: features.has("mdx"), useMessageIndex: features.has("mx"), useChunkIndex: features.has("chx"),
  });
  const schemaIds = new Map(), channelIds = new Map();
  for (const json of records) {
    if (json.type === "DataEnd") { await writer.end(); continue; }
    const r = parseRecord(json);
    if (!r) continue;
    if (r.type === "Header") await writer.start(r);
    else if (r.type === "Schema") schemaIds.set(r.id, await writer.registerSchema(r));
    else if (r.type === "Channel") channelIds.set(r.id, await writer.registerChannel({ ...r, schemaId: r.schemaId === 0 ? 0 : schemaIds.get(r.schemaId) }));
    else if (r.type === "Message") await writer.addMessage({ ...r, channelId: channelIds.get(r.channelId) });
    else if (r.type === "Attachment") await writer.addAttachment(r);
    else if (r.type === "Metadata") await writer.addMetadata(r);
  }
  return Buffer.concat(chunks);
}

// "pad" variants: records in one chunk (if "ch"), laid out as the suite's reference files.
function writePadded(records, features) {
  const b = new McapRecordBuilder({ padRecords: true });
  b.writeMagic();
  const typed = records.map(parseRecord).filter(Boolean);
  b.writeHeader(typed.find((r) => r.type === "Header"));
  const chunk = features.has("ch") ? new McapChunkBuilder({ useMessageIndex: features.has("mx") }) : undefined;
  const mdIdx = [], atIdx = [], chIdx = [];
  const stats = { messageCount: 0n, schemaCount: 0, channelCount: 0, attachmentCount: 0, metadataCount: 0,
    chunkCount: chunk ? 1 : 0, messageStartTime: undefined, messageEndTime: undefined, channelMessageCounts: new Map() };
  for (const r of typed) {
    if (r.type === "Schema") { stats.schemaCount++; chunk ? chunk.addSchema(r) : b.writeSchema(r); }
    else if (r.type === "Channel") { stats.channelCount++; chunk ? chunk.addChannel(r) : b.writeChannel(r); }
    else if (r.type === "Message") {
      stats.messageCount++;
      stats.channelMessageCounts.set(r.channelId, (stats.channelMessageCounts.get(r.channelId) ?? 0n) + 1n);
      if (stats.messageStartTime === undefined || r.logTime < stats.messageStartTime) stats.messageStartTime = r.logTime;
      if (stats.messageEndTime === undefined || r.logTime > stats.messageEndTime) stats.messageEndTime = r.logTime;
      chunk ? chunk.addMessage(r) : b.writeMessage(r);
    } else if (r.type === "Attachment") {
      stats.attachmentCount++;
      const offset = BigInt(b.length), length = b.writeAttachment(r);
      if (features.has("ax")) atIdx.push({ name: r.name, length, offset, dataSize: BigInt(r.data.byteLength),
        mediaType: r.mediaType, logTime: r.logTime, createTime: r.createTime });
    } else if (r.type === "Metadata") {
      stats.metadataCount++;
      const offset = BigInt(b.length), length = b.writeMetadata(r);
      if (features.has("mdx")) mdIdx.push({ name: r.name, length, offset });
    }
  }
  if (chunk) {
    const chunkStartOffset = BigInt(b.length);
    const chunkLength = b.writeChunk({ compression: "", messageStartTime: chunk.messageStartTime, messageEndTime: chunk.messageEndTime,
      uncompressedCrc: crc32(chunk.buffer), uncompressedSize: BigInt(chunk.buffer.byteLength), records: chunk.buffer });
    const messageIndexOffsets = new Map();
    let messageIndexLength = 0n;
    for (const index of chunk.indices) {
      messageIndexOffsets.set(index.channelId, BigInt(b.length));
      messageIndexLength += b.writeMessageIndex(index);
    }
    if (features.has("chx")) chIdx.push({ compression: "", messageStartTime: chunk.messageStartTime, messageEndTime: chunk.messageEndTime,
      uncompressedSize: BigInt(chunk.buffer.byteLength), compressedSize: BigInt(chunk.buffer.byteLength),
      chunkStartOffset, chunkLength, messageIndexLength, messageIndexOffsets });
  }
  b.writeDataEnd({ dataSectionCrc: crc32(b.buffer) });
  const summaryStart = BigInt(b.length);
  const groups = [];
  const group = (opcode, fn) => { const s = BigInt(b.length); fn(); const l = BigInt(b.length) - s; if (l !== 0n) groups.push({ groupOpcode: opcode, groupStart: s, groupLength: l }); };
  if (features.has("rsh")) group(Opcode.SCHEMA, () => typed.filter((r) => r.type === "Schema").forEach((r) => b.writeSchema(r)));
  if (features.has("rch")) group(Opcode.CHANNEL, () => typed.filter((r) => r.type === "Channel").forEach((r) => b.writeChannel(r)));
  if (features.has("st")) group(Opcode.STATISTICS, () => b.writeStatistics({ ...stats, messageStartTime: stats.messageStartTime ?? 0n, messageEndTime: stats.messageEndTime ?? 0n }));
  group(Opcode.METADATA_INDEX, () => mdIdx.forEach((r) => b.writeMetadataIndex(r)));
  group(Opcode.ATTACHMENT_INDEX, () => atIdx.forEach((r) => b.writeAttachmentIndex(r)));
  group(Opcode.CHUNK_INDEX, () => chIdx.forEach((r) => b.writeChunkIndex(r)));
  const hasSummary = BigInt(b.length) !== summaryStart;
  let summaryOffsetStart = 0n;
  if (features.has("sum")) { summaryOffsetStart = BigInt(b.length); groups.forEach((g) => b.writeSummaryOffset(g)); }
  const footerPrefix = new DataView(new ArrayBuffer(25));
  footerPrefix.setUint8(0, Opcode.FOOTER);
  footerPrefix.setBigUint64(1, 20n, true);
  footerPrefix.setBigUint64(9, hasSummary ? summaryStart : 0n, true);
  footerPrefix.setBigUint64(17, summaryOffsetStart, true);
  const buf = b.buffer;
  let crc = crc32Update(crc32Init(), new Uint8Array(buf.buffer, buf.byteOffset + Number(summaryStart), buf.byteLength - Number(summaryStart)));
  crc = crc32Final(crc32Update(crc, new Uint8Array(footerPrefix.buffer)));
  b.writeFooter({ summaryStart: hasSummary ? summaryStart : 0n, summaryOffsetStart, summaryCrc: crc });
  b.writeMagic();
  return Buffer.from(b.buffer);
}

function streamRead(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const out = [];
  for (let r; (r = reader.nextRecord()); ) {
    if (r.type === "Chunk" || r.type === "MessageIndex") continue;
    out.push(toJson(r.type, r));
  }
  if (!reader.done()) throw new Error("stream reader did not reach the end of the file");
  return { records: out };
}

async function indexedRead(bytes) {
  const readable = { size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(length)) };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const result = { schemas: [], channels: [], messages: [], statistics: [] };
  for (const r of reader.schemasById.values()) result.schemas.push(toJson("Schema", r));
  for (const r of reader.channelsById.values()) result.channels.push(toJson("Channel", r));
  for await (const r of reader.readMessages()) result.messages.push(toJson("Message", r));
  if (reader.statistics) result.statistics.push(toJson("Statistics", reader.statistics));
  return result;
}

// The variants @mcap/core's indexed reader supports (as the suite's TypeScript runner states).
const indexedSupported = (f) => ["ch", "chx", "rch", "rsh", "mx"].every((x) => f.has(x));

const [mode, a, b] = process.argv.slice(2);
const jsonFiles = (dir) => fs.readdirSync(dir, { recursive: true }).filter((p) => p.endsWith(".json")).map((p) => path.join(dir, p));
if (mode === "write") {
  fs.mkdirSync(b, { recursive: true });
  for (const file of jsonFiles(a)) {
    const features = featuresOf(file);
    const all = JSON.parse(fs.readFileSync(file, "utf8")).records;
    // The data section's records; what follows DataEnd is the writer's own summary.
    const records = all.slice(0, all.findIndex((r) => r.type === "DataEnd") + 1);
    const data = features.has("pad") ? writePadded(records, features) : await writeWithMcapWriter(records, features);
    fs.writeFileSync(path.join(b, path.basename(file, ".json") + ".mcap"), data);
  }
} else if (mode === "read") {
  for (const name of fs.readdirSync(a).filter((p) => p.endsWith(".mcap"))) {
    const file = path.join(a, name), base = file.slice(0, -5);
    const bytes = fs.readFileSync(file);
    try {
      fs.writeFileSync(base + ".stream.json", JSON.stringify(streamRead(bytes)));
      const features = featuresOf(name.replace(/\.mcap$/, ".json"));
      if (indexedSupported(features) || name.startsWith("compressed-")) {
        fs.writeFileSync(base + ".indexed.json", JSON.stringify(await indexedRead(bytes)));
      }
    } catch (e) {
      fs.writeFileSync(base + ".error.txt", String(e && e.stack ? e.stack : e));
    }
  }
} else {
  console.error("usage: node mcap_conformance.mjs write DATA_DIR OUT_DIR | read IN_DIR");
  process.exit(2);
}
