/**
 * What three.js's GLTFExporter needs from a browser and Node 20 lacks: `FileReader` (it reads
 * its Blobs back as an ArrayBuffer, or a data URL for .gltf). Node has `Blob`, so the shim is a
 * FileReader over `Blob.arrayBuffer()`. Installed only where there is no FileReader, so in a
 * browser nothing changes. This is the only shim the exporters need.
 */
class BlobFileReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((buffer) => {
      this.result = buffer;
      this.onloadend?.();
    });
  }
  readAsDataURL(blob: Blob): void {
    void blob.arrayBuffer().then((buffer) => {
      this.result = `data:${blob.type || "application/octet-stream"};base64,${Buffer.from(buffer).toString("base64")}`;
      this.onloadend?.();
    });
  }
}

export function installFileReaderShim(): void {
  const g = globalThis as { FileReader?: unknown };
  if (g.FileReader === undefined) g.FileReader = BlobFileReader;
}
