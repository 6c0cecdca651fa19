/**
 * Typed-array buffers that grow by doubling, so the hot paths that fill
 * them allocate only while a scene is larger than anything seen before.
 */

type Buffer = Float64Array | Float32Array | Uint32Array | Int32Array | Uint16Array | Uint8Array | Int8Array;

/** `a`, or a copy of it at least `need` long (by doubling). */
export function grow<T extends Buffer>(a: T, need: number): T {
  if (need <= a.length) return a;
  const b = room(a, need);
  b.set(a);
  return b;
}

/** `a`, or a new zeroed array of its kind at least `need` long (by doubling): for scratch whose contents need not survive. */
export function room<T extends Buffer>(a: T, need: number): T {
  if (need <= a.length) return a;
  let n = a.length || 16;
  while (n < need) n *= 2;
  return new (a.constructor as new (n: number) => T)(n);
}
