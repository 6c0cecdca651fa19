// Writes the demo's texture images into scenes/images/ (node scripts/make-texture-images.mjs):
//   checker.png  256 × 256, 8 × 8 squares, one of them marked, to see how a texture runs and turns
//   uvgrid.png   256 × 256, s in red and t in green with a grid every 1/8: where each texture coordinate lands
//   terrain.png  256 × 256, colour by height band with contour lines, for an ElevationGrid
//   smooth.png   256 × 256, a colour field with nothing finer than a quarter of the image: how an image is filtered
//                (minified, mipmapped) then changes little, and where it lands shows
import { mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';

const S = 256;
function image(name, pixel) {
  const png = new PNG({ width: S, height: S });
  for (let y = 0; y < S; y++) {
    for (let x = 0; x < S; x++) {
      const [r, g, b] = pixel(x / S, 1 - y / S);
      const o = (y * S + x) * 4;
      png.data[o] = r; png.data[o + 1] = g; png.data[o + 2] = b; png.data[o + 3] = 255;
    }
  }
  writeFileSync(`scenes/images/${name}`, PNG.sync.write(png, { colorType: 2 }));
}

mkdirSync('scenes/images', { recursive: true });
image('checker.png', (s, t) => {
  const i = Math.floor(s * 8), j = Math.floor(t * 8), dark = (i + j) % 2 === 0;
  if (i === 0 && j === 7) return [200, 40, 40]; // the top-left square: which way up
  return dark ? [40, 44, 52] : [232, 228, 214];
});
image('uvgrid.png', (s, t) => {
  const line = Math.min(Math.abs(s * 8 - Math.round(s * 8)), Math.abs(t * 8 - Math.round(t * 8))) < 0.04;
  return line ? [255, 255, 255] : [Math.round(s * 255), Math.round(t * 255), 96];
});
image('terrain.png', (s, t) => {
  // a smooth height field: bands of colour, and a darker contour every tenth
  const h = 0.5 + 0.25 * Math.sin(s * 7.1 + 1.3) * Math.cos(t * 5.3) + 0.2 * Math.sin((s + t) * 11);
  const band = [[40, 90, 160], [70, 140, 60], [120, 160, 70], [150, 130, 90], [235, 235, 240]];
  const c = band[Math.max(0, Math.min(4, Math.floor(h * 5)))];
  const contour = Math.abs(h * 10 - Math.round(h * 10)) < 0.06;
  return contour ? c.map((v) => Math.round(v * 0.6)) : c;
});
image('smooth.png', (s, t) => [
  Math.round(255 * (0.5 + 0.5 * Math.sin(s * Math.PI * 2 + 0.3))),
  Math.round(255 * t),
  Math.round(255 * (0.5 + 0.4 * Math.cos((s + t) * Math.PI * 1.5))),
]);
