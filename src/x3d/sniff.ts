/**
 * What a file is: which of X3D's text encodings (XML, ClassicVRML and
 * VRML97, JSON) a document is in, and, for files x3d-svg does not read
 * (VRML 1.0, the compressed binary encoding, archives), a message naming
 * the format instead of "malformed XML" about its first character. Told
 * from the first bytes or characters, not the file name.
 */

/** The text encodings of X3D that parseX3D reads. */
export type Encoding = 'xml' | 'classic' | 'json';

/**
 * Which encoding a document is in, from its first characters: `<` XML,
 * `#X3D V` ClassicVRML and `#VRML V2.0` VRML97 (ISO/IEC 19776-2 5.1,
 * ISO/IEC 14772-1 5.1: the first line names the file), `{` JSON. A text
 * that is none of them is read as XML, whose parser then says what is wrong.
 */
export function encodingOfText(text: string): Encoding {
  let i = 0;
  while (i < text.length && (text.charCodeAt(i) <= 32 || text.charCodeAt(i) === 0xfeff)) i++;
  const c = text.charCodeAt(i);
  if (c === 35 && /^#(X3D|VRML) V/.test(text.slice(i, i + 8))) return 'classic';
  if (c === 123) return 'json';
  return 'xml';
}

/** A message naming the format of a document given as text when it is none x3d-svg reads, or null. */
export function formatOfText(text: string): string | null {
  let i = 0;
  while (i < text.length && (text.charCodeAt(i) <= 32 || text.charCodeAt(i) === 0xfeff)) i++;
  const head = text.slice(i, i + 64);
  const m = /^#VRML V(\d+(?:\.\d+)?)/.exec(head);
  if (m && m[1]!.startsWith('1')) return `the file is in VRML 1.0 (#VRML V${m[1]}), which is not X3D; x3d-svg reads VRML97 (V2.0) and X3D`;
  if (head.startsWith('[')) return 'the file is JSON, not an X3D document (X3D JSON is an object: { "X3D": … })';
  return null;
}

const startsWith = (b: Uint8Array, ...bytes: number[]): boolean => bytes.every((x, k) => b[k] === x);

/** A message naming the format of a file's bytes when they are not text XML could be in, or null. */
export function formatOfBytes(b: Uint8Array): string | null {
  if (startsWith(b, 0x1f, 0x8b)) {
    return 'the file is compressed with gzip (as .x3dz, .x3dvz and .wrz files are); decompress it first (inflateX3D, or gunzip)';
  }
  if (startsWith(b, 0x50, 0x4b, 0x03, 0x04)) return 'the file is a ZIP archive; x3d-svg reads X3D files, not archives: unpack it first';
  // Fast Infoset (ITU-T X.891), X3D's compressed binary encoding, begins E0 00 00 01
  if (startsWith(b, 0xe0, 0x00, 0x00, 0x01)) return notRead("X3D's compressed binary encoding (Fast Infoset, a .x3db file)");
  return null;
}

const notRead = (format: string): string => `the file is in ${format}; x3d-svg reads X3D's text encodings (.x3d, .x3dv, .x3dj) and VRML97 (.wrl)`;
