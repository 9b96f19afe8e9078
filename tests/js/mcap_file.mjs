// Opens an MCAP file with @mcap/core's indexed reader, with the zstd (fzstd) and lz4 (lz4js)
// chunk decompressors: shared by the validation scripts.
import { McapIndexedReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import fs from "node:fs";

export const decompressHandlers = {
  zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))),
  lz4: (data, size) => Uint8Array.from(lz4.decompress(data, Number(size))),
};

export async function openIndexedReader(file) {
  const bytes = fs.readFileSync(file);
  const readable = { size: async () => BigInt(bytes.byteLength),
    read: async (offset, length) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(length)) };
  return McapIndexedReader.Initialize({ readable, decompressHandlers });
}
