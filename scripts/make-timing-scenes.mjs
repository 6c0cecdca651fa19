// Writes the scenes of the original translator's timing table to scenes/:
// a cone (32 polygons in its counting), 1 to 10 spheres (64 each), and ten
// spheres plus a cone (672). Render them with tessellation 'seed' to get
// those counts; with 'auto' they are tessellated for their size on screen.
import { writeFileSync } from 'node:fs';
import { x3dFile } from './x3d-file.mjs';

const colors = ['0.9 0.3 0.3', '0.3 0.8 0.4', '0.3 0.5 0.9', '0.9 0.8 0.3', '0.8 0.4 0.9'];
const file = (title, polygons, body) => x3dFile({
  meta: { title, 'seed-polygons': polygons }, title, viewpoint: 'description="Overview" position="0 0 16"', body,
});
const shape = (x, y, geometry, i) => `    <Transform translation="${x} ${y} 0">
      <Shape>
        <Appearance><Material diffuseColor="${colors[i % colors.length]}"/></Appearance>
        ${geometry}
      </Shape>
    </Transform>
`;
// Spheres on a 5 × 2 grid, two units apart; the cone below them.
const sphereAt = (i) => shape(-4 + 2.2 * (i % 5), 1.2 - 2.4 * Math.floor(i / 5), '<Sphere radius="1"/>', i);
const cone = (i) => shape(0, -3.8, '<Cone bottomRadius="1" height="2"/>', i);

writeFileSync('scenes/timing-cone.x3d', file('A cone (32 polygons)', 32, cone(0)));
for (let n = 1; n <= 10; n++) {
  let body = '';
  for (let i = 0; i < n; i++) body += sphereAt(i);
  writeFileSync(`scenes/timing-spheres-${String(n).padStart(2, '0')}.x3d`, file(`${n} sphere${n > 1 ? 's' : ''} (${64 * n} polygons)`, 64 * n, body));
}
let all = '';
for (let i = 0; i < 10; i++) all += sphereAt(i);
writeFileSync('scenes/timing-spheres-10-cone.x3d', file('Ten spheres and a cone (672 polygons)', 672, all + cone(10)));
