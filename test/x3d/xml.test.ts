import { describe, expect, it } from 'vitest';
import { LineIndex, X3DParseError, normalizeAttribute, scanStartTags, scanXml, type ScanWork } from '../../src/x3d/xml.js';

describe('scanStartTags', () => {
  it('finds start tags and skips comments, CDATA, declarations and end tags', () => {
    const text = `<?xml version="1.0"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd" >
<!-- <Fake/> --> <?pi <Fake/> ?>
<X3D a="x > y"><!-- <Box/> --><Scene>
<![CDATA[ <Sphere/> ]]><Shape/></Scene></X3D>`;
    const { offsets, names } = scanStartTags(text);
    expect(names).toEqual(['X3D', 'Scene', 'Shape']);
    const lines = new LineIndex(text);
    expect(offsets.map((o) => [lines.line(o), lines.column(o)])).toEqual([[4, 1], [4, 31], [5, 24]]);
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
      scanXml(text, { maxDepth, maxElements: 1e6, maxValues: 1e6 }, 'f.x3d');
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

describe('the DOCTYPE, read by its grammar', () => {
  const error = (text: string): string => {
    try {
      scanXml(text, { maxDepth: 512, maxElements: 1e6, maxValues: 1e6 }, 'f.x3d');
    } catch (e) {
      if (e instanceof X3DParseError) return e.message;
      throw e;
    }
    return 'no error';
  };
  const X3D = '<X3D><Scene><WorldInfo title="&amp;"/></Scene></X3D>';

  it('takes the DOCTYPEs X3D files carry, with comments and processing instructions inside', () => {
    expect(error(`<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "https://www.web3d.org/specifications/x3d-3.3.dtd">${X3D}`)).toBe('no error');
    expect(error(`<!DOCTYPE X3D SYSTEM 'x3d-4.0.dtd'>\n${X3D}`)).toBe('no error');
    expect(error(`<!DOCTYPE X3D>${X3D}`)).toBe('no error');
    expect(error(`<!DOCTYPE X3D [ ]>${X3D}`)).toBe('no error');
    expect(error(`<!DOCTYPE X3D [\n\t]>${X3D}`)).toBe('no error');
  });

  it('refuses an internal subset that holds anything, even comments and processing instructions alone', () => {
    expect(error(`<!DOCTYPE X3D [ <!-- "a ' quote ]> --> <?note ' "]> ?> ]>${X3D}`)).toBe(
      'f.x3d:1:17: a DOCTYPE with an internal subset is not supported (X3D files do not need one): only white space may stand between its brackets');
    expect(error(`<!DOCTYPE X3D [<?pi ?'>'?>]>${X3D}`)).toMatch(/^f\.x3d:1:16: a DOCTYPE with an internal subset is not supported/);
  });

  it('a quote in a comment does not hide the declarations after it', () => {
    // the attack: a scanner that takes the comment's quote as a string start skips to the next quote
    expect(error(`<!DOCTYPE X3D [<!-- ' --><!ENTITY t "INJECTED"><!-- ' --><!ATTLIST WorldInfo title CDATA "&t;">]>${X3D}`))
      .toBe('f.x3d:1:26: entity declarations are not supported: X3D files do not need them, and expanding them can be abused');
    expect(error(`<!DOCTYPE X3D [<?pi ' ?><!ATTLIST WorldInfo title CDATA "x"><?pi ' ?>]>${X3D}`))
      .toMatch(/^f\.x3d:1:25: attribute-list declarations \(<!ATTLIST>\) are not supported/);
    // and a quote inside a literal does not end it early
    expect(error(`<!DOCTYPE X3D SYSTEM "it's.dtd" [<!ENTITY t "x">]>${X3D}`)).toMatch(/^f\.x3d:1:34: entity declarations/);
  });

  it('refuses every declaration, and parameter-entity references', () => {
    expect(error(`<!DOCTYPE X3D [<!ATTLIST WorldInfo title CDATA "injected">]>${X3D}`)).toMatch(/^f\.x3d:1:16: attribute-list declarations/);
    expect(error(`<!DOCTYPE X3D [<!ELEMENT X3D ANY>]>${X3D}`)).toMatch(/^f\.x3d:1:16: element declarations/);
    expect(error(`<!DOCTYPE X3D [<!NOTATION n SYSTEM "x">]>${X3D}`)).toMatch(/^f\.x3d:1:16: notation declarations/);
    expect(error(`<!DOCTYPE X3D [ %ext; ]>${X3D}`)).toMatch(/^f\.x3d:1:17: parameter-entity references/);
    expect(error(`<!DOCTYPE X3D [ <!entity a "b"> ]>${X3D}`)).toMatch(/^f\.x3d:1:17: malformed XML: the DOCTYPE's internal subset may hold only/);
    // a declaration after comments is named, wherever it is
    expect(error(`<!DOCTYPE X3D [ <!-- a --> <?b c?> <!ENTITY t "x"> ]>${X3D}`)).toMatch(/^f\.x3d:1:36: entity declarations/);
  });

  it('malformed DOCTYPEs, at their place', () => {
    expect(error(`<!DOCTYPE X3D [ <!-- never closed ]>${X3D}`)).toBe('f.x3d:1:17: malformed XML: a comment is never closed (-->)');
    expect(error(`<!DOCTYPE X3D [ <!-- a -- b --> ]>${X3D}`)).toBe("f.x3d:1:24: malformed XML: '--' is not allowed inside a comment");
    expect(error('<!DOCTYPE X3D SYSTEM "never closed><X3D/>')).toBe('f.x3d:1:22: malformed XML: a quoted string in the DOCTYPE is never closed');
    expect(error(`<!DOCTYPE X3D PUBLIC "a<b" "c">${X3D}`)).toBe('f.x3d:1:22: malformed XML: a public identifier holds a character it may not');
    expect(error(`<!DOCTYPE X3D [ ${X3D}`)).toMatch(/^f\.x3d:1:17: malformed XML: the DOCTYPE's internal subset may hold only/);
    expect(error(`<!DOCTYPE X3D><!DOCTYPE X3D>${X3D}`)).toBe('f.x3d:1:15: malformed XML: a second DOCTYPE');
    expect(error(`<!doctype X3D>${X3D}`)).toBe("f.x3d:1:1: malformed XML: '<!' must start a comment, a CDATA section or the DOCTYPE");
    expect(error(`<!DOCTYPE X3D junk>${X3D}`)).toBe('f.x3d:1:15: malformed XML: the DOCTYPE should end here (>)');
  });
});

describe('start tags', () => {
  const error = (text: string, limits = {}): string => {
    try {
      scanXml(text, { maxDepth: 512, maxElements: 1e6, maxValues: 1e6, ...limits }, 'f.x3d');
    } catch (e) {
      if (e instanceof X3DParseError) return e.message;
      throw e;
    }
    return 'no error';
  };

  it('attributes by the grammar: a name, =, a quoted value, white space between', () => {
    expect(error('<X3D a = "1"\tb=\'2\'\n/>')).toBe('no error');
    expect(error('<X3D a="1"b="2"/>')).toBe('f.x3d:1:11: malformed XML: attributes must be separated by white space');
    expect(error('<X3D solid/>')).toBe('f.x3d:1:6: malformed XML: attribute \'solid\' has no value (write solid="…")');
    expect(error('<X3D a=1/>')).toBe("f.x3d:1:8: malformed XML: the value of attribute 'a' must be quoted");
    expect(error('<X3D / >')).toBe("f.x3d:1:6: malformed XML: '/' is not allowed in a start tag");
  });

  it('counts the values of a long attribute before any front end copies it', () => {
    const point = '1 2 3 '.repeat(40);
    expect(error(`<X3D>\n<Coordinate point="${point}"/></X3D>`, { maxValues: 100 }))
      .toBe("f.x3d:2:13: attribute 'point' of <Coordinate> holds 120 values, more than the limit of 100 (maxValues)");
    expect(error(`<X3D>\n<Coordinate point="${point}"/></X3D>`, { maxValues: 120 })).toBe('no error');
    // commas, tabs and runs of white space count as the field tokenizer counts them
    expect(error(`<X3D a="${'7,\t '.repeat(101)}"/>`, { maxValues: 100 })).toMatch(/holds 101 values/);
  });

  it('attributes past four per element the limit allows', () => {
    const many = Array.from({ length: 41 }, (_, i) => `a${i}="1"`).join(' ');
    expect(error(`<X3D ${many}/>`, { maxElements: 10 })).toMatch(/^f\.x3d:1:\d+: the document has more than 40 attributes \(4 for each element the limit maxElements allows\)$/);
    expect(error(`<X3D ${many.slice(0, many.lastIndexOf(' '))}/>`, { maxElements: 10 })).toBe('no error');
  });
});

describe('the scan is linear in the text', () => {
  // Each search remembers what it found; a search that went to the end of the
  // document from every tag made 200,000 empty groups take seconds.
  const searched = (text: string): number => {
    const work: ScanWork = { searched: 0 };
    scanXml(text, { maxDepth: 512, maxElements: 1e7, maxValues: 1e7 }, 'f.x3d', work);
    return work.searched / text.length;
  };
  const docs: [string, (n: number) => string][] = [
    ['empty sibling groups', (n) => `<X3D><Scene>${'<Group/>'.repeat(n)}</Scene></X3D>`],
    ['text between tags', (n) => `<X3D><Scene>${'<Group> x </Group>\n'.repeat(n)}</Scene></X3D>`],
    ['attributes with references', (n) => `<X3D><Scene>${'<WorldInfo title="a &amp; b" info=\'"c"\'/>'.repeat(n)}</Scene></X3D>`],
    ['comments and CDATA', (n) => `<X3D><Scene>${'<!-- c --><Group><![CDATA[ d ]]></Group>'.repeat(n)}</Scene></X3D>`],
  ];
  for (const [what, make] of docs) {
    it(`${what}: the searches pass over each character a bounded number of times, at any size`, () => {
      const small = searched(make(1000)), large = searched(make(4000));
      expect(small).toBeLessThan(5);
      expect(large).toBeLessThan(5);
      expect(large).toBeLessThan(small * 1.05);
    });
  }
});
