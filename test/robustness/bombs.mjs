// Hostile files made on demand: small texts that declare, repeat or nest
// their way to enormous work, and large ones just past (or just under) a
// limit. Shared by the robustness tests (test/robustness/limits.test.ts),
// which run the small ones and scaled-down limits, and the benchmark
// (bench/hostile.mjs), which times every one at the default limits and
// measures its peak memory.

import { gzipSync } from 'node:zlib';
import { rng as random } from '../reference/random-scenes.mjs';

/**
 * A lumpy closed mesh as an IndexedFaceSet: a sphere of `segments` × `rings`
 * whose every point is moved in or out at random, so every face has its own
 * normal (a scanned or modelled object, not a grid of identical faces).
 * 2 × segments × (rings − 1) triangles.
 */
export function lumpyMesh(segments, rings, seed = 1, def = 'mesh') {
  const r = random(seed), points = [], index = [];
  points.push('0 1 0');
  for (let j = 1; j < rings; j++) {
    const phi = (Math.PI * j) / rings;
    for (let i = 0; i < segments; i++) {
      const theta = (2 * Math.PI * i) / segments, rad = 0.8 + 0.4 * r();
      points.push(`${(rad * Math.sin(phi) * Math.cos(theta)).toFixed(4)} ${(rad * Math.cos(phi)).toFixed(4)} ${(rad * Math.sin(phi) * Math.sin(theta)).toFixed(4)}`);
    }
  }
  points.push('0 -1 0');
  const at = (j, i) => 1 + (j - 1) * segments + (i % segments), south = points.length - 1;
  for (let i = 0; i < segments; i++) index.push(`0 ${at(1, i + 1)} ${at(1, i)} -1`);
  for (let j = 1; j + 1 < rings; j++) {
    for (let i = 0; i < segments; i++) {
      index.push(`${at(j, i)} ${at(j, i + 1)} ${at(j + 1, i + 1)} -1`, `${at(j, i)} ${at(j + 1, i + 1)} ${at(j + 1, i)} -1`);
    }
  }
  for (let i = 0; i < segments; i++) index.push(`${south} ${at(rings - 1, i)} ${at(rings - 1, i + 1)} -1`);
  return `<Shape DEF="${def}"><Appearance><Material diffuseColor="0.8 0.6 0.4"/></Appearance>`
    + `<IndexedFaceSet creaseAngle="1" coordIndex="${index.join(' ')}"><Coordinate point="${points.join(', ')}"/></IndexedFaceSet></Shape>`;
}

/** `levels` nested groups, each holding `copies` USEs of the one below (an array: copies per level); `leaf` at the bottom. */
export function useTree(leaf, levels, copies, group = 'Transform') {
  const per = Array.isArray(copies) ? copies : Array.from({ length: levels }, () => copies);
  let body = `<${group} DEF="g0">${leaf}</${group}>`;
  for (let l = 1; l <= levels; l++) {
    const uses = Array.from({ length: per[l - 1] }, (_, k) => `<Transform translation="${(k % 10) * 3} ${Math.floor(k / 10) * 3} ${l}"><${group} USE="g${l - 1}"/></Transform>`);
    body += `<${group} DEF="g${l}">${uses.join('')}</${group}>`;
  }
  return `<X3D><Scene><Viewpoint position="15 15 80"/>${body}</Scene></X3D>`;
}

/** An ElevationGrid of xd × zd points, with heights or without. */
export function grid(xd, zd, heights = false, seed = 1) {
  let h = '';
  if (heights) {
    const r = random(seed), values = new Array(xd * zd);
    for (let i = 0; i < values.length; i++) values[i] = (r() * 0.5).toFixed(2);
    h = ` height="${values.join(' ')}"`;
  }
  return `<X3D><Scene><Viewpoint position="${xd / 2} ${Math.max(xd, zd)} ${zd * 1.5}" orientation="1 0 0 -0.6"/>`
    + `<Shape><Appearance><Material/></Appearance><ElevationGrid xDimension="${xd}" zDimension="${zd}"${h}/></Shape></Scene></X3D>`;
}

/** A Coordinate of `values` numbers (a multiple of 3), under one triangle. */
export function pointList(values) {
  const point = '0.5 '.repeat(values);
  return `<X3D><Scene><Shape><IndexedFaceSet coordIndex="0 1 2"><Coordinate point="${point}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/** One face of `corners` corners on a star (every other corner reflex): earcut's worst case grows with the square. */
export function starFace(corners) {
  const points = [];
  for (let i = 0; i < corners; i++) {
    const a = (2 * Math.PI * i) / corners, rad = i % 2 ? 1 : 0.5;
    points.push(`${(rad * Math.cos(a)).toFixed(6)} ${(rad * Math.sin(a)).toFixed(6)} 0`);
  }
  const index = Array.from({ length: corners }, (_, i) => i).join(' ');
  return `<X3D><Scene><Shape><IndexedFaceSet convex="false" solid="false" coordIndex="${index} -1"><Coordinate point="${points.join(' ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/** `faces` triangles that all meet at one point: a fan whose crease test compares faces² corner pairs. */
export function fan(faces) {
  const points = ['0 0 0'], index = [];
  for (let i = 0; i <= faces; i++) {
    const a = (2 * Math.PI * i) / faces;
    points.push(`${Math.cos(a).toFixed(6)} ${Math.sin(a).toFixed(6)} ${(0.3 * Math.sin(7 * a)).toFixed(6)}`);
  }
  for (let i = 1; i <= faces; i++) index.push(`0 ${i} ${i + 1} -1`);
  return `<X3D><Scene><Shape><IndexedFaceSet creaseAngle="0.5" solid="false" coordIndex="${index.join(' ')}"><Coordinate point="${points.join(' ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/** `n` sibling elements of `tag`. */
export function siblings(n, tag = '<Group/>') {
  return `<X3D><Scene>${tag.repeat(n)}</Scene></X3D>`;
}

/** One element with `n` attributes. */
export function manyAttributes(n) {
  const a = [];
  for (let i = 0; i < n; i++) a.push(`a${i}="1"`);
  return `<X3D><Scene><Group ${a.join(' ')}/></Scene></X3D>`;
}

/** `levels` levels of ten USEs of a group of ten `leaf`s: 10^(levels + 1) copies. */
export function tens(prefix, leaf, levels) {
  let b = `<Group DEF="${prefix}0">${leaf.repeat(10)}</Group>`;
  for (let l = 1; l <= levels; l++) b += `<Group DEF="${prefix}${l}">${`<Group USE="${prefix}${l - 1}"/>`.repeat(10)}</Group>`;
  return b;
}

/** A grid mesh of n × n points at multiples of 2^30: coordinates of few significant bits, which a weak hash piles into one slot. */
export function powersGrid(n) {
  const points = [], index = [];
  for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) points.push(`${i * 2 ** 30} ${j * 2 ** 30} 0`);
  for (let j = 0; j + 1 < n; j++) {
    for (let i = 0; i + 1 < n; i++) {
      const v = j * n + i;
      index.push(`${v} ${v + 1} ${v + n + 1} -1 ${v} ${v + n + 1} ${v + n} -1`);
    }
  }
  return `<X3D><Scene><Viewpoint position="${(n / 2) * 2 ** 30} ${(n / 2) * 2 ** 30} ${n * 2 ** 31}"/><Shape><IndexedFaceSet solid="false" coordIndex="${index.join(' ')}"><Coordinate point="${points.join(' ')}"/></IndexedFaceSet></Shape></Scene></X3D>`;
}

/** Instances nested `depth` deep through single USEs of a Transform each, around a box. */
export function useChain(depth) {
  let body = '<Transform DEF="c0"><Shape><Box/></Shape></Transform>';
  for (let d = 1; d <= depth; d++) body += `<Transform DEF="c${d}"><Transform USE="c${d - 1}"/></Transform>`;
  return `<X3D><Scene>${body}</Scene></X3D>`;
}

/**
 * The benchmark's hostile files at the default limits: each with the
 * limit it must stop at (null: it is within every limit and is drawn), and
 * its issue class (1 declared sizes, 2 DEF/USE, 3 tags, 6 bytes, 7 indices).
 */
/** An IndexedLineSet of n two-point segments over three points. */
function manySegments(n) {
  return `<X3D><Scene><Shape><IndexedLineSet coordIndex="${'0 1 -1 '.repeat(n)}"><Coordinate point="0 0 0 1 0 0 0 1 0"/></IndexedLineSet></Shape></Scene></X3D>`;
}

/** n segments behind `quads` overlapping quads that fill the view: every segment meets every quad (the line stage's test budget). */
function linesBehindQuads(quads, n) {
  const quad = (z) => `<Shape><IndexedFaceSet solid="false" coordIndex="0 1 2 3"><Coordinate point="-9 -9 ${z} 9 -9 ${z} 9 9 ${z} -9 9 ${z}"/></IndexedFaceSet></Shape>`;
  let faces = '';
  for (let k = 0; k < quads; k++) faces += quad((k / quads).toFixed(4));
  const pts = [], idx = [];
  for (let i = 0; i < n; i++) { const y = -3 + (6 * i) / n; pts.push(`-3 ${y.toFixed(5)} -1 3 ${y.toFixed(5)} -1`); idx.push(`${2 * i} ${2 * i + 1} -1`); }
  return `<X3D><Scene><Viewpoint position="0 0 8"/>${faces}<Shape><IndexedLineSet coordIndex="${idx.join(' ')}"><Coordinate point="${pts.join(' ')}"/></IndexedLineSet></Shape></Scene></X3D>`;
}

/** An Extrusion of n spine points and m cross-section points: a spiral of circles. */
function extrusion(n, m) {
  const spine = Array.from({ length: n }, (_, i) => `${Math.cos(i / 50).toFixed(3)} ${(i / 100).toFixed(2)} ${Math.sin(i / 50).toFixed(3)}`).join(' ');
  const cs = Array.from({ length: m }, (_, k) => `${(0.1 * Math.cos((2 * Math.PI * k) / m)).toFixed(4)} ${(0.1 * Math.sin((2 * Math.PI * k) / m)).toFixed(4)}`).join(' ');
  return `<X3D><Scene><Shape><Extrusion spine="${spine}" crossSection="${cs}"/></Shape></Scene></X3D>`;
}

/** A Background whose sky colour alternates at each of n angles. */
function manyAngles(n) {
  const angles = Array.from({ length: n }, (_, i) => (((i + 1) * Math.PI) / (n + 1)).toFixed(7)).join(' ');
  const colors = Array.from({ length: n + 1 }, (_, i) => (i % 2 ? '1 1 1' : '0 0 0')).join(' ');
  return `<X3D><Scene><Background skyColor="${colors}" skyAngle="${angles}"/></Scene></X3D>`;
}

/** `levels` nested prototypes of `fan` instances each, around one Box: fan^levels boxes from a few hundred bytes. */
export function protoBomb(levels, fan, encoding = 'classic') {
  if (encoding === 'xml') {
    let decls = '<ProtoDeclare name="P0"><ProtoBody><Shape><Box/></Shape></ProtoBody></ProtoDeclare>';
    for (let k = 1; k <= levels; k++) decls += `<ProtoDeclare name="P${k}"><ProtoBody><Group>${`<ProtoInstance name="P${k - 1}"/>`.repeat(fan)}</Group></ProtoBody></ProtoDeclare>`;
    return `<X3D><Scene>${decls}<ProtoInstance name="P${levels}"/></Scene></X3D>`;
  }
  let text = '#X3D V3.3 utf8\nPROTO P0 [] { Shape { geometry Box {} } }\n';
  for (let k = 1; k <= levels; k++) text += `PROTO P${k} [] { Group { children [ ${`P${k - 1} {} `.repeat(fan)}] } }\n`;
  return `${text}P${levels} {}\n`;
}

export const BOMBS = [
  { name: 'grid 3000 × 3000, no heights (93 bytes)', cls: 1, limit: 'maxPolygons', make: () => grid(3000, 3000) },
  { name: 'grid 10⁹ × 10⁹', cls: 1, limit: 'maxPolygons', make: () => grid(1e9, 1e9) },
  { name: 'grid 2 × 10⁹', cls: 1, limit: 'maxPolygons', make: () => grid(2, 1e9) },
  { name: 'grid 10⁹ × 1 (no faces)', cls: 1, limit: null, make: () => grid(1e9, 1) },
  { name: 'grid 1500 × 1500 with heights', cls: 1, limit: 'maxPolygons', make: () => grid(1500, 1500, true) },
  { name: 'grid 708 × 708 with heights (999,698 triangles)', cls: 1, limit: null, heavy: true, make: () => grid(708, 708, true) },
  { name: 'a 100 MB point list', cls: 1, limit: 'maxValues', make: () => pointList(25_000_002) },
  { name: 'a point list of 16,777,215 values', cls: 1, limit: null, heavy: true, make: () => pointList(16_777_215) },
  { name: 'one star face of 100,000 corners', cls: 1, limit: null, make: () => starFace(100_000) },
  { name: 'a fan of 999,000 triangles round one point', cls: 1, limit: null, heavy: true, make: () => fan(999_000) },
  { name: '2,000-triangle mesh × 1,111 USEs', cls: 2, limit: 'maxPolygons', make: () => useTree(lumpyMesh(32, 32), 3, 10) },
  { name: '2,000-triangle mesh × 111,111 USEs', cls: 2, limit: 'maxPolygons', make: () => useTree(lumpyMesh(32, 32), 5, 10) },
  { name: '2,000-triangle mesh × 445 USEs', cls: 2, limit: null, heavy: true, make: () => useTree(lumpyMesh(32, 32), 3, [4, 10, 10]) },
  { name: '100,000 boxes in one place', cls: 2, limit: null, heavy: true, make: () => useTree('<Shape><Box/></Shape>', 5, 10, 'Group') },
  { name: 'a USE chain 1,000 deep', cls: 2, limit: 'maxDepth', make: () => useChain(1000) },
  { name: '10⁹ empty groups through USE', cls: 2, limit: 'maxShapes', make: () => useTree('', 9, 10, 'Group') },
  { name: '999,000 sibling <Group/>', cls: 3, limit: null, make: () => siblings(999_000) },
  { name: '1,000,001 sibling <Group/>', cls: 3, limit: 'maxElements', make: () => siblings(1_000_001) },
  { name: 'one element of 5,000,000 attributes', cls: 3, limit: 'maxElements', make: () => manyAttributes(5_000_000) },
  { name: '500,000 elements of unknown fields', cls: 3, limit: null, make: () => siblings(500_000, '<Group a="1" b="2"/>') },
  { name: '10⁵ lights beside 10⁴ shapes through USE (2 kB)', cls: 2, limit: 'maxLights', make: () => `<X3D><Scene>${tens('L', '<DirectionalLight global="true"/>', 4)}${tens('S', '<Shape><Box/></Shape>', 3)}</Scene></X3D>` },
  { name: '33 tokens of 30,000 digits', cls: 1, limit: null, make: () => `<X3D><Scene><Shape><IndexedFaceSet coordIndex="${Array(33).fill(`${'1'.repeat(30000)}x`).join(' ')}"><Coordinate point="0 0 0 1 0 0 0 1 0"/></IndexedFaceSet></Shape></Scene></X3D>` },
  { name: '500 nested elements of 1,000-letter names around 200,000 leaves', cls: 3, limit: null, make: () => { const n = 'A'.repeat(1000); return `<X3D><Scene>${`<${n}>`.repeat(500)}${'<G/>'.repeat(200000)}${`</${n}>`.repeat(500)}</Scene></X3D>`; } },
  { name: 'a mesh of 290 × 290 points at multiples of 2³⁰', cls: 1, limit: null, make: () => powersGrid(290) },
  { name: 'a file of 129 MiB', cls: 6, limit: 'maxBytes', make: () => `<X3D><Scene>${' '.repeat(129 * 1024 * 1024)}</Scene></X3D>` },
  { name: 'an Extrusion of 2,000 spine × 2,000 cross-section points', cls: 1, limit: 'maxPolygons', make: () => extrusion(2000, 2000) },
  { name: 'an Extrusion of 700 × 700 points (977,202 faces)', cls: 1, limit: null, heavy: true, make: () => extrusion(700, 700) },
  { name: 'a Background of 1,000,000 sky angles', cls: 1, limit: null, make: () => manyAngles(1_000_000) },
  { name: '10,000 Billboard boxes over 1,000 static boxes', cls: 2, limit: null, heavy: true, make: () => `<X3D><Scene><Viewpoint position="0 0 60"/>${tens('S', '<Transform translation="0.1 0 0"><Shape><Box/></Shape></Transform>', 3)}<Billboard>${tens('B', '<Transform translation="0 0.1 0.1"><Shape><Box size="1 1 0.1"/></Shape></Transform>', 4)}</Billboard></Scene></X3D>` },
  { name: 'an IndexedLineSet of 2,000,000 segments', cls: 1, limit: 'maxPolygons', make: () => manySegments(2_000_000) },
  { name: '10,000 segments behind 2,000 quads filling the view', cls: 1, limit: null, heavy: true, make: () => linesBehindQuads(2000, 10_000) },
  { name: 'a Text of 1,000,000 characters', cls: 1, limit: 'maxPolygons', make: () => `<X3D><Scene><Shape><Text string='"${'a'.repeat(1_000_000)}"'/></Shape></Scene></X3D>` },
  { name: 'a Text of 20,000 characters on 200 lines', cls: 1, limit: null, heavy: true, make: () => `<X3D><Scene><Viewpoint position="0 0 300"/><Shape><Text string='${Array.from({ length: 200 }, (_, i) => `"${`line ${i} `.repeat(12).slice(0, 100)}"`).join(' ')}'/></Shape></Scene></X3D>` },
  { name: 'ClassicVRML: ten levels of ten PROTO instances, 10¹⁰ boxes (1 kB)', cls: 2, limit: 'maxElements', make: () => protoBomb(10, 10) },
  { name: 'XML: ten levels of ten ProtoInstances, 10¹⁰ boxes (2 kB)', cls: 2, limit: 'maxElements', make: () => protoBomb(10, 10, 'xml') },
  { name: 'a ProtoDeclare that contains itself', cls: 2, limit: 'maxDepth', make: () => '<X3D><Scene><ProtoDeclare name="B"><ProtoBody><Group><ProtoInstance name="B"/></Group></ProtoBody></ProtoDeclare><ProtoInstance name="B"/></Scene></X3D>' },
  { name: 'ClassicVRML: Groups nested 1,000,000 deep', cls: 3, limit: 'maxDepth', make: () => `#X3D V3.3 utf8\n${'Group { children [ '.repeat(1_000_000)}` },
  { name: 'JSON: objects nested 1,000,000 deep', cls: 3, limit: 'maxDepth', make: () => `{"X3D":{"Scene":{"-children":[${'{"Group":{"-children":['.repeat(1_000_000)}` },
  { name: 'ClassicVRML: a point list of 25,000,002 values', cls: 1, limit: 'maxValues', make: () => `#X3D V3.3 utf8\nShape { geometry PointSet { coord Coordinate { point [ ${'1 '.repeat(25_000_002)}] } } }` },
  { name: 'gzip: 256 MiB of spaces in 256 kB', cls: 6, limit: 'maxBytes', ext: 'x3dz', make: () => gzipSync(Buffer.concat([Buffer.from('<X3D><Scene>'), Buffer.alloc(256 << 20, 0x20), Buffer.from('</Scene></X3D>')]), { level: 9 }) },
  { name: 'an Inline naming 5,000 files that are not there', cls: 4, limit: 'maxFiles', make: () => `<X3D><Scene><Inline url='${Array.from({ length: 5000 }, (_, i) => `"missing-${i}.x3d"`).join(' ')}'/></Scene></X3D>` },
];
