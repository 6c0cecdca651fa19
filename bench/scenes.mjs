// Scenes the benchmarks make on the fly.

/** n spheres of one colour on a square grid in front of the camera (at 16 × 8 polygons each, n = 78 is about 10k). */
export function spheres(n) {
  const side = Math.ceil(Math.sqrt(n));
  let body = '';
  for (let i = 0; i < n; i++) {
    const x = ((i % side) - (side - 1) / 2) * (8 / side), y = (Math.floor(i / side) - (side - 1) / 2) * (8 / side);
    body += `<Transform translation="${x.toFixed(3)} ${y.toFixed(3)} 0"><Shape><Appearance><Material diffuseColor="0.8 0.4 0.3"/></Appearance><Sphere radius="${(3 / side).toFixed(3)}"/></Shape></Transform>`;
  }
  return `<X3D><Scene><Viewpoint position="0 0 12"/>${body}</Scene></X3D>`;
}
