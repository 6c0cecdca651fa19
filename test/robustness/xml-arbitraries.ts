// Random XML documents built from the pieces that trip scanners up: quotes,
// brackets and '>' inside comments, processing instructions and DOCTYPE
// literals; declarations and parameter-entity references in the internal
// subset; names with characters XML does and does not allow; references,
// raw '<' and '&', ']]>' and '--' where they may or may not stand. The
// robustness tests hold the scan (src/x3d/xml.ts) and the fast-xml-parser
// front end against a browser's own XML parser on them.
import fc from 'fast-check';
import type { XmlElement } from '../../src/x3d/xml.js';

const pick = <T>(...xs: T[]): fc.Arbitrary<T> => fc.constantFrom(...xs);
/** Mostly the first (well-formed pieces), sometimes the second (the ones that must be refused). */
const mostly = <T>(good: fc.Arbitrary<T>, bad: fc.Arbitrary<T>): fc.Arbitrary<T> =>
  fc.oneof({ weight: 8, arbitrary: good }, { weight: 1, arbitrary: bad });
/** Short strings from characters that matter to a scanner, and some that do not. */
const tricky = (chars: string[]): fc.Arbitrary<string> => fc.array(fc.constantFrom(...chars), { maxLength: 8 }).map((a) => a.join(''));
const literalChars = ["'", '"', '>', '<', ']', '[', '&', '%', ' ', 'a', '-', '?', '/'];

const comment = mostly(
  tricky(literalChars).map((t) => `<!--${t.split('--').join('-')}${t.endsWith('-') ? ' ' : ''}-->`),
  fc.oneof(tricky(literalChars).map((t) => `<!--${t}--${t}-->`), fc.constant('<!-- never closed')), // '--' inside: not allowed
);
const pi = fc.tuple(mostly(pick('pi', 'xml-stylesheet', 'x3d-note'), pick('xml', 'XML', '1pi', 'p:i')), tricky(literalChars))
  .map(([target, body]) => `<?${target} ${body.split('?>').join('')}?>`);
const declaration = pick(
  '<!ENTITY t "INJECTED">', '<!ENTITY t SYSTEM "file:///etc/passwd">', '<!ENTITY % p "x">',
  '<!ATTLIST WorldInfo title CDATA "&t;">', '<!ATTLIST WorldInfo title CDATA "injected">', '<!ATTLIST Group a CDATA "x">',
  '<!ELEMENT X3D ANY>', '<!NOTATION n SYSTEM "x">', '%p;', 'junk',
);
const subsetItem = fc.oneof(
  { weight: 4, arbitrary: comment }, { weight: 3, arbitrary: pi }, { weight: 1, arbitrary: declaration },
  { weight: 2, arbitrary: pick(' ', '\n') }, { weight: 1, arbitrary: pick(']', '>', "'", '"') },
);
const literal = fc.tuple(pick('"', "'"), tricky(literalChars)).map(([q, t]) => `${q}${t.split(q).join('')}${q}`);
const pubid = fc.tuple(pick('"', "'"), tricky(['I', 'S', 'O', '/', ' ', '-', "'", '(', ':', '<'])).map(([q, t]) => `${q}${t.split(q).join('')}${q}`);
const externalId = mostly(fc.oneof(
  fc.constant(''),
  literal.map((l) => ` SYSTEM ${l}`),
  fc.tuple(pubid, literal).map(([a, b]) => ` PUBLIC ${a} ${b}`),
), literal.map((l) => ` PUBLIC ${l}`)); // no system literal: malformed
const doctype = fc.oneof(
  { weight: 2, arbitrary: fc.constant('') },
  {
    weight: 6,
    arbitrary: fc.tuple(pick('X3D', 'x3d'), externalId, fc.option(fc.array(subsetItem, { maxLength: 5 }), { nil: null }), pick('', ' '))
      .map(([name, id, subset, s]) => `<!DOCTYPE ${name}${id}${subset === null ? '' : ` [${subset.join('')}]`}${s}>`),
  },
  { weight: 1, arbitrary: pick('<!doctype X3D>', '<!DOCTYPE>', '<!DOCTYPE X3D [', '<!DOCTYPE X3D junk>') },
);

const name = mostly(pick('Group', 'Shape', 'WorldInfo', 'Transform', '_a', 'a-b', 'a.b', 'a1', 'é', 'ä·b', 'x3d:Box'),
  pick('y:Box', '1a', 'a%b', '×', '-a', 'a:b:c', ':a', 'xmlns:a', 'toString', '__proto__', 'constructor'));
const attrName = mostly(pick('title', 'info', 'DEF', 'a', 'xml:lang', '_b', 'c-d', 'é', 'xmlns:x3d', 'x3d:a', 'xmlns:y', 'y:a', 'xmlns'),
  pick('p:q', '2e', 'f%g', 'a:', 'valueOf', 'hasOwnProperty', 'xmlns:xmlns', 'xmlns:xml'));
const valueChars = ['a', ' ', '&amp;', '&lt;', '&#65;', '&#x42;', '>', '"', "'", '\t', '\n', ']]>', '/'];
const badValueChars = ['&t;', '&', '<', '&#0;'];
const namespace = pick('u', 'urn:x3d', 'http://www.w3.org/XML/1998/namespace', 'http://www.w3.org/2000/xmlns/', '', 'a b');
const attribute = fc.oneof(
  { weight: 4, arbitrary: fc.tuple(attrName, pick('"', "'"), mostly(tricky(valueChars), tricky([...valueChars, ...badValueChars])), pick(' ', ' ', '\n', ''))
    .map(([n, q, v, s]) => `${s}${n}=${q}${n.startsWith('xmlns') ? 'u' : v.split(q).join('')}${q}`) },
  { weight: 1, arbitrary: fc.tuple(pick('xmlns:x3d', 'xmlns:y', 'xmlns'), namespace).map(([n, u]) => ` ${n}="${u}"`) },
);
const text = mostly(tricky(['x', ' ', '&amp;', '>', '\n', ']', '<![CDATA[ < & ]]>']), tricky(['&t;', '&', ']]>', 'x']));

type Tree = { name: string; attributes: string[]; children: (Tree | string)[] };
const tree: fc.Arbitrary<Tree> = fc.letrec((tie) => ({
  node: fc.record({
    name,
    attributes: fc.array(attribute, { maxLength: 3 }),
    children: fc.array(fc.oneof({ maxDepth: 3, depthIdentifier: 'tree' }, { weight: 1, arbitrary: text },
      { weight: 1, arbitrary: comment }, { weight: 1, arbitrary: pi }, { weight: 2, arbitrary: tie('node') as fc.Arbitrary<Tree> }),
    { maxLength: 3 }),
  }),
})).node as fc.Arbitrary<Tree>;

/** End tags mostly as they must be, now and then with white space where XML allows it or does not. */
const endings = ['', '', '', '', '', ' ', '\n', '\u00a0'];
let ending = 0;
function write(t: Tree | string): string {
  if (typeof t === 'string') return t;
  const open = `<${t.name}${t.attributes.map((a) => (/^\s/.test(a) ? a : ` ${a}`)).join('')}`;
  const close = endings[ending++ % endings.length]!;
  return t.children.length === 0 ? `${open}/>` : `${open}>${t.children.map(write).join('')}</${t.name}${close}>`;
}

/** A whole document: an optional declaration, prolog comments and PIs, a DOCTYPE, the root and what may follow it. */
export const xmlDocument: fc.Arbitrary<string> = fc.tuple(
  mostly(pick('', '<?xml version="1.0" encoding="UTF-8"?>\n', "<?xml version='1.1' standalone='no'?>"),
    pick(' <?xml version="1.0"?>', '<?xml encoding="UTF-8"?>', '<?xml version="1.0" standalone="maybe"?>', '<?xml version="1.0"encoding="UTF-8"?>',
      '<?xml version="1.0" standalone="yes" encoding="UTF-8"?>', '<?xml version="1.0\'?>', '<?xml version="1.0" other="x"?>', '\ufeff<X3D/>')),
  fc.array(fc.oneof(comment, pi), { maxLength: 2 }), doctype, pick('', '\n'),
  tree.map((t) => ({ ...t, name: 'X3D' })), mostly(pick('', '\n', '<!-- after -->'), pick('text after', '<X3D/>', '\u00a0', '\u2028', '\ufeff')),
).map(([decl, prolog, dt, s, root, after]) => `${decl}${prolog.join('')}${dt}${s}${write(root)}${after}`);

/**
 * An element tree as plain data, to compare two front ends' results; the
 * attributes sorted by name (Chromium lists namespace declarations first,
 * and no field's meaning depends on where it stands).
 */
export function plain(el: XmlElement | { name: string; attributes: [string, string][]; children: unknown[] }): unknown {
  const attributes = el.attributes.map(([k, v]) => [k, v]).sort((a, b) => (a[0]! < b[0]! ? -1 : a[0]! > b[0]! ? 1 : 0));
  return { name: el.name, attributes, children: (el.children as XmlElement[]).map(plain) };
}
