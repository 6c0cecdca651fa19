// The part of pngjs (a devDependency without types) the tests use.
declare module 'pngjs' {
  export class PNG {
    constructor(options?: { width: number; height: number });
    width: number;
    height: number;
    /** RGBA, 4 bytes a pixel, row by row. */
    data: Uint8Array;
    static sync: { read(buffer: Uint8Array): PNG; write(png: PNG): Uint8Array };
  }
}
