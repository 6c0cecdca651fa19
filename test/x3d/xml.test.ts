import { describe, expect, it } from 'vitest';
import { LineIndex, normalizeAttribute, scanStartTags } from '../../src/x3d/xml.js';

describe('scanStartTags', () => {
  it('finds start tags and skips comments, CDATA, declarations and end tags', () => {
    const text = `<?xml version="1.0"?>
<!DOCTYPE X3D [ <!ENTITY e "<Fake/>"> ]>
<X3D a="x > y"><!-- <Box/> --><Scene>
<![CDATA[ <Sphere/> ]]><Shape/></Scene></X3D>`;
    const { offsets, names } = scanStartTags(text);
    expect(names).toEqual(['X3D', 'Scene', 'Shape']);
    const lines = new LineIndex(text);
    expect(offsets.map((o) => [lines.line(o), lines.column(o)])).toEqual([[3, 1], [3, 31], [4, 24]]);
  });
});

describe('normalizeAttribute', () => {
  it('turns literal whitespace into spaces and decodes references, as XML 1.0 3.3.3 says', () => {
    expect(normalizeAttribute('a\tb\r\nc\nd')).toBe('a b c d');
    expect(normalizeAttribute('&lt;&amp;&gt;&quot;&apos;&#65;&#x42;')).toBe('<&>"\'AB');
    expect(normalizeAttribute('x&#10;y')).toBe('x\ny');
  });
});
