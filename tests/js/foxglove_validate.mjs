// Validates every message of an MCAP file whose schema is a Foxglove one ("foxglove.*", JSON
// encoding) against the JSON schema of @foxglove/schemas, reading the file with @mcap/core's
// indexed reader.   node foxglove_validate.mjs FILE.mcap REPORT.json
// REPORT: {"messages": n, "validated": {"foxglove.RawImage": n, ...}, "topics": {...}, "failures": [...]}
import * as schemas from "@foxglove/schemas/jsonschema.js";
import Ajv from "ajv";
import fs from "node:fs";
import { openIndexedReader } from "./mcap_file.mjs";

const [file, reportPath] = process.argv.slice(2);
const reader = await openIndexedReader(file);
const ajv = new Ajv({ strict: false, allErrors: true });
const validators = new Map();
const report = { messages: 0, validated: {}, topics: {}, failures: [] };
const decoder = new TextDecoder();
for await (const m of reader.readMessages()) {
  report.messages++;
  const channel = reader.channelsById.get(m.channelId);
  const schema = reader.schemasById.get(channel.schemaId);
  report.topics[channel.topic] = schema ? schema.name : "";
  if (!schema || !schema.name.startsWith("foxglove.") || channel.messageEncoding !== "json") continue;
  const name = schema.name.slice("foxglove.".length);
  if (!validators.has(name)) {
    if (!schemas[name]) { report.failures.push({ topic: channel.topic, error: `no @foxglove/schemas schema ${schema.name}` }); continue; }
    validators.set(name, ajv.compile(schemas[name]));
  }
  const validate = validators.get(name);
  let message;
  try {
    message = JSON.parse(decoder.decode(m.data));
  } catch (e) {
    report.failures.push({ topic: channel.topic, logTime: String(m.logTime), error: "not JSON: " + e.message });
    continue;
  }
  if (validate(message)) {
    report.validated[schema.name] = (report.validated[schema.name] ?? 0) + 1;
  } else if (report.failures.length < 20) {
    report.failures.push({ topic: channel.topic, logTime: String(m.logTime), error: ajv.errorsText(validate.errors) });
  }
}
fs.writeFileSync(reportPath, JSON.stringify(report, null, 1));
process.exit(report.failures.length ? 1 : 0);
