import { describe, expect, it } from 'vitest';
import { LineIndex, X3DParseError, normalizeAttribute, scanStartTags, scanXml } from '../../src/x3d/xml.js';

describe('scanStartTags', () => {
  it('finds start tags and skips comments, CDATA, declarations and end tags', () => {
    const text = `<?xml version="1.0"?>
<!DOCTYPE X3D [ <!ATTLIST X3D a CDATA "<Fake/>"> ]>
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

describe('scanXml rejects, with line and column, what the front ends would treat differently', () => {
  const error = (text: string, maxDepth = 512): string => {
    try {
      scanXml(text, maxDepth, 'f.x3d');
    } catch (e) {
      if (e instanceof X3DParseError) return e.message;
      throw e;
    }
    return 'no error';
  };

  it('nesting deeper than the limit, at the tag that goes too deep, without recursion', () => {
    expect(error('<a>\n<b><c/></b></a>', 2)).toBe('f.x3d:2:4: elements are nested deeper than 2 levels (the limit maxDepth)');
    expect(error('<a><b/><b/></a>', 2)).toBe('no error');
    const deep = '<G>'.repeat(100_000) + '</G>'.repeat(100_000);
    expect(error(deep)).toBe('f.x3d:1:1537: elements are nested deeper than 512 levels (the limit maxDepth)');
  });

  it('raw < and stray & in values, and undefined entities', () => {
    expect(error('<X3D a="1 < 2"/>')).toBe("f.x3d:1:11: malformed XML: '<' is not allowed in an attribute value (write &lt;)");
    expect(error('<X3D a="fish & chips"/>')).toBe("f.x3d:1:14: malformed XML: '&' must start a reference such as &amp;");
    expect(error('<X3D a="&nbsp;"/>')).toMatch(/^f\.x3d:1:9: malformed XML: &nbsp; is not a defined entity/);
    expect(error('<X3D a="&amp;&#65;&#x41;&lt;"/>')).toBe('no error');
  });

  it('entity declarations', () => {
    expect(error('<!DOCTYPE X3D [\n <!ENTITY a "aaaa">\n]><X3D/>')).toMatch(/^f\.x3d:2:2: entity declarations are not supported/);
  });

  it('things never closed', () => {
    expect(error('<X3D><!-- forever')).toBe('f.x3d:1:6: malformed XML: a comment is never closed (-->)');
    expect(error('<X3D a="1')).toBe('f.x3d:1:8: malformed XML: an attribute value is never closed');
    expect(error('<X3D><Scene')).toBe('f.x3d:1:6: malformed XML: a start tag is never closed (>)');
    expect(error('<X3D><![CDATA[ x')).toBe('f.x3d:1:6: malformed XML: a CDATA section is never closed (]]>)');
  });
});
