/**
 * Point3D: a thin view of one x y z triple inside a flat Float64Array
 * (a mesh's positions, normals, …). Reading or writing it reads or writes
 * the array; nothing is copied.
 */

export class Point3D {
  constructor(readonly array: Float64Array, readonly index: number = 0) {}

  /** A free-standing point with its own storage. */
  static of(x: number, y: number, z: number): Point3D {
    return new Point3D(new Float64Array([x, y, z]), 0);
  }

  get x(): number { return this.array[this.index * 3]!; }
  set x(v: number) { this.array[this.index * 3] = v; }
  get y(): number { return this.array[this.index * 3 + 1]!; }
  set y(v: number) { this.array[this.index * 3 + 1] = v; }
  get z(): number { return this.array[this.index * 3 + 2]!; }
  set z(v: number) { this.array[this.index * 3 + 2] = v; }

  set(x: number, y: number, z: number): this {
    const i = this.index * 3;
    this.array[i] = x;
    this.array[i + 1] = y;
    this.array[i + 2] = z;
    return this;
  }

  toArray(): [number, number, number] {
    return [this.x, this.y, this.z];
  }

  toString(): string {
    return `${this.x} ${this.y} ${this.z}`;
  }
}
