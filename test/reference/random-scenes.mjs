// Seeded random scenes of intersecting, rotated primitives and random
// cameras, for the visibility tests and the visibility benchmark. The same
// seed always gives the same scene and camera.

/** mulberry32: a small, fast, well-mixed 32-bit generator. */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const f = (x) => (Math.abs(x) < 1e-4 ? '0' : x.toFixed(4));

/**
 * A scene of `count` primitives packed into a cube of side 2·spread, so
 * most of them intersect: random kind, size, rotation, sometimes a
 * non-uniform scale, and now and then solid="false" or a missing part.
 */
export function randomScene(seed, { count = 2 + Math.floor(rng(seed ^ 0x9e3779b9)() * 5), spread = 0.9 } = {}) {
  const r = rng(seed);
  const u = (a, b) => a + (b - a) * r();
  const shapes = [];
  for (let i = 0; i < count; i++) {
    const kind = ['Box', 'Sphere', 'Cylinder', 'Cone'][Math.floor(r() * 4)];
    const solid = r() < 0.8;
    const colour = `${f(u(0.2, 1))} ${f(u(0.2, 1))} ${f(u(0.2, 1))}`;
    let geometry;
    switch (kind) {
      case 'Box': geometry = `<Box size="${f(u(0.3, 1.6))} ${f(u(0.3, 1.6))} ${f(u(0.3, 1.6))}"`; break;
      case 'Sphere': geometry = `<Sphere radius="${f(u(0.2, 0.9))}"`; break;
      case 'Cylinder': geometry = `<Cylinder radius="${f(u(0.1, 0.6))}" height="${f(u(0.4, 2))}"${r() < 0.15 ? ' top="false"' : ''}`; break;
      default: geometry = `<Cone bottomRadius="${f(u(0.2, 0.8))}" height="${f(u(0.4, 1.8))}"${r() < 0.15 ? ' bottom="false"' : ''}`;
    }
    geometry += solid ? '/>' : ' solid="false"/>';
    const axis = [u(-1, 1), u(-1, 1), u(-1, 1)];
    const len = Math.hypot(...axis) || 1;
    const scale = r() < 0.3 ? `${f(u(0.5, 1.5))} ${f(u(0.5, 1.5))} ${f(u(0.5, 1.5))}` : '1 1 1';
    shapes.push(
      `<Transform translation="${f(u(-spread, spread))} ${f(u(-spread, spread))} ${f(u(-spread, spread))}"`
      + ` rotation="${axis.map((a) => f(a / len)).join(' ')} ${f(u(0, Math.PI))}" scale="${scale}">`
      + `<Shape><Appearance><Material diffuseColor="${colour}"/></Appearance>${geometry}</Shape></Transform>`,
    );
  }
  return `<X3D profile="Interchange" version="3.3"><Scene>${shapes.join('')}</Scene></X3D>`;
}

/**
 * A camera for the scene: usually outside, 2.5–7 units from the centre and
 * looking near it; one in five placed among the objects (between or inside
 * them) looking anywhere.
 */
export function randomCamera(seed) {
  const r = rng(seed ^ 0x5bd1e995);
  const u = (a, b) => a + (b - a) * r();
  const dir = () => {
    const z = u(-1, 1), t = u(0, 2 * Math.PI), s = Math.sqrt(1 - z * z);
    return [s * Math.cos(t), s * Math.sin(t), z];
  };
  if (r() < 0.2) {
    const p = dir().map((c) => c * u(0, 1.2));
    return { position: p, look: dir() };
  }
  const d = u(2.5, 7), p = dir().map((c) => c * d);
  const target = [u(-0.4, 0.4), u(-0.4, 0.4), u(-0.4, 0.4)];
  return { position: p, look: target.map((t, i) => t - p[i]) };
}
