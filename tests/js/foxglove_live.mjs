// A live-view client of sink.foxglove with the official Foxglove WebSocket client
// (@foxglove/ws-protocol's FoxgloveClient over the `ws` package): waits for PORT_FILE, connects,
// subscribes to the TOPICS as soon as they are advertised, decodes one message of each and
// validates it against @foxglove/schemas' JSON schema, writes REPORT.json and exits 0 when every
// topic has one valid message (1 on a failure or after 60 s).
//   node foxglove_live.mjs PORT_FILE REPORT.json TOPIC [TOPIC...]
// REPORT: {"port", "serverInfo", "advertised": {topic: schemaName}, "received": {topic: {schemaName,
//          logTime, bytes, valid}}, "failures": [...]}
import wsProtocol from "@foxglove/ws-protocol";  // CommonJS: its named exports are not static
import * as schemas from "@foxglove/schemas/jsonschema.js";
import Ajv from "ajv";
import fs from "node:fs";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const [portFile, reportPath, ...topics] = process.argv.slice(2);
const report = { port: null, serverInfo: null, advertised: {}, received: {}, failures: [] };
const finish = (code) => {
  fs.writeFileSync(reportPath, JSON.stringify(report, null, 1));
  process.exit(code);
};
const deadline = setTimeout(() => {
  report.failures.push(`timed out: received ${Object.keys(report.received).join(", ") || "nothing"} of ${topics.join(", ")}`);
  finish(1);
}, 60000);

while (!fs.existsSync(portFile)) await new Promise((r) => setTimeout(r, 50));
report.port = Number(fs.readFileSync(portFile, "utf8").trim());

const ws = new WebSocket(`ws://127.0.0.1:${report.port}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const ajv = new Ajv({ strict: false, allErrors: true });
const decoder = new TextDecoder();
const channelOfSubscription = new Map();

client.on("error", (e) => report.failures.push("client error: " + e.message));
client.on("close", () => {
  if (Object.keys(report.received).length < topics.length) {
    report.failures.push("connection closed before every topic arrived");
    finish(1);
  }
});
client.on("serverInfo", (info) => { report.serverInfo = info; });
client.on("advertise", (channels) => {
  for (const channel of channels) {
    report.advertised[channel.topic] = channel.schemaName;
    if (topics.includes(channel.topic)) channelOfSubscription.set(client.subscribe(channel.id), channel);
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const channel = channelOfSubscription.get(subscriptionId);
  if (!channel) {
    report.failures.push(`message for unknown subscription ${subscriptionId}`);
    return;
  }
  if (report.received[channel.topic]) return;
  const entry = { schemaName: channel.schemaName, logTime: String(timestamp), bytes: data.byteLength, valid: false };
  report.received[channel.topic] = entry;
  try {
    const message = JSON.parse(decoder.decode(data));
    const name = channel.schemaName.replace(/^foxglove\./, "");
    if (!schemas[name]) throw new Error(`no @foxglove/schemas schema ${channel.schemaName}`);
    const validate = ajv.compile(schemas[name]);
    entry.valid = validate(message);
    if (!entry.valid) report.failures.push(`${channel.topic}: ${ajv.errorsText(validate.errors)}`);
    if (name === "RawImage") Object.assign(entry, { width: message.width, height: message.height, encoding: message.encoding });
    if (name === "SceneUpdate") entry.entities = message.entities.map((e) => e.id);
  } catch (e) {
    report.failures.push(`${channel.topic}: ${e.message}`);
  }
  if (topics.every((t) => report.received[t])) {
    clearTimeout(deadline);
    client.close();
    finish(report.failures.length ? 1 : 0);
  }
});
