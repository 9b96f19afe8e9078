// Validates the ROS 2 messages of an MCAP file with code nobody here wrote: @mcap/core's indexed
// reader reads the file; every channel with message encoding "cdr" must have a "ros2msg" schema,
// which @foxglove/rosmsg parses (ros2 mode); @foxglove/rosmsg2-serialization's MessageReader
// decodes each message and its MessageWriter encodes the decoded value again, which must give
// back exactly the bytes in the file (so nothing was left over, misaligned or truncated).
//   node ros2_validate.mjs FILE.mcap REPORT.json
// REPORT: {"profile": "...", "messages": n, "topics": {topic: {type, message_encoding,
//   schema_encoding, count, reencoded_equal, first: {...}}}, "failures": [...]}
// `first` summarises the topic's first message: images (size, encoding, step, data length,
// first bytes, first float for 32FC1), CameraInfo (k, d, size), PointCloud2 (fields, sizes,
// first point), TFMessage (every transform).
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";
import fs from "node:fs";
import { openIndexedReader } from "./mcap_file.mjs";

const [file, reportPath] = process.argv.slice(2);
const reader = await openIndexedReader(file);
const report = { profile: reader.header.profile, messages: 0, topics: {}, failures: [] };
const codecs = new Map();  // schema id -> {reader, writer}
const fail = (entry) => { if (report.failures.length < 20) report.failures.push(entry); };

function summary(type, m) {
  const view = (d) => new DataView(d.buffer, d.byteOffset, d.byteLength);
  switch (type) {
    case "sensor_msgs/msg/Image": {
      const s = { frame_id: m.header.frame_id, stamp: m.header.stamp, width: m.width, height: m.height,
        encoding: m.encoding, is_bigendian: m.is_bigendian, step: m.step, data_length: m.data.length,
        first_bytes: Array.from(m.data.slice(0, 6)) };
      if (m.encoding === "32FC1" && m.data.length >= 4) s.first_float = view(m.data).getFloat32(0, true);
      if (m.encoding === "16UC1" && m.data.length >= 2) s.first_uint16 = view(m.data).getUint16(0, true);
      return s;
    }
    case "sensor_msgs/msg/CameraInfo":
      return { frame_id: m.header.frame_id, width: m.width, height: m.height, distortion_model: m.distortion_model,
        d: Array.from(m.d), k: Array.from(m.k), r: Array.from(m.r), p: Array.from(m.p) };
    case "sensor_msgs/msg/PointCloud2": {
      const s = { frame_id: m.header.frame_id, width: m.width, height: m.height, point_step: m.point_step,
        row_step: m.row_step, is_dense: m.is_dense, data_length: m.data.length,
        fields: m.fields.map((f) => ({ name: f.name, offset: f.offset, datatype: f.datatype, count: f.count })) };
      if (m.data.length >= 12) s.first_point = [0, 4, 8].map((o) => view(m.data).getFloat32(o, true));
      if (m.point_step === 16 && m.data.length >= 16) s.first_rgb = Array.from(m.data.slice(12, 16));
      return s;
    }
    case "tf2_msgs/msg/TFMessage":
      return { transforms: m.transforms.map((t) => ({ parent: t.header.frame_id, child: t.child_frame_id,
        translation: [t.transform.translation.x, t.transform.translation.y, t.transform.translation.z],
        rotation: [t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w] })) };
    default:
      return {};
  }
}

for await (const m of reader.readMessages()) {
  report.messages++;
  const channel = reader.channelsById.get(m.channelId);
  const schema = reader.schemasById.get(channel.schemaId);
  const topic = (report.topics[channel.topic] ??= { type: schema ? schema.name : "", message_encoding: channel.messageEncoding,
    schema_encoding: schema ? schema.encoding : "", count: 0, reencoded_equal: 0 });
  topic.count++;
  if (channel.messageEncoding !== "cdr") continue;
  if (!schema || schema.encoding !== "ros2msg") {
    fail({ topic: channel.topic, error: `cdr channel without a ros2msg schema (${schema ? schema.encoding : "none"})` });
    continue;
  }
  if (!codecs.has(schema.id)) {
    try {
      const definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
      codecs.set(schema.id, { reader: new MessageReader(definitions), writer: new MessageWriter(definitions) });
    } catch (e) {
      fail({ topic: channel.topic, error: `schema ${schema.name} does not parse: ${e.message}` });
      codecs.set(schema.id, null);
    }
  }
  const codec = codecs.get(schema.id);
  if (!codec) continue;
  let decoded;
  try {
    decoded = codec.reader.readMessage(m.data);
  } catch (e) {
    fail({ topic: channel.topic, logTime: String(m.logTime), error: "does not decode: " + e.message });
    continue;
  }
  const again = codec.writer.writeMessage(decoded);
  if (again.length === m.data.length && again.every((b, i) => b === m.data[i])) {
    topic.reencoded_equal++;
  } else {
    fail({ topic: channel.topic, logTime: String(m.logTime),
      error: `re-encoded to ${again.length} bytes that differ from the ${m.data.length} in the file` });
  }
  if (!topic.first) topic.first = summary(schema.name, decoded);
}
fs.writeFileSync(reportPath, JSON.stringify(report, (k, v) => (typeof v === "bigint" ? Number(v) : v), 1));
process.exit(report.failures.length ? 1 : 0);
