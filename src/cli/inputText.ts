/**
 * Reading stdin within bounds: the whole input up to a byte limit, or JSON Lines one line at a
 * time with a per-line limit. Nothing past a limit is kept: an oversized input is refused after
 * reading one byte more than the limit, an oversized line is skipped to its end.
 */
import type { Readable } from "node:stream";

function asBuffer(chunk: unknown): Buffer {
  return typeof chunk === "string" ? Buffer.from(chunk) : (chunk as Buffer);
}

/** The stream's bytes, or null as soon as it holds more than `maxBytes`. */
export async function readInputBytes(stream: Readable, maxBytes: number): Promise<Buffer | null> {
  const chunks: Buffer[] = [];
  let size = 0;
  for await (const chunk of stream) {
    const b = asBuffer(chunk);
    size += b.length;
    if (size > maxBytes) {
      stream.destroy();
      return null;
    }
    chunks.push(b);
  }
  return Buffer.concat(chunks);
}

/**
 * The stream's lines (UTF-8). A line ends at LF; a CR just before it is dropped (CRLF), any other
 * CR is part of the line — so a bare CR inside a request neither splits it nor shifts the line
 * numbers. A line over `maxBytes` comes as null (its bytes are not kept); a last line without LF
 * comes too.
 */
export async function* readLines(stream: Readable, maxBytes: number): AsyncGenerator<string | null, void, undefined> {
  let parts: Buffer[] = [];
  let size = 0;
  let over = false;
  const finish = (): string | null => {
    if (over) return null;
    const bytes = Buffer.concat(parts);
    const end = bytes.length > 0 && bytes[bytes.length - 1] === 0x0d ? bytes.length - 1 : bytes.length;
    return end > maxBytes ? null : bytes.toString("utf8", 0, end);
  };
  for await (const chunk of stream) {
    const b = asBuffer(chunk);
    let start = 0;
    for (let nl = b.indexOf(0x0a, start); nl >= 0; nl = b.indexOf(0x0a, start)) {
      const piece = b.subarray(start, nl);
      // One byte of slack for the CR of a CRLF line end.
      if (!over && size + piece.length <= maxBytes + 1) parts.push(piece);
      else over = true;
      yield finish();
      parts = [];
      size = 0;
      over = false;
      start = nl + 1;
    }
    const rest = b.subarray(start);
    if (!over && size + rest.length <= maxBytes + 1) {
      parts.push(Buffer.from(rest)); // a copy: the chunk's buffer may be reused
      size += rest.length;
    } else {
      over = true;
      parts = [];
    }
  }
  if (over || size > 0) yield finish();
}
