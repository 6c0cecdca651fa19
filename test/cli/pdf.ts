// Reading the command's PDFs back: the text of the file, and its content
// streams inflated, so a test can count the objects and operators in them.
import { inflateSync } from 'node:zlib';

/** The PDF as text (latin1), with every Flate stream's content inflated after it. */
export function pdfText(pdf: Uint8Array): { file: string; content: string } {
  const file = Buffer.from(pdf).toString('latin1');
  let content = '';
  for (const m of file.matchAll(/<<((?:[^<>]|<<(?:[^<>]|<<[^<>]*>>)*>>)*)>>\s*stream\r?\n/g)) {
    const start = m.index + m[0].length, end = file.indexOf('endstream', start);
    const raw = Buffer.from(pdf.subarray(start, end));
    content += `${(/\/FlateDecode/.test(m[1]!) ? inflateSync(raw) : raw).toString('latin1')}\n`;
  }
  return { file, content };
}

/** How often an operator stands in a content stream (as its own word). */
export function operators(content: string, op: string): number {
  return content.split(/\s+/).filter((w) => w === op).length;
}
