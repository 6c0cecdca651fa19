// scenes/many-spheres.x3d: 200 spheres of mixed sizes on a seeded random
// grid, some nearly touching — a scene of many small objects.
import { writeFileSync } from 'node:fs';
import { x3dFile } from './x3d-file.mjs';

let seed = 7;
const random = () => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
let body = '';
for (let i = 0; i < 200; i++) {
  const x = ((i % 20) - 9.5) * 0.9, y = (Math.floor(i / 20) - 4.5) * 0.9, z = (random() - 0.5) * 3;
  const r = (0.15 + random() * 0.3).toFixed(3);
  const c = [random(), random(), random()].map((v) => (0.3 + 0.7 * v).toFixed(2)).join(' ');
  body += `    <Transform translation="${x.toFixed(2)} ${y.toFixed(2)} ${z.toFixed(2)}"><Shape><Appearance><Material diffuseColor="${c}"/></Appearance><Sphere radius="${r}"/></Shape></Transform>\n`;
}
writeFileSync('scenes/many-spheres.x3d', x3dFile({
  meta: {
    title: 'many-spheres.x3d',
    description: '200 spheres of mixed sizes and colours on a jittered grid (made by scripts/make-many-spheres.mjs).',
  },
  title: '200 spheres',
  viewpoint: 'description="Front" position="0 0 16"',
  body,
}));
