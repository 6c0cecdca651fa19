/**
 * What a file is, when it is not X3D's XML encoding: the other X3D
 * encodings (ClassicVRML, JSON, the compressed binary), VRML, and archives
 * and compressed files, told from their first bytes or characters. x3d-svg
 * reads only the XML encoding; a file in another format gets a message
 * naming it, instead of "malformed XML" about its first character.
 */

/** A message naming the format of a document given as text, or null when it may be XML. */
export function formatOfText(text: string): string | null {
  let i = 0;
  while (i < text.length && (text.charCodeAt(i) <= 32 || text.charCodeAt(i) === 0xfeff)) i++;
  const head = text.slice(i, i + 64);
  if (head.startsWith('<')) return null;
  // the first line of a ClassicVRML or VRML file names it (ISO/IEC 19776-2 5.1, ISO/IEC 14772-1 5.1)
  const m = /^#(X3D|VRML) V(\d+(?:\.\d+)?)/.exec(head);
  if (m) {
    const version = m[2]!;
    if (m[1] === 'X3D') return notRead(`X3D's ClassicVRML encoding (#X3D V${version}, a .x3dv file)`);
    if (version.startsWith('1')) return notRead(`VRML 1.0 (#VRML V${version}), which is not X3D`);
    return notRead(`VRML97 (#VRML V${version}, a .wrl file)`);
  }
  if (head.startsWith('{') || head.startsWith('[')) {
    const x3d = /"X3D"\s*:/.test(text.slice(i, i + 4096));
    return notRead(x3d ? "X3D's JSON encoding (a .x3dj or .json file)" : 'JSON, not an X3D document');
  }
  return null;
}

const startsWith = (b: Uint8Array, ...bytes: number[]): boolean => bytes.every((x, k) => b[k] === x);

/** A message naming the format of a file's bytes when they are not text XML could be in, or null. */
export function formatOfBytes(b: Uint8Array): string | null {
  if (startsWith(b, 0x1f, 0x8b)) {
    return 'the file is compressed with gzip (as .x3dz, .x3dvz and .wrz files are); x3d-svg does not read compressed files yet: decompress it first (gunzip)';
  }
  if (startsWith(b, 0x50, 0x4b, 0x03, 0x04)) return 'the file is a ZIP archive; x3d-svg reads X3D files, not archives: unpack it first';
  // Fast Infoset (ITU-T X.891), X3D's compressed binary encoding, begins E0 00 00 01
  if (startsWith(b, 0xe0, 0x00, 0x00, 0x01)) return notRead("X3D's compressed binary encoding (Fast Infoset, a .x3db file)");
  return null;
}

const notRead = (format: string): string => `the file is in ${format}; x3d-svg reads only X3D's XML encoding (.x3d) so far`;
