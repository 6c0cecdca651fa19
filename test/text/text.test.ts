import { describe, expect, it } from 'vitest';
import { Renderer, cameraFor } from '../../src/render.js';
import { renderSvg } from '../../src/render-to-string.js';
import { SceneState } from '../../src/scene/state.js';
import { parseX3D } from '../../src/x3d/parse.js';
import type { TextNode } from '../../src/x3d/graph.js';
import { faceName, faceOf, familyOf } from '../../src/text/fonts.js';
import { needFace } from '../../src/text/font-files.js';
import { loadFonts } from '../../src/text/load.js';
import { layoutText } from '../../src/text/layout.js';
import { glyphContours, textLevel, textMesh, withHoles } from '../../src/text/mesh.js';
import { x3d } from '../helpers/parse.js';
import { frameIds } from '../reference/zbuffer.mjs';

const textOf = (fields: string, style = ''): TextNode => {
  const scene = parseX3D(x3d(`<Shape><Text ${fields}>${style ? `<FontStyle ${style}/>` : ''}</Text></Shape>`));
  return (scene.children[0] as { geometry: TextNode }).geometry;
};
const face = (name: string) => {
  expect(needFace(name)).toBe(true);
  return faceOf(name)!;
};
const advance = (name: string, c: string) => face(name).glyphs[c.codePointAt(0)!]![0];

describe('FontStyle (15.4.1)', () => {
  it('maps families to SERIF, SANS or TYPEWRITER, the first one known winning; SERIF by default', () => {
    expect(familyOf(['Courier New'])).toBe('typewriter');
    expect(familyOf(['Helvetica', 'SERIF'])).toBe('sans');
    expect(familyOf(['Times New Roman'])).toBe('serif');
    expect(familyOf(['Zapf Dingbats', 'SANS'])).toBe('sans');
    expect(familyOf([])).toBe('serif');
    expect(faceName(textOf('string=\'"a"\'', 'family=\'"TYPEWRITER"\' style="BOLDITALIC"').fontStyle)).toBe('typewriter-bolditalic');
  });

  it('reads its style field (a page\'s style attribute elsewhere is still not a field)', () => {
    expect(textOf('string=\'"a"\'', 'style="BOLD"').fontStyle!.style).toBe('BOLD');
    const scene = parseX3D(x3d('<Group style="color: red"/>'));
    expect(scene.warnings).toEqual([]);
  });
});

describe('Text layout (15.2.2)', () => {
  it('advances each glyph by its width times size over the em', () => {
    const n = textOf('string=\'"AV"\'', 'family=\'"SANS"\' size="2"');
    const f = face('sans-plain');
    const l = layoutText(n, f);
    expect(l.glyphs.map((g) => g.x)).toEqual([0, (advance('sans-plain', 'A') * 2) / f.unitsPerEm]);
    expect(l.box[2]).toBeCloseTo(((advance('sans-plain', 'A') + advance('sans-plain', 'V')) * 2) / f.unitsPerEm, 9);
  });

  it('justifies: MIDDLE centres the line on 0, END ends it there; minor MIDDLE centres the block', () => {
    const f = face('serif-plain');
    const w = ((advance('serif-plain', 'h') + advance('serif-plain', 'i')) * 1) / f.unitsPerEm;
    const mid = layoutText(textOf('string=\'"hi"\'', 'justify=\'"MIDDLE" "MIDDLE"\''), f);
    expect(mid.box[0]).toBeCloseTo(-w / 2, 9);
    expect(mid.box[2]).toBeCloseTo(w / 2, 9);
    expect((mid.box[1] + mid.box[3]) / 2).toBeCloseTo(0, 9);
    const end = layoutText(textOf('string=\'"hi"\'', 'justify=\'"END"\''), f);
    expect(end.box[2]).toBeCloseTo(0, 9);
    // a second line one size × spacing below the first
    const two = layoutText(textOf('string=\'"a" "b"\'', 'spacing="1.5" size="2"'), f);
    expect(two.glyphs[1]!.y).toBeCloseTo(-3, 9);
  });

  it('length stretches a line to its length; a shorter maxExtent squeezes the longest to it', () => {
    const f = face('serif-plain');
    const stretched = layoutText(textOf('string=\'"wide" "x"\' length="7 0"'), f);
    expect(stretched.box[2] - stretched.box[0]).toBeCloseTo(7, 9);
    const squeezed = layoutText(textOf('string=\'"a long line"\' maxExtent="2"'), f);
    expect(squeezed.box[2] - squeezed.box[0]).toBeCloseTo(2, 9);
    const loose = layoutText(textOf('string=\'"a"\' maxExtent="20"'), f);
    expect(loose.box[2] - loose.box[0]).toBeCloseTo(advance('serif-plain', 'a') / f.unitsPerEm, 9);
  });

  it('right to left runs from 0 towards −X', () => {
    const l = layoutText(textOf('string=\'"ab"\'', 'leftToRight="false"'), face('serif-plain'));
    expect(l.box[2]).toBeCloseTo(0, 9);
    expect(l.glyphs[0]!.x).toBeGreaterThan(l.glyphs[1]!.x);
  });
});

describe('glyph outlines', () => {
  it('an o is an outline with a hole, and its triangles cover the ring only', () => {
    const f = face('sans-plain');
    const shapes = withHoles(glyphContours(f.glyphs['o'.codePointAt(0)!]![1], f.yDown, f.unitsPerEm / 512));
    expect(shapes).toHaveLength(1);
    expect(shapes[0]!.holes).toHaveLength(1);
    const mesh = textMesh(textOf('string=\'"o"\'', 'family=\'"SANS"\''), f, 6);
    let area = 0;
    for (let k = 0; k < mesh.faceCount; k++) {
      const i = mesh.faceStart[k]!, p = (j: number) => mesh.indices[i + j]! * 3, P = mesh.positions;
      const cross = (P[p(1)]! - P[p(0)]!) * (P[p(2) + 1]! - P[p(0) + 1]!) - (P[p(1) + 1]! - P[p(0) + 1]!) * (P[p(2)]! - P[p(0)]!);
      expect(cross).toBeGreaterThan(0); // every triangle faces +Z
      area += cross / 2;
    }
    const ringArea = (c: number[]) => Math.abs(c.reduce((s, _, i) => (i % 2 ? s : s + c[i]! * c[(i + 3) % c.length]! - c[(i + 2) % c.length]! * c[i + 1]!), 0) / 2);
    const u = f.unitsPerEm;
    expect(area).toBeCloseTo((ringArea(shapes[0]!.outer) - ringArea(shapes[0]!.holes[0]!)) / (u * u), 3);
  });

  it('is flattened finer for a larger em on screen, to the same tolerance in pixels', () => {
    expect(textLevel(8, 0.5)).toBeLessThan(textLevel(400, 0.5));
    const f = face('serif-plain');
    const coarse = textMesh(textOf('string=\'"O"\''), f, textLevel(8, 0.5)), fine = textMesh(textOf('string=\'"O"\''), f, textLevel(400, 0.5));
    expect(fine.faceCount).toBeGreaterThan(coarse.faceCount);
  });

  it('a character the fonts lack is a warning and a box', () => {
    const scene = parseX3D(x3d('<Shape><Text string=\'"a中"\'/></Shape>'));
    expect(scene.warnings.map((w) => w.message).join('\n')).toMatch(/1 character the fonts do not have, drawn as boxes: '中' \(U\+4E2D\)/);
    const n = (scene.children[0] as { geometry: TextNode }).geometry, f = face('serif-plain');
    expect(layoutText(n, f).missing).toEqual([0x4e2d]);
    expect(textMesh(n, f, 4).faceCount).toBeGreaterThan(textMesh(textOf('string=\'"a"\''), f, 4).faceCount);
  });
});

describe('Text in the picture', () => {
  it('is drawn as faces, finer when near, and hidden behind a box like any face', () => {
    const draw = (z: number, box: boolean) => {
      const state = new SceneState(parseX3D(x3d(`<Viewpoint position="0 0 ${z}"/>
        <Shape><Text string='"Hi"'><FontStyle justify='"MIDDLE" "MIDDLE"'/></Text></Shape>
        ${box ? '<Transform translation="0 0 1"><Shape><Box size="4 4 0.1"/></Shape></Transform>' : ''}`)));
      const r = new Renderer(state);
      r.render(cameraFor(state), 320, 240);
      // pixels showing the text, the frame painted in its order
      return { drawn: frameIds(r.frame).filter((id) => id === 1).length, faces: r.meshOf(0)!.faceCount };
    };
    const far = draw(40, false), near = draw(4, false);
    expect(far.drawn).toBeGreaterThan(0);
    expect(near.faces).toBeGreaterThan(far.faces);
    expect(draw(10, true).drawn).toBe(0);
  });
});

describe('the strings as text', () => {
  it('each line drawn is a transparent <text> where its baseline starts, one em high and as long as the line on screen', () => {
    const { svg } = renderSvg(x3d(`<Viewpoint position="0 0 10"/><Shape><Text string='"Find me" "&amp; me &lt;too&gt;"'><FontStyle size="2"/></Text></Shape>`), { width: 400, height: 300 });
    const f = face('serif-plain');
    const focal = 150 / Math.tan(0.785398 / 2);
    const m = /<g class="labels" fill="transparent" pointer-events="none" font-family="sans-serif">\n<text x="([\d.]+)" y="([\d.]+)" font-size="([\d.]+)" textLength="([\d.]+)" lengthAdjust="spacingAndGlyphs">Find me<\/text>\n<text [^>]*>&amp; me &lt;too&gt;<\/text>/.exec(svg);
    expect(m).not.toBeNull();
    expect(Number(m![1])).toBeCloseTo(200, 1);
    expect(Number(m![2])).toBeCloseTo(150, 1);
    expect(Number(m![3])).toBeCloseTo((focal * 2) / 10, 1);
    const width = Array.from('Find me').reduce((w, c) => w + f.glyphs[c.codePointAt(0)!]![0], 0) * 2 / f.unitsPerEm;
    expect(Number(m![4])).toBeCloseTo((focal * width) / 10, 1);
  });

  it('a Text in view gives its label; one out of view gives none', () => {
    const hidden = renderSvg(x3d(`<Viewpoint position="0 0 10"/><Shape><Text string='"behind"'/></Shape>
      <Transform translation="0 0 20"><Shape><Text string='"out of view"'/></Shape></Transform>`), { width: 200, height: 150 });
    expect(hidden.svg).toContain('>behind</text>');
    expect(hidden.svg).not.toContain('out of view');
  });
});

describe('loadFonts', () => {
  it('resolves once every face the scene\'s Text uses is read (in Node: read at once)', async () => {
    const scene = parseX3D(x3d(`<Shape><Text string='"a"'><FontStyle family='"TYPEWRITER"' style="ITALIC"/></Text></Shape>
      <Transform><Shape><Text string='"b"'><FontStyle family='"SANS"' style="BOLD"/></Text></Shape></Transform>`));
    await loadFonts(scene, 5000);
    expect(faceOf('typewriter-italic')).not.toBeNull();
    expect(faceOf('sans-bold')).not.toBeNull();
  });
});

describe('vertical text', () => {
  it('runs down one em per character, and the next string one size × spacing to the right', () => {
    const f = face('sans-plain');
    const l = layoutText(textOf('string=\'"ab" "c"\'', 'family=\'"SANS"\' horizontal="false" size="2" spacing="1.5"'), f);
    const [a, b, c] = l.glyphs;
    expect(a!.y - b!.y).toBeCloseTo(2, 9);
    expect(c!.x + (f.glyphs['c'.codePointAt(0)!]![0] * 2) / f.unitsPerEm / 2 - (a!.x + (f.glyphs['a'.codePointAt(0)!]![0] * 2) / f.unitsPerEm / 2)).toBeCloseTo(3, 9);
    // upward with topToBottom FALSE
    const up = layoutText(textOf('string=\'"ab"\'', 'horizontal="false" topToBottom="false"'), f);
    expect(up.glyphs[1]!.y).toBeGreaterThan(up.glyphs[0]!.y);
  });
});
