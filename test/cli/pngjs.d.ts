// The part of pngjs (a devDependency without types) the command's tests use.
declare module 'pngjs' {
  export class PNG {
    width: number;
    height: number;
    /** RGBA, 4 bytes a pixel, row by row. */
    data: Uint8Array;
    static sync: { read(buffer: Uint8Array): PNG };
  }
}
